// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// `trajecta-cli run` with the reconstruction sections (docs/case-file-and-cli.md, "run output"):
// "fit", "solve", "typeI", "uncertainty" and their warnings, from the published example
// and from a solve case, as users run it.
#include "clirunner.h"
#include "testfiles.h"
#include "units/units.h"

#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

using nlohmann::json;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;

using trajecta::testing::example;

namespace {

const char* const kSolveCase = R"({
  "trajecta": 1,
  "units": "imperial",
  "pedestrian": {
    "impact": "wrap",
    "inputs": {
      "vc0": "40 ft/s", "a0": 0.719, "s0": "7.0 ft", "s1": "0 ft", "xL": "5.0 ft", "h": "3.5 ft",
      "theta": {"value": "16 deg", "pm": "4 deg"}, "alpha": 1.0, "mu": 0.684,
      "fp": {"value": 0.548, "pm": 0.05}, "phi": "0 deg", "m": "86.871 slug",
      "mp": "1.834 slug"
    },
    "measured": { "sp": {"value": "74.9 ft", "pm": "2 ft"} },
    "solve": { "unknown": "vc0", "target": {"sp": "74.9 ft"} }
  }
})";

} // namespace

class TestCliReconstruction : public QObject {
    Q_OBJECT
private slots:
    void publishedFit();
    void solveCase();
};

void TestCliReconstruction::publishedFit()
{
    const CliRun r = runCli(
        {"run", example("arc-csi-2017-s8.trajecta.json"), "--samples", "2000", "--seed", "3"});
    QCOMPARE(r.exitCode, 0);
    const json doc = json::parse(r.out.toStdString());
    const json& ped = doc.at("pedestrian");
    const json& fit = ped.at("fit");
    QVERIFY(fit.at("Q").get<double>() <= 0.330);
    for (const char* p : {"a0", "fp", "mu", "theta"})
        QVERIFY2(fit.at("parameters").contains(p), p);
    QCOMPARE(fit.at("parameters").at("theta").at("unit").get<std::string>(), std::string("deg"));
    QVERIFY(fit.at("residuals").contains("tc"));
    QVERIFY(ped.at("typeI").at("checks").contains("wood_mean"));
    QCOMPARE(ped.at("uncertainty").at("montecarlo").at("samples").get<int>(), 2000);
    QVERIFY(ped.at("warnings").is_array());

    const CliRun m = runCli({"run", example("arc-csi-2017-s8.trajecta.json"), "--units", "metric",
                             "--samples", "2000", "--seed", "3"});
    QCOMPARE(m.exitCode, 0);
    const json dm = json::parse(m.out.toStdString());
    QCOMPARE(dm.at("pedestrian").at("fit").at("Q").get<double>(), fit.at("Q").get<double>());
    QCOMPARE(dm.at("pedestrian").at("fit").at("residuals").at("sp").at("unit").get<std::string>(),
             std::string("m"));
    // Same case and seed: the same document, byte for byte.
    QCOMPARE(runCli({"run", example("arc-csi-2017-s8.trajecta.json"), "--samples", "2000", "--seed",
                     "3"})
                 .out,
             r.out);
}

void TestCliReconstruction::solveCase()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("solve.trajecta.json");
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(kSolveCase);
    }
    const CliRun r = runCli({"run", path, "--samples", "3000"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString()).at("pedestrian");
    const json& s = ped.at("solve");
    QCOMPARE(s.at("status").get<std::string>(), std::string("ok"));
    QVERIFY(std::abs(s.at("vc0").at("value").get<double>() - 49.867) < 0.01);
    QCOMPARE(s.at("vc0").at("unit").get<std::string>(), std::string("ft/s"));
    QVERIFY(s.at("outputs").contains("d"));
    const json& u = ped.at("uncertainty");
    QCOMPARE(u.at("quantity").get<std::string>(), std::string("vc0"));
    const json& mc = u.at("montecarlo");
    QVERIFY(mc.at("p05").get<double>() < mc.at("p95").get<double>());
    QCOMPARE(mc.at("valid").get<int>() + mc.at("outside_domain").get<int>(), 3000);
}

QTEST_GUILESS_MAIN(TestCliReconstruction)
#include "test_clireconstruction.moc"
