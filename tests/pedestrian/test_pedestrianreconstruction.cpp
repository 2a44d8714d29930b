// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The reconstruction sections of `run` (pedestrianreconstruction.h) from case files: the
// published examples' fits in imperial and metric views (same Q, same parameters), a solve
// with its outputs, the Type I checks and the uncertainty analysis, and errors reported in
// their section without stopping the others.
#include "casefile/casefile.h"
#include "output/pedestrianreconstruction.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>

using namespace trajecta::core;
using nlohmann::ordered_json;

namespace {

Case exampleCase(const char* name)
{
    return readCaseFile(std::string(TRAJECTA_EXAMPLES_DIR) + "/" + name);
}

/// A case around S8 with a solve and uncertain inputs.
const char* const kSolveCase = R"({
  "trajecta": 1,
  "units": "imperial",
  "pedestrian": {
    "impact": "wrap",
    "inputs": {
      "a0": {"value": 0.719, "pm": 0.05}, "s0": "7.0 ft", "s1": "0 ft", "xL": "5.0 ft",
      "h": {"value": "3.5 ft", "sd": "0.2 ft"}, "theta": {"value": "16 deg", "pm": "4 deg"},
      "alpha": 1.0, "mu": 0.684, "fp": {"value": 0.548, "range": [0.48, 0.62]},
      "phi": "0 deg", "m": "86.871 slug", "mp": "1.834 slug"
    },
    "measured": { "sp": {"value": "74.9 ft", "pm": "2 ft"} },
    "solve": { "unknown": "vc0", "target": {"sp": "74.9 ft"},
               "bracket": ["1 ft/s", "150 ft/s"] }
  }
})";

/// The published vaulted rider: R = 43.8 ft, s = 32.4 ft, theta held at 9.9 deg and
/// h = 3.3 ft (h is not published; this value reproduces 53.9 ft/s and fp = 0.76).
const char* const kRiderCase = R"({
  "trajecta": 1,
  "units": "imperial",
  "pedestrian": {
    "impact": "rider-vault",
    "inputs": { "vc0": "50 ft/s", "h": "3.3 ft", "theta": "9.9 deg", "fp": 0.7,
                "phi": "0 deg" },
    "measured": { "R": "43.8 ft", "s": "32.4 ft" },
    "fit": { "free": { "vc0": ["20 ft/s", "100 ft/s"], "fp": [0.3, 1.2] } }
  }
})";

} // namespace

class TestPedestrianReconstruction : public QObject {
    Q_OBJECT
private slots:
    void publishedFitInEveryUnitSystem_data();
    void publishedFitInEveryUnitSystem();
    void solveTypeOneAndUncertainty();
    void sameSeedSameOutput();
    void noRootIsReportedNotGuessed();
    void badFitSpecIsReportedInItsSection();
    void riderVaultIsALowerBound();
};

void TestPedestrianReconstruction::publishedFitInEveryUnitSystem_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("target");
    QTest::newRow("S8") << "arc-csi-2017-s8.trajecta.json" << 0.330;
    QTest::newRow("M6") << "arc-csi-2017-m6.trajecta.json" << 1.232;
    QTest::newRow("S2a") << "arc-csi-2017-s2a.trajecta.json" << 0.081;
}

void TestPedestrianReconstruction::publishedFitInEveryUnitSystem()
{
    QFETCH(QString, file);
    QFETCH(double, target);
    const Case c = exampleCase(file.toStdString().c_str());
    QVERIFY(c.pedestrian);
    RunOptions o;
    const PedestrianReconstruction imp =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Imperial, o);
    const PedestrianReconstruction met =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Metric, o);
    QVERIFY(imp.errors.empty());
    const ordered_json& fi = imp.sections.at("fit");
    const ordered_json& fm = met.sections.at("fit");
    QCOMPARE(fi.at("status").get<std::string>(), std::string("ok"));
    const double q = fi.at("Q").get<double>();
    QVERIFY2(q <= target, qPrintable(QString::number(q)));
    // Q is evaluated in ft and s whatever the view.
    QCOMPARE(fm.at("Q").get<double>(), q);
    for (const auto& [name, p] : fi.at("parameters").items()) {
        const std::string unit = p.at("unit").get<std::string>();
        const double a = toSI(p.at("value").get<double>(), unit);
        const auto& pm = fm.at("parameters").at(name);
        const double b = toSI(pm.at("value").get<double>(), pm.at("unit").get<std::string>());
        QVERIFY(std::abs(a - b) < 1e-9 * std::max(1.0, std::abs(a)));
        QVERIFY(p.contains("profile") && p.contains("std_error") && p.contains("determined"));
    }
    QCOMPARE(fi.at("residuals").at("sp").at("unit").get<std::string>(), std::string("ft"));
    QCOMPARE(fm.at("residuals").at("sp").at("unit").get<std::string>(), std::string("m"));
    QVERIFY(fi.at("outputs").contains("tc"));
    QVERIFY(fi.at("determination").contains("correlation"));
    // The measured throw distance gives the Type I checks.
    const ordered_json& t1 = imp.sections.at("typeI");
    QCOMPARE(t1.at("checks").at("wood_mean").at("unit").get<std::string>(), std::string("mph"));
    QCOMPARE(met.sections.at("typeI").at("checks").at("wood_mean").at("unit").get<std::string>(),
             std::string("km/h"));
    QVERIFY(t1.at("checks").at("wood_mean").at("source").get<std::string>().find("Wood") !=
            std::string::npos);
    // S8's file gives uncertainties for h, theta, mu and fp: the forward s_p is analysed.
    bool uncertain = false;
    for (const auto& [name, q] : c.pedestrian->inputs)
        uncertain = uncertain || q.uncertain();
    QCOMPARE(imp.sections.contains("uncertainty"), uncertain);
    if (uncertain) {
        const ordered_json& u = imp.sections.at("uncertainty");
        QCOMPARE(u.at("quantity").get<std::string>(), std::string("sp"));
        QCOMPARE(u.at("tornado").size(), std::size_t(4));
        QCOMPARE(u.at("montecarlo").at("samples").get<std::size_t>(), o.samplesOr());
    }
}

void TestPedestrianReconstruction::solveTypeOneAndUncertainty()
{
    const Case c = readCase(kSolveCase, "solve.trajecta.json");
    RunOptions o;
    o.samples = 4000;
    o.seed = 5;
    const PedestrianReconstruction r =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Imperial, o);
    QVERIFY(r.errors.empty());
    const ordered_json& s = r.sections.at("solve");
    QCOMPARE(s.at("status").get<std::string>(), std::string("ok"));
    QCOMPARE(s.at("vc0").at("unit").get<std::string>(), std::string("ft/s"));
    QCOMPARE(s.at("vc0_road").at("unit").get<std::string>(), std::string("mph"));
    QVERIFY(std::abs(s.at("outputs").at("sp").at("value").get<double>() - 74.9) < 1e-6);
    // The bracket reaches below sqrt(2 a0 g s0): restricted, and said so.
    QVERIFY(s.at("bracket").at(0).get<double>() > 17.0);
    QVERIFY(!s.at("notes").empty());

    const ordered_json& t1 = r.sections.at("typeI");
    QCOMPARE(t1.at("sp_from").get<std::string>(), std::string("measured"));
    QVERIFY(t1.contains("han_brach_vc0"));

    const ordered_json& u = r.sections.at("uncertainty");
    QCOMPARE(u.at("quantity").get<std::string>(), std::string("vc0"));
    QCOMPARE(u.at("unit").get<std::string>(), std::string("ft/s"));
    QCOMPARE(u.at("tornado").size(), std::size_t(5)); // a0, h, theta, fp and the measured sp
    const ordered_json& mc = u.at("montecarlo");
    for (const char* key : {"best", "min", "max", "p05", "p50", "p95", "p05_ci95", "histogram",
                            "samples", "valid", "outside_domain", "redraws", "seed"})
        QVERIFY2(mc.contains(key), key);
    QCOMPARE(mc.at("samples").get<std::size_t>(), std::size_t(4000));
    QVERIFY(mc.at("p05").get<double>() < mc.at("p50").get<double>());
    QVERIFY(mc.at("p50").get<double>() < mc.at("p95").get<double>());
    QVERIFY(std::abs(mc.at("best").get<double>() - s.at("vc0").at("value").get<double>()) < 1e-6);
}

void TestPedestrianReconstruction::sameSeedSameOutput()
{
    const Case c = readCase(kSolveCase, "solve.trajecta.json");
    RunOptions o;
    o.samples = 2000;
    const auto a = reconstructPedestrian(*c.pedestrian, UnitSystem::Metric, o).sections.dump();
    const auto b = reconstructPedestrian(*c.pedestrian, UnitSystem::Metric, o).sections.dump();
    QCOMPARE(a, b);
    o.seed = 2;
    QVERIFY(reconstructPedestrian(*c.pedestrian, UnitSystem::Metric, o).sections.dump() != a);
}

void TestPedestrianReconstruction::noRootIsReportedNotGuessed()
{
    Case c = readCase(kSolveCase, "solve.trajecta.json");
    c.pedestrian->solve->targetValue = Quantity::fromSI(toSI(900.0, "ft"), Dimension::Length, "ft");
    c.pedestrian->measured.clear();
    RunOptions o;
    o.samples = 500;
    const PedestrianReconstruction r =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Imperial, o);
    const ordered_json& s = r.sections.at("solve");
    QCOMPARE(s.at("status").get<std::string>(), std::string("no-root"));
    QVERIFY(!s.contains("vc0"));
    QVERIFY(s.at("message").get<std::string>().find("no vc0 in") != std::string::npos);
    bool warned = false;
    for (const auto& w : r.warnings)
        warned = warned || w.find("solve: no vc0") != std::string::npos;
    QVERIFY(warned);
}

void TestPedestrianReconstruction::badFitSpecIsReportedInItsSection()
{
    Case c = exampleCase("arc-csi-2017-m6.trajecta.json");
    c.pedestrian->fit->free["fp"] = {Quantity::fromSI(1.0, Dimension::None, ""),
                                     Quantity::fromSI(0.3, Dimension::None, "")};
    RunOptions o;
    const PedestrianReconstruction r =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Imperial, o);
    const ordered_json& f = r.sections.at("fit");
    QCOMPARE(f.at("status").get<std::string>(), std::string("error"));
    QVERIFY2(f.at("message").get<std::string>().find("/pedestrian/fit/free/fp") == 0,
             f.at("message").get<std::string>().c_str());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QVERIFY(r.sections.contains("typeI")); // the other analyses still run

    // Evidence the rider-vault model cannot compute names its own location.
    Case v = readCase(kRiderCase, "rider.trajecta.json");
    v.pedestrian->measured["sc"] = v.pedestrian->measured.at("R");
    const PedestrianReconstruction rv =
        reconstructPedestrian(*v.pedestrian, UnitSystem::Imperial, RunOptions{});
    QVERIFY2(rv.sections.at("fit").at("message").get<std::string>().find(
                 "/pedestrian/measured/sc: ") == 0,
             rv.sections.at("fit").at("message").get<std::string>().c_str());
}

void TestPedestrianReconstruction::riderVaultIsALowerBound()
{
    const Case c = readCase(kRiderCase, "rider.trajecta.json");
    const PedestrianReconstruction r =
        reconstructPedestrian(*c.pedestrian, UnitSystem::Imperial, RunOptions{});
    QVERIFY(r.errors.empty());
    const ordered_json& f = r.sections.at("fit");
    QCOMPARE(f.at("status").get<std::string>(), std::string("ok"));
    QVERIFY(f.at("lower_bound").get<bool>());
    const ordered_json& v = f.at("parameters").at("vc0");
    QVERIFY(std::abs(v.at("value").get<double>() - 53.9) < 0.05);
    QCOMPARE(v.at("road").at("unit").get<std::string>(), std::string("mph"));
    QVERIFY(std::abs(v.at("road").at("value").get<double>() - 36.8) < 0.05);
    QVERIFY(!f.at("outputs").contains("sc")); // the vehicle is ignored
    bool warned = false;
    for (const auto& w : r.warnings)
        warned = warned || w.find("lower bound") != std::string::npos;
    QVERIFY(warned);
}

QTEST_APPLESS_MAIN(TestPedestrianReconstruction)
#include "test_pedestrianreconstruction.moc"
