// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// EDR pulse tables and the `edr` case-file section: import of the published CDR tables and
// the end of the crash pulse, the error-source checks as diagnostics, case-file errors with
// their JSON locations, the rule table, the typed round trip, the analysis's diagnostics
// (codes, locations, SI arguments; English in the run's units) and the run output of the
// bundled 2018 IPTM test 3 example.
#include "casefile/casefile.h"
#include "casefile/edrsection.h"
#include "diagnostics/text.h"
#include "edr/analysis.h"
#include "edr/casemap.h"
#include "edr/pulse.h"
#include "edr/rules.h"
#include "output/edrjson.h"
#include "output/edrmapcsv.h"
#include "units/units.h"

#include <QtTest>

#include <fstream>
#include <sstream>
#include <tuple>

using namespace trajecta::core;
using nlohmann::json;

namespace {

const std::string kExample = TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json";

json exampleDocument()
{
    std::ifstream in(kExample);
    std::stringstream ss;
    ss << in.rdbuf();
    return json::parse(ss.str());
}

EdrCase readEdr(const json& edr, std::vector<CaseProblem>* problems = nullptr)
{
    JsonReader r("case.trajecta.json");
    EdrCase c = readEdrCase(r, edr, "/edr", TRAJECTA_EXAMPLES_DIR);
    if (problems)
        *problems = r.problems();
    return c;
}

bool anyCode(const Diagnostics& d, const std::string& code)
{
    for (const auto& x : d)
        if (x.code == code)
            return true;
    return false;
}

const Diagnostic* findCode(const Diagnostics& d, const std::string& code)
{
    for (const auto& x : d)
        if (x.code == code)
            return &x;
    return nullptr;
}

std::string exampleText()
{
    std::ifstream in(kExample);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string pulseCsv(const std::vector<std::pair<double, double>>& rows)
{
    std::string s = "# synthetic\ntime_ms,longitudinal_mph,lateral_mph\n";
    int t = 10;
    for (const auto& [l, y] : rows) {
        s += std::to_string(t) + "," + std::to_string(l) + "," + std::to_string(y) + "\n";
        t += 10;
    }
    return s;
}

double mph(double si)
{
    return fromSI(si, "mph");
}

} // namespace

class TestEdrCase : public QObject {
    Q_OBJECT
private slots:
    void publishedPulses_data();
    void publishedPulses();
    void pulseWarnings();
    void pulseCsvErrors_data();
    void pulseCsvErrors();
    void exampleReads();
    void roundTrip();
    void caseErrors_data();
    void caseErrors();
    void exampleRunOutput();
    void r0LineRecorderIsImpossible();
    void recorderPairClosingSpeed();
    void caseReaderTypesTheSection();
    void inlinePulseRoundTrip();
    void knownValuesRoundTrip();
    void rulesTable();
    void readerLimitsFromRules();
    void diagnosticsLocated();
    void metricWarnings();
    void mapCsv();
};

void TestEdrCase::publishedPulses_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("endMs");
    QTest::addColumn<double>("lon");
    QTest::addColumn<double>("lat");
    QTest::newRow("A") << "iptm2018-test3-edr-A.csv" << 100.0 << 24.19 << 5.09;
    QTest::newRow("C") << "iptm2018-test3-edr-C.csv" << 90.0 << 0.64 << -6.37;
}

void TestEdrCase::publishedPulses()
{
    QFETCH(QString, file);
    QFETCH(double, endMs);
    QFETCH(double, lon);
    QFETCH(double, lat);
    const EdrPulse p =
        EdrPulse::readCsv(std::string(TRAJECTA_EXAMPLES_DIR "/") + file.toStdString());
    QCOMPARE(p.samples().size(), size_t(30));
    QCOMPARE(fromSI(p.samples().front().time, "ms"), 10.0);
    const size_t end = p.automaticEndIndex();
    QCOMPARE(fromSI(p.samples()[end].time, "ms"), endMs);
    QCOMPARE(mph(p.readingAt(end).x), lon);
    QCOMPARE(mph(p.readingAt(end).y), lat);
    // Neither the resultant's maximum nor each axis's own maximum is the end for A.
    QCOMPARE(p.indexAt(toSI(endMs, "ms")), end);
}

void TestEdrCase::pulseWarnings()
{
    // A: the lateral reading keeps climbing after the pulse (post-impact rotation).
    const EdrPulse a = EdrPulse::readCsv(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3-edr-A.csv");
    const Diagnostics wa = a.diagnostics(a.automaticEndIndex(), "/edr/recorders/0/pulse");
    QVERIFY(anyCode(wa, "edr.pulse.minor_changes"));
    QVERIFY(!anyCode(wa, "edr.pulse.clipping"));
    QVERIFY(!anyCode(wa, "edr.pulse.still_rising"));
    // Located at the pulse, the readings as speeds in SI and the times as times.
    const Diagnostic* m = findCode(wa, "edr.pulse.minor_changes");
    QCOMPARE(m->location, std::string("/edr/recorders/0/pulse"));
    QCOMPARE(m->severity, Severity::Warning);
    QCOMPARE(m->arg("component")->text, std::string("lateral"));
    QCOMPARE(m->arg("atEnd")->dimension, Dimension::Speed);
    QVERIFY(std::abs(m->arg("atEnd")->value - toSI(5.09, "mph")) < 1e-12);
    QCOMPARE(m->arg("endTime")->value, toSI(100.0, "ms"));
    QCOMPARE(diagnosticEnglish(*m, UnitSystem::Imperial),
             std::string("the lateral reading keeps changing after the end of the pulse (5.09 "
                         "mph at 100 ms, 15.91 mph at 300 ms): post-impact rotation or tyre "
                         "forces; the value at the end of the pulse is used"));
    const EdrPulse c = EdrPulse::readCsv(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3-edr-C.csv");
    QVERIFY(c.diagnostics(c.automaticEndIndex(), "/p").empty());

    const auto warn = [](const std::vector<std::pair<double, double>>& rows) {
        const EdrPulse p = EdrPulse::parseCsv(pulseCsv(rows), "synthetic");
        return p.diagnostics(p.automaticEndIndex(), "/p");
    };
    QVERIFY(anyCode(warn({{2, 0}, {5, 0}, {9, 0}, {14, 0}}), "edr.pulse.still_rising"));
    QVERIFY(anyCode(warn({{3, 0}, {9, 0}, {14, 0}, {14, 0}, {13, 0}, {11, 0}, {12, 0}, {13.5, 0}}),
                    "edr.pulse.drift_after_end"));
    QVERIFY(anyCode(warn({{2, 0}, {10, 0}, {20, 0}, {18, 0}, {21, 0}, {25, 0}}),
                    "edr.pulse.dip_before_end"));
    // 15 mph per 10 ms (68 g) held over four intervals: clipping.
    const Diagnostics clip = warn({{5, 0}, {20, 0}, {35, 0}, {50, 0}, {65, 0}, {68, 0}, {68, 0}});
    QVERIFY(anyCode(clip, "edr.pulse.clipping"));
    QCOMPARE(
        diagnosticArgText(*findCode(clip, "edr.pulse.clipping")->arg("rate"), UnitSystem::Metric),
        std::string("68.4 g"));
    QVERIFY(anyCode(warn({{6, 0}, {9, 0}, {12, 0}, {12, 0}}), "edr.pulse.enable_threshold"));
}

void TestEdrCase::pulseCsvErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("no header") << "10,0.6,0\n"
                               << "column '10'";
    QTest::newRow("bad unit") << "time_ms,longitudinal_mpg,lateral_mph\n10,1,1\n"
                              << "unknown unit 'mpg'";
    QTest::newRow("wrong dimension") << "time_ft,longitudinal_mph,lateral_mph\n10,1,1\n"
                                     << "is not a time";
    QTest::newRow("bad number") << "time_ms,longitudinal_mph,lateral_mph\n10,1,x\n"
                                << "t.csv:2: 'x' is not a number";
    QTest::newRow("columns") << "# c\ntime_ms,longitudinal_mph,lateral_mph\n10,1\n"
                             << "t.csv:3: found 2 columns";
    QTest::newRow("times") << "time_ms,longitudinal_mph,lateral_mph\n10,1,1\n10,2,2\n"
                           << "must increase";
    QTest::newRow("empty") << "# only a comment\n"
                           << "no header line";
}

void TestEdrCase::pulseCsvErrors()
{
    QFETCH(QString, text);
    QFETCH(QString, message);
    try {
        EdrPulse::parseCsv(text.toStdString(), "t.csv");
        QFAIL("no error");
    } catch (const EdrPulseError& e) {
        QVERIFY2(std::string(e.what()).find(message.toStdString()) != std::string::npos, e.what());
    }
}

void TestEdrCase::exampleReads()
{
    std::vector<CaseProblem> problems;
    const EdrCase c = readEdr(exampleDocument().at("edr"), &problems);
    QVERIFY2(problems.empty(), problems.empty() ? "" : problems[0].message.c_str());
    QCOMPARE(c.recorders.size(), size_t(4));
    QVERIFY(c.recorders[0].recorder.pulse.has_value());
    QVERIFY(!c.recorders[1].recorder.pulse.has_value());
    QCOMPARE(c.vehicles[1].heading->distribution, Distribution::PlusMinus);
    QCOMPARE(c.vehicles[1].impulseX.distribution, Distribution::Range);
    QVERIFY(c.vehicles[0].usesMacInnis());
    // CG from the axle weights with equal overhangs: 41.5 in + 107 in * 1026 / 2832 behind
    // the front bumper.
    QVERIFY(std::abs(fromSI(c.vehicles[0].outline().front, "in") -
                     (41.5 + 107.0 * 1026.0 / 2832.0)) < 1e-9);
    QVERIFY(std::abs(fromSI(c.vehicles[1].outline().front, "in") - 84.56) < 1e-9);
}

void TestEdrCase::roundTrip()
{
    const json edr = exampleDocument().at("edr");
    const EdrCase c = readEdr(edr);
    const json written = json(edrCaseToJson(c));
    QVERIFY2(written == edr, written.dump(1).c_str());
    // Written from the typed case in the format's key order: the example's own section, byte
    // for byte.
    const nlohmann::ordered_json asWritten = nlohmann::ordered_json::parse(exampleText()).at("edr");
    QCOMPARE(edrCaseToJson(c).dump(), asWritten.dump());
    std::vector<CaseProblem> problems;
    const EdrCase again = readEdr(written, &problems);
    QVERIFY(problems.empty());
    EdrAnalysisOptions o;
    QCOMPARE(runEdr(again, UnitSystem::Imperial, o).json.dump(),
             runEdr(c, UnitSystem::Imperial, o).json.dump());
    // The whole case too: read, written, read again gives the same section.
    const Case whole = readCase(exampleText(), "iptm.trajecta.json", TRAJECTA_EXAMPLES_DIR);
    QVERIFY(whole.edr.has_value());
    const Case back = readCase(writeCase(whole), "back.trajecta.json", TRAJECTA_EXAMPLES_DIR);
    QCOMPARE(edrCaseToJson(*back.edr).dump(), asWritten.dump());
}

void TestEdrCase::caseErrors_data()
{
    QTest::addColumn<QString>("patch"); // JSON Patch applied to the example's edr section
    QTest::addColumn<QString>("pointer");
    QTest::addColumn<QString>("message");
    const auto row = [](const char* name, const char* patch, const char* ptr, const char* msg) {
        QTest::newRow(name) << patch << ptr << msg;
    };
    row("typo", R"([{"op":"move","from":"/vehicles/1/length","path":"/vehicles/1/lenght"}])",
        "/edr/vehicles/1/lenght", "did you mean 'length'");
    row("bare number", R"([{"op":"replace","path":"/recorders/1/position/0","value":-6.98}])",
        "/edr/recorders/1/position/0", "has no unit");
    row("wrong dimension",
        R"([{"op":"replace","path":"/vehicles/2/heading/value","value":"90 ft"}])",
        "/edr/vehicles/2/heading/value", "is a length; expected an angle");
    row("no vehicle 2", R"([{"op":"remove","path":"/vehicles/2"}])", "/edr/vehicles/2", "missing");
    row("heading on 1", R"([{"op":"add","path":"/vehicles/1/heading","value":"10 deg"}])",
        "/edr/vehicles/1/heading", "belongs to vehicle 2");
    row("no heading on 2", R"([{"op":"remove","path":"/vehicles/2/heading"}])",
        "/edr/vehicles/2/heading", "missing");
    row("wheelbase", R"([{"op":"replace","path":"/vehicles/1/wheelbase","value":"200 in"}])",
        "/edr/vehicles/1/wheelbase", "not shorter than the length");
    row("dv and pulse", R"([{"op":"add","path":"/recorders/0/dv","value":["1 mph","2 mph"]}])",
        "/edr/recorders/0/pulse", "both dv and pulse");
    row("no reading", R"([{"op":"remove","path":"/recorders/1/dv"}])", "/edr/recorders/1/dv",
        "missing");
    row("vehicle 3", R"([{"op":"add","path":"/recorders/1/vehicle","value":"3"}])",
        "/edr/recorders/1/vehicle", "expected \"1\" or \"2\"");
    row("pulse file", R"([{"op":"replace","path":"/recorders/0/pulse/file","value":"nope.csv"}])",
        "/edr/recorders/0/pulse/file", "cannot be read");
    row("pulse end", R"([{"op":"add","path":"/recorders/0/pulse/end","value":"900 ms"}])",
        "/edr/recorders/0/pulse/end", "not a time of the record");
    row("inline lengths",
        R"([{"op":"replace","path":"/recorders/0/pulse","value":{"time":[10,20],"time_unit":"ms","longitudinal":[1,2],"lateral":[1],"unit":"mph"}}])",
        "/edr/recorders/0/pulse", "expected the same number");
    row("inline unit",
        R"([{"op":"replace","path":"/recorders/0/pulse","value":{"time":[10,20],"time_unit":"ms","longitudinal":[1,2],"lateral":[1,2],"unit":"ft"}}])",
        "/edr/recorders/0/pulse/unit", "not a unit of a speed");
    row("inline value",
        R"([{"op":"replace","path":"/recorders/0/pulse","value":{"time":[10,"20"],"time_unit":"ms","longitudinal":[1,2],"lateral":[1,2],"unit":"mph"}}])",
        "/edr/recorders/0/pulse/time/1", "expected a number");
    row("mounting key", R"([{"op":"add","path":"/recorders/0/mounting/pitch","value":"1 deg"}])",
        "/edr/recorders/0/mounting/pitch", "unknown key");
    row("restitution", R"([{"op":"replace","path":"/restitution","value":1.5}])",
        "/edr/restitution", "between 0 and 1");
    row("samples", R"([{"op":"replace","path":"/montecarlo/samples","value":1.5}])",
        "/edr/montecarlo/samples", "whole number");
    row("cut key",
        R"([{"op":"add","path":"/montecarlo/cuts","value":{"dv_cg":["1 mph","2 mph"]}}])",
        "/edr/montecarlo/cuts/dv_cg", "did you mean 'dv1_cg'");
    row("cut order",
        R"([{"op":"add","path":"/montecarlo/cuts","value":{"dw1":["3 rad/s","1 rad/s"]}}])",
        "/edr/montecarlo/cuts/dw1", "expected lo <= hi");
    row("corridor",
        R"([{"op":"add","path":"/corridor","value":{"threshold":"4.4 kph","ofset":"2.9 kph"}}])",
        "/edr/corridor/ofset", "did you mean 'offset'");
    row("duplicate name", R"([{"op":"replace","path":"/recorders/1/name","value":"EDR A"}])",
        "/edr/recorders/1/name", "used twice");
    row("known key", R"([{"op":"add","path":"/known","value":{"dv_cg_x":"1 mph"}}])",
        "/edr/known/dv_cg_x", "did you mean 'dv1_cg_x'");
    row("known closing speed",
        R"([{"op":"add","path":"/known","value":{"closing_speed":"-27 mph"}}])",
        "/edr/known/closing_speed", "expected a speed from 0");
    row("known delta-V", R"([{"op":"add","path":"/known","value":{"dv1_cg_y":"300 mph"}}])",
        "/edr/known/dv1_cg_y", "expected a delta-V between");
}

void TestEdrCase::caseErrors()
{
    QFETCH(QString, patch);
    QFETCH(QString, pointer);
    QFETCH(QString, message);
    const json edr = exampleDocument().at("edr").patch(json::parse(patch.toStdString()));
    std::vector<CaseProblem> problems;
    readEdr(edr, &problems);
    bool found = false;
    std::string all;
    for (const auto& p : problems) {
        all += p.pointer + ": " + p.message + "\n";
        if (p.pointer == pointer.toStdString() &&
            p.message.find(message.toStdString()) != std::string::npos)
            found = true;
    }
    QVERIFY2(found, all.empty() ? "no problem reported" : all.c_str());
}

void TestEdrCase::exampleRunOutput()
{
    const EdrCase c = readEdr(exampleDocument().at("edr"));
    EdrAnalysisOptions o;
    const EdrRunResult r = runEdr(c, UnitSystem::Imperial, o);
    QVERIFY(r.errors.empty());
    const auto& recs = r.json.at("recorders");
    QCOMPARE(recs.size(), size_t(4));
    const auto& a = recs.at(0);
    QCOMPARE(a.at("name").get<std::string>(), std::string("EDR A"));
    for (const char* key :
         {"matrix", "det", "dv_cg", "pdof", "dw", "lever_arm", "gamma", "closing_speed", "r0_point",
          "zero_box", "montecarlo", "dv_recorder", "dv_vehicle"})
        QVERIFY2(a.contains(key), key);
    QCOMPARE(a.at("dv_vehicle").at(1).at("value").get<double>(), -24.19);
    QCOMPARE(a.at("dv_recorder").at(0).at("value").get<double>(), 24.19);
    QVERIFY(std::abs(a.at("closing_speed").at("value").get<double>() - 25.82) < 0.006);
    QCOMPARE(a.at("closing_speed").at("unit").get<std::string>(), std::string("mph"));
    for (const char* k : {"dv_cg_x", "dv_cg_y", "dv_cg", "pdof", "closing_speed"})
        for (const char* s : {"best", "min", "max", "p05", "p50", "p95", "unit"})
            QVERIFY2(a.at("montecarlo").at(k).contains(s), k);
    for (const auto& rec : recs) {
        const auto& cs = rec.at("montecarlo").at("closing_speed");
        QVERIFY2(cs.at("min").get<double>() <= 27.0 && cs.at("max").get<double>() >= 27.0,
                 rec.at("name").get<std::string>().c_str());
        // The R0 point is inside the zero box.
        const double x = rec.at("r0_point").at(0).at("value").get<double>();
        const double y = rec.at("r0_point").at(1).at("value").get<double>();
        const auto& z = rec.at("zero_box");
        QVERIFY(z.at("x").at(0).at("value").get<double>() <= x &&
                x <= z.at("x").at(1).at("value").get<double>());
        QVERIFY(z.at("y").at(0).at("value").get<double>() <= y &&
                y <= z.at("y").at(1).at("value").get<double>());
    }
    QCOMPARE(r.json.at("r0_line").at("vehicle").get<std::string>(), std::string("1"));
    QCOMPARE(r.json.at("r0_line").at("points").size(), size_t(2));
    QVERIFY(!r.json.at("warnings").empty());
    // Same case, same output; metric output converts.
    QCOMPARE(runEdr(c, UnitSystem::Imperial, o).json.dump(), r.json.dump());
    const EdrRunResult m = runEdr(c, UnitSystem::Metric, o);
    QCOMPARE(m.json.at("recorders").at(0).at("closing_speed").at("unit").get<std::string>(),
             std::string("km/h"));
    QCOMPARE(m.json.at("recorders").at(0).at("r0_point").at(0).at("unit").get<std::string>(),
             std::string("m"));
}

void TestEdrCase::r0LineRecorderIsImpossible()
{
    // Put recorder D on vehicle 1's R0 line: a refusal for that recorder, the others computed.
    json edr = exampleDocument().at("edr");
    const EdrCase c0 = readEdr(edr);
    const EdrR0Line line =
        r0Line(c0.vehicles[0].impulseCentroid(), c0.vehicles[0].radiusOfGyrationSquared());
    edr["recorders"][3]["position"] = {formatQuantityExact(line.foot.x, "m"),
                                       formatQuantityExact(line.foot.y, "m")};
    const EdrCase c = readEdr(edr);
    EdrAnalysisOptions o;
    const EdrRunResult r = runEdr(c, UnitSystem::Imperial, o);
    QCOMPARE(r.errors.size(), size_t(1));
    QVERIFY(r.errors[0].find("/edr/recorders/3/position") == 0);
    QVERIFY(r.errors[0].find("R0 line") != std::string::npos);
    QVERIFY(!r.json.at("recorders").at(3).contains("dv_cg"));
    QVERIFY(r.json.at("recorders").at(0).contains("closing_speed"));
    EdrMapRequest req;
    req.recorder = "EDR D";
    try {
        edrCaseMap(c, req);
        QFAIL("no error");
    } catch (const EdrMapError& e) {
        QVERIFY(e.impossible());
    }
}

void TestEdrCase::recorderPairClosingSpeed()
{
    // A recorder in vehicle 2 that reads what recorder A's solution implies there: the
    // closing speed from both delta-Vs equals A's from momentum, and the momentum ratio is 1.
    json edr = exampleDocument().at("edr");
    const EdrCase c0 = readEdr(edr);
    EdrChainResult a;
    QCOMPARE(solveEdrChain(bestChainInput(edrMonteCarloInput(c0, 0)), a), EdrStatus::Ok);
    const EdrVehicle& v2 = c0.vehicles[1];
    const Vec2 rA2{toSI(-3.0, "ft"), toSI(0.5, "ft")};
    const Vec2 dvA2 =
        offAxisMatrix(v2.impulseCentroid(), rA2, v2.radiusOfGyrationSquared()).apply(a.dvCg[1]);
    edr["recorders"].push_back(
        {{"name", "EDR bullet"},
         {"vehicle", "2"},
         {"position", {"-3 ft", "0.5 ft"}},
         {"dv", {formatQuantityExact(dvA2.x, "mph"), formatQuantityExact(dvA2.y, "mph")}}});
    edr.erase("montecarlo");
    std::vector<CaseProblem> problems;
    const EdrCase c = readEdr(edr, &problems);
    QVERIFY(problems.empty());
    EdrAnalysisOptions o;
    const EdrAnalysis an = analyseEdr(c, o);
    QCOMPARE(an.recorders.size(), size_t(5));
    const EdrRecorderAnalysis& b = an.recorders[4];
    QCOMPARE(b.status, EdrStatus::Ok);
    QVERIFY(std::abs(b.chain.dvCg[0].x - a.dvCg[0].x) < 1e-9);
    QVERIFY(std::abs(b.chain.closingSpeed - a.closingSpeed) < 1e-9);
    QCOMPARE(an.pairs.size(), size_t(4)); // A, B, C, D with the bullet's recorder
    const EdrRecorderPair& p = an.pairs[0];
    QCOMPARE(p.recorder1, size_t(0));
    QVERIFY(std::abs(p.momentumRatio - 1.0) < 1e-9);
    QVERIFY(std::abs(p.closingSpeed - a.closingSpeed) < 1e-9);
    const json out = runEdr(c, UnitSystem::Imperial, o).json;
    QCOMPARE(out.at("pairs").size(), size_t(4));
}

void TestEdrCase::caseReaderTypesTheSection()
{
    // The case reader types the section once; its problems are the case file's.
    const Case c = readCase(exampleText(), "iptm.trajecta.json", TRAJECTA_EXAMPLES_DIR);
    QCOMPARE(c.edr->recorders.size(), size_t(4));
    QVERIFY(c.edr->recorders[0].recorder.pulse.has_value());
    QCOMPARE(*c.edr->recorders[0].pulseSource->file, std::string("iptm2018-test3-edr-A.csv"));
    EdrAnalysisOptions o;
    QCOMPARE(runEdr(*c.edr, UnitSystem::Imperial, o).json.dump(),
             runEdr(readEdr(exampleDocument().at("edr")), UnitSystem::Imperial, o).json.dump());
    QVERIFY(edrModelDiagnostics(*c.edr).empty());
    json bad = exampleDocument();
    bad["edr"]["restitution"] = "0.1 mph";
    try {
        readCase(bad.dump(), "bad.trajecta.json", TRAJECTA_EXAMPLES_DIR);
        QFAIL("no error");
    } catch (const CaseFileError& e) {
        QCOMPARE(e.problems().size(), size_t(1));
        QCOMPARE(e.problems()[0].pointer, std::string("/edr/restitution"));
    }
}

void TestEdrCase::inlinePulseRoundTrip()
{
    // An inline table with an end override goes back as written: numbers, units, end text.
    json edr = exampleDocument().at("edr");
    edr["recorders"][0]["pulse"] = json::parse(
        R"({"time": [10, 20, 30, 40.5], "time_unit": "ms", "longitudinal": [1, 2.25, 3, 3],
            "lateral": [0, -1, -2, -2], "unit": "mph", "end": "30 ms"})");
    std::vector<CaseProblem> problems;
    const EdrCase c = readEdr(edr, &problems);
    QVERIFY(problems.empty());
    const EdrRecorder& rec = c.recorders[0].recorder;
    QCOMPARE(rec.pulseEndTime(), toSI(30.0, "ms"));
    QCOMPARE(rec.readingRecorderAxes().x, toSI(3.0, "mph"));
    const nlohmann::ordered_json w = edrCaseToJson(c);
    QCOMPARE(w.at("recorders").at(0).at("pulse").dump(),
             std::string(R"({"time":[10,20,30,40.5],"time_unit":"ms","longitudinal":[1,2.25,3,3],)"
                         R"("lateral":[0,-1,-2,-2],"unit":"mph","end":"30 ms"})"));
}

void TestEdrCase::knownValuesRoundTrip()
{
    // The known true values are read, written back as written, and change no result.
    json edr = exampleDocument().at("edr");
    const EdrCase without = readEdr(edr);
    edr["known"] = json::parse(R"({"dv1_cg_x": "1.04 mph", "dv1_cg_y": "-6.30 mph",
                                   "dv1_cg": "6.39 mph", "closing_speed": "27 mph"})");
    std::vector<CaseProblem> problems;
    const EdrCase c = readEdr(edr, &problems);
    QVERIFY(problems.empty());
    QVERIFY(c.known.dvCgX && c.known.dvCgY && c.known.dvCg && c.known.closingSpeed);
    QCOMPARE(c.known.dvCgX->si, toSI(1.04, "mph"));
    QCOMPARE(c.known.dvCgY->si, toSI(-6.30, "mph"));
    QCOMPARE(c.known.closingSpeed->si, toSI(27.0, "mph"));
    QCOMPARE(json(edrCaseToJson(c)).at("known"), edr.at("known"));
    QVERIFY(!edrCaseToJson(without).contains("known"));
    EdrAnalysisOptions o;
    o.monteCarlo = false;
    QCOMPARE(runEdr(c, UnitSystem::Imperial, o).json.dump(),
             runEdr(without, UnitSystem::Imperial, o).json.dump());
    // Only some of them: the others stay absent.
    edr["known"] = json::parse(R"({"closing_speed": "43.5 km/h"})");
    const EdrCase one = readEdr(edr, &problems);
    QVERIFY(problems.empty());
    QVERIFY(!one.known.dvCgX && one.known.closingSpeed);
    QCOMPARE(edrCaseToJson(one).at("known").dump(),
             std::string(R"({"closing_speed":"43.5 km/h"})"));
}

void TestEdrCase::rulesTable()
{
    // One rule per input, in order; the published constants come from it.
    const auto& rules = edrInputRules();
    for (std::size_t i = 0; i < rules.size(); ++i)
        QCOMPARE(std::size_t(rules[i].input), i);
    const EdrCorridorParameters published;
    QCOMPARE(published.threshold, toSI(4.4, "kph"));
    QCOMPARE(published.offset, toSI(2.9, "kph"));
    QCOMPARE(published.lowerFactor, 0.90);
    QCOMPARE(published.upperFactor, 1.17);
    QCOMPARE(EdrVehicle::kMacInnisCoefficient, 0.1478);
    QCOMPARE(edrInputRule(EdrInput::MacInnisFactor).scatter, 0.048);
    QCOMPARE(edrDefault(EdrInput::Restitution), 0.0);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, edrDefault(EdrInput::Mass));
    // The Monte Carlo truncates to the same limits: masses > 0, restitution in [0, 1].
    json edr = exampleDocument().at("edr");
    edr["restitution"] = {{"value", 0.95}, {"sd", 0.2}};
    edr["vehicles"]["1"]["weight"] = {{"value", "2832 lb"}, {"sd", "600 lb"}};
    const EdrCase c = readEdr(edr);
    const EdrMonteCarloInput in = edrMonteCarloInput(c, 1);
    QVERIFY(in.restitution.limits.contains(1.0) && !in.restitution.limits.contains(1.0001));
    QVERIFY(!in.vehicles[0].mass.limits.contains(0.0));
    QCOMPARE(in.vehicles[0].inertiaFactor.lo, 1.0 - 0.048);
    EdrMonteCarloSettings s = edrMonteCarloSettings(c, {});
    s.samples = 20000;
    const EdrMonteCarloResult r = EdrMonteCarlo().run(in, s);
    QCOMPARE(r.accepted, s.samples);
}

void TestEdrCase::readerLimitsFromRules()
{
    const auto problem = [](const json& edr) {
        std::vector<CaseProblem> problems;
        readEdr(edr, &problems);
        return problems.empty() ? CaseProblem{} : problems[0];
    };
    json edr = exampleDocument().at("edr");
    edr["corridor"] = {{"upper_factor", 0.5}};
    QCOMPARE(problem(edr).pointer, std::string("/edr/corridor/upper_factor"));
    edr["corridor"] = {{"offset", "-1 kph"}};
    CaseProblem p = problem(edr);
    QCOMPARE(p.pointer, std::string("/edr/corridor/offset"));
    QCOMPARE(p.message, std::string(edrInputRule(EdrInput::CorridorOffset).outside));
    edr.erase("corridor");
    // A weight's limits hold over its whole uncertainty, a restitution's normal only at its
    // mean (its tails are truncated).
    edr["vehicles"]["1"]["weight"] = {{"value", "2832 lb"}, {"sd", "1500 lb"}};
    QCOMPARE(problem(edr).pointer, std::string("/edr/vehicles/1/weight"));
    edr["vehicles"]["1"]["weight"] = "2832 lb";
    edr["restitution"] = {{"value", 0.9}, {"sd", 0.2}};
    QCOMPARE(problem(edr).pointer, std::string());
    edr["montecarlo"]["bins"] = 0;
    QCOMPARE(problem(edr).pointer, std::string("/edr/montecarlo/bins"));
    edr["montecarlo"].erase("bins");
    // Every measured value has finite physical limits from the table: a value no vehicle
    // or recorder can have is refused at its location with the rule's wording.
    const std::vector<std::tuple<std::string, json, EdrInput>> absurd = {
        {"/edr/vehicles/1/weight", "1e-300 lb", EdrInput::Mass},
        {"/edr/vehicles/1/length", "1e6 ft", EdrInput::Length},
        {"/edr/vehicles/1/impulse_centroid/0", json::array({"1e6 ft", "0 ft"}),
         EdrInput::ImpulseCentroid},
        {"/edr/vehicles/2/heading", "1e20 deg", EdrInput::Heading},
        {"/edr/recorders/1/position/1", json::array({"0 ft", "-1e9 in"}), EdrInput::Position},
        {"/edr/recorders/1/dv/0", json::array({"1e6 mph", "5 mph"}), EdrInput::DeltaV},
        {"/edr/recorders/1/mounting/yaw", "720.5 deg", EdrInput::MountingYaw},
    };
    for (const auto& [pointer, value, input] : absurd) {
        json e = exampleDocument().at("edr");
        const std::string rel = pointer.substr(4);
        std::string at = rel;
        if (const auto slash = at.find_last_of('/'); value.is_array())
            at = at.substr(0, slash);
        e[json::json_pointer(at)] = value;
        const CaseProblem p = problem(e);
        QCOMPARE(p.pointer, pointer);
        QCOMPARE(p.message, std::string(edrInputRule(input).outside));
    }
    // The bundled example's own values are inside every limit.
    QCOMPARE(problem(exampleDocument().at("edr")).pointer, std::string());
}

void TestEdrCase::diagnosticsLocated()
{
    const EdrAnalysis a = analyseEdr(readEdr(exampleDocument().at("edr")));
    QVERIFY(!a.hasError());
    QCOMPARE(a.diagnostics.at(0).code, std::string("edr.method.instantaneous"));
    const Diagnostic* mac = findCode(a.diagnostics, "edr.vehicle.macinnis");
    QVERIFY(mac && mac->location == "/edr/vehicles/1");
    // Recorder A: inside the crush zone (lengths in SI), the yaw during its pulse.
    const Diagnostic* crush = findCode(a.recorders[0].diagnostics, "edr.recorder.crush_zone");
    QVERIFY(crush);
    QCOMPARE(crush->location, std::string("/edr/recorders/0/position"));
    QCOMPARE(crush->arg("toCg")->dimension, Dimension::Length);
    QVERIFY(std::abs(fromSI(crush->arg("toCg")->value, "ft") - 7.94) < 0.005);
    const Diagnostic* yaw = findCode(a.recorders[0].diagnostics, "edr.recorder.pulse_yaw");
    QVERIFY(yaw && yaw->location == "/edr/recorders/0/pulse");
    QCOMPARE(yaw->arg("yaw")->dimension, Dimension::Angle);
    QVERIFY(a.recorders[3].diagnostics.empty());
    // Without the Monte Carlo the same findings but for its own.
    EdrAnalysisOptions forward;
    forward.monteCarlo = false;
    const EdrAnalysis f = analyseEdr(readEdr(exampleDocument().at("edr")), forward);
    QVERIFY(!f.recorders[0].montecarlo);
    QCOMPARE(f.allDiagnostics().size(), a.allDiagnostics().size());
    // Too many samples: an Error at the case's samples, the Monte Carlo skipped.
    EdrAnalysisOptions many;
    many.samples = kEdrMaxSamples + 1;
    const EdrAnalysis m = analyseEdr(readEdr(exampleDocument().at("edr")), many);
    QVERIFY(m.hasError());
    QCOMPARE(findCode(m.diagnostics, "edr.montecarlo.too_many")->location,
             std::string("/edr/montecarlo/samples"));
    QVERIFY(!m.recorders[0].montecarlo);
}

void TestEdrCase::metricWarnings()
{
    // A metric run words every EDR warning in metric units: no ft, mph or slug.
    const EdrCase c = readEdr(exampleDocument().at("edr"));
    EdrAnalysisOptions o;
    o.samples = 2000;
    for (UnitSystem u : {UnitSystem::Metric, UnitSystem::SI}) {
        const nlohmann::ordered_json out = runEdr(c, u, o).json;
        std::vector<std::string> all = out.at("warnings").get<std::vector<std::string>>();
        for (const auto& r : out.at("recorders"))
            for (const auto& w : r.at("warnings"))
                all.push_back(w.get<std::string>());
        QVERIFY(all.size() > 5);
        for (const std::string& w : all)
            for (const char* imperial : {" ft", "mph", "slug", " in)", " lb"})
                QVERIFY2(w.find(imperial) == std::string::npos, w.c_str());
    }
    const auto warnings = runEdr(c, UnitSystem::Metric, o).json.at("warnings");
    bool metres = false, kmh = false;
    for (const auto& w : warnings) {
        metres = metres || w.get<std::string>().find(" m)") != std::string::npos;
        kmh = kmh || w.get<std::string>().find("km/h") != std::string::npos;
    }
    QVERIFY(metres && kmh);
}

void TestEdrCase::mapCsv()
{
    const EdrCase c = readEdr(exampleDocument().at("edr"));
    EdrMapRequest req;
    req.nx = 40;
    req.ny = 16;
    req.preset = "pdof-90";
    const std::string csv = edrCaseMapCsv(c, req, UnitSystem::Imperial);
    std::istringstream in(csv);
    std::string line;
    int rows = 0, comments = 0;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.rfind("#", 0) == 0)
            ++comments;
        else if (!header) {
            QCOMPARE(line, std::string("x_ft,y_ft,dvx_cg_mph,dvy_cg_mph"));
            header = true;
        } else
            ++rows;
    }
    QCOMPARE(rows, 40 * 16);
    QVERIFY(csv.find("# R0 line") != std::string::npos);
    QVERIFY(csv.find("# zero box") != std::string::npos);
    QVERIFY(csv.find("# recorder EDR A") != std::string::npos);
    req.preset = "bogus";
    QVERIFY_THROWS_EXCEPTION(EdrMapError, edrCaseMap(c, req));
    req.preset.reset();
    req.recorder = "EDR Z";
    QVERIFY_THROWS_EXCEPTION(EdrMapError, edrCaseMap(c, req));
}

QTEST_GUILESS_MAIN(TestEdrCase)
#include "test_edrcase.moc"
