// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Hostile case files (tests/README.md, "Fuzzing"): whatever a case file holds, reading it
// takes time and memory linear in its size and ends in a clear message with exit 2, never a
// hang, a crash, an "internal error" or an infinite value. The time bounds below are
// complexity checks with a wide margin for a shared CI machine and sanitizer builds: the
// quadratic readers they replace took seconds to minutes on the same input (measured
// before: 20,000 nested arrays 2.6 s and 488 MB, 300,000 objects 16 s, 100,000 keys 115 s).
#include "casefile/casefile.h"
#include "casefile/edrsection.h"
#include "casefile/jsonlimits.h"
#include "clirunner.h"
#include "edr/pulse.h"
#include "testfiles.h"
#include "units/quantity.h"
#include "units/regularfile.h"
#include "units/units.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

using namespace trajecta::core;
using nlohmann::json;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;

using trajecta::testing::writeFile;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr qint64 kSanitizerFactor = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr qint64 kSanitizerFactor = 4;
#else
constexpr qint64 kSanitizerFactor = 1;
#endif
#else
constexpr qint64 kSanitizerFactor = 1;
#endif
/// Bound for refusing a deep file: the refusal is a linear scan, microseconds here.
constexpr qint64 kDeepMs = 1000;
/// Bound for checking a wide file: 0.1 to 0.5 s of processor time in a release build, two
/// to five times that under AddressSanitizer (every allocation checked), hence the factor.
constexpr qint64 kWideMs = 3000 * kSanitizerFactor;

/// Processor time of this process in ms since construction: what the reader costs, whatever
/// else runs on a shared machine (the reader is single-threaded).
class CpuTimer {
public:
    CpuTimer() : m_start(std::clock()) {}
    qint64 elapsed() const
    {
        return static_cast<qint64>(std::clock() - m_start) * 1000 / CLOCKS_PER_SEC;
    }

private:
    std::clock_t m_start;
};

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string example(const char* name)
{
    return std::string(TRAJECTA_EXAMPLES_DIR "/") + name;
}

json exampleJson(const char* name)
{
    return json::parse(readText(example(name)));
}

std::string repeat(const std::string& s, size_t n)
{
    std::string out;
    out.reserve(s.size() * n);
    for (size_t i = 0; i < n; ++i)
        out += s;
    return out;
}

/// Every problem of `text` as one string, and the time checkCase took.
std::string checkTimed(const std::string& text, qint64& ms)
{
    const CpuTimer t;
    const std::vector<CaseProblem> problems = checkCase(text, "hostile.trajecta.json");
    ms = t.elapsed();
    return formatProblems("hostile.trajecta.json", problems);
}

/// The joined text of `value` between "{"trajecta": 1, "<key>": " and "}".
std::string caseWith(const std::string& key, const std::string& value)
{
    return "{\"trajecta\": 1, \"" + key + "\": " + value + "}";
}

/// The problems of the IPTM example with recorder 0's pulse read from `file`.
std::string pulseProblems(const std::string& file)
{
    json c = exampleJson("iptm2018-test3.trajecta.json");
    c["edr"]["recorders"][0]["pulse"] = {{"file", file}};
    return formatProblems("c", checkCase(c.dump(), "c", TRAJECTA_EXAMPLES_DIR));
}

/// True when every number in `j` is finite (nlohmann writes NaN as null, so the text alone
/// would not tell).
bool allFinite(const json& j)
{
    if (j.is_number_float())
        return std::isfinite(j.get<double>());
    if (!j.is_structured())
        return true;
    for (const auto& v : j)
        if (!allFinite(v))
            return false;
    return true;
}

} // namespace

class TestHostile : public QObject {
    Q_OBJECT
private slots:
    void deepArrayRefusedFast();
    void deepObjectInEdrRefusedFast();
    void depthLimitIsExact();
    void wideArrayCheckedFast();
    void manyKeysCheckedFast();
    void manyRecordersRefused();
    void repeatedKeysSummarised();
    void duplicateKeyPointer();
    void tooManyValuesRefused();
    void largeCaseFileRefused();
    void caseFileNotRegularRefused();
    void numberOverflowNamedByCli_data();
    void numberOverflowNamedByCli();
    void infiniteQuantityRefused();
    void infiniteQuantityRefusedByCli();
    void pulseFromDeviceRefused_data();
    void pulseFromDeviceRefused();
    void pulseFromFifoRefused();
    void pulseFromStdinRefusedByCli();
    void largePulseFileRefused();
    void extremePulseValuesGiveNoNaN();
};

void TestHostile::deepArrayRefusedFast()
{
    const size_t depth = 100000;
    qint64 ms = 0;
    const std::string problems =
        checkTimed(caseWith("notes", repeat("[", depth) + repeat("]", depth)), ms);
    qInfo("%lld ms of processor time", ms);
    QVERIFY2(ms < kDeepMs, qPrintable(QString::number(ms) + " ms"));
    QVERIFY2(QString::fromStdString(problems).contains("nested more than 64 levels deep at "
                                                       "line 1, column 89"),
             problems.c_str());
}

void TestHostile::deepObjectInEdrRefusedFast()
{
    // 55,000 levels crashed `check` with a stack overflow (a recursive copy of /edr).
    const size_t depth = 100000;
    qint64 ms = 0;
    const std::string problems =
        checkTimed(caseWith("edr", repeat("{\"a\": ", depth) + "1" + repeat("}", depth)), ms);
    qInfo("%lld ms of processor time", ms);
    QVERIFY2(ms < kDeepMs, qPrintable(QString::number(ms) + " ms"));
    QVERIFY2(problems.find("hostile.trajecta.json: /edr" + repeat("/a", 63) +
                           ": objects and arrays nested more than 64") != std::string::npos,
             problems.substr(0, 300).c_str());
}

void TestHostile::depthLimitIsExact()
{
    // 64 levels in all (the case object is the first) are read; 65 are not.
    const auto nested = [](size_t levels) {
        return caseWith("notes", repeat("[", levels - 1) + repeat("]", levels - 1));
    };
    const std::string at64 = formatProblems("f", checkCase(nested(kMaxJsonDepth), "f"));
    QVERIFY2(at64.find("expected text") != std::string::npos, at64.c_str());
    QVERIFY(at64.find("nested") == std::string::npos);
    const std::string at65 = formatProblems("f", checkCase(nested(kMaxJsonDepth + 1), "f"));
    QVERIFY2(at65.find("nested more than 64") != std::string::npos, at65.c_str());
}

void TestHostile::wideArrayCheckedFast()
{
    // 300,000 objects took 16 s (the parser callback walked the open array at each close).
    std::string items = repeat("{\"a\": 1},", 300000);
    items.pop_back();
    qint64 ms = 0;
    const std::string problems = checkTimed(caseWith("notes", "[" + items + "]"), ms);
    qInfo("%lld ms of processor time", ms);
    QVERIFY2(ms < kWideMs, qPrintable(QString::number(ms) + " ms"));
    QCOMPARE(QString::fromStdString(problems),
             QString("hostile.trajecta.json: /notes: found an array; expected text in quotes"));
}

void TestHostile::manyKeysCheckedFast()
{
    // 100,000 unknown inputs: each a problem, the first 1000 listed.
    std::string keys;
    for (int i = 0; i < 100000; ++i)
        keys += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": 1";
    const std::string text =
        R"({"trajecta": 1, "pedestrian": {"impact": "wrap", "inputs": {)" + keys + "}}}";
    const CpuTimer t;
    const std::vector<CaseProblem> problems = checkCase(text, "f");
    const qint64 ms = t.elapsed();
    qInfo("%lld ms of processor time", ms);
    QVERIFY2(ms < kWideMs, qPrintable(QString::number(ms) + " ms"));
    QCOMPARE(problems.size(), kMaxListedProblems + 1);
    QCOMPARE(QString::fromStdString(problems.front().pointer), QString("/pedestrian/inputs/k0"));
    QVERIFY(problems.back().message.find("more problems follow") != std::string::npos);
}

void TestHostile::manyRecordersRefused()
{
    // Each recorder read takes about 3 kB; 300,000 of them are refused by their count.
    json c = exampleJson("iptm2018-test3.trajecta.json");
    json recorders = json::array();
    for (int i = 0; i < 300000; ++i)
        recorders.push_back({{"name", "r" + std::to_string(i)}});
    c["edr"]["recorders"] = recorders;
    qint64 ms = 0;
    const std::string problems = checkTimed(c.dump(), ms);
    qInfo("%lld ms of processor time", ms);
    QVERIFY2(ms < kWideMs, qPrintable(QString::number(ms) + " ms"));
    QVERIFY2(problems.find("/edr/recorders: found 300000 recorders; expected at most 64") !=
                 std::string::npos,
             problems.substr(0, 300).c_str());
}

void TestHostile::repeatedKeysSummarised()
{
    std::string keys = repeat("\"k\": 1,", 100000);
    keys.pop_back();
    const CpuTimer t;
    const std::vector<CaseProblem> problems = checkCase(caseWith("notes", "{" + keys + "}"), "f");
    QVERIFY2(t.elapsed() < kWideMs, qPrintable(QString::number(t.elapsed()) + " ms"));
    QVERIFY(problems.size() > 10 && problems.size() < 1000);
    QCOMPARE(QString::fromStdString(problems.front().pointer), QString("/notes/k"));
    bool summary = false;
    for (const auto& p : problems)
        summary = summary || p.message.find("more keys written twice") != std::string::npos;
    QVERIFY(summary);
}

void TestHostile::duplicateKeyPointer()
{
    const auto problems =
        checkCase(R"({"trajecta": 1, "b": {"c": [0, {"d/e": 1, "d/e": 2}]}})", "f");
    QVERIFY(!problems.empty());
    QCOMPARE(QString::fromStdString(problems.front().pointer), QString("/b/c/1/d~1e"));
    QVERIFY(problems.front().message.find("appears twice") != std::string::npos);
}

void TestHostile::tooManyValuesRefused()
{
    std::string items = repeat("0,", kMaxJsonValues);
    items.pop_back();
    const std::string problems =
        formatProblems("f", checkCase(caseWith("notes", "[" + items + "]"), "f"));
    QVERIFY2(problems.find("more than 1000000 values") != std::string::npos,
             problems.substr(0, 300).c_str());
    // One value fewer (the case object, "trajecta", the array) is read.
    items.resize(items.size() - 6);
    const std::string fits =
        formatProblems("f", checkCase(caseWith("notes", "[" + items + "]"), "f"));
    QVERIFY2(fits.find("expected text") != std::string::npos, fits.substr(0, 300).c_str());
}

void TestHostile::largeCaseFileRefused()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("big.trajecta.json").toStdString();
    std::filesystem::resize_file(writeFile(dir, "big.trajecta.json", "{}").toStdString(),
                                 kMaxCaseFileBytes + 1);
    try {
        readCaseFile(path);
        QFAIL("no CaseFileError");
    } catch (const CaseFileError& e) {
        QVERIFY2(QString(e.what()).contains("larger than 16 MiB"), e.what());
    }
    QVERIFY(checkCase(std::string(kMaxCaseFileBytes + 1, ' '), "f")
                .front()
                .message.find("larger than 16 MiB") != std::string::npos);
}

void TestHostile::caseFileNotRegularRefused()
{
    QTemporaryDir dir;
    const std::string fifo = dir.filePath("case.fifo").toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& path : {std::string("/dev/zero"), fifo, dir.path().toStdString()}) {
        try {
            readCaseFile(path);
            QFAIL("no CaseFileError");
        } catch (const CaseFileError& e) {
            QVERIFY2(QString(e.what()).contains("not a regular file"), e.what());
        }
    }
}

void TestHostile::numberOverflowNamedByCli_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("1e400") << R"({"trajecta": 1, "title": 1e400})"
                           << "/title: the number 1e400 at line 1, column 26 is out of range";
    QTest::newRow("exponent") << "{\"trajecta\": 1,\n \"notes\": 123123e100000}"
                              << "/notes: the number 123123e100000 at line 2, column 11";
    QTest::newRow("negative in array") << R"({"trajecta": 1, "edr": {"x": [1, {"y": -1e400}]}})"
                                       << "/edr/x/1/y: the number -1e400 at line 1, column 40";
    QTest::newRow("in a string")
        << R"({"trajecta": 1, "pedestrian": {"inputs": {"h": "1e400 ft"}}})"
        << "/pedestrian/inputs/h: '1e400 ft' is out of range";
}

void TestHostile::numberOverflowNamedByCli()
{
    QFETCH(QString, text);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = writeFile(dir, "n.trajecta.json", text.toStdString());
    for (const char* command : {"run", "check"}) {
        const CliRun r = runCli({command, path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
        QVERIFY(!r.err.contains("internal error"));
        QVERIFY(r.out.isEmpty());
    }
}

void TestHostile::infiniteQuantityRefused()
{
    QVERIFY_THROWS_EXCEPTION(UnitError, Quantity::fromText("1e308 slug", Dimension::Mass));
    QVERIFY_THROWS_EXCEPTION(UnitError, Quantity::fromText("1e308 mi", Dimension::Length));
    QCOMPARE(Quantity::fromText("1e307 slug", Dimension::Mass).si, toSI(1e307, "slug"));
}

void TestHostile::infiniteQuantityRefusedByCli()
{
    // Was an infinite mass and exit 3.
    json c = exampleJson("arc-csi-2017-s8.trajecta.json");
    c["pedestrian"]["inputs"]["m"] = "1e308 slug";
    QTemporaryDir dir;
    const QString path = writeFile(dir, "m.trajecta.json", c.dump());
    for (const char* command : {"run", "check"}) {
        const CliRun r = runCli({command, path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("/pedestrian/inputs/m: '1e308 slug' is out of range"),
                 r.err.constData());
    }
}

void TestHostile::pulseFromDeviceRefused_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("/dev/zero") << "/dev/zero";
    QTest::newRow("/dev/null") << "/dev/null";
    QTest::newRow("folder") << ".";
}

void TestHostile::pulseFromDeviceRefused()
{
    QFETCH(QString, file);
    const CpuTimer t;
    const std::string problems = pulseProblems(file.toStdString());
    QVERIFY(t.elapsed() < kDeepMs);
    QVERIFY2(problems.find("/edr/recorders/0/pulse/file: ") != std::string::npos &&
                 problems.find("cannot be read: not a regular file") != std::string::npos,
             problems.c_str());
}

void TestHostile::pulseFromFifoRefused()
{
    // Opening a FIFO for reading blocks until a writer comes; it must not be opened at all.
    QTemporaryDir dir;
    const std::string fifo = dir.filePath("pulse.csv").toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string problems = pulseProblems(fifo);
    QVERIFY2(problems.find("not a regular file (a FIFO)") != std::string::npos, problems.c_str());
    // A symbolic link is followed to what it names.
    const std::string link = dir.filePath("link.csv").toStdString();
    std::filesystem::create_symlink("/dev/zero", link);
    QVERIFY(pulseProblems(link).find("not a regular file (a character device)") !=
            std::string::npos);
    QVERIFY_THROWS_EXCEPTION(EdrPulseError, EdrPulse::readCsv(fifo));
}

void TestHostile::pulseFromStdinRefusedByCli()
{
    // Through the CLI, whose stdin stays open and empty: reading it would never end.
    json c = exampleJson("iptm2018-test3.trajecta.json");
    c["edr"]["recorders"][0]["pulse"] = {{"file", "/dev/stdin"}};
    QTemporaryDir dir;
    const QString path = writeFile(dir, "stdin.trajecta.json", c.dump());
    const CliRun r = runCli({"check", path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("/edr/recorders/0/pulse/file: /dev/stdin: cannot be read: not a "
                            "regular file"),
             r.err.constData());
}

void TestHostile::largePulseFileRefused()
{
    QTemporaryDir dir;
    const QString path = writeFile(dir, "big.csv", "time_ms,longitudinal_mph,lateral_mph\n");
    std::filesystem::resize_file(path.toStdString(), kMaxPulseFileBytes + 1);
    const std::string problems = pulseProblems(path.toStdString());
    QVERIFY2(problems.find("larger than 16 MiB, the largest pulse table read") != std::string::npos,
             problems.c_str());
    // At the limit the file is read (and then refused for its content, NUL bytes).
    std::filesystem::resize_file(path.toStdString(), kMaxPulseFileBytes);
    QVERIFY(readRegularFile(path.toStdString(), kMaxPulseFileBytes, "pulse table").size() ==
            kMaxPulseFileBytes);
}

void TestHostile::extremePulseValuesGiveNoNaN()
{
    // 1.797e308 mph is finite in SI (8e307 m/s), but spans of such samples overflow: the
    // Monte Carlo histogram converted NaN to an integer (undefined; the sanitizer build
    // stops there). The rule table's delta-V limits (+-100 m/s) refuse them, each with its
    // location, before the analysis; the same for a pulse time no recorder writes.
    json c = exampleJson("iptm2018-test3.trajecta.json");
    c["edr"]["recorders"][0]["pulse"] = {{"time", {10, 20, 30}},
                                         {"time_unit", "ms"},
                                         {"longitudinal", {1, 1.797e308, -1.797e308}},
                                         {"lateral", {1, 2, 3}},
                                         {"unit", "mph"}};
    c["edr"]["recorders"][1]["dv"] = {"1.797e308 mph", "-1.797e308 mph"};
    c["edr"]["recorders"][2]["pulse"]["file"] = example("iptm2018-test3-edr-C.csv");
    c["edr"]["montecarlo"]["samples"] = 2000;
    QTemporaryDir dir;
    QString path = writeFile(dir, "x.trajecta.json", c.dump());
    for (const char* command : {"run", "check"}) {
        const CliRun r = runCli({command, path});
        QCOMPARE(r.exitCode, 2);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains("/edr/recorders/0/pulse/time: sample 2: the longitudinal delta-V "
                              "1.797e+308 mph is out of range"),
                 r.err.constData());
        QVERIFY2(err.contains("/edr/recorders/1/dv/0: expected a delta-V between -100 m/s and "
                              "100 m/s"),
                 r.err.constData());
        QVERIFY2(!err.contains("internal error"), r.err.constData());
        QVERIFY2(!err.contains(QRegularExpression("\\b(nan|inf)\\b",
                                                  QRegularExpression::CaseInsensitiveOption)),
                 r.err.constData());
    }
    // A pulse file with a time of 1e300 ms names its file and sample.
    QFile in(QString::fromStdString(example("iptm2018-test3-edr-C.csv")));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray table = in.readAll();
    const qsizetype last = table.lastIndexOf('\n', table.size() - 2) + 1;
    table = table.left(last) + "1e300,0,0\n";
    writeFile(dir, "far.csv", table.toStdString());
    c["edr"]["recorders"][1]["dv"] = {"21.01 mph", "5.09 mph"};
    c["edr"]["recorders"][0]["pulse"] = {{"file", "far.csv"}};
    path = writeFile(dir, "x.trajecta.json", c.dump());
    const CliRun r = runCli({"run", path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(
                 QRegularExpression("/edr/recorders/0/pulse/file: .*far.csv: sample \\d+: the "
                                    "time 1e\\+300 ms is out of range")),
             r.err.constData());
}

QTEST_GUILESS_MAIN(TestHostile)
#include "test_hostile.moc"
