// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Case files (docs/case-file-and-cli.md, "Format"): reading, writing and round trips that keep the
// user's units and text, every uncertainty form, and one row per class of bad input with the
// JSON location it must name.
#include "casefile/casefile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <sstream>

using namespace trajecta::core;
using nlohmann::json;

namespace {

std::string examplePath(const char* name)
{
    return std::string(TRAJECTA_EXAMPLES_DIR) + "/" + name;
}

std::string readText(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

/// A minimal good wrap case; `inputs` replaces or adds keys of the inputs object.
std::string wrapCase(const json& inputs = json::object(), const json& extra = json::object())
{
    json doc = {{"trajecta", 1},
                {"units", "imperial"},
                {"pedestrian",
                 {{"impact", "wrap"},
                  {"inputs",
                   {{"vc0", "49.867 ft/s"},
                    {"a0", 0.719},
                    {"s0", "7.0 ft"},
                    {"s1", "0 ft"},
                    {"xL", "5.0 ft"},
                    {"h", "3.500 ft"},
                    {"theta", "15.996 deg"},
                    {"alpha", 1.0},
                    {"mu", 0.684},
                    {"fp", 0.548},
                    {"phi", "0 deg"},
                    {"m", "86.871 slug"},
                    {"mp", "1.834 slug"}}}}}};
    for (const auto& [k, v] : inputs.items())
        doc["pedestrian"]["inputs"][k] = v;
    doc.merge_patch(extra);
    return doc.dump();
}

} // namespace

class TestCaseFile : public QObject {
    Q_OBJECT
private slots:
    void examplesRoundTrip_data();
    void examplesRoundTrip();
    void keyOrder();
    void mixedUnitsRoundTrip();
    void plainNumberAsText();
    void uncertaintyForms_data();
    void uncertaintyForms();
    void errors_data();
    void errors();
    void everyProblemCollected();
    void missingFile();
    void s8ModelInputsArePublished();
    void modelInputDefaults();
    void missingRequiredInput();
    void riderVaultFixedValues();
    void setModelInputsKeepsUnitsAndUncertainty();
    void fitAndSolveRead();
    void edrKeptRaw();
    void writeCaseFileAtomic();
};

void TestCaseFile::examplesRoundTrip_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("S8") << "arc-csi-2017-s8.trajecta.json";
    QTest::newRow("M6") << "arc-csi-2017-m6.trajecta.json";
    QTest::newRow("S2a") << "arc-csi-2017-s2a.trajecta.json";
}

void TestCaseFile::examplesRoundTrip()
{
    QFETCH(QString, file);
    const std::string path = examplePath(file.toStdString().c_str());
    const Case c = readCaseFile(path);
    const std::string written = writeCase(c);
    QVERIFY(!written.empty() && written.back() == '\n');

    // Every leaf the user wrote comes back at the same place, text for text.
    const json original = json::parse(readText(path)).flatten();
    const json back = json::parse(written).flatten();
    for (const auto& [pointer, value] : original.items()) {
        QVERIFY2(back.contains(pointer), pointer.c_str());
        if (value.is_number())
            QCOMPARE(back.at(pointer).get<double>(), value.get<double>());
        else
            QCOMPARE(QString::fromStdString(back.at(pointer).dump()),
                     QString::fromStdString(value.dump()));
    }
    QCOMPARE(back.size(), original.size());
    // Writing what was read is a fixed point.
    QCOMPARE(QString::fromStdString(writeCase(readCase(written, "again"))),
             QString::fromStdString(written));
}

void TestCaseFile::keyOrder()
{
    Case c = readCase(
        wrapCase(json::object(),
                 {{"date", "2017-06-14"},
                  {"agency", "A"},
                  {"investigator", "I"},
                  {"notes", "N"},
                  {"title", "T"}}),
        "order");
    QCOMPARE(QString::fromStdString(c.investigator), QString("I"));
    QCOMPARE(QString::fromStdString(c.agency), QString("A"));
    QCOMPARE(QString::fromStdString(c.date), QString("2017-06-14"));
    c.edr = EdrCase{};
    const std::string text = writeCase(c);
    const auto at = [&](const char* key) { return text.find(std::string("\"") + key + "\""); };
    QVERIFY(at("trajecta") < at("title"));
    QVERIFY(at("title") < at("notes"));
    QVERIFY(at("notes") < at("investigator"));
    QVERIFY(at("investigator") < at("agency"));
    QVERIFY(at("agency") < at("date"));
    QVERIFY(at("date") < at("units"));
    QVERIFY(at("units") < at("pedestrian"));
    QVERIFY(at("pedestrian") < at("edr"));
    QVERIFY(at("impact") < at("inputs"));
    QVERIFY(at("vc0") < at("a0"));
    QVERIFY(at("a0") < at("mp"));
}

void TestCaseFile::mixedUnitsRoundTrip()
{
    // Files may mix units freely; each value goes back in its own unit, a weight as a weight.
    const json inputs = {{"vc0", "55 km/h"},  {"s0", "2.1336 m"}, {"h", "42 in"},
                         {"m", "2832 lb"},    {"mp", "80 kg"},    {"theta", "0.279 rad"},
                         {"g", "9.81 m/s^2"}, {"a2", "0.7"}};
    Case c = readCase(wrapCase(inputs), "mixed");
    json back = json::parse(writeCase(c))["pedestrian"]["inputs"];
    for (const auto& [k, v] : inputs.items())
        QCOMPARE(QString::fromStdString(back[k].dump()), QString::fromStdString(v.dump()));
    // The model sees the weight as a mass.
    PedestrianInputs in = c.pedestrian->modelInputs();
    QVERIFY(std::abs(in.m - toSI(2832.0, "lbf") / kStandardGravity) < 1e-9);
    // A changed mass is written back as a weight in lb.
    in.m = toSI(3000.0, "lbf") / kStandardGravity;
    in.vc0 = toSI(60.0, "km/h");
    c.pedestrian->setModelInputs(in);
    back = json::parse(writeCase(c))["pedestrian"]["inputs"];
    QCOMPARE(QString::fromStdString(back["m"].get<std::string>()), QString("3000 lb"));
    QCOMPARE(QString::fromStdString(back["vc0"].get<std::string>()), QString("60 km/h"));
}

void TestCaseFile::plainNumberAsText()
{
    // docs/case-file-and-cli.md writes {"value": "0.15", "sd": "0.03"}: plain numbers as text.
    const json fp = {{"value", "0.15"}, {"sd", "0.03"}};
    const Case c = readCase(wrapCase({{"fp", fp}}), "text");
    const UncertainQuantity& q = c.pedestrian->inputs.at("fp");
    QCOMPARE(q.si(), 0.15);
    QCOMPARE(q.sd.si, 0.03);
    QCOMPARE(QString::fromStdString(json::parse(writeCase(c))["pedestrian"]["inputs"]["fp"].dump()),
             QString::fromStdString(fp.dump()));
}

void TestCaseFile::uncertaintyForms_data()
{
    QTest::addColumn<QString>("h");
    QTest::addColumn<int>("distribution");
    QTest::addColumn<double>("lowerFt");
    QTest::addColumn<double>("upperFt");
    QTest::newRow("exact") << R"("3.5 ft")" << int(Distribution::None) << 3.5 << 3.5;
    QTest::newRow("pm") << R"({"value": "3.5 ft", "pm": "0.5 ft"})" << int(Distribution::PlusMinus)
                        << 3.0 << 4.0;
    QTest::newRow("pm metric") << R"({"value": "3.5 ft", "pm": "0.1524 m"})"
                               << int(Distribution::PlusMinus) << 3.0 << 4.0;
    QTest::newRow("range") << R"({"value": "3.5 ft", "range": ["3 ft", "4.5 ft"]})"
                           << int(Distribution::Range) << 3.0 << 4.5;
    QTest::newRow("rel") << R"({"value": "3.5 ft", "rel": 0.2})" << int(Distribution::Relative)
                         << 2.8 << 4.2;
    QTest::newRow("sd") << R"({"value": "3.5 ft", "sd": "0.25 ft"})" << int(Distribution::Normal)
                        << 3.0 << 4.0;
}

void TestCaseFile::uncertaintyForms()
{
    QFETCH(QString, h);
    QFETCH(int, distribution);
    QFETCH(double, lowerFt);
    QFETCH(double, upperFt);
    const json hj = json::parse(h.toStdString());
    const Case c = readCase(wrapCase({{"h", hj}}), "forms");
    const UncertainQuantity& q = c.pedestrian->inputs.at("h");
    QCOMPARE(int(q.distribution), distribution);
    QVERIFY(std::abs(fromSI(q.lowerSI(), "ft") - lowerFt) < 1e-9);
    QVERIFY(std::abs(fromSI(q.upperSI(), "ft") - upperFt) < 1e-9);
    QVERIFY(std::abs(fromSI(q.si(), "ft") - 3.5) < 1e-12);
    // The form and its text survive a round trip.
    const json back = json::parse(writeCase(c));
    QCOMPARE(QString::fromStdString(back["pedestrian"]["inputs"]["h"].dump()),
             QString::fromStdString(hj.dump()));
}

void TestCaseFile::errors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("pointer");
    QTest::addColumn<QString>("message"); // a fragment the message must hold

    QTest::newRow("not JSON") << "{\"trajecta\": 1,\n  \"title\": nope}"
                              << ""
                              << "line 2, column";
    QTest::newRow("duplicate key") << R"({"trajecta": 1, "title": "a", "title": "b"})"
                                   << "/title"
                                   << "appears twice";
    QTest::newRow("duplicate key in an array")
        << R"({"trajecta": 1, "edr": {"r": [{"a": 1}, [2, {"b": 1, "b": 2}]]}})"
        << "/edr/r/1/1/b"
        << "appears twice";
    QTest::newRow("not an object") << "[1, 2]"
                                   << ""
                                   << "expected a JSON object";
    QTest::newRow("newer version") << R"({"trajecta": 2, "future": {}})"
                                   << "/trajecta"
                                   << "newer Trajecta";
    QTest::newRow("missing version") << R"({"title": "x"})"
                                     << "/trajecta"
                                     << "missing";
    QTest::newRow("version not a number") << R"({"trajecta": "1"})"
                                          << "/trajecta"
                                          << "whole number";
    QTest::newRow("unknown top key") << R"({"trajecta": 1, "pedestrain": {}})"
                                     << "/pedestrain"
                                     << "did you mean 'pedestrian'";
    QTest::newRow("bad unit system") << R"({"trajecta": 1, "units": "furlongs"})"
                                     << "/units"
                                     << "expected \"imperial\"";
    QTest::newRow("title not text") << R"({"trajecta": 1, "title": 3})"
                                    << "/title"
                                    << "text";
    const auto pc = [](const json& inputs) { return QString::fromStdString(wrapCase(inputs)); };
    QTest::newRow("bare number") << pc({{"h", 3.5}}) << "/pedestrian/inputs/h"
                                 << "no unit";
    QTest::newRow("wrong dimension") << pc({{"h", "3.5 s"}}) << "/pedestrian/inputs/h"
                                     << "expected a length";
    QTest::newRow("unknown unit") << pc({{"vc0", "30 mhp"}}) << "/pedestrian/inputs/vc0"
                                  << "mhp";
    QTest::newRow("unit on a plain number") << pc({{"fp", "0.5 ft"}}) << "/pedestrian/inputs/fp"
                                            << "plain number";
    QTest::newRow("two uncertainty forms")
        << pc({{"h", {{"value", "3.5 ft"}, {"pm", "0.1 ft"}, {"sd", "0.1 ft"}}}})
        << "/pedestrian/inputs/h"
        << "more than one";
    QTest::newRow("negative pm") << pc({{"h", {{"value", "3.5 ft"}, {"pm", "-0.1 ft"}}}})
                                 << "/pedestrian/inputs/h/pm"
                                 << "negative";
    QTest::newRow("range excludes value")
        << pc({{"h", {{"value", "3.5 ft"}, {"range", {"4 ft", "5 ft"}}}}})
        << "/pedestrian/inputs/h/range"
        << "does not contain";
    QTest::newRow("uncertainty typo")
        << pc({{"h", {{"value", "3.5 ft"}, {"pn", "0.1 ft"}}}}) << "/pedestrian/inputs/h/pn"
        << "did you mean 'pm'";
    QTest::newRow("uncertainty missing value")
        << pc({{"h", {{"pm", "0.1 ft"}}}}) << "/pedestrian/inputs/h/value"
        << "missing";
    QTest::newRow("rel out of range")
        << pc({{"mu", {{"value", 0.6}, {"rel", 1.5}}}}) << "/pedestrian/inputs/mu/rel"
        << "between 0 and 1";
    QTest::newRow("unknown input name") << pc({{"vco", "30 mph"}}) << "/pedestrian/inputs/vco"
                                        << "did you mean 'vc0'";
    const auto with = [](const json& patch) {
        return QString::fromStdString(wrapCase(json::object(), {{"pedestrian", patch}}));
    };
    QTest::newRow("unknown impact") << with({{"impact", "roof-vault"}}) << "/pedestrian/impact"
                                    << "rider-vault";
    QTest::newRow("pedestrian key typo")
        << with({{"mesured", json::object()}}) << "/pedestrian/mesured"
        << "did you mean 'measured'";
    QTest::newRow("unknown measured output")
        << with({{"measured", {{"spp", "70 ft"}}}}) << "/pedestrian/measured/spp"
        << "did you mean 'sp'";
    QTest::newRow("measured wrong dimension")
        << with({{"measured", {{"tp", "2.8 ft"}}}}) << "/pedestrian/measured/tp"
        << "time";
    QTest::newRow("fit free unknown input")
        << with({{"fit", {{"free", {{"a00", {0.5, 0.9}}}}}}}) << "/pedestrian/fit/free/a00"
        << "did you mean 'a0'";
    QTest::newRow("fit bounds reversed")
        << with({{"fit", {{"free", {{"fp", {1.0, 0.3}}}}}}}) << "/pedestrian/fit/free/fp"
        << "lo <= hi";
    QTest::newRow("fit bound wrong dimension")
        << with({{"fit", {{"free", {{"theta", {"0 ft", "30 deg"}}}}}}})
        << "/pedestrian/fit/free/theta/0"
        << "angle";
    QTest::newRow("tie to unknown")
        << with({{"fit", {{"tie", {{"a2", "aO"}}}}}}) << "/pedestrian/fit/tie/a2"
        << "did you mean 'a0'";
    QTest::newRow("tie across dimensions")
        << with({{"fit", {{"tie", {{"a2", "h"}}}}}}) << "/pedestrian/fit/tie/a2"
        << "dimension";
    QTest::newRow("negative weight")
        << with({{"fit", {{"weights", {{"tp", -1}}}}}}) << "/pedestrian/fit/weights/tp"
        << "at least 0";
    QTest::newRow("limit unknown output")
        << with({{"fit", {{"limits", {{"Rr", {"10 ft", "15 ft"}}}}}}})
        << "/pedestrian/fit/limits/Rr"
        << "did you mean 'R'";
    QTest::newRow("solve two targets")
        << with({{"solve", {{"target", {{"sp", "70 ft"}, {"d", "20 ft"}}}}}})
        << "/pedestrian/solve/target"
        << "exactly one";
    QTest::newRow("solve unknown input")
        << with({{"solve", {{"unknown", "vc"}, {"target", {{"sp", "70 ft"}}}}}})
        << "/pedestrian/solve/unknown"
        << "did you mean 'vc0'";
    QTest::newRow("solve bracket wrong dimension")
        << with({{"solve", {{"target", {{"sp", "70 ft"}}}, {"bracket", {"10 ft", "90 ft"}}}}})
        << "/pedestrian/solve/bracket/0"
        << "speed";
    QTest::newRow("edr not an object") << R"({"trajecta": 1, "edr": [1]})"
                                       << "/edr"
                                       << "expected an object";
}

void TestCaseFile::errors()
{
    QFETCH(QString, text);
    QFETCH(QString, pointer);
    QFETCH(QString, message);
    try {
        readCase(text.toStdString(), "bad.trajecta.json");
        QFAIL("no CaseFileError");
    } catch (const CaseFileError& e) {
        QCOMPARE(QString::fromStdString(e.file()), QString("bad.trajecta.json"));
        bool found = false;
        for (const auto& p : e.problems())
            if (QString::fromStdString(p.pointer) == pointer &&
                QString::fromStdString(p.message).contains(message))
                found = true;
        QVERIFY2(found, formatProblems(e.file(), e.problems()).c_str());
        // The same problems from checkCase, and a one-line what() naming the file.
        QCOMPARE(checkCase(text.toStdString(), "bad.trajecta.json").size(), e.problems().size());
        QVERIFY(QString(e.what()).startsWith("bad.trajecta.json: "));
    }
}

void TestCaseFile::everyProblemCollected()
{
    const std::string text =
        wrapCase({{"h", 3.5}, {"vco", "1 ft/s"}, {"theta", "3 s"}}, {{"titel", "x"}});
    const auto problems = checkCase(text, "many");
    QStringList pointers;
    for (const auto& p : problems)
        pointers << QString::fromStdString(p.pointer);
    QVERIFY2(pointers.contains("/pedestrian/inputs/h"), qPrintable(pointers.join(' ')));
    QVERIFY(pointers.contains("/pedestrian/inputs/vco"));
    QVERIFY(pointers.contains("/pedestrian/inputs/theta"));
    QVERIFY(pointers.contains("/titel"));
    QCOMPARE(problems.size(), size_t(4));
    QVERIFY(checkCase(wrapCase(), "good").empty());
}

void TestCaseFile::missingFile()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("absent.trajecta.json").toStdString();
    try {
        readCaseFile(path);
        QFAIL("no CaseFileError");
    } catch (const CaseFileError& e) {
        QCOMPARE(e.file(), path);
        QVERIFY(QString(e.what()).contains("cannot open"));
    }
}

void TestCaseFile::s8ModelInputsArePublished()
{
    // docs/pedestrian-throw.md, Validation data, S8 (ft, ft/s, slug, deg, g).
    const Case c = readCaseFile(examplePath("arc-csi-2017-s8.trajecta.json"));
    QVERIFY(c.pedestrian);
    QCOMPARE(int(c.pedestrian->impact), int(ImpactType::Wrap));
    QCOMPARE(int(c.units), int(UnitSystem::Imperial));
    const PedestrianInputs in = c.pedestrian->modelInputs();
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
    QVERIFY(near(in.vc0, toSI(49.867, "ft/s")));
    QCOMPARE(in.a0, 0.719);
    QCOMPARE(in.a2, 0.719);
    QCOMPARE(in.fp, 0.548);
    QVERIFY(near(in.h, toSI(3.5, "ft")));
    QCOMPARE(in.s1, 0.0);
    QVERIFY(near(in.xL, toSI(5.0, "ft")));
    QCOMPARE(in.alpha, 1.0);
    QVERIFY(near(in.theta, toSI(15.996, "deg")));
    QCOMPARE(in.phi, 0.0);
    QCOMPARE(in.mu, 0.684);
    QVERIFY(near(in.m, toSI(86.871, "slug")));
    QVERIFY(near(in.mp, toSI(1.834, "slug")));
    QVERIFY(near(in.s0, toSI(7.0, "ft")));
    QCOMPARE(in.g, kStandardGravity);
    QCOMPARE(c.pedestrian->measured.size(), size_t(4));
    QVERIFY(near(c.pedestrian->measured.at("tc").si(), 2.067));
    QVERIFY(c.pedestrian->fit);
    QCOMPARE(QString::fromStdString(c.pedestrian->fit->tie.at("a2")), QString("a0"));
    QCOMPARE(c.pedestrian->fit->free.at("a0").first.si, 0.5);
    // S8 carries every uncertainty form for the uncertainty analysis.
    QCOMPARE(int(c.pedestrian->inputs.at("h").distribution), int(Distribution::PlusMinus));
    QCOMPARE(int(c.pedestrian->inputs.at("theta").distribution), int(Distribution::Range));
    QCOMPARE(int(c.pedestrian->inputs.at("mu").distribution), int(Distribution::Relative));
    QCOMPARE(int(c.pedestrian->inputs.at("fp").distribution), int(Distribution::Normal));
}

void TestCaseFile::modelInputDefaults()
{
    Case c = readCase(wrapCase(), "defaults");
    PedestrianInputs in = c.pedestrian->modelInputs();
    QCOMPARE(in.a2, in.a0);
    QCOMPARE(in.g, kStandardGravity);
    c = readCase(wrapCase({{"a2", 0.5}, {"g", "32 ft/s^2"}}), "given");
    in = c.pedestrian->modelInputs();
    QCOMPARE(in.a2, 0.5);
    QVERIFY(std::abs(in.g - toSI(32.0, "ft/s^2")) < 1e-12);
}

void TestCaseFile::missingRequiredInput()
{
    json doc = json::parse(wrapCase());
    doc["pedestrian"]["inputs"].erase("vc0");
    const Case c = readCase(doc.dump(), "missing");
    try {
        c.pedestrian->modelInputs();
        QFAIL("no ModelError");
    } catch (const ModelError& e) {
        QCOMPARE(QString::fromStdString(e.field()), QString("vc0"));
        QVERIFY(QString(e.what()).contains("missing"));
    }
}

void TestCaseFile::riderVaultFixedValues()
{
    const std::string text =
        R"({"trajecta": 1, "pedestrian": {"impact": "rider-vault", "inputs": {
        "vc0": "53.9 ft/s", "h": "3 ft", "theta": "9.9 deg", "fp": 0.76, "phi": "0 deg",
        "mu": 0.3, "xL": "4 ft"}}})";
    const Case c = readCase(text, "vault");
    const PedestrianInputs in = c.pedestrian->modelInputs();
    QCOMPARE(in.xL, 0.0);
    QCOMPARE(in.alpha, 1.0);
    QCOMPARE(in.mu, 0.76);
    QCOMPARE(in.s0, 0.0);
    QCOMPARE(in.s1, 0.0);
}

void TestCaseFile::setModelInputsKeepsUnitsAndUncertainty()
{
    Case c = readCase(wrapCase({{"h", {{"value", "3.5 ft"}, {"pm", "0.5 ft"}}}}), "set");
    PedestrianInputs in = c.pedestrian->modelInputs();
    // Unchanged values keep their text exactly.
    c.pedestrian->setModelInputs(in);
    json back = json::parse(writeCase(c));
    QCOMPARE(QString::fromStdString(back["pedestrian"]["inputs"]["vc0"].get<std::string>()),
             QString("49.867 ft/s"));
    QVERIFY(!back["pedestrian"]["inputs"].contains("a2")); // a2 = a0 stays implicit
    QVERIFY(!back["pedestrian"]["inputs"].contains("g"));
    // Changed values are written in the user's unit; the uncertainty stays.
    in.vc0 = toSI(50.5, "ft/s");
    in.h = toSI(4.0, "ft");
    in.a2 = 0.6;
    c.pedestrian->setModelInputs(in, UnitSystem::Metric);
    back = json::parse(writeCase(c));
    QCOMPARE(QString::fromStdString(back["pedestrian"]["inputs"]["vc0"].get<std::string>()),
             QString("50.5 ft/s"));
    QCOMPARE(QString::fromStdString(back["pedestrian"]["inputs"]["h"].dump()),
             QString(R"({"pm":"0.5 ft","value":"4 ft"})"));
    QCOMPARE(back["pedestrian"]["inputs"]["a2"].get<double>(), 0.6);
    // A range widens to a value moved outside it, so the written file stays valid.
    c.pedestrian->inputs["theta"].distribution = Distribution::Range;
    c.pedestrian->inputs["theta"].lo = Quantity::fromText("10 deg", Dimension::Angle);
    c.pedestrian->inputs["theta"].hi = Quantity::fromText("20 deg", Dimension::Angle);
    in.theta = toSI(25.0, "deg");
    c.pedestrian->setModelInputs(in);
    back = json::parse(writeCase(c));
    QCOMPARE(QString::fromStdString(back["pedestrian"]["inputs"]["theta"].dump()),
             QString(R"({"range":["10 deg","25 deg"],"value":"25 deg"})"));
    const Case again = readCase(writeCase(c), "again");
    QCOMPARE(again.pedestrian->modelInputs().a2, 0.6);
    QVERIFY(std::abs(again.pedestrian->modelInputs().vc0 - in.vc0) < 1e-12);
}

void TestCaseFile::fitAndSolveRead()
{
    const json patch = {
        {"fit",
         {{"free", {{"a0", {0.5, 0.9}}, {"theta", {"0 deg", "30 deg"}}}},
          {"tie", {{"a2", "a0"}}},
          {"weights", {{"sp", 1}, {"tp", 10}}},
          {"limits", {{"R", {"10 ft", "15 ft"}}}}}},
        {"solve",
         {{"unknown", "vc0"}, {"target", {{"d", "-20 ft"}}}, {"bracket", {"20 mph", "60 mph"}}}}};
    const Case c = readCase(wrapCase(json::object(), {{"pedestrian", patch}}), "fit");
    const PedestrianCase& pc = *c.pedestrian;
    QVERIFY(pc.fit && pc.solve);
    QVERIFY(std::abs(pc.fit->free.at("theta").second.si - toSI(30.0, "deg")) < 1e-15);
    QCOMPARE(pc.fit->weights.at("tp"), 10.0);
    QVERIFY(std::abs(pc.fit->limits.at("R").first.si - toSI(10.0, "ft")) < 1e-15);
    QCOMPARE(QString::fromStdString(pc.solve->target), QString("d"));
    QVERIFY(std::abs(pc.solve->targetValue.si - toSI(-20.0, "ft")) < 1e-15);
    QVERIFY(pc.solve->bracket);
    QVERIFY(std::abs(pc.solve->bracket->second.si - toSI(60.0, "mph")) < 1e-12);
    // Kept intact through a round trip (numbers compared as numbers: 1 == 1.0).
    const json back = json::parse(writeCase(c))["pedestrian"];
    QVERIFY2(back["fit"] == patch["fit"], back["fit"].dump().c_str());
    QVERIFY2(back["solve"] == patch["solve"], back["solve"].dump().c_str());
}

void TestCaseFile::edrKeptRaw()
{
    // The edr section is checked by the EDR reader (edrcase.h) and kept as written.
    const Case c = readCaseFile(examplePath("iptm2018-test3.trajecta.json"));
    QVERIFY(c.edr);
    QVERIFY(!c.pedestrian);
    std::ifstream in(examplePath("iptm2018-test3.trajecta.json"));
    std::stringstream text;
    text << in.rdbuf();
    const json edr = json::parse(text.str())["edr"];
    QCOMPARE(QString::fromStdString(json::parse(writeCase(c))["edr"].dump()),
             QString::fromStdString(edr.dump()));
    // An incomplete one is refused, naming what is missing.
    const json bad = {{"vehicles", {{"1", {{"name", "Car"}, {"weight", "3000 lb"}}}}},
                      {"restitution", 0.1}};
    bool found = false;
    for (const auto& p : checkCase(json{{"trajecta", 1}, {"edr", bad}}.dump(), "edr"))
        found = found || p.pointer == "/edr/vehicles/2";
    QVERIFY(found);
}

void TestCaseFile::writeCaseFileAtomic()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::filesystem::path path = dir.filePath("case.trajecta.json").toStdString();
    Case c = readCaseFile(examplePath("arc-csi-2017-s8.trajecta.json"));
    writeCaseFile(c, path);
    c.title = "second save";
    writeCaseFile(c, path); // replaces the file
    const Case back = readCaseFile(path);
    QCOMPARE(QString::fromStdString(back.title), QString("second save"));
    QCOMPARE(back.baseDir, path.parent_path());
    QCOMPARE(QString::fromStdString(readText(path.string())), QString::fromStdString(writeCase(c)));
    // Nothing but the file is left in the folder (no temporary).
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    // A folder that does not exist is an error naming the file, not a crash.
    const std::filesystem::path bad = dir.filePath("no/such/folder/x.trajecta.json").toStdString();
    QVERIFY_THROWS_EXCEPTION(CaseFileError, writeCaseFile(c, bad));
}

QTEST_APPLESS_MAIN(TestCaseFile)
#include "test_casefile.moc"
