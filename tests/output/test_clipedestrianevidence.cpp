// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// `trajecta-cli run` on the pedestrian evidence users bring (docs/pedestrian-throw.md, "Inverse
// problems users solve"): a solved or fitted input the case leaves out feeds the forward
// outputs; the point of impact from an EDR speed (`pedestrian.impact_point`) with its
// momentum delta-V check; the skid-to-impact speed of a vaulted rider (`pedestrian.skid`).
#include "casefile/casefile.h"
#include "clirunner.h"
#include "testfiles.h"
#include "units/units.h"

#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cmath>

using nlohmann::json;
using trajecta::core::fromSI;
using trajecta::core::kStandardGravity;
using trajecta::core::toSI;

using trajecta::testing::example;
using trajecta::testing::exampleJson;

namespace {

using Run = trajecta::testing::CliRun;
using trajecta::testing::runCli;

/// The published S8 wrap case without its fit (the fit is not what these tests are about,
/// and it would make each run slower).
json s8WithoutFit()
{
    json d = exampleJson("arc-csi-2017-s8.trajecta.json");
    d["pedestrian"].erase("fit");
    d["pedestrian"].erase("measured");
    for (auto& [name, value] : d["pedestrian"]["inputs"].items())
        if (value.is_object())
            value = value["value"];
    return d;
}

bool anyContains(const json& array, const std::string& text)
{
    for (const auto& s : array)
        if (s.is_string() && s.get<std::string>().find(text) != std::string::npos)
            return true;
    return false;
}

double value(const json& q)
{
    return q["value"].get<double>();
}

} // namespace

class TestCliPedestrianEvidence : public QObject {
    Q_OBJECT

private slots:
    void init() { QVERIFY(m_dir.isValid()); }
    void solvedUnknownFeedsForward_data();
    void solvedUnknownFeedsForward();
    void unsolvableAbsentUnknown();
    void checkAcceptsAbsentUnknown();
    void impactPointPublished();
    void impactPointRiderVault();
    void badBlocks_data();
    void badBlocks();
    void roundTripKeepsText();
    void skidPublished();
    void riderVaultExample();
    void skidUsesFitOverInput();
    void failedFitAbsentInputs();
    void impactPointFromSolvedSpeed();

private:
    QString write(const QString& name, const json& doc)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(QByteArray::fromStdString(doc.dump()));
        return path;
    }
    QTemporaryDir m_dir;
};

void TestCliPedestrianEvidence::solvedUnknownFeedsForward_data()
{
    QTest::addColumn<QString>("unknown");
    QTest::addColumn<QString>("unit");
    // S8's published throw distance, with the unknown left out of the inputs.
    QTest::newRow("vc0") << "vc0"
                         << "ft/s";
    QTest::newRow("fp") << "fp"
                        << "";
}

void TestCliPedestrianEvidence::solvedUnknownFeedsForward()
{
    QFETCH(QString, unknown);
    QFETCH(QString, unit);
    const std::string name = unknown.toStdString();
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"].erase(name);
    d["pedestrian"]["solve"] = {{"unknown", name}, {"target", {{"sp", "74.9 ft"}}}};
    const Run r = runCli({"run", write("solve.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    QCOMPARE(QString::fromStdString(ped["solve"]["status"].get<std::string>()), "ok");
    const double solved = value(ped["solve"][name]);
    // The forward part runs at the solution: its input is the solved one and s_p the target.
    QCOMPARE(value(ped["inputs"][name]), solved);
    QCOMPARE(QString::fromStdString(ped["inputs"][name]["unit"].get<std::string>()), unit);
    QVERIFY(std::abs(value(ped["outputs"]["sp"]) - 74.9) < 1e-6);
    QVERIFY(anyContains(ped["notes"], name + " is not in inputs: the forward outputs use the "
                                             "solve's value"));
    QVERIFY(!anyContains(ped["warnings"], "missing"));
}

void TestCliPedestrianEvidence::unsolvableAbsentUnknown()
{
    // No vc0 in the bracket throws the pedestrian 5000 ft: the solve's message, exit 3,
    // and the forward part says why it has no outputs rather than "vc0 is missing".
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"].erase("vc0");
    d["pedestrian"]["solve"] = {{"target", {{"sp", "5000 ft"}}},
                                {"bracket", {"20 ft/s", "90 ft/s"}}};
    const Run r = runCli({"run", write("noroot.trajecta.json", d)});
    QCOMPARE(r.exitCode, 3);
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    QCOMPARE(QString::fromStdString(ped["solve"]["status"].get<std::string>()), "no-root");
    QVERIFY(!ped.contains("outputs"));
    QVERIFY(r.err.contains("/pedestrian/solve: vc0 is not in inputs and the solve found no "
                           "value"));
    QVERIFY(!r.err.contains("is missing"));
    QVERIFY(anyContains(ped["warnings"], "solve: "));
}

void TestCliPedestrianEvidence::checkAcceptsAbsentUnknown()
{
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"].erase("vc0");
    d["pedestrian"]["solve"] = {{"target", {{"sp", "74.9 ft"}}}};
    const Run good = runCli({"check", write("check.trajecta.json", d)});
    QVERIFY2(good.exitCode == 0, good.err.constData());
    // Another missing input is still reported.
    d["pedestrian"]["inputs"].erase("h");
    const Run bad = runCli({"check", write("check-h.trajecta.json", d)});
    QCOMPARE(bad.exitCode, 3);
    QVERIFY(bad.err.contains("/pedestrian/inputs/h"));
}

void TestCliPedestrianEvidence::impactPointPublished()
{
    // docs/pedestrian-throw.md: EDR 29 mph pre-impact, vehicle and driver 3803 lb, pedestrian
    // 135 lb: momentum gives 0.99 mph against 1.03 mph recorded. The positions follow the
    // model's s_p and s_c at 29 mph (S8's other inputs).
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"]["vc0"] = "29 mph";
    d["pedestrian"]["inputs"]["m"] = "3803 lb";
    d["pedestrian"]["inputs"]["mp"] = "135 lb";
    d["pedestrian"]["impact_point"] = {{"rest_position", "120 ft"}, {"recorded_dv", "1.03 mph"}};
    const Run r = runCli({"run", write("poi.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    const json& ip = ped["impact_point"];
    QCOMPARE(QString::fromStdString(ip["dv_momentum"]["unit"].get<std::string>()), "mph");
    QVERIFY(std::abs(value(ip["dv_momentum"]) - 0.99) < 0.005); // published to 0.01 mph
    QCOMPARE(value(ip["dv_recorded"]), 1.03);
    QVERIFY(std::abs(value(ip["dv_difference"]) - (0.99 - 1.03)) < 0.005);
    QVERIFY(std::abs(ip["dv_relative"].get<double>() - (0.99 - 1.03) / 1.03) < 0.005);
    QCOMPARE(value(ip["vc0"]), 29.0);
    QCOMPARE(QString::fromStdString(ip["vc0_from"].get<std::string>()), "inputs");
    const double sp = value(ped["outputs"]["sp"]);
    const double sc = value(ped["outputs"]["sc"]);
    QVERIFY(std::abs(value(ip["sp"]) - sp) < 1e-9);
    QVERIFY(std::abs(value(ip["impact"]) - (120.0 - sp)) < 1e-9);
    QVERIFY(std::abs(value(ip["vehicle_rest"]) - (120.0 - sp + sc)) < 1e-9);

    // Without a recorded delta-V: the momentum one only.
    d["pedestrian"]["impact_point"].erase("recorded_dv");
    const Run r2 = runCli({"run", write("poi2.trajecta.json", d)});
    QVERIFY2(r2.exitCode == 0, r2.err.constData());
    const json ip2 = json::parse(r2.out.toStdString())["pedestrian"]["impact_point"];
    QVERIFY(ip2.contains("dv_momentum"));
    QVERIFY(!ip2.contains("dv_recorded"));
    QVERIFY(!ip2.contains("dv_difference"));
}

void TestCliPedestrianEvidence::impactPointRiderVault()
{
    // The rider vault ignores the vehicle: the impact position only, and a note.
    json d = {{"trajecta", 1},
              {"pedestrian",
               {{"impact", "rider-vault"},
                {"inputs",
                 {{"vc0", "53.9 ft/s"},
                  {"h", "3.3 ft"},
                  {"theta", "9.9 deg"},
                  {"fp", 0.76},
                  {"phi", "0 deg"}}},
                {"impact_point", {{"rest_position", "200 ft"}}}}}};
    const Run r = runCli({"run", write("vault-poi.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    const json& ip = ped["impact_point"];
    QVERIFY(std::abs(value(ip["impact"]) - (200.0 - value(ped["outputs"]["sp"]))) < 1e-9);
    QVERIFY(!ip.contains("vehicle_rest"));
    QVERIFY(!ip.contains("dv_momentum"));
    QVERIFY(anyContains(ip["notes"], "ignores the vehicle"));
}

void TestCliPedestrianEvidence::badBlocks_data()
{
    QTest::addColumn<QString>("block");
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("pointer");
    QTest::addColumn<QString>("message");
    QTest::newRow("typo") << "impact_point"
                          << R"({"rest_positon": "10 ft"})"
                          << "/pedestrian/impact_point/rest_positon"
                          << "did you mean 'rest_position'?";
    QTest::newRow("no rest") << "impact_point"
                             << R"({"recorded_dv": "1 mph"})"
                             << "/pedestrian/impact_point/rest_position"
                             << "missing";
    QTest::newRow("dv length") << "impact_point"
                               << R"({"rest_position": "10 ft", "recorded_dv": "1 ft"})"
                               << "/pedestrian/impact_point/recorded_dv"
                               << "speed";
    QTest::newRow("dv zero") << "impact_point"
                             << R"({"rest_position": "10 ft", "recorded_dv": "0 mph"})"
                             << "/pedestrian/impact_point/recorded_dv"
                             << "above zero";
    QTest::newRow("not object") << "skid"
                                << R"("41.5 ft")"
                                << "/pedestrian/skid"
                                << "object";
    QTest::newRow("f text") << "skid"
                            << R"({"length": "41.5 ft", "f": "0.35"})"
                            << "/pedestrian/skid/f"
                            << "number";
    QTest::newRow("f negative") << "skid"
                                << R"({"length": "41.5 ft", "f": -0.1})"
                                << "/pedestrian/skid/f"
                                << "0";
    QTest::newRow("length negative") << "skid"
                                     << R"({"length": "-2 ft", "f": 0.35})"
                                     << "/pedestrian/skid/length"
                                     << "zero or more";
    QTest::newRow("skid typo") << "skid"
                               << R"({"lenght": "41.5 ft", "f": 0.35})"
                               << "/pedestrian/skid/lenght"
                               << "did you mean 'length'?";
}

void TestCliPedestrianEvidence::badBlocks()
{
    QFETCH(QString, block);
    QFETCH(QString, content);
    QFETCH(QString, pointer);
    QFETCH(QString, message);
    json d = s8WithoutFit();
    d["pedestrian"][block.toStdString()] = json::parse(content.toStdString());
    const Run r = runCli({"check", write("bad.trajecta.json", d)});
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(pointer + ":"), r.err.constData());
    QVERIFY2(err.contains(message), r.err.constData());
}

void TestCliPedestrianEvidence::roundTripKeepsText()
{
    using namespace trajecta::core;
    json d = s8WithoutFit();
    d["pedestrian"]["impact_point"] = {{"rest_position", "36.6 m"}, {"recorded_dv", "1.03 mph"}};
    d["pedestrian"]["skid"] = {{"length", "41.50 ft"}, {"f", 0.35}};
    const Case c = readCase(d.dump(), "rt.trajecta.json");
    QVERIFY(c.pedestrian && c.pedestrian->impactPoint && c.pedestrian->skid);
    QCOMPARE(c.pedestrian->impactPoint->restPosition.si, toSI(36.6, "m"));
    QCOMPARE(c.pedestrian->skid->f, 0.35);
    const json written = caseToJson(c);
    QCOMPARE(written["pedestrian"]["impact_point"], d["pedestrian"]["impact_point"]);
    QCOMPARE(written["pedestrian"]["skid"], d["pedestrian"]["skid"]);
    // The ordered document puts them after the solve/fit keys and reads back the same.
    const std::string text = writeCase(c);
    QVERIFY(text.find("\"impact_point\"") > text.find("\"inputs\""));
    const Case again = readCase(text, "rt.trajecta.json");
    QCOMPARE(writeCase(again), text);
}

void TestCliPedestrianEvidence::skidPublished()
{
    // docs/pedestrian-throw.md: 53.9 ft/s at impact, 41.5 ft rear-wheel skid, f = 0.35. The
    // formula v^2 = v_impact^2 + 2 f g L gives 61.97 ft/s; the paper prints 62.4 ft/s
    // (42.6 mph), which the formula does not reproduce with standard g (it would need
    // L of about 44 ft or f of about 0.37), so the test holds the formula's value.
    json d = {{"trajecta", 1},
              {"pedestrian",
               {{"impact", "rider-vault"},
                {"inputs",
                 {{"vc0", "53.9 ft/s"},
                  {"h", "3.3 ft"},
                  {"theta", "9.9 deg"},
                  {"fp", 0.76},
                  {"phi", "0 deg"}}},
                {"skid", {{"length", "41.5 ft"}, {"f", 0.35}}}}}};
    const Run r = runCli({"run", write("skid.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json skid = json::parse(r.out.toStdString())["pedestrian"]["skid"];
    QCOMPARE(QString::fromStdString(skid["speed"]["unit"].get<std::string>()), "ft/s");
    QVERIFY(std::abs(value(skid["speed"]) - 61.97) < 0.005);
    QCOMPARE(QString::fromStdString(skid["speed"]["road"]["unit"].get<std::string>()), "mph");
    QVERIFY(std::abs(value(skid["speed"]["road"]) - fromSI(toSI(61.967, "ft/s"), "mph")) < 0.01);
    QCOMPARE(value(skid["impact_speed"]), 53.9);
    QCOMPARE(QString::fromStdString(skid["impact_speed_from"].get<std::string>()), "inputs");
    QVERIFY(skid["lower_bound"].get<bool>());
    QCOMPARE(value(skid["length"]), 41.5);
}

void TestCliPedestrianEvidence::riderVaultExample()
{
    // The bundled example: v and f_p fitted to R and s with theta at 9.9 deg, vc0 not in
    // its inputs; published 53.9 ft/s, a lower bound. The skid starts from the fit's speed.
    const Run r = runCli({"run", example("rider-vault-2017.trajecta.json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    const json& fit = ped["fit"];
    QCOMPARE(QString::fromStdString(fit["status"].get<std::string>()), "ok");
    const double v = value(fit["parameters"]["vc0"]);
    QVERIFY(std::abs(v - 53.9) < 0.05);
    QVERIFY(std::abs(value(fit["parameters"]["fp"]) - 0.76) < 0.005);
    QVERIFY(fit["lower_bound"].get<bool>());
    QCOMPARE(value(ped["inputs"]["vc0"]), v);
    QVERIFY(anyContains(ped["notes"], "vc0 is not in inputs: the forward outputs use the "
                                      "fit's value"));
    QVERIFY(std::abs(value(ped["outputs"]["R"]) - 43.8) < 0.01);
    const json& skid = ped["skid"];
    QCOMPARE(QString::fromStdString(skid["impact_speed_from"].get<std::string>()), "fit");
    QCOMPARE(value(skid["impact_speed"]), v);
    const double vSI = toSI(v, "ft/s");
    const double expected =
        fromSI(std::sqrt(vSI * vSI + 2.0 * 0.35 * kStandardGravity * toSI(41.5, "ft")), "ft/s");
    QVERIFY(std::abs(value(skid["speed"]) - expected) < 1e-6);
    QVERIFY(skid["lower_bound"].get<bool>());
}

void TestCliPedestrianEvidence::skidUsesFitOverInput()
{
    // With vc0 also in the inputs (a starting value), the skid still takes the fitted speed.
    json d = exampleJson("rider-vault-2017.trajecta.json");
    d["pedestrian"]["inputs"]["vc0"] = "40 ft/s";
    const Run r = runCli({"run", write("vault-start.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    QCOMPARE(value(ped["inputs"]["vc0"]), 40.0);
    QCOMPARE(QString::fromStdString(ped["skid"]["impact_speed_from"].get<std::string>()), "fit");
    QCOMPARE(value(ped["skid"]["impact_speed"]), value(ped["fit"]["parameters"]["vc0"]));
}

void TestCliPedestrianEvidence::failedFitAbsentInputs()
{
    // Output limits no point satisfies: the fit is infeasible, its free inputs have no
    // value, so the forward part and the skid say why and the exit status is 3.
    json d = exampleJson("rider-vault-2017.trajecta.json");
    d["pedestrian"]["fit"]["limits"] = {{"sp", {"1000 ft", "2000 ft"}}};
    const Run r = runCli({"run", write("vault-infeasible.trajecta.json", d)});
    QCOMPARE(r.exitCode, 3);
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    QCOMPARE(QString::fromStdString(ped["fit"]["status"].get<std::string>()), "infeasible");
    QVERIFY(!ped.contains("outputs"));
    QVERIFY(r.err.contains("is not in inputs and the fit found no value"));
    QCOMPARE(QString::fromStdString(ped["skid"]["status"].get<std::string>()), "error");
    QVERIFY(r.err.contains("/pedestrian/fit/free/vc0: the fit of vc0 found no value"));
}

void TestCliPedestrianEvidence::impactPointFromSolvedSpeed()
{
    // vc0 solved from the throw distance: the impact lies s_p (the target) before the rest.
    json d = s8WithoutFit();
    d["pedestrian"]["inputs"].erase("vc0");
    d["pedestrian"]["solve"] = {{"target", {{"sp", "74.9 ft"}}}};
    d["pedestrian"]["impact_point"] = {{"rest_position", "100 ft"}};
    const Run r = runCli({"run", write("poi-solve.trajecta.json", d)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    const json& ip = ped["impact_point"];
    QCOMPARE(QString::fromStdString(ip["vc0_from"].get<std::string>()), "solve");
    QVERIFY(std::abs(value(ip["impact"]) - (100.0 - 74.9)) < 1e-6);
    QCOMPARE(QString::fromStdString(ip["vc0"]["unit"].get<std::string>()), "mph");
    QVERIFY(std::abs(value(ip["vc0"]) - value(ped["solve"]["vc0_road"])) < 1e-9);
}

QTEST_GUILESS_MAIN(TestCliPedestrianEvidence)
#include "test_clipedestrianevidence.moc"
