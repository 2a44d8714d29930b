// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Golden outputs: `trajecta-cli run` on every bundled example (resources/examples/
// *.trajecta.json) against the committed document in tests/golden/<name>.json. Strings,
// keys, key order, booleans and nulls must match exactly; numbers within a relative 1e-9
// (and an absolute 1e-12 around zero), so that a change of the last printed digit by a
// compiler's floating-point contraction does not fail, but any real change does.
//
// The output guard (output/finiteguard.h) is tested here too: it refuses a NaN or an
// infinity with its JSON location, counts it, and never fires on the bundled examples.
//
// To accept a deliberate change, run the test with TRAJECTA_UPDATE_GOLDEN=1: it rewrites
// tests/golden/ from the current trajecta-cli (see tests/README.md, "Golden outputs").
#include "casefile/casefile.h"
#include "clirunner.h"
#include "output/caserunner.h"
#include "output/finiteguard.h"

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFile>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using trajecta::testing::runCli;
using ordered_json = nlohmann::ordered_json;

namespace {

constexpr double kRelative = 1e-9;
constexpr double kAbsolute = 1e-12;

QString goldenDir()
{
    return QStringLiteral(TRAJECTA_SOURCE_DIR "/tests/golden");
}

QStringList examples()
{
    QDir dir(QStringLiteral(TRAJECTA_EXAMPLES_DIR));
    QStringList names = dir.entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name);
    for (QString& n : names)
        n.chop(int(std::string(".trajecta.json").size()));
    return names;
}

bool closeNumbers(double a, double b)
{
    return a == b ||
           std::abs(a - b) <= std::max(kAbsolute, kRelative * std::max(std::abs(a), std::abs(b)));
}

/// The first difference between `expected` and `actual`, as "<JSON pointer>: <what>", or "".
std::string firstDifference(const ordered_json& expected, const ordered_json& actual,
                            const std::string& at)
{
    if (expected.is_number() && actual.is_number()) {
        const double a = expected.get<double>(), b = actual.get<double>();
        return closeNumbers(a, b) ? ""
                                  : at + ": expected " + expected.dump() + ", got " + actual.dump();
    }
    if (expected.type() != actual.type())
        return at + ": expected " + expected.type_name() + ", got " + actual.type_name();
    if (expected.is_object()) {
        auto e = expected.begin();
        auto a = actual.begin();
        for (; e != expected.end() && a != actual.end(); ++e, ++a) {
            if (e.key() != a.key())
                return at + ": expected key '" + e.key() + "', got '" + a.key() + "'";
            const std::string d = firstDifference(e.value(), a.value(), at + "/" + e.key());
            if (!d.empty())
                return d;
        }
        if (e != expected.end())
            return at + ": missing key '" + e.key() + "'";
        if (a != actual.end())
            return at + ": extra key '" + a.key() + "'";
        return "";
    }
    if (expected.is_array()) {
        if (expected.size() != actual.size())
            return at + ": expected " + std::to_string(expected.size()) + " elements, got " +
                   std::to_string(actual.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const std::string d =
                firstDifference(expected[i], actual[i], at + "/" + std::to_string(i));
            if (!d.empty())
                return d;
        }
        return "";
    }
    return expected == actual ? ""
                              : at + ": expected " + expected.dump() + ", got " + actual.dump();
}

} // namespace

class TestGolden : public QObject {
    Q_OBJECT
private slots:
    void everyExampleHasAGolden();
    void runMatchesGolden_data();
    void runMatchesGolden();
    void differenceFinderSeesChanges();
    void guardNeverFiresOnExamples();
    void guardRefusesNonFinite();
};

void TestGolden::everyExampleHasAGolden()
{
    QVERIFY(!examples().isEmpty());
    if (qEnvironmentVariableIntValue("TRAJECTA_UPDATE_GOLDEN"))
        QSKIP("updating the golden outputs");
    for (const QString& name : examples())
        QVERIFY2(QFile::exists(goldenDir() + "/" + name + ".json"), qPrintable(name));
    // No golden without its example: a removed example takes its golden along.
    const QStringList goldens =
        QDir(goldenDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    QCOMPARE(goldens.size(), examples().size());
}

void TestGolden::runMatchesGolden_data()
{
    QTest::addColumn<QString>("name");
    for (const QString& name : examples())
        QTest::newRow(qPrintable(name)) << name;
}

void TestGolden::runMatchesGolden()
{
    QFETCH(QString, name);
    const QString casePath = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + name + ".trajecta.json";
    const auto r = runCli({QStringLiteral("run"), casePath});
    // Every bundled example can be computed: exit 0 and nothing on stderr.
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.isEmpty(), r.err.constData());
    const QString goldenPath = goldenDir() + "/" + name + ".json";
    if (qEnvironmentVariableIntValue("TRAJECTA_UPDATE_GOLDEN")) {
        QFile f(goldenPath);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(f.write(r.out), qint64(r.out.size()));
        qInfo("updated %s", qPrintable(goldenPath));
        return;
    }
    QFile f(goldenPath);
    QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(goldenPath));
    const ordered_json expected = ordered_json::parse(f.readAll().toStdString());
    const ordered_json actual = ordered_json::parse(r.out.toStdString());
    const std::string d = firstDifference(expected, actual, "");
    QVERIFY2(d.empty(), qPrintable(name + ": " + QString::fromStdString(d) +
                                   " (accept a deliberate change with TRAJECTA_UPDATE_GOLDEN=1)"));
}

void TestGolden::differenceFinderSeesChanges()
{
    // The comparison itself must be able to fail: a changed number beyond the tolerance, a
    // changed string, a reordered or missing key, a changed array length.
    const ordered_json base = ordered_json::parse(R"({"a": 1.0, "b": "x", "c": [1, 2]})");
    QVERIFY(firstDifference(base, base, "").empty());
    ordered_json near = base;
    near["a"] = 1.0 + 1e-12;
    QVERIFY(firstDifference(base, near, "").empty());
    ordered_json far = base;
    far["a"] = 1.0 + 1e-6;
    QCOMPARE(QString::fromStdString(firstDifference(base, far, "")).left(3), QString("/a:"));
    ordered_json text = base;
    text["b"] = "y";
    QVERIFY(!firstDifference(base, text, "").empty());
    const ordered_json reordered = ordered_json::parse(R"({"b": "x", "a": 1.0, "c": [1, 2]})");
    QVERIFY(!firstDifference(base, reordered, "").empty());
    ordered_json shorter = base;
    shorter["c"].erase(1);
    QVERIFY(!firstDifference(base, shorter, "").empty());
    ordered_json missing = base;
    missing.erase("c");
    QVERIFY(!firstDifference(base, missing, "").empty());
}

void TestGolden::guardNeverFiresOnExamples()
{
    // In this process, as `run` does it: every example's document passes the guard, and the
    // counter stays at zero (a model path that let a NaN through would make it fire).
    const std::size_t before = trajecta::core::nonFiniteOutputCount();
    for (const QString& name : examples()) {
        const std::string path = TRAJECTA_EXAMPLES_DIR "/" + name.toStdString() + ".trajecta.json";
        trajecta::core::RunOptions options;
        options.samples = 2000;
        const auto r = trajecta::core::runCase(trajecta::core::readCaseFile(path), options);
        const std::string text = trajecta::core::formatRunDocument(r.document);
        QVERIFY2(!text.empty(), qPrintable(name));
    }
    QCOMPARE(trajecta::core::nonFiniteOutputCount(), before);
}

void TestGolden::guardRefusesNonFinite()
{
    using trajecta::core::NonFiniteOutputError;
    const std::size_t before = trajecta::core::nonFiniteOutputCount();
    ordered_json doc = ordered_json::parse(
        R"({"edr": {"recorders": [{"name": "A"}, {"name": "C", "pdof/min": [1.0, 2.0]}]},
            "std_error": null})");
    QVERIFY(trajecta::core::formatRunDocument(doc).find("null") != std::string::npos);
    doc["edr"]["recorders"][1]["pdof/min"][1] = std::numeric_limits<double>::quiet_NaN();
    QString location;
    try {
        (void)trajecta::core::formatRunDocument(doc);
    } catch (const NonFiniteOutputError& e) {
        location = QString::fromStdString(e.location());
        QVERIFY(QString::fromUtf8(e.what()).contains("nothing was written"));
    }
    // The pointer escapes the '/' of the key (RFC 6901).
    QCOMPARE(location, QStringLiteral("/edr/recorders/1/pdof~1min/1"));
    QCOMPARE(trajecta::core::nonFiniteOutputCount(), before + 1);
    ordered_json inf = ordered_json::object();
    inf["value"] = -std::numeric_limits<double>::infinity();
    QVERIFY_THROWS_EXCEPTION(NonFiniteOutputError, trajecta::core::requireFiniteOutput(inf));
    QCOMPARE(trajecta::core::nonFiniteOutputCount(), before + 2);
    // What `run` does with one: the quantity, or the array, that holds it is left out and
    // its location listed; the rest stays.
    ordered_json run = ordered_json::parse(
        R"({"a": {"s": {"value": 1.0, "unit": "ft"}, "t": {"value": 2.0, "unit": "s"}},
            "b": {"profile": [1.0, 2.0]}, "c": 3.0})");
    run["a"]["s"]["value"] = std::numeric_limits<double>::quiet_NaN();
    run["b"]["profile"][1] = std::numeric_limits<double>::infinity();
    const std::vector<std::string> removed = trajecta::core::removeNonFinite(run);
    QCOMPARE(removed.size(), std::size_t{2});
    QVERIFY(std::find(removed.begin(), removed.end(), "/a/s") != removed.end());
    QVERIFY(std::find(removed.begin(), removed.end(), "/b/profile") != removed.end());
    QCOMPARE(QString::fromStdString(run.dump()),
             QStringLiteral(R"({"a":{"t":{"value":2.0,"unit":"s"}},"b":{},"c":3.0})"));
    QCOMPARE(trajecta::core::nonFiniteOutputCount(), before + 4);
    // The map's CSV: comment lines are not data; a "nan" or "-inf" field is refused.
    trajecta::core::requireFiniteCsv("# nan in a comment\nx,y,v\n1,2,3.5\n");
    try {
        trajecta::core::requireFiniteCsv("# header\n1,2,3\n4,5, -inf\n");
        QFAIL("a -inf field passed");
    } catch (const NonFiniteOutputError& e) {
        QCOMPARE(QString::fromStdString(e.location()), QStringLiteral("line 3, column 3"));
    }
    QCOMPARE(trajecta::core::nonFiniteOutputCount(), before + 5);
}

QTEST_GUILESS_MAIN(TestGolden)
#include "test_golden.moc"
