// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The Han-Brach forward model against the published ARC-CSI 2017 tables
// (docs/pedestrian-throw.md, "Validation data"). Inputs are published to three decimals, so
// outputs are compared within 0.03 (ft, ft/s, s); tau_c is compared within 0.005 s with the
// spec's consistent formula (from v''_c0), not the published column.
#include "pedestrian/model.h"
#include "publishedcases.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace trajecta::core;
using namespace trajecta::testing;

class TestPedestrianModel : public QObject {
    Q_OBJECT
private slots:
    void publishedTable_data();
    void publishedTable();
    void grade_zero_reduces_to_flat();
    void throwDistanceGrowsWithSpeed();
    void uphillShortensThrow();
    void impossibleInputs_data();
    void impossibleInputs();
    void rangeWarnings();
    void riderVaultIgnoresVehicle();
};

void TestPedestrianModel::publishedTable_data()
{
    QTest::addColumn<int>("type");
    QTest::addColumn<QVector<double>>("in");  // vc0 a0 fp h s1 xL alpha theta mu m mp s0
    QTest::addColumn<QVector<double>>("out"); // vpp vp0 R tpI s sp tp tc1 s2 sc tc d
    const int wrap = int(ImpactType::Wrap), fwd = int(ImpactType::ForwardProjection);
    // tc here is the consistent value, from v''_c0 (2.114, 2.233, 1.795 s). The spec prints
    // 2.209 s for M6, but its own Q of 1.233 at the published parameters needs 2.233 s, and so
    // does the formula (0.111 s + 43.558 ft/s / (0.638 g)); the spec's 2.209 is a misprint.
    QTest::newRow("S8") << wrap << QVector<double>{49.867, 0.719,  0.548, 3.5,    0,     5.0,
                                                   1.0,    15.996, 0.684, 86.871, 1.834, 7.0}
                        << QVector<double>{45.544, 45.544, 43.700, 1.143,  26.200, 74.900,
                                           2.867,  0.145,  44.829, 51.829, 2.114,  -23.071};
    QTest::newRow("M6") << wrap << QVector<double>{46.200, 0.638, 0.664, 2.0,    0,     5.0,
                                                   1.0,    4.998, 0.592, 82.054, 0.684, 5.0}
                        << QVector<double>{43.558, 43.558, 21.252, 0.601,  30.848, 57.100,
                                           2.300,  0.111,  46.189, 51.189, 2.233,  -5.911};
    QTest::newRow("S2a") << fwd << QVector<double>{41.844, 0.706, 0.486, 3.0,     0,     9.0,
                                                   1.281,  0,     0.786, 154.068, 4.600, 8.0}
                         << QVector<double>{36.167, 46.313, 20.000, 0.634,  40.100, 69.100,
                                            2.900,  0.202,  28.778, 36.778, 1.795,  -32.322};
}

void TestPedestrianModel::publishedTable()
{
    QFETCH(int, type);
    QFETCH(QVector<double>, in);
    QFETCH(QVector<double>, out);
    const PedestrianInputs inputs = imperialInputs(in[0], in[1], in[2], in[3], in[4], in[5], in[6],
                                                   in[7], in[8], in[9], in[10], in[11]);
    const PedestrianOutputs o = evaluatePedestrianChecked(inputs, ImpactType(type));
    const double got[] = {fromSI(o.vpp, "ft/s"),
                          fromSI(o.vp0, "ft/s"),
                          fromSI(o.R, "ft"),
                          o.tpI,
                          fromSI(o.s, "ft"),
                          fromSI(o.sp, "ft"),
                          o.tp,
                          o.tc1,
                          fromSI(o.s2, "ft"),
                          fromSI(o.sc, "ft"),
                          o.tc,
                          fromSI(o.d, "ft")};
    const char* names[] = {"vpp", "vp0", "R", "tpI", "s", "sp", "tp", "tc1", "s2", "sc", "tc", "d"};
    for (int i = 0; i < 12; ++i) {
        const double tol = QString(names[i]) == "tc" ? 0.005 : 0.03;
        QVERIFY2(std::abs(got[i] - out[i]) <= tol,
                 qPrintable(QString("%1: got %2, published %3 (tolerance %4)")
                                .arg(names[i])
                                .arg(got[i], 0, 'f', 4)
                                .arg(out[i], 0, 'f', 3)
                                .arg(tol)));
    }
}

void TestPedestrianModel::grade_zero_reduces_to_flat()
{
    // With phi = 0 the flight and slide are the textbook flat-ground formulas.
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 500; ++k) {
        PedestrianInputs in =
            imperialInputs(30 + 40 * u(rng), 0.5 + 0.4 * u(rng), 0.4 + 0.5 * u(rng), 2 + 3 * u(rng),
                           0, 5 + 5 * u(rng), 1.0, 25 * u(rng), 0.3 + 0.7 * u(rng), 90, 5, 7);
        PedestrianOutputs o;
        QCOMPARE(evaluatePedestrian(in, ImpactType::Wrap, o), ModelStatus::Ok);
        const double g = in.g, vx = o.vp0 * std::cos(in.theta), vy = o.vp0 * std::sin(in.theta);
        const double t = (vy + std::sqrt(vy * vy + 2 * g * in.h)) / g;
        QVERIFY(std::abs(o.R - vx * t) < 1e-9);
        const double vland = vx + in.mu * (vy - g * t);
        const double s = vland > 0 ? vland * vland / (2 * g * in.fp) : 0.0;
        QVERIFY(std::abs(o.s - s) < 1e-9);
    }
}

void TestPedestrianModel::throwDistanceGrowsWithSpeed()
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 300; ++k) {
        PedestrianInputs in =
            imperialInputs(25, 0.5 + 0.4 * u(rng), 0.4 + 0.5 * u(rng), 2 + 3 * u(rng), 0,
                           5 + 5 * u(rng), 1.0 + 0.3 * u(rng), 25 * u(rng), 0.3 + 0.5 * u(rng),
                           60 + 100 * u(rng), 2 + 4 * u(rng), 5 + 9 * u(rng));
        in.phi = toSI(-3 + 6 * u(rng), "deg");
        double last = -1;
        for (double v = 30; v <= 90; v += 1) {
            in.vc0 = toSI(v, "ft/s");
            PedestrianOutputs o;
            QCOMPARE(evaluatePedestrian(in, ImpactType::Wrap, o), ModelStatus::Ok);
            QVERIFY2(o.sp > last, "throw distance must grow with impact speed");
            last = o.sp;
        }
    }
}

void TestPedestrianModel::uphillShortensThrow()
{
    PedestrianInputs in = arcCsiS8();
    const double flat = evaluatePedestrianChecked(in, ImpactType::Wrap).sp;
    in.phi = toSI(3, "deg");
    const double up = evaluatePedestrianChecked(in, ImpactType::Wrap).sp;
    in.phi = toSI(-3, "deg");
    const double down = evaluatePedestrianChecked(in, ImpactType::Wrap).sp;
    QVERIFY(up < flat);
    QVERIFY(down > flat);
}

void TestPedestrianModel::impossibleInputs_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("expectedField");
    QTest::addColumn<QString>("words");
    QTest::newRow("stops before separation") << "vc0" << 3.0 << "vc0"
                                             << "stops before separation";
    QTest::newRow("never stops downhill") << "phi" << -40.0 << "phi"
                                          << "never stops";
    QTest::newRow("negative height") << "h" << -1.0 << "h"
                                     << "negative";
    QTest::newRow("zero vehicle mass") << "m" << 0.0 << "m"
                                       << "positive";
    QTest::newRow("negative pedestrian mass") << "mp" << -2.0 << "mp"
                                              << "positive";
    QTest::newRow("zero drag") << "fp" << 0.0 << "fp"
                               << "positive";
    QTest::newRow("launch angle 90") << "theta" << 90.0 << "theta"
                                     << "-90 deg and 90 deg";
    QTest::newRow("zero a2") << "a2" << 0.0 << "a2"
                             << "positive";
}

void TestPedestrianModel::impossibleInputs()
{
    QFETCH(QString, field);
    QFETCH(double, value);
    QFETCH(QString, expectedField);
    QFETCH(QString, words);
    PedestrianInputs in = arcCsiS8();
    const auto* info = findPedestrianInput(field.toStdString());
    QVERIFY(info);
    const char* unit = info->dimension == Dimension::Speed    ? "ft/s"
                       : info->dimension == Dimension::Length ? "ft"
                       : info->dimension == Dimension::Angle  ? "deg"
                       : info->dimension == Dimension::Mass   ? "slug"
                                                              : "";
    in.*(info->member) = toSI(value, unit);
    try {
        evaluatePedestrianChecked(in, ImpactType::Wrap);
        QFAIL("expected a ModelError");
    } catch (const ModelError& e) {
        QCOMPARE(QString::fromStdString(e.field()), expectedField);
        QVERIFY2(QString(e.what()).contains(words), e.what());
    }
}

void TestPedestrianModel::rangeWarnings()
{
    PedestrianInputs in = arcCsiS8();
    QVERIFY(pedestrianRangeWarnings(in, ImpactType::Wrap).empty());
    in.a0 = 0.3;
    const auto w = pedestrianRangeWarnings(in, ImpactType::Wrap);
    QCOMPARE(w.size(), size_t(1));
    QVERIFY(QString::fromStdString(w[0]).contains("a0"));
    // Out-of-range inputs are warnings only: the model still evaluates.
    QVERIFY(evaluatePedestrianChecked(in, ImpactType::Wrap).sp > 0);
    // The published M6 inputs (theta = 4.998 deg, mu/fp = 0.89) are inside the ranges as
    // published (whole degrees, one decimal); a clearly lower angle still warns.
    PedestrianInputs m6 = arcCsiM6();
    QVERIFY(pedestrianRangeWarnings(m6, ImpactType::Wrap).empty());
    m6.theta = toSI(4.0, "deg");
    QCOMPARE(pedestrianRangeWarnings(m6, ImpactType::Wrap).size(), size_t(1));
}

void TestPedestrianModel::riderVaultIgnoresVehicle()
{
    // Published rider example: 53.9 ft/s, fp = 0.76, theta = 9.9 deg gave R = 43.8 ft and
    // s = 32.4 ft. The launch height was not published; a seated rider's CG is about 3.3 ft.
    PedestrianInputs in;
    in.vc0 = toSI(53.9, "ft/s");
    in.fp = 0.76;
    in.theta = toSI(9.9, "deg");
    in.h = toSI(3.3, "ft");
    const PedestrianOutputs o = evaluatePedestrianChecked(in, ImpactType::RiderVault);
    QVERIFY(!o.vehicleOutputs);
    QCOMPARE(o.vp0, in.vc0);
    QVERIFY(std::abs(fromSI(o.s, "ft") - 32.4) < 1.5);
    QVERIFY(std::abs(fromSI(o.R, "ft") - 43.8) < 3.0);
}

QTEST_APPLESS_MAIN(TestPedestrianModel)
#include "test_pedestrianmodel.moc"
