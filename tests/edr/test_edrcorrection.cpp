// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The EDR off-axis correction (docs/edr-offaxis.md) against the published worked example of
// Scurlock, Rich and Poe (2019) for recorder A of the 2018 IPTM crash test 3, and the
// physics that must hold whatever the inputs: Newton's third law, momentum, the R0 line,
// the zero box, the corridor, mounting transforms, maps and the Monte Carlo.
#include "edr/correction.h"
#include "edr/corridor.h"
#include "edr/map.h"
#include "edr/montecarlo.h"
#include "edr/montecarlobatch.h"
#include "edr/montecarlosummary.h"
#include "edr/pulse.h"
#include "edr/recorder.h"
#include "edr/vehicle.h"
#include "stats/percentile.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <random>

using namespace trajecta::core;

namespace {

EdrVehicle vehicle(double weightLb, double lengthIn, double wheelbaseIn, double rxFt, double ryFt)
{
    EdrVehicle v;
    v.mass.value = Quantity::fromText(std::to_string(weightLb) + " lb", Dimension::Mass);
    v.length.value = Quantity::fromSI(toSI(lengthIn, "in"), Dimension::Length, "in");
    v.wheelbase.value = Quantity::fromSI(toSI(wheelbaseIn, "in"), Dimension::Length, "in");
    v.impulseX.value = Quantity::fromSI(toSI(rxFt, "ft"), Dimension::Length, "ft");
    v.impulseY.value = Quantity::fromSI(toSI(ryFt, "ft"), Dimension::Length, "ft");
    return v;
}

// The test's two vehicles. Vehicle 2's impulse centroid is its front bumper, 84.56 in
// ahead of its CG: the paper prints 7.05 ft, and its h2 = -0.537 ft needs the unrounded value.
EdrVehicle malibu()
{
    return vehicle(2832, 190, 107, -8.2, 1.46);
}
EdrVehicle leSabre()
{
    return vehicle(3755, 200, 112, fromSI(toSI(84.56, "in"), "ft"), 1.3);
}

/// A map window around the Malibu's footprint (110 in behind the CG to 80 in ahead, 35 in
/// each side) with nx by ny cells.
EdrMapGrid malibuGrid(int nx, int ny)
{
    EdrMapGrid g;
    g.xMin = -toSI(110.0, "in");
    g.xMax = toSI(80.0, "in");
    g.yMin = -toSI(35.0, "in");
    g.yMax = toSI(35.0, "in");
    g.nx = nx;
    g.ny = ny;
    return g;
}

EdrChainInput chainInput(Vec2 dvAmph, Vec2 rAft)
{
    const EdrVehicle v1 = malibu(), v2 = leSabre();
    EdrChainInput in;
    in.dvA = {toSI(dvAmph.x, "mph"), toSI(dvAmph.y, "mph")};
    in.rA = {toSI(rAft.x, "ft"), toSI(rAft.y, "ft")};
    in.r = v1.impulseCentroid();
    in.k2 = v1.radiusOfGyrationSquared();
    in.m = v1.mass.si();
    in.rOther = v2.impulseCentroid();
    in.k2Other = v2.radiusOfGyrationSquared();
    in.mOther = v2.mass.si();
    in.theta2 = toSI(-90.0, "deg");
    in.restitution = 0.15;
    return in;
}

EdrChainInput recorderA()
{
    return chainInput({5.09, -24.19}, {-7.80, -1.50});
}

double mph(double si)
{
    return fromSI(si, "mph");
}
double ft(double si)
{
    return fromSI(si, "ft");
}

#define CHECK_NEAR(got, want, tol)                                                                 \
    QVERIFY2(std::abs((got) - (want)) <= (tol), qPrintable(QString("%1 = %2, expected %3 +- %4")   \
                                                               .arg(#got)                          \
                                                               .arg(got, 0, 'g', 12)               \
                                                               .arg(want)                          \
                                                               .arg(tol)))

} // namespace

class TestEdrCorrection : public QObject {
    Q_OBJECT
private slots:
    void publishedExample_data();
    void publishedExample();
    void macInnisRadiusOfGyration();
    void forwardMapRoundTrip();
    void newtonThirdLaw();
    void momentumConsistency();
    void recorderInVehicleTwo();
    void mounting_data();
    void mounting();
    void pulseOfRecorderAInVehicleAxes();
    void r0Line();
    void r0LineRefusal();
    void mapBlowsUpNearR0Line();
    void mapFlatWithoutModification();
    void mapCorrectionsUndoTheModel();
    void zeroBox();
    void corridorPublishedValues_data();
    void corridorPublishedValues();
    void corridorContinuity_data();
    void corridorContinuity();
    void thresholdOffsetRoundTrip();
    void monteCarloReproducible();
    void monteCarloMatchesChain_data();
    void monteCarloMatchesChain();
    void monteCarloBracketsTruth_data();
    void monteCarloBracketsTruth();
    void monteCarloCuts();
    void monteCarloCorridorWidens();
    void monteCarloFailedCountedNotSummarised();
    void monteCarloRedrawnEqualsKept_data();
    void monteCarloRedrawnEqualsKept();
    void monteCarloBlocksMatchReference_data();
    void monteCarloBlocksMatchReference();
    void monteCarloSummaryLoopsMatchScalar();
    void monteCarloKeptSummaryIsExact_data();
    void monteCarloKeptSummaryIsExact();
};

void TestEdrCorrection::publishedExample_data()
{
    // Published to three decimals (closing speed to two): tolerance half a unit in the last
    // digit plus rounding of the inputs' own three-digit prints.
    QTest::addColumn<double>("got");
    QTest::addColumn<double>("published");
    QTest::addColumn<double>("tol");
    EdrChainResult r;
    QCOMPARE(solveEdrChain(recorderA(), r), EdrStatus::Ok);
    const double t3 = 0.0006;
    const Vec2 u{r.dvCg[0].x / norm(r.dvCg[0]), r.dvCg[0].y / norm(r.dvCg[0])};
    QTest::newRow("k1") << ft(std::sqrt(malibu().radiusOfGyrationSquared())) << 4.568 << t3;
    QTest::newRow("k2") << ft(std::sqrt(leSabre().radiusOfGyrationSquared())) << 4.795 << t3;
    QTest::newRow("a") << r.R.a << 0.895 << t3;
    QTest::newRow("b") << r.R.b << -0.589 << t3;
    QTest::newRow("c") << r.R.c << 0.546 << t3;
    QTest::newRow("d") << r.R.d << 4.065 << t3;
    QTest::newRow("|R|") << r.R.det << 3.960 << t3;
    QTest::newRow("dv1x") << mph(r.dvCg[0].x) << 1.624 << t3;
    QTest::newRow("dv1y") << mph(r.dvCg[0].y) << -6.169 << t3;
    QTest::newRow("|dv1|") << mph(norm(r.dvCg[0])) << 6.379 << t3;
    QTest::newRow("pdof ux") << u.x << 0.255 << t3;
    QTest::newRow("pdof uy") << u.y << -0.967 << t3;
    QTest::newRow("dw1") << r.dw[0] << 3.389 << t3;
    QTest::newRow("dv2x v1 axes") << mph(r.dvOtherInOwnAxes.x) << -1.225 << t3;
    QTest::newRow("dv2y v1 axes") << mph(r.dvOtherInOwnAxes.y) << 4.652 << t3;
    QTest::newRow("dv2x v2 axes") << mph(r.dvCg[1].x) << -4.652 << t3;
    QTest::newRow("dv2y v2 axes") << mph(r.dvCg[1].y) << -1.225 << t3;
    QTest::newRow("h1") << ft(r.h[0]) << 7.558 << t3;
    QTest::newRow("h2") << ft(r.h[1]) << -0.537 << t3;
    QTest::newRow("gamma1") << r.gamma[0] << 0.268 << t3;
    QTest::newRow("gamma2") << r.gamma[1] << 0.988 << t3;
    QTest::newRow("closing pdof") << mph(r.closingPdof) << 24.967 << t3;
    QTest::newRow("cos phi") << r.cosPhi << -0.967 << t3;
    QTest::newRow("closing speed") << mph(r.closingSpeed) << 25.82 << 0.006;
}

void TestEdrCorrection::publishedExample()
{
    QFETCH(double, got);
    QFETCH(double, published);
    QFETCH(double, tol);
    CHECK_NEAR(got, published, tol);
}

void TestEdrCorrection::macInnisRadiusOfGyration()
{
    // k^2 = 0.1478 L WB does not depend on the mass; I does, linearly.
    EdrVehicle v = malibu();
    const double k2 = v.radiusOfGyrationSquared();
    const double I = v.yawInertiaSI();
    v.mass.value.si *= 2.0;
    CHECK_NEAR(v.radiusOfGyrationSquared(), k2, 1e-15);
    CHECK_NEAR(v.yawInertiaSI(), 2.0 * I, 1e-9 * I);
    CHECK_NEAR(ft(ft(k2)), 0.1478 * (190.0 / 12.0) * (107.0 / 12.0), 1e-12);
    const UncertainQuantity u = v.yawInertiaUncertain();
    QCOMPARE(u.distribution, Distribution::Relative);
    CHECK_NEAR(u.rel, 0.048, 0.0);
    // A measured inertia wins.
    v.yawInertia = UncertainQuantity{};
    v.yawInertia->value = Quantity::fromText("1836.7 slug*ft^2", Dimension::MomentOfInertia);
    CHECK_NEAR(v.radiusOfGyrationSquared(), v.yawInertia->si() / v.mass.si(), 1e-15);
}

void TestEdrCorrection::forwardMapRoundTrip()
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < 1000; ++k) {
        const Vec2 r{u(rng), u(rng)}, rA{u(rng), u(rng)}, dv{u(rng), u(rng)};
        const double k2 = 1.0 + std::abs(u(rng));
        const OffAxisMatrix R = offAxisMatrix(r, rA, k2);
        CHECK_NEAR(R.det, 1.0 + dot(r, rA) / k2, 1e-12);
        if (std::abs(R.det) < 1e-3)
            continue;
        // Delta v^A = Delta v^CG + Delta omega x r^A with Delta omega = (r x Delta v^CG) / k^2.
        const double dw = cross(r, dv) / k2;
        const Vec2 a = R.apply(dv);
        CHECK_NEAR(a.x, dv.x - dw * rA.y, 1e-12);
        CHECK_NEAR(a.y, dv.y + dw * rA.x, 1e-12);
        const Vec2 back = R.solve(a);
        CHECK_NEAR(back.x, dv.x, 1e-9);
        CHECK_NEAR(back.y, dv.y, 1e-9);
    }
}

void TestEdrCorrection::newtonThirdLaw()
{
    // m1 dv1 = -m2 dv2 in a common frame, for any heading.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 500; ++k) {
        EdrChainInput in = recorderA();
        in.theta2 = 3.2 * u(rng);
        in.dvA = {5.0 * u(rng), 10.0 * u(rng)};
        EdrChainResult r;
        if (solveEdrChain(in, r) != EdrStatus::Ok)
            continue;
        const Vec2 dv2InV1 = outOfFrame(r.dvCg[1], in.theta2);
        CHECK_NEAR(in.m * r.dvCg[0].x + in.mOther * dv2InV1.x, 0.0, 1e-9 * in.m);
        CHECK_NEAR(in.m * r.dvCg[0].y + in.mOther * dv2InV1.y, 0.0, 1e-9 * in.m);
        CHECK_NEAR(dv2InV1.x, r.dvOtherInOwnAxes.x, 1e-12);
        // The yaw-rate changes are the angular impulses r x J over each inertia.
        const Vec2 J{in.m * r.dvCg[0].x, in.m * r.dvCg[0].y};
        CHECK_NEAR(r.dw[0], cross(in.r, J) / (in.m * in.k2), 1e-9);
    }
}

void TestEdrCorrection::momentumConsistency()
{
    // With |dv2| = m1 |dv1| / m2 (momentum), the two closing-speed formulas agree.
    EdrChainResult r;
    const EdrChainInput in = recorderA();
    QCOMPARE(solveEdrChain(in, r), EdrStatus::Ok);
    const double dv1 = norm(r.dvCg[0]), dv2 = norm(r.dvCg[1]);
    CHECK_NEAR(dv2, in.m * dv1 / in.mOther, 1e-12);
    const double two = closingPdofFromTwo(dv1, r.gamma[0], dv2, r.gamma[1], in.restitution);
    CHECK_NEAR(two, r.closingPdof, 1e-12);
    // More restitution, less closing speed; gamma <= 1 so closing >= the plain sum.
    EdrChainInput e = in;
    e.restitution = 0.3;
    EdrChainResult re;
    QCOMPARE(solveEdrChain(e, re), EdrStatus::Ok);
    QVERIFY(re.closingSpeed < r.closingSpeed);
    QVERIFY(r.gamma[0] <= 1.0 && r.gamma[1] <= 1.0);
    QVERIFY(r.closingPdof * (1.0 + in.restitution) >= dv1 + dv2 - 1e-12);
}

void TestEdrCorrection::recorderInVehicleTwo()
{
    // A recorder in vehicle 2 that sees the forward-mapped truth of recorder A's solution
    // must give back the same vehicle 1 delta-V through momentum.
    EdrChainResult a;
    const EdrChainInput in = recorderA();
    QCOMPARE(solveEdrChain(in, a), EdrStatus::Ok);
    const Vec2 rA2{toSI(-3.0, "ft"), toSI(0.5, "ft")};
    const Vec2 dvA2 = offAxisMatrix(in.rOther, rA2, in.k2Other).apply(a.dvCg[1]);
    EdrChainInput b;
    b.ownVehicle = 2;
    b.dvA = dvA2;
    b.rA = rA2;
    b.r = in.rOther;
    b.k2 = in.k2Other;
    b.m = in.mOther;
    b.rOther = in.r;
    b.k2Other = in.k2;
    b.mOther = in.m;
    b.theta2 = in.theta2;
    b.restitution = in.restitution;
    EdrChainResult r;
    QCOMPARE(solveEdrChain(b, r), EdrStatus::Ok);
    CHECK_NEAR(r.dvCg[0].x, a.dvCg[0].x, 1e-9);
    CHECK_NEAR(r.dvCg[0].y, a.dvCg[0].y, 1e-9);
    CHECK_NEAR(r.closingSpeed, a.closingSpeed, 1e-9);
    CHECK_NEAR(r.gamma[0], a.gamma[0], 1e-12);
    CHECK_NEAR(r.h[1], a.h[1], 1e-12);
}

void TestEdrCorrection::mounting_data()
{
    QTest::addColumn<double>("yawDeg");
    QTest::addColumn<bool>("mirrored");
    QTest::addColumn<double>("vx");
    QTest::addColumn<double>("vy");
    // Recorder reading (24.19, 5.09) in its own axes.
    QTest::newRow("aligned") << 0.0 << false << 24.19 << 5.09;
    QTest::newRow("trunk, yaw -90") << -90.0 << false << 5.09 << -24.19;
    QTest::newRow("yaw +90") << 90.0 << false << -5.09 << 24.19;
    QTest::newRow("backwards") << 180.0 << false << -24.19 << -5.09;
    QTest::newRow("upside down") << 0.0 << true << 24.19 << -5.09;
    QTest::newRow("upside down, yaw -90") << -90.0 << true << -5.09 << -24.19;
}

void TestEdrCorrection::mounting()
{
    QFETCH(double, yawDeg);
    QFETCH(bool, mirrored);
    QFETCH(double, vx);
    QFETCH(double, vy);
    const double yaw = toSI(yawDeg, "deg");
    const Vec2 rec{24.19, 5.09};
    const Vec2 v = EdrMounting::toVehicle(rec, yaw, mirrored);
    CHECK_NEAR(v.x, vx, 1e-12);
    CHECK_NEAR(v.y, vy, 1e-12);
    const Vec2 back = EdrMounting::toRecorder(v, yaw, mirrored);
    CHECK_NEAR(back.x, rec.x, 1e-12);
    CHECK_NEAR(back.y, rec.y, 1e-12);
}

void TestEdrCorrection::pulseOfRecorderAInVehicleAxes()
{
    EdrRecorder rec;
    rec.pulse =
        EdrPulse::readCsv(TRAJECTA_SOURCE_DIR "/resources/examples/iptm2018-test3-edr-A.csv");
    rec.hasMounting = true;
    rec.mounting.yaw = UncertainQuantity{};
    rec.mounting.yaw->value = Quantity::fromText("-90 deg", Dimension::Angle);
    CHECK_NEAR(fromSI(rec.pulseEndTime(), "ms"), 100.0, 1e-9);
    const Vec2 v = rec.readingVehicleAxes();
    CHECK_NEAR(mph(v.x), 5.09, 1e-9);
    CHECK_NEAR(mph(v.y), -24.19, 1e-9);
    const Vec2 own = rec.readingRecorderAxes();
    CHECK_NEAR(mph(own.x), 24.19, 1e-9);
    CHECK_NEAR(mph(own.y), 5.09, 1e-9);
}

void TestEdrCorrection::r0Line()
{
    const EdrChainInput in = recorderA();
    const EdrR0Line line = trajecta::core::r0Line(in.r, in.k2);
    QVERIFY(line.exists);
    // Perpendicular to r, at k^2/|r| from the CG on the side away from the impulse.
    CHECK_NEAR(norm(line.foot), in.k2 / norm(in.r), 1e-12);
    QVERIFY(dot(line.foot, in.r) < 0.0);
    CHECK_NEAR(dot(line.direction, in.r), 0.0, 1e-12);
    for (double t : {-2.0, -0.5, 0.0, 0.7, 3.0}) {
        const Vec2 p = line.foot + t * line.direction;
        QVERIFY(std::abs(offAxisMatrix(in.r, p, in.k2).det) < 1e-12);
        // On the line the recorded delta-V is parallel to r for any CG delta-V.
        const Vec2 a = offAxisMatrix(in.r, p, in.k2).apply({1.3, -0.4});
        CHECK_NEAR(cross(a, in.r), 0.0, 1e-9);
    }
    // The R0 point of recorder A's solution lies on the line and on the perpendicular to
    // Delta v^CG through the CG.
    EdrChainResult r;
    QCOMPARE(solveEdrChain(in, r), EdrStatus::Ok);
    const auto p = r0Point(r.dvCg[0], r.dw[0]);
    QVERIFY(p.has_value());
    CHECK_NEAR(dot(in.r, *p), -in.k2, 1e-9);
    CHECK_NEAR(dot(*p, r.dvCg[0]), 0.0, 1e-9);
    // Its recorded delta-V is zero.
    const Vec2 a = offAxisMatrix(in.r, *p, in.k2).apply(r.dvCg[0]);
    CHECK_NEAR(norm(a), 0.0, 1e-9);
}

void TestEdrCorrection::r0LineRefusal()
{
    EdrChainInput in = recorderA();
    in.rA = trajecta::core::r0Line(in.r, in.k2).foot;
    EdrChainResult r;
    QCOMPARE(solveEdrChain(in, r), EdrStatus::OnR0Line);
    QVERIFY(std::abs(r.R.det) < kR0LineTolerance);
    QVERIFY(edrStatusMessage(EdrStatus::OnR0Line).find("R0 line") != std::string::npos);
}

void TestEdrCorrection::mapBlowsUpNearR0Line()
{
    auto s = edrMapPreset("iptm-test3", {});
    QVERIFY(s.has_value());
    QCOMPARE(s->modification, EdrMapModification::ThresholdOffset);
    const EdrVehicle v = malibu();
    const EdrMapGrid g = malibuGrid(400, 160);
    EdrMap map;
    map.compute(g, v.radiusOfGyrationSquared(), *s);
    const EdrR0Line line = map.overlays().r0Line;
    const double cell = (g.xMax - g.xMin) / g.nx;
    double nearMax = 0.0, farMax = 0.0;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const Vec2 p{g.x(i), g.y(j)};
            const double dist = std::abs(dot(p - line.foot, {-line.direction.y, line.direction.x}));
            const float e = std::max(map.dvxAt(i, j), map.dvyAt(i, j));
            if (std::isnan(e))
                continue;
            if (dist < cell)
                nearMax = std::max(nearMax, double(e));
            else if (dist > toSI(2.0, "ft"))
                farMax = std::max(farMax, double(e));
        }
    const double truth = norm(s->dvCg);
    QVERIFY2(nearMax > 20.0 * truth, qPrintable(QString("near the line %1 mph").arg(mph(nearMax))));
    QVERIFY2(farMax < 5.0 * truth, qPrintable(QString("away from it %1 mph").arg(mph(farMax))));
}

void TestEdrCorrection::mapFlatWithoutModification()
{
    for (const auto& name : edrMapPresetNames()) {
        auto s = edrMapPreset(name, malibu().impulseCentroid());
        QVERIFY(s.has_value());
        s->modification = EdrMapModification::None;
        EdrMapGrid g;
        g.nx = 200;
        g.ny = 80;
        EdrMap map;
        map.compute(g, malibu().radiusOfGyrationSquared(), *s);
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const Vec2 p{g.x(i), g.y(j)};
                if (std::abs(
                        offAxisMatrix(s->impulseCentroid, p, malibu().radiusOfGyrationSquared())
                            .det) < 1e-3)
                    continue;
                QVERIFY(std::abs(map.dvxAt(i, j) - std::abs(s->dvCg.x)) < 1e-5);
                QVERIFY(std::abs(map.dvyAt(i, j) - std::abs(s->dvCg.y)) < 1e-5);
            }
    }
    QVERIFY(!edrMapPreset("nonsense", {}).has_value());
    // The PDOF presets have |dv| = 5 mph at their angle.
    auto p = edrMapPreset("pdof-135", {});
    CHECK_NEAR(mph(norm(p->dvCg)), 5.0, 1e-12);
    CHECK_NEAR(fromSI(std::atan2(p->dvCg.y, p->dvCg.x), "deg"), -135.0, 1e-9);
}

void TestEdrCorrection::mapCorrectionsUndoTheModel()
{
    // Where both true components are above the threshold, adding the offset back (or
    // inverting the corridor's upper bound) recovers the truth exactly; without the
    // corrections the estimate is off. Longitudinal-only drops the lateral reading.
    auto s = edrMapPreset("iptm-test3", {});
    const double k2 = malibu().radiusOfGyrationSquared();
    const EdrCorridor corridor(s->corridor);
    const EdrMapGrid g = malibuGrid(80, 32);
    for (auto mod : {EdrMapModification::ThresholdOffset, EdrMapModification::CorridorUpper}) {
        EdrMap on, off;
        s->modification = mod;
        s->corrections = true;
        on.compute(g, k2, *s);
        s->corrections = false;
        off.compute(g, k2, *s);
        int checked = 0;
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const Vec2 rA{g.x(i), g.y(j)};
                const OffAxisMatrix R = offAxisMatrix(s->impulseCentroid, rA, k2);
                const Vec2 a = R.apply(s->dvCg);
                const double thr = corridor.parameters().threshold;
                if (std::abs(a.x) < 1.1 * thr || std::abs(a.y) < 1.1 * thr ||
                    std::abs(R.det) < 0.05)
                    continue;
                ++checked;
                QVERIFY(std::abs(on.dvxAt(i, j) - std::abs(s->dvCg.x)) < 1e-5);
                QVERIFY(std::abs(on.dvyAt(i, j) - std::abs(s->dvCg.y)) < 1e-5);
                QVERIFY(std::abs(off.dvxAt(i, j) - std::abs(s->dvCg.x)) +
                            std::abs(off.dvyAt(i, j) - std::abs(s->dvCg.y)) >
                        1e-3);
            }
        QVERIFY(checked > 100);
    }
    s->modification = EdrMapModification::LongitudinalOnly;
    EdrMap lon;
    lon.compute(g, k2, *s);
    const Vec2 rA{g.x(3), g.y(5)};
    const OffAxisMatrix R = offAxisMatrix(s->impulseCentroid, rA, k2);
    const Vec2 e = R.solve({R.apply(s->dvCg).x, 0.0});
    QVERIFY(std::abs(lon.dvxAt(3, 5) - std::abs(e.x)) < 1e-5);
    QVERIFY(std::abs(lon.dvyAt(3, 5) - std::abs(e.y)) < 1e-5);
}

void TestEdrCorrection::zeroBox()
{
    EdrChainResult r;
    const EdrChainInput in = recorderA();
    QCOMPARE(solveEdrChain(in, r), EdrStatus::Ok);
    const EdrCorridor corridor;
    const double thr = corridor.parameters().threshold;
    const auto z = zeroCorridors(r.dvCg[0], r.dw[0], thr);
    const auto p = r0Point(r.dvCg[0], r.dw[0]);
    QVERIFY(z && p);
    QVERIFY(z->contains(*p));
    CHECK_NEAR(z->rxHi - z->rxLo, 2.0 * thr / std::abs(r.dw[0]), 1e-12);
    CHECK_NEAR(z->ryHi - z->ryLo, 2.0 * thr / std::abs(r.dw[0]), 1e-12);
    // Inside the box a threshold recorder reads (0, 0) and every correction yields zero;
    // just outside, one component is recorded.
    for (int a = 1; a < 10; ++a)
        for (int b = 1; b < 10; ++b) {
            const Vec2 rA{z->rxLo + (z->rxHi - z->rxLo) * a / 10.0,
                          z->ryLo + (z->ryHi - z->ryLo) * b / 10.0};
            const OffAxisMatrix R = offAxisMatrix(in.r, rA, in.k2);
            const Vec2 t = R.apply(r.dvCg[0]);
            const Vec2 rec{corridor.record(t.x), corridor.record(t.y)};
            QCOMPARE(rec.x, 0.0);
            QCOMPARE(rec.y, 0.0);
            if (std::abs(R.det) > kR0LineTolerance) {
                const Vec2 e = R.solve(rec);
                QCOMPARE(norm(e), 0.0);
            }
        }
    for (const Vec2 out : {Vec2{z->rxHi + 0.05, 0.5 * (z->ryLo + z->ryHi)},
                           Vec2{0.5 * (z->rxLo + z->rxHi), z->ryLo - 0.05}}) {
        const Vec2 t = offAxisMatrix(in.r, out, in.k2).apply(r.dvCg[0]);
        QVERIFY(corridor.record(t.x) != 0.0 || corridor.record(t.y) != 0.0);
    }
}

void TestEdrCorrection::corridorPublishedValues_data()
{
    QTest::addColumn<double>("reading"); // kph
    QTest::addColumn<double>("lower");
    QTest::addColumn<double>("upper");
    QTest::newRow("zero hides up to 4.4") << 0.0 << -4.4 << 4.4;
    QTest::newRow("small") << 1.0 << 0.9 << 4.4;
    QTest::newRow("middle") << 10.0 << 9.0 << 12.9;
    QTest::newRow("middle, negative") << -10.0 << -9.0 << -12.9;
    QTest::newRow("large") << 30.0 << 27.0 << 35.1;
}

void TestEdrCorrection::corridorPublishedValues()
{
    QFETCH(double, reading);
    QFETCH(double, lower);
    QFETCH(double, upper);
    const EdrCorridor c;
    CHECK_NEAR(fromSI(c.lower(toSI(reading, "kph")), "kph"), lower, 1e-9);
    CHECK_NEAR(fromSI(c.upper(toSI(reading, "kph")), "kph"), upper, 1e-9);
}

void TestEdrCorrection::corridorContinuity_data()
{
    QTest::addColumn<double>("threshold"); // kph
    QTest::addColumn<double>("offset");
    QTest::addColumn<double>("factor");
    QTest::newRow("published") << 4.4 << 2.9 << 1.17;
    QTest::newRow("edited") << 6.0 << 2.0 << 1.10;
    QTest::newRow("no middle band") << 8.0 << 1.0 << 1.5;
}

void TestEdrCorrection::corridorContinuity()
{
    QFETCH(double, threshold);
    QFETCH(double, offset);
    QFETCH(double, factor);
    EdrCorridorParameters p;
    p.threshold = toSI(threshold, "kph");
    p.offset = toSI(offset, "kph");
    p.upperFactor = factor;
    const EdrCorridor c(p);
    if (threshold == 4.4) {
        CHECK_NEAR(fromSI(c.lowerBreakpoint(), "kph"), 1.5, 1e-9);
        CHECK_NEAR(fromSI(c.upperBreakpoint(), "kph"), 2.9 / 0.17, 1e-9);
    }
    const double eps = 1e-9;
    for (double b : {c.lowerBreakpoint(), c.upperBreakpoint(), p.threshold / factor}) {
        if (b <= 0.0)
            continue;
        CHECK_NEAR(c.upper(b - eps), c.upper(b + eps), 1e-8);
        CHECK_NEAR(c.upper(-b - eps), c.upper(-b + eps), 1e-8);
    }
    // Monotonic, and always containing the reading.
    double last = 0.0;
    for (double v = 0.01; v < 40.0; v += 0.01) {
        const double u = c.upper(toSI(v, "kph"));
        QVERIFY(u >= last);
        QVERIFY(u >= toSI(v, "kph") && c.lower(toSI(v, "kph")) <= toSI(v, "kph"));
        last = u;
    }
}

void TestEdrCorrection::thresholdOffsetRoundTrip()
{
    const EdrCorridor c;
    QCOMPARE(c.record(toSI(3.0, "kph")), 0.0);
    QCOMPARE(c.record(toSI(-4.3, "kph")), 0.0);
    CHECK_NEAR(fromSI(c.record(toSI(10.0, "kph")), "kph"), 7.1, 1e-9);
    CHECK_NEAR(fromSI(c.record(toSI(-10.0, "kph")), "kph"), -7.1, 1e-9);
    for (double v : {-30.0, -5.0, 4.4, 12.0, 40.0})
        CHECK_NEAR(fromSI(c.unrecord(c.record(toSI(v, "kph"))), "kph"), v, 1e-9);
    QCOMPARE(c.unrecord(0.0), 0.0);
    for (double v : {-30.0, -5.0, 12.0, 40.0}) // the upper bound is invertible off its flat part
        CHECK_NEAR(fromSI(c.upperInverse(c.upper(toSI(v, "kph"))), "kph"), v, 1e-9);
}

namespace {

EdrSampledValue pm(double best, double half)
{
    return EdrSampledValue::uniform(best, best - half, best + half);
}

// The published Monte Carlo ranges (docs/edr-offaxis.md, validation) for a vehicle 1 recorder.
EdrMonteCarloInput publishedRanges(Vec2 readingMph, double yawDeg, Vec2 positionFt)
{
    EdrMonteCarloInput in;
    in.readingLongitudinal = EdrSampledValue::constant(toSI(readingMph.x, "mph"));
    in.readingLateral = EdrSampledValue::constant(toSI(readingMph.y, "mph"));
    in.mountingYaw = EdrSampledValue::constant(toSI(yawDeg, "deg"));
    in.positionX = pm(toSI(positionFt.x, "ft"), toSI(4.0, "in"));
    in.positionY = pm(toSI(positionFt.y, "ft"), toSI(2.0, "in"));
    const auto veh = [](const EdrVehicle& v, EdrSampledValue rx, EdrSampledValue ry) {
        EdrSampledVehicle s;
        s.mass = EdrSampledValue::constant(v.mass.si());
        s.length = EdrSampledValue::constant(v.length.si());
        s.wheelbase = EdrSampledValue::constant(v.wheelbase.si());
        s.inertiaFactor = pm(1.0, EdrVehicle::kMacInnisScatter);
        s.impulseX = rx;
        s.impulseY = ry;
        return s;
    };
    const EdrVehicle v1 = malibu(), v2 = leSabre();
    in.vehicles[0] =
        veh(v1, pm(v1.impulseX.si(), toSI(4.6, "in")), pm(v1.impulseY.si(), toSI(1.0, "in")));
    in.vehicles[1] =
        veh(v2,
            EdrSampledValue::uniform(v2.impulseX.si(), v2.impulseX.si() - toSI(1.0, "ft"),
                                     v2.impulseX.si()),
            EdrSampledValue::constant(v2.impulseY.si()));
    in.theta2 = pm(toSI(-90.0, "deg"), toSI(5.0, "deg"));
    in.restitution = EdrSampledValue::uniform(0.15, 0.05, 0.25);
    return in;
}

bool sameDistribution(const EdrDistribution& a, const EdrDistribution& b)
{
    return a.best == b.best && a.min == b.min && a.max == b.max && a.p05 == b.p05 &&
           a.p50 == b.p50 && a.p95 == b.p95 && a.histogram.counts == b.histogram.counts;
}

} // namespace

void TestEdrCorrection::monteCarloReproducible()
{
    const EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    EdrMonteCarloSettings s;
    s.samples = 100003; // not a multiple of the chunk size
    s.seed = 42;
    EdrMonteCarlo mc;
    s.threads = 1;
    const EdrMonteCarloResult one = mc.run(in, s);
    s.threads = 2;
    const EdrMonteCarloResult two = mc.run(in, s);
    s.threads = 5;
    const EdrMonteCarloResult five = EdrMonteCarlo().run(in, s);
    QCOMPARE(one.accepted, s.samples);
    for (int j = 0; j < kEdrOutputCount; ++j) {
        QVERIFY(sameDistribution(one.outputs[j], two.outputs[j]));
        QVERIFY(sameDistribution(one.outputs[j], five.outputs[j]));
    }
    s.seed = 43;
    const EdrMonteCarloResult other = mc.run(in, s);
    QVERIFY(other[EdrOutput::ClosingSpeed].p50 != one[EdrOutput::ClosingSpeed].p50);
    // Percentiles ordered and inside [min, max]; the best estimate is the chain's.
    const EdrDistribution& d = one[EdrOutput::DvCgY];
    QVERIFY(d.min <= d.p05 && d.p05 <= d.p50 && d.p50 <= d.p95 && d.p95 <= d.max);
    CHECK_NEAR(mph(d.best), -6.169, 0.0006);
    std::uint64_t total = 0;
    for (auto c : d.histogram.counts)
        total += c;
    QCOMPARE(total, std::uint64_t(one.accepted));
}

void TestEdrCorrection::monteCarloMatchesChain_data()
{
    QTest::addColumn<int>("ownVehicle");
    QTest::addColumn<double>("thetaDeg");
    QTest::newRow("vehicle 1, published heading") << 1 << -90.0;
    QTest::newRow("vehicle 1, oblique") << 1 << -130.0;
    QTest::newRow("vehicle 2") << 2 << -90.0;
    QTest::newRow("vehicle 2, oblique") << 2 << 60.0;
}

void TestEdrCorrection::monteCarloMatchesChain()
{
    // The Monte Carlo's folded kernel must give what solveEdrChain gives. Every input is
    // fixed except the heading, drawn from a 1e-12 rad wide band at an offset from its best
    // estimate: 0 (the best itself), 0.2 rad (the polynomial sin/cos branch) and 0.6 rad
    // (libm). Each sample then equals the chain at that heading.
    QFETCH(int, ownVehicle);
    QFETCH(double, thetaDeg);
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    in.ownVehicle = ownVehicle;
    const auto fix = [](EdrSampledValue& v) { v = EdrSampledValue::constant(v.best); };
    fix(in.positionX);
    fix(in.positionY);
    for (auto& v : in.vehicles) {
        fix(v.inertiaFactor);
        fix(v.impulseX);
        fix(v.impulseY);
    }
    fix(in.restitution);
    const double theta = toSI(thetaDeg, "deg");
    EdrMonteCarloSettings s;
    s.samples = 1000;
    for (double offset : {0.0, 0.2, 0.6}) {
        in.theta2 = EdrSampledValue::uniform(theta, theta + offset, theta + offset + 1e-12);
        const EdrMonteCarloResult r = EdrMonteCarlo().run(in, s);
        QCOMPARE(r.accepted, s.samples);
        EdrChainInput ci = bestChainInput(in);
        ci.theta2 = theta + offset;
        EdrChainResult c;
        QCOMPARE(solveEdrChain(ci, c), EdrStatus::Ok);
        const int own = ownVehicle - 1;
        const double want[kEdrOutputCount] = {c.dvCg[own].x, c.dvCg[own].y, norm(c.dvCg[own]),
                                              c.pdof, c.closingSpeed};
        for (int j = 0; j < kEdrOutputCount; ++j) {
            const EdrDistribution& d = r.outputs[j];
            const double tol = 1e-9 * std::max(1.0, std::abs(want[j]));
            QVERIFY2(std::abs(d.min - want[j]) <= tol && std::abs(d.max - want[j]) <= tol,
                     qPrintable(QString("%1 at offset %2: %3 to %4, chain %5")
                                    .arg(edrOutputKey(EdrOutput(j)))
                                    .arg(offset)
                                    .arg(d.min, 0, 'g', 15)
                                    .arg(d.max, 0, 'g', 15)
                                    .arg(want[j], 0, 'g', 15)));
        }
    }
}

void TestEdrCorrection::monteCarloBracketsTruth_data()
{
    QTest::addColumn<double>("lx");
    QTest::addColumn<double>("ly");
    QTest::addColumn<double>("yaw");
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    // Readings in the recorders' own axes (A and B in the trunk, yaw -90 deg).
    QTest::newRow("A") << 24.19 << 5.09 << -90.0 << -7.80 << -1.50;
    QTest::newRow("B") << 21.01 << 5.09 << -90.0 << -6.98 << -1.50;
    QTest::newRow("C") << 0.64 << -6.37 << 0.0 << -0.67 << 0.00;
    QTest::newRow("D") << 0.00 << -5.73 << 0.0 << 0.30 << 0.73;
}

void TestEdrCorrection::monteCarloBracketsTruth()
{
    QFETCH(double, lx);
    QFETCH(double, ly);
    QFETCH(double, yaw);
    QFETCH(double, x);
    QFETCH(double, y);
    const EdrMonteCarloInput in = publishedRanges({lx, ly}, yaw, {x, y});
    EdrMonteCarloSettings s;
    s.samples = 200000;
    s.seed = 2018;
    const EdrMonteCarloResult r = EdrMonteCarlo().run(in, s);
    const EdrDistribution& cs = r[EdrOutput::ClosingSpeed];
    QVERIFY2(mph(cs.min) <= 27.0 && mph(cs.max) >= 27.0,
             qPrintable(QString("closing speed %1 to %2 mph").arg(mph(cs.min)).arg(mph(cs.max))));
    if (QString(QTest::currentDataTag()) == "A") {
        // Published: Delta v_y^CG -6.17 (+0.62 / -0.67) mph.
        const EdrDistribution& dy = r[EdrOutput::DvCgY];
        CHECK_NEAR(mph(dy.max) - mph(dy.best), 0.62, 0.05);
        CHECK_NEAR(mph(dy.best) - mph(dy.min), 0.67, 0.05);
    }
}

void TestEdrCorrection::monteCarloCuts()
{
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    const double lo = toSI(6.2, "mph"), hi = toSI(6.5, "mph");
    in.cuts.dv1Cg = std::make_pair(lo, hi);
    in.cuts.dw1 = std::make_pair(0.0, 3.5);
    EdrMonteCarloSettings s;
    s.samples = 50000;
    const EdrMonteCarloResult r = EdrMonteCarlo().run(in, s);
    QVERIFY(r.cut > 0 && r.accepted > 0);
    QCOMPARE(r.accepted + r.cut + r.failed, r.samples);
    QVERIFY(r[EdrOutput::DvCg].min >= lo && r[EdrOutput::DvCg].max <= hi);
}

void TestEdrCorrection::monteCarloCorridorWidens()
{
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    EdrMonteCarloSettings s;
    s.samples = 50000;
    EdrMonteCarlo mc;
    const EdrMonteCarloResult without = mc.run(in, s);
    in.sampleCorridor = true;
    const EdrMonteCarloResult with = mc.run(in, s);
    const auto width = [](const EdrDistribution& d) { return d.p95 - d.p05; };
    QVERIFY(width(with[EdrOutput::ClosingSpeed]) > width(without[EdrOutput::ClosingSpeed]));
    QCOMPARE(with[EdrOutput::ClosingSpeed].best, without[EdrOutput::ClosingSpeed].best);
}

void TestEdrCorrection::monteCarloFailedCountedNotSummarised()
{
    // Restitution normal (0.15, sd 0.05) truncated to e >= 0.3045: a draw falls inside with
    // probability 0.001, so about 0.999^1001 = 37 % of the samples find no draw inside their
    // limits in kMaxRedraws + 1 tries. They are counted as failed and left out of every
    // summary: the histograms count the accepted samples only, and every percentile lies
    // between the accepted samples' extremes; kept and redrawn summaries agree.
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    in.restitution = EdrSampledValue::normal(0.15, 0.05);
    in.restitution.limits = SampleLimits::closed(0.15 + 3.09 * 0.05, 1.0);
    EdrMonteCarloSettings s;
    s.samples = 4000;
    EdrMonteCarlo mc;
    const EdrMonteCarloResult r = mc.run(in, s);
    QVERIFY2(r.failed > 1000 && r.failed < 2000, qPrintable(QString::number(r.failed)));
    QCOMPARE(r.accepted + r.failed + r.cut, r.samples);
    for (const EdrDistribution& d : r.outputs) {
        std::uint64_t counted = 0;
        for (std::uint64_t c : d.histogram.counts)
            counted += c;
        QCOMPARE(counted, std::uint64_t(r.accepted));
        QVERIFY(std::isfinite(d.p05) && std::isfinite(d.p50) && std::isfinite(d.p95));
        QVERIFY(d.min <= d.p05 && d.p05 <= d.p50 && d.p50 <= d.p95 && d.p95 <= d.max);
    }
    // e >= 0.3045 lowers every closing speed below the untruncated run's median.
    in.restitution = EdrSampledValue::uniform(0.15, 0.05, 0.25);
    const EdrMonteCarloResult plain = mc.run(in, s);
    QVERIFY(r[EdrOutput::ClosingSpeed].max < plain[EdrOutput::ClosingSpeed].p50);
    in.restitution = EdrSampledValue::normal(0.15, 0.05);
    in.restitution.limits = SampleLimits::closed(0.15 + 3.09 * 0.05, 1.0);
    s.keepLimit = 0;
    const EdrMonteCarloResult redrawn = mc.run(in, s);
    QCOMPARE(redrawn.failed, r.failed);
    for (int j = 0; j < kEdrOutputCount; ++j)
        QVERIFY(sameDistribution(r.outputs[j], redrawn.outputs[j]));
}

void TestEdrCorrection::monteCarloRedrawnEqualsKept_data()
{
    QTest::addColumn<bool>("heavyTail");
    QTest::addColumn<bool>("cuts");
    QTest::addColumn<bool>("constant");
    QTest::newRow("published ranges") << false << false << false;
    QTest::newRow("published ranges, cuts") << false << true << false;
    // Vehicle 2's mass normal with an sd as large as itself (truncated to m > 0): the mass
    // ratio and the closing speed get a long tail; with a gather limit of 64 samples the
    // bins holding the percentiles are divided again, some more than once.
    QTest::newRow("heavy tail") << true << false << false;
    // Every input constant: every sample has the same outputs, a bin that cannot be divided.
    QTest::newRow("all constant") << false << false << true;
}

void TestEdrCorrection::monteCarloRedrawnEqualsKept()
{
    // Above keepLimit nothing per sample is kept: the summary comes from the samples drawn
    // again. It must be the very same numbers (counts, extremes, percentiles, histograms).
    QFETCH(bool, heavyTail);
    QFETCH(bool, cuts);
    QFETCH(bool, constant);
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    if (constant) {
        const auto fix = [](EdrSampledValue& v) { v = EdrSampledValue::constant(v.best); };
        for (EdrSampledValue* v : {&in.positionX, &in.positionY, &in.theta2, &in.restitution})
            fix(*v);
        for (EdrSampledVehicle& v : in.vehicles)
            for (EdrSampledValue* x : {&v.inertiaFactor, &v.impulseX, &v.impulseY})
                fix(*x);
    }
    if (heavyTail)
        in.vehicles[1].mass =
            EdrSampledValue::normal(in.vehicles[1].mass.best, in.vehicles[1].mass.best);
    in.vehicles[1].mass.limits = SampleLimits::above(0.0);
    if (cuts)
        in.cuts.dv1Cg = std::make_pair(toSI(6.2, "mph"), toSI(6.5, "mph"));
    EdrMonteCarloSettings s;
    s.samples = 100000;
    s.seed = 7;
    s.threads = 2;
    EdrMonteCarlo mc;
    const EdrMonteCarloResult kept = mc.run(in, s);
    s.keepLimit = 0;
    if (heavyTail || constant)
        s.gatherLimit = 64;
    const EdrMonteCarloResult redrawn = mc.run(in, s);
    QCOMPARE(kept.passes, std::size_t(1));
    // Two passes (counts and provisional bins; exact histograms and the gather), more when
    // a bin is divided again.
    if (heavyTail)
        QVERIFY2(redrawn.passes > 2, qPrintable(QString::number(redrawn.passes)));
    else if (constant) // the one bin cannot be divided: its samples' extremes are equal
        QCOMPARE(redrawn.passes, std::size_t(2));
    else
        QCOMPARE(redrawn.passes, std::size_t(2));
    QVERIFY(!redrawn.cancelled);
    QCOMPARE(redrawn.accepted, kept.accepted);
    QCOMPARE(redrawn.failed, kept.failed);
    QCOMPARE(redrawn.cut, kept.cut);
    for (int j = 0; j < kEdrOutputCount; ++j)
        QVERIFY2(sameDistribution(kept.outputs[j], redrawn.outputs[j]), edrOutputKey(EdrOutput(j)));
    // One thread draws the same again.
    s.threads = 1;
    const EdrMonteCarloResult one = mc.run(in, s);
    for (int j = 0; j < kEdrOutputCount; ++j)
        QVERIFY(sameDistribution(one.outputs[j], redrawn.outputs[j]));
}

void TestEdrCorrection::monteCarloKeptSummaryIsExact_data()
{
    QTest::addColumn<int>("variant");
    QTest::addColumn<int>("bins");
    QTest::addColumn<int>("samples");
    // 150001 samples: the provisional bins counted in groups of four.
    QTest::newRow("published ranges") << 0 << 37 << 150001;
    QTest::newRow("heavy tail beyond chunk 0's widened range") << 1 << 37 << 150001;
    QTest::newRow("vehicle 2, cuts, corridor") << 2 << 37 << 150001;
    // Edges far apart (the scan's arithmetic test, the runs between the edges' groups) and
    // too close for it (every group checked, every sample a candidate; bins not grouped).
    QTest::newRow("3 bins") << 0 << 3 << 150001;
    QTest::newRow("1 bin") << 1 << 1 << 150001;
    QTest::newRow("400 bins") << 0 << 400 << 150001;
    // Groups of 32 bins, as for the benchmark; 16 and 4 with more reported bins.
    QTest::newRow("10^6 samples") << 0 << 40 << 1000000;
    QTest::newRow("10^6 samples, heavy tail") << 1 << 40 << 1000000;
    QTest::newRow("10^6 samples, 100 bins") << 2 << 100 << 1000000;
    QTest::newRow("10^6 samples, 400 bins") << 0 << 400 << 1000000;
}

void TestEdrCorrection::monteCarloKeptSummaryIsExact()
{
    // The kept run's summary (provisional bins counted while sampling, straddling bins
    // binned one by one) against the definition: every kept value binned on [min, max]
    // (128 fine bins to a reported bin) and sorted for the order statistics.
    QFETCH(int, variant);
    QFETCH(int, bins);
    QFETCH(int, samples);
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    if (variant == 1) {
        in.vehicles[1].mass =
            EdrSampledValue::normal(in.vehicles[1].mass.best, in.vehicles[1].mass.best);
        in.vehicles[1].mass.limits = SampleLimits::above(0.0);
    }
    if (variant == 2) {
        in.ownVehicle = 2;
        in.sampleCorridor = true;
        in.cuts.dv1Cg = std::pair{toSI(3.0, "mph"), toSI(60.0, "mph")};
        in.cuts.dw1 = std::pair{2.0, 50.0};
    }
    EdrMonteCarloSettings s;
    s.samples = static_cast<std::size_t>(samples);
    s.seed = 11;
    s.threads = 2;
    s.bins = bins;
    EdrMonteCarlo mc;
    const EdrMonteCarloResult r = mc.run(in, s);
    QVERIFY(r.accepted > 1000);
    if (variant == 2)
        QVERIFY(r.cut > 0);
    for (int j = 0; j < kEdrOutputCount; ++j) {
        std::vector<double> v = mc.keptSamples(EdrOutput(j));
        QCOMPARE(v.size(), r.accepted);
        const EdrDistribution& d = r.outputs[j];
        QCOMPARE(d.min, *std::min_element(v.begin(), v.end()));
        QCOMPARE(d.max, *std::max_element(v.begin(), v.end()));
        const std::size_t nb = static_cast<std::size_t>(bins);
        const std::size_t sub = 65535 / nb > 128 ? 128 : 65535 / nb;
        const double fine = double(nb * sub);
        std::vector<std::uint64_t> counts(nb, 0);
        for (double x : v)
            ++counts[edrBinOf(x, d.min, fine / (d.max - d.min), fine - 1) / sub];
        QVERIFY2(counts == d.histogram.counts, edrOutputKey(EdrOutput(j)));
        std::sort(v.begin(), v.end());
        QCOMPARE(d.p05, v[percentileRank(0.05, v.size())]);
        QCOMPARE(d.p50, v[percentileRank(0.50, v.size())]);
        QCOMPARE(d.p95, v[percentileRank(0.95, v.size())]);
    }
}

QTEST_GUILESS_MAIN(TestEdrCorrection)
void TestEdrCorrection::monteCarloBlocksMatchReference_data()
{
    QTest::addColumn<int>("variant");
    QTest::addColumn<bool>("blocked");
    QTest::newRow("published ranges") << 0 << true;
    QTest::newRow("every input varies, far angles, corridor, cuts, vehicle 2") << 1 << true;
    QTest::newRow("measured inertia, mirrored, vehicle 1") << 2 << true;
    QTest::newRow("zero reading: every sample fails") << 3 << true;
    QTest::newRow("a normal input: drawn sample by sample into the blocks") << 4 << true;
    QTest::newRow("normals and truncated uniforms, far angles, corridor, cuts") << 5 << true;
    // Constant inputs' columns are filled once a chunk; the corridor overwrites the
    // readings' in every block, and a constant k^2 is computed once.
    QTest::newRow("corridor on constant readings, constant measured inertia") << 6 << true;
}

void TestEdrCorrection::monteCarloBlocksMatchReference()
{
    // The blocked, vectorised loop (baseline and AVX2) must give the reference's samples bit
    // for bit, in the same order, with the same counts. Rows 1 and 2 draw angles up to 0.7
    // rad from their best estimates, beyond the polynomials' 0.35 rad, so that some samples
    // go back to the reference's libm branch; 20011 samples end in a partial block and
    // cross a chunk.
    QFETCH(int, variant);
    QFETCH(bool, blocked);
    EdrMonteCarloInput in = publishedRanges({24.19, 5.09}, -90.0, {-7.80, -1.50});
    const auto widen = [](EdrSampledValue& v, double half) { v = pm(v.best, half); };
    if (variant == 1 || variant == 2) {
        widen(in.readingLongitudinal, toSI(2.0, "mph"));
        widen(in.readingLateral, toSI(2.0, "mph"));
        widen(in.mountingYaw, toSI(25.0, "deg"));
        widen(in.theta2, toSI(40.0, "deg"));
        for (auto& v : in.vehicles) {
            widen(v.mass, 0.05 * v.mass.best);
            widen(v.length, toSI(3.0, "in"));
            widen(v.wheelbase, toSI(2.0, "in"));
        }
    }
    if (variant == 1) {
        in.ownVehicle = 2;
        in.sampleCorridor = true;
        in.cuts.dv1Cg = std::pair{toSI(3.0, "mph"), toSI(60.0, "mph")};
        in.cuts.dw1 = std::pair{2.0, 50.0};
        in.cuts.dw2 = std::pair{0.0, 100.0};
    }
    if (variant == 2) {
        in.mirrored = true;
        for (auto& v : in.vehicles) {
            const double i =
                v.mass.best * EdrVehicle::kMacInnisCoefficient * v.length.best * v.wheelbase.best;
            v.macInnis = false;
            v.yawInertia = pm(i, 0.1 * i);
        }
    }
    if (variant == 3) {
        in.readingLongitudinal = EdrSampledValue::constant(0.0);
        in.readingLateral = EdrSampledValue::constant(0.0);
    }
    if (variant == 4)
        in.restitution = EdrSampledValue::normal(0.15, 0.03);
    if (variant == 6) {
        in.sampleCorridor = true;
        EdrSampledVehicle& v = in.vehicles[1];
        v.macInnis = false;
        v.yawInertia = EdrSampledValue::constant(v.mass.best * EdrVehicle::kMacInnisCoefficient *
                                                 v.length.best * v.wheelbase.best);
    }
    if (variant == 5) {
        // Normal draws take a varying count of random numbers (polar method, a spare kept
        // between samples); truncated ones are redrawn, and sometimes rejected.
        in.readingLongitudinal = EdrSampledValue::normal(toSI(24.19, "mph"), toSI(1.5, "mph"));
        in.readingLateral = EdrSampledValue::normal(toSI(5.09, "mph"), toSI(1.5, "mph"));
        in.mountingYaw = EdrSampledValue::normal(toSI(-90.0, "deg"), toSI(15.0, "deg"));
        in.theta2 = EdrSampledValue::normal(toSI(-90.0, "deg"), toSI(25.0, "deg"));
        in.vehicles[0].mass = EdrSampledValue::normal(in.vehicles[0].mass.best, 60.0);
        in.vehicles[0].mass.limits = SampleLimits::above(0.0);
        in.restitution = EdrSampledValue::uniform(0.15, -0.05, 0.35);
        in.restitution.limits = SampleLimits::closed(0.0, 1.0);
        // 1/200 of its support inside its limits: about 0.7 % of the samples find no draw
        // inside them in 1001 tries and fail.
        const double ry = toSI(1.3, "ft");
        in.vehicles[1].impulseY = EdrSampledValue::uniform(ry, ry - 1.0, ry + 1.0);
        in.vehicles[1].impulseY.limits = SampleLimits::closed(ry + 0.99, 50.0);
        in.sampleCorridor = true;
        in.cuts.dv1Cg = std::pair{toSI(3.0, "mph"), toSI(60.0, "mph")};
        in.cuts.dw1 = std::pair{2.0, 50.0};
    }
    using Loop = EdrMonteCarloSettings::Loop;
    for (std::uint64_t seed : {1, 7, 2018}) {
        EdrMonteCarloSettings s;
        s.samples = 20011;
        s.seed = seed;
        s.threads = 2;
        s.loop = Loop::Reference;
        EdrMonteCarlo ref;
        const EdrMonteCarloResult want = ref.run(in, s);
        QVERIFY(!want.blocked);
        if (variant == 1)
            QVERIFY(want.cut > 0 && want.accepted > 0);
        if (variant == 3)
            QCOMPARE(want.failed, s.samples);
        if (variant == 5)
            QVERIFY(want.cut > 0 && want.failed > 0 && want.accepted > 0);
        for (Loop loop : {Loop::Baseline, Loop::Avx2, Loop::Avx512, Loop::Auto}) {
            s.loop = loop;
            EdrMonteCarlo mc;
            const EdrMonteCarloResult got = mc.run(in, s);
            QCOMPARE(got.blocked, blocked);
            QCOMPARE(got.accepted, want.accepted);
            QCOMPARE(got.failed, want.failed);
            QCOMPARE(got.cut, want.cut);
            for (int j = 0; j < kEdrOutputCount; ++j) {
                const std::vector<double> a = ref.keptSamples(EdrOutput(j));
                const std::vector<double> b = mc.keptSamples(EdrOutput(j));
                QCOMPARE(b.size(), want.accepted);
                QVERIFY2(a.empty() ||
                             std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0,
                         edrOutputKey(EdrOutput(j)));
                QVERIFY(sameDistribution(got.outputs[j], want.outputs[j]));
            }
        }
    }
}

void TestEdrCorrection::monteCarloSummaryLoopsMatchScalar()
{
    // The binning's vectorised loops (baseline SSE2 and AVX2) against edrBinOf and the
    // sequential loops, on values that probe the clamp: NaN, infinities, -0, the ends and
    // edges of the range, and a length that leaves a remainder.
    const double lo = -1.5, span = 3.0, bins = 5120;
    const double scale = bins / span, last = bins - 1;
    std::vector<double> x;
    const double inf = std::numeric_limits<double>::infinity();
    for (double v : {std::nan(""), inf, -inf, -0.0, 0.0, lo, lo + span, lo - 1e-300, 1e300, -1e300})
        x.push_back(v);
    for (int b = 0; b <= 5120; b += 37) // bin edges and their neighbours
        for (double e : {lo + b / scale, std::nextafter(lo + b / scale, -inf),
                         std::nextafter(lo + b / scale, inf)})
            x.push_back(e);
    RandomStream rng(3, 0);
    while (x.size() < 3001)
        x.push_back(lo - 0.2 + (span + 0.4) * rng.uniform());
    std::vector<std::uint16_t> want(x.size());
    std::vector<std::uint32_t> wantCounts(5120, 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        want[i] = static_cast<std::uint16_t>(edrBinOf(x[i], lo, scale, last));
        ++wantCounts[want[i]];
    }
    const std::vector<std::uint16_t> idxAll = want;
    QCOMPARE(int(want[0]), 0);    // NaN
    QCOMPARE(int(want[1]), 5119); // +inf
    for (EdrBlockIsa isa : {EdrBlockIsa::Baseline, EdrBlockIsa::Avx2, EdrBlockIsa::Avx512}) {
        if ((isa == EdrBlockIsa::Avx2 && !edrBlockAvx2Available()) ||
            (isa == EdrBlockIsa::Avx512 && !edrBlockAvx512Available()))
            continue;
        // Counted by bin and by groups of eight bins.
        for (unsigned shift : {0u, 3u}) {
            std::vector<std::uint16_t> idx(x.size());
            std::vector<std::uint16_t> counts((5119 >> shift) + 1, 0);
            edrFineBins(isa, x.data(), x.size(), lo, scale, last, shift, idx.data(), counts.data());
            QVERIFY(idx == want);
            std::vector<std::uint16_t> byGroup(counts.size(), 0);
            for (std::size_t b = 0; b < wantCounts.size(); ++b)
                byGroup[b >> shift] = static_cast<std::uint16_t>(byGroup[b >> shift] + wantCounts[b]);
            QVERIFY(counts == byGroup);
        }
        // Extremes of a block as the sequential min and max: NaN never taken.
        double v[5][kEdrBlock];
        for (int j = 0; j < 5; ++j)
            for (std::size_t i = 0; i < kEdrBlock; ++i)
                v[j][i] = x[(j * 700 + i * 3) % x.size()];
        v[2][17] = std::nan("");
        double l[5], h[5], ls[5], hs[5];
        for (int j = 0; j < 5; ++j) {
            l[j] = ls[j] = j == 4 ? -3.0 : inf;
            h[j] = hs[j] = -inf;
            for (std::size_t i = 0; i < kEdrBlock; ++i) {
                ls[j] = std::min(ls[j], v[j][i]);
                hs[j] = std::max(hs[j], v[j][i]);
            }
        }
        edrBlockExtremes(isa, v, l, h);
        for (int j = 0; j < 5; ++j) {
            QCOMPARE(l[j], ls[j]);
            QCOMPARE(h[j], hs[j]);
        }
        // The extremes at every position of the block: each lane of each accumulator.
        for (std::size_t p = 0; p < kEdrBlock; ++p) {
            for (int j = 0; j < 5; ++j)
                for (std::size_t i = 0; i < kEdrBlock; ++i)
                    v[j][i] = static_cast<double>(i % 7);
            for (int j = 0; j < 5; ++j) {
                v[j][p] = -5.0 - j;
                v[j][(p + 37 * (j + 1)) % kEdrBlock] = 100.0 + j;
                l[j] = inf;
                h[j] = -inf;
            }
            edrBlockExtremes(isa, v, l, h);
            for (int j = 0; j < 5; ++j)
                QVERIFY2(l[j] == -5.0 - j && h[j] == 100.0 + j,
                         qPrintable(QString("position %1, output %2").arg(p).arg(j)));
        }
        // |dv_cg| and the PDOF of a block from its dv_cg: the norm bit for bit, the PDOF the
        // series' (to 1e-15 of atan2) within 5.7 degrees of the best direction; a sample
        // beyond that before n makes the block the reference's, one past n does not.
        {
            const double ux = std::cos(0.3), uy = std::sin(0.3), origin = 0.3;
            double b[5][kEdrBlock], base[5][kEdrBlock];
            for (std::size_t i = 0; i < kEdrBlock; ++i) {
                const double a = 0.3 + 0.09 * std::sin(0.37 * double(i)), r = 1.0 + 0.01 * i;
                b[0][i] = r * std::cos(a);
                b[1][i] = r * std::sin(a);
            }
            b[0][100] = -1.0; // 180 degrees away
            b[1][100] = 0.0;
            std::memcpy(base, b, sizeof b);
            QVERIFY(edrDerivedBlock(isa, ux, uy, origin, b, 100));
            QVERIFY(edrDerivedBlock(EdrBlockIsa::Baseline, ux, uy, origin, base, 100));
            QVERIFY(!edrDerivedBlock(isa, ux, uy, origin, b, 101));
            for (std::size_t i = 0; i < 100; ++i) {
                QCOMPARE(b[2][i], std::sqrt(b[0][i] * b[0][i] + b[1][i] * b[1][i]));
                QVERIFY(b[3][i] == base[3][i]);
                QVERIFY(std::abs(b[3][i] - std::atan2(b[1][i], b[0][i])) < 1e-15);
            }
        }
        // A chunk's 16-bit counts added to the 32-bit ones and zeroed, at every remainder of
        // the vectorised steps, with counts near both types' limits.
        for (std::size_t n : {0, 1, 7, 8, 9, 15, 16, 17, 31, 33, 4096, 4101}) {
            std::vector<std::uint16_t> near(n);
            std::vector<std::uint32_t> c(n), want(n);
            for (std::size_t b = 0; b < n; ++b) {
                near[b] = static_cast<std::uint16_t>(b % 3 == 0 ? 65535 : rng.uniform() * 900.0);
                c[b] = static_cast<std::uint32_t>(b % 5 == 0 ? 4294901760u : rng.uniform() * 1e6);
                want[b] = c[b] + near[b];
            }
            edrAddCounts(isa, near.data(), c.data(), n);
            QVERIFY2(c == want && std::all_of(near.begin(), near.end(), [](auto v) { return v == 0; }),
                     qPrintable(QString("n = %1").arg(n)));
        }
        // Running sums in place, over lengths that leave every remainder of the eight-bin
        // step, on counts up to 2^24 (the sums stay below 2^32).
        for (std::size_t n : {0, 1, 7, 8, 9, 15, 16, 17, 63, 5120, 5123}) {
            std::vector<std::uint32_t> c(n), want(n);
            std::uint32_t run = 0;
            for (std::size_t b = 0; b < n; ++b) {
                c[b] = static_cast<std::uint32_t>(rng.uniform() * (b % 5 == 0 ? 16777216.0 : 90.0));
                want[b] = run += c[b];
            }
            edrRunningSums(isa, c.data(), n);
            QVERIFY2(c == want, qPrintable(QString("n = %1").arg(n)));
        }
    }
    // The scan for candidates: the vectorised loops' fixed-point test on the bins' groups
    // (edges every 37.5 groups from group 11.25, two groups' margin, extra groups) against
    // edrScanCandidate one bin at a time, over lengths that leave remainders; with the test
    // off, every sample. The test must pass every group within the margin of an edge, and
    // few others.
    for (unsigned shift : {0u, 3u}) {
        EdrScanPlan plan = edrScanPlan(11.25, 37.5, 2.0, shift);
        const std::uint16_t extra[5] = {77, 400, 400, 3, 600};
        std::copy(std::begin(extra), std::end(extra), plan.extra);
        const std::size_t groups = (5119 >> shift) + 1;
        std::size_t passed = 0;
        for (std::size_t g = 0; g < groups; ++g) {
            const double t = (static_cast<double>(g) - 11.25) / 37.5, f = t - std::floor(t);
            const bool nearEdge = f <= 2.0 / 37.5 || f >= 1.0 - 3.0 / 37.5;
            const bool candidate = edrScanCandidate(plan, static_cast<std::uint16_t>(g << shift));
            const bool isExtra = std::find(std::begin(extra), std::end(extra), g) != std::end(extra);
            QVERIFY2(!(nearEdge || isExtra) || candidate,
                     qPrintable(QString("group %1, shift %2").arg(g).arg(shift)));
            passed += candidate && !isExtra ? 1 : 0;
        }
        QVERIFY2(passed > groups * 5 / 38 && passed < groups * 7 / 38,
                 qPrintable(QString("%1 of %2 groups").arg(passed).arg(groups)));
        for (std::size_t begin : {std::size_t(0), std::size_t(5)}) {
            std::vector<std::uint32_t> want, all;
            for (std::size_t i = begin; i < idxAll.size(); ++i) {
                if (edrScanCandidate(plan, idxAll[i]))
                    want.push_back(static_cast<std::uint32_t>(i));
                all.push_back(static_cast<std::uint32_t>(i));
            }
            QVERIFY(want.size() > 20 && want.size() < all.size() / 2);
            for (EdrBlockIsa isa : {EdrBlockIsa::Baseline, EdrBlockIsa::Avx2, EdrBlockIsa::Avx512})
                for (bool arithmetic : {false, true}) {
                    if ((isa == EdrBlockIsa::Avx2 && !edrBlockAvx2Available()) ||
                        (isa == EdrBlockIsa::Avx512 && !edrBlockAvx512Available()))
                        continue;
                    plan.arithmetic = arithmetic;
                    std::vector<std::uint16_t> out(idxAll.size() + 16, 0xdead);
                    const std::size_t m =
                        edrCandidates(isa, idxAll.data(), begin, idxAll.size(), plan, out.data());
                    std::vector<std::uint32_t> got;
                    for (std::size_t c = 0; c < m; ++c)
                        got.push_back(static_cast<std::uint32_t>(begin + out[c]));
                    QVERIFY2(got == (arithmetic ? want : all),
                             qPrintable(QString("isa %1, arithmetic %2, shift %3")
                                            .arg(int(isa)).arg(arithmetic).arg(shift)));
                }
        }
    }
}

#include "test_edrcorrection.moc"
