// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// trajecta-cli as users run it (docs/case-file-and-cli.md, "Command line"): the published S8, M6
// and S2a outputs from `run`, unit systems, one test per error class (exit 2, the JSON
// location on stderr, nothing on stdout), exit 3 for an impossible case, determinism (runs and
// thread counts); the conventions (help COMMAND, COMMAND --help, "--", "-o -", write errors
// on stdout and on a full disk that keep the previous file) and the start-up without Qt.
#include "clirunner.h"
#include "testfiles.h"
#include "units/units.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <map>

#include <csignal>
#include <sys/resource.h>

using nlohmann::json;
using trajecta::core::fromSI;
using trajecta::core::toSI;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;

using trajecta::testing::example;
using trajecta::testing::writeFile;

namespace {

json s8Json()
{
    QFile f(example("arc-csi-2017-s8.trajecta.json"));
    if (!f.open(QIODevice::ReadOnly))
        return json::object();
    return json::parse(f.readAll().toStdString());
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void publishedOutputs_data();
    void publishedOutputs();
    void metricChangesUnitsNotValues();
    void siUnits();
    void badFile_data();
    void badFile();
    void badArguments_data();
    void badArguments();
    void impossibleCase();
    void riderVault();
    void deterministic();
    void checkListsEveryProblem();
    void checkGoodFile();
    void helpAndVersion();
    void commandHelp_data();
    void commandHelp();
    void doubleDashEndsOptions();
    void dashIsStandardOutput();
    void outputFileIsTheDocument();
    void writeErrorOnStandardOutput_data();
    void writeErrorOnStandardOutput();
    void fullDiskKeepsPreviousFile_data();
    void fullDiskKeepsPreviousFile();
    void sameBytesWhateverThreads_data();
    void sameBytesWhateverThreads();
    void linksNoQt();
    void reportWithoutTrajectaReport();

private:
    std::map<QString, json> m_outputs; ///< "pedestrian.outputs" of each example, imperial
    QTemporaryDir m_dir;
};

void TestCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
    for (const char* name : {"s8", "m6", "s2a"}) {
        const QString file = QString("arc-csi-2017-%1.trajecta.json").arg(name);
        const CliRun r = runCli({"run", example(file.toUtf8().constData())});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.err.isEmpty());
        const json doc = json::parse(r.out.toStdString());
        QCOMPARE(doc["trajecta"].get<int>(), 1);
        QCOMPARE(QString::fromStdString(doc["version"].get<std::string>()),
                 QString(TRAJECTA_VERSION));
        QVERIFY(doc["pedestrian"]["warnings"].is_array());
        m_outputs[name] = doc["pedestrian"]["outputs"];
    }
}

void TestCli::publishedOutputs_data()
{
    // docs/pedestrian-throw.md, Validation data: published outputs (ft, ft/s, s) within 0.03 as the
    // inputs are published to three decimals; tc is the consistent value from v''_c0 (S8
    // 2.114 s; M6 0.111 s + 43.558 ft/s / 0.638 g = 2.233 s, the spec's 2.209 is a misprint
    // that its own Q of 1.233 contradicts; S2a 1.795 s) within 0.005 s.
    QTest::addColumn<QString>("test");
    QTest::addColumn<QString>("output");
    QTest::addColumn<QString>("unit");
    QTest::addColumn<double>("expected");
    QTest::addColumn<double>("tolerance");
    const std::vector<const char*> names{"vpp", "vp0", "R",  "tpI", "s",  "sp",
                                         "tp",  "tc1", "s2", "sc",  "tc", "d"};
    const std::vector<const char*> units{"ft/s", "ft/s", "ft", "s",  "ft", "ft",
                                         "s",    "s",    "ft", "ft", "s",  "ft"};
    const std::map<QString, std::vector<double>> published{
        {"s8",
         {45.544, 45.544, 43.700, 1.143, 26.200, 74.900, 2.867, 0.145, 44.829, 51.829, 2.114,
          -23.071}},
        {"m6",
         {43.558, 43.558, 21.252, 0.601, 30.848, 57.100, 2.300, 0.111, 46.189, 51.189, 2.233,
          -5.911}},
        {"s2a",
         {36.167, 46.313, 20.000, 0.634, 40.100, 69.100, 2.900, 0.202, 28.778, 36.778, 1.795,
          -32.322}}};
    for (const auto& [test, values] : published)
        for (size_t i = 0; i < names.size(); ++i) {
            const bool tc = std::string(names[i]) == "tc";
            QTest::newRow(qPrintable(test + " " + names[i]))
                << test << names[i] << units[i] << values[i] << (tc ? 0.005 : 0.03);
        }
}

void TestCli::publishedOutputs()
{
    QFETCH(QString, test);
    QFETCH(QString, output);
    QFETCH(QString, unit);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const json& o = m_outputs.at(test)[output.toStdString()];
    QCOMPARE(QString::fromStdString(o["unit"].get<std::string>()), unit);
    const double value = o["value"].get<double>();
    QVERIFY2(std::abs(value - expected) <= tolerance,
             qPrintable(QString("%1 = %2, published %3").arg(output).arg(value).arg(expected)));
}

void TestCli::metricChangesUnitsNotValues()
{
    const CliRun r = runCli({"run", example("arc-csi-2017-s8.trajecta.json"), "--units", "metric"});
    QCOMPARE(r.exitCode, 0);
    const json doc = json::parse(r.out.toStdString());
    QCOMPARE(QString::fromStdString(doc["units"].get<std::string>()), QString("metric"));
    const json& metric = doc["pedestrian"]["outputs"];
    const json& imperial = m_outputs.at("s8");
    QCOMPARE(metric.size(), imperial.size());
    const std::map<std::string, std::string> expectedUnit{{"ft", "m"}, {"ft/s", "m/s"}, {"s", "s"}};
    for (const auto& [name, im] : imperial.items()) {
        const std::string iu = im["unit"].get<std::string>();
        const std::string mu = metric[name]["unit"].get<std::string>();
        QCOMPARE(QString::fromStdString(mu), QString::fromStdString(expectedUnit.at(iu)));
        const double si = toSI(im["value"].get<double>(), iu);
        const double back = toSI(metric[name]["value"].get<double>(), mu);
        QVERIFY2(std::abs(si - back) <= 1e-9 * std::max(1.0, std::abs(si)), name.c_str());
    }
    // The inputs echoed in metric too: mass in kg.
    QCOMPARE(QString::fromStdString(doc["pedestrian"]["inputs"]["m"]["unit"].get<std::string>()),
             QString("kg"));
}

void TestCli::siUnits()
{
    const CliRun r = runCli({"run", "--units=si", example("arc-csi-2017-s8.trajecta.json")});
    QCOMPARE(r.exitCode, 0);
    const json doc = json::parse(r.out.toStdString());
    const json& sp = doc["pedestrian"]["outputs"]["sp"];
    QCOMPARE(QString::fromStdString(sp["unit"].get<std::string>()), QString("m"));
    QVERIFY(std::abs(fromSI(toSI(sp["value"].get<double>(), "m"), "ft") - 74.9) < 0.03);
}

void TestCli::badFile_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("location"); // must appear in stderr with the file name
    QTest::addColumn<QString>("message");
    json s8 = s8Json();
    const auto patched = [&](const json& patch) {
        json d = s8;
        d.merge_patch(patch);
        return QString::fromStdString(d.dump(2));
    };
    QTest::newRow("not JSON") << "{\n  \"trajecta\": 1,\n  oops\n}"
                              << ": /: "
                              << "line 3, column 3";
    QTest::newRow("newer version") << patched({{"trajecta", 7}}) << ": /trajecta: "
                                   << "newer Trajecta";
    json noVersion = s8;
    noVersion.erase("trajecta");
    QTest::newRow("missing version") << QString::fromStdString(noVersion.dump()) << ": /trajecta: "
                                     << "missing";
    QTest::newRow("unknown key") << patched({{"pedestrian", {{"inputz", json::object()}}}})
                                 << ": /pedestrian/inputz: "
                                 << "did you mean 'inputs'";
    QTest::newRow("bare number") << patched({{"pedestrian", {{"inputs", {{"h", 3.5}}}}}})
                                 << ": /pedestrian/inputs/h: "
                                 << "no unit";
    QTest::newRow("wrong dimension")
        << patched({{"pedestrian", {{"inputs", {{"vc0", "49.867 ft"}}}}}})
        << ": /pedestrian/inputs/vc0: "
        << "speed";
    QTest::newRow("unknown unit") << patched({{"pedestrian", {{"inputs", {{"s0", "7 fts"}}}}}})
                                  << ": /pedestrian/inputs/s0: "
                                  << "fts";
    json badSd = s8;
    badSd["pedestrian"]["inputs"]["h"] = {{"value", "3.5 ft"}, {"sd", "x"}};
    QTest::newRow("bad uncertainty")
        << QString::fromStdString(badSd.dump()) << ": /pedestrian/inputs/h/sd: "
        << "expected a length";
    QTest::newRow("unknown input") << patched({{"pedestrian", {{"inputs", {{"Vc0", "1 mph"}}}}}})
                                   << ": /pedestrian/inputs/Vc0: "
                                   << "did you mean 'vc0'";
    QTest::newRow("unknown impact")
        << patched({{"pedestrian", {{"impact", "carry"}}}}) << ": /pedestrian/impact: "
        << "wrap";
}

void TestCli::badFile()
{
    QFETCH(QString, text);
    QFETCH(QString, location);
    QFETCH(QString, message);
    const QString path = writeFile(
        m_dir, QString("bad-%1.trajecta.json").arg(QTest::currentDataTag()).replace(' ', '-'),
        text.toStdString());
    for (const char* command : {"run", "check"}) {
        const CliRun r = runCli({command, path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.out.isEmpty(), r.out.constData());
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(path + location), qPrintable(err));
        QVERIFY2(err.contains(message), qPrintable(err));
    }
}

void TestCli::badArguments_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QString s8 = example("arc-csi-2017-s8.trajecta.json");
    QTest::newRow("no command") << QStringList{} << "no command";
    QTest::newRow("unknown command") << QStringList{"rnu", s8} << "did you mean 'run'";
    QTest::newRow("no case") << QStringList{"run"} << "no case file";
    QTest::newRow("two cases") << QStringList{"run", s8, s8} << "more than one";
    QTest::newRow("bad units") << QStringList{"run", s8, "--units", "cubits"} << "cubits";
    QTest::newRow("units without value") << QStringList{"run", s8, "--units"} << "needs a value";
    QTest::newRow("bad samples") << QStringList{"run", s8, "--samples", "-5"} << "--samples";
    QTest::newRow("zero samples") << QStringList{"run", s8, "--samples", "0"} << "at least 1";
    QTest::newRow("bad seed") << QStringList{"run", s8, "--seed", "1.5"} << "--seed";
    QTest::newRow("unknown option")
        << QStringList{"run", s8, "--unit", "si"} << "did you mean '--units'";
    QTest::newRow("missing file") << QStringList{"run", m_dir.filePath("absent.trajecta.json")}
                                  << "absent.trajecta.json: /: cannot open";
}

void TestCli::badArguments()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const CliRun r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), r.out.constData());
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
}

void TestCli::impossibleCase()
{
    // 5 ft/s cannot cover s0 = 7 ft braking at 0.719 g: the vehicle stops before separation.
    json d = s8Json();
    d["pedestrian"]["inputs"]["vc0"] = "5 ft/s";
    const QString path = writeFile(m_dir, "stops.trajecta.json", d.dump());
    const CliRun r = runCli({"run", path});
    QCOMPARE(r.exitCode, 3);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(path + ": /pedestrian/inputs/vc0: "), qPrintable(err));
    QVERIFY2(err.contains("stops before separation"), qPrintable(err));
    // The document is still printed, with the reason among the warnings.
    const json doc = json::parse(r.out.toStdString());
    bool found = false;
    for (const auto& w : doc["pedestrian"]["warnings"])
        found = found || w.get<std::string>().find("/pedestrian/inputs/vc0") != std::string::npos;
    QVERIFY(found);
    QVERIFY(!doc["pedestrian"].contains("outputs"));
    QCOMPARE(runCli({"check", path}).exitCode, 3);
}

void TestCli::riderVault()
{
    // docs/pedestrian-throw.md, "Motorcycle rider vaulted over a car": x_L = 0, alpha = 1,
    // mu = f_p, the car ignored. Its published R and s need an unpublished h; this checks the
    // structure: no vehicle outputs, s_p = R + s, the lower-bound warning.
    const std::string text = R"({"trajecta": 1, "pedestrian": {"impact": "rider-vault",
        "inputs": {"vc0": "53.9 ft/s", "h": "3 ft", "theta": "9.9 deg", "fp": 0.76,
                   "phi": "0 deg"}}})";
    const QString path = writeFile(m_dir, "vault.trajecta.json", text);
    const CliRun r = runCli({"run", path});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const json ped = json::parse(r.out.toStdString())["pedestrian"];
    const json& out = ped["outputs"];
    for (const char* vehicle : {"tc1", "s2", "sc", "tc", "d"})
        QVERIFY2(!out.contains(vehicle), vehicle);
    QVERIFY(!ped["inputs"].contains("m"));
    QCOMPARE(ped["inputs"]["mu"]["value"].get<double>(), 0.76);
    QCOMPARE(ped["inputs"]["xL"]["value"].get<double>(), 0.0);
    const double sp = out["sp"]["value"].get<double>();
    QVERIFY(std::abs(sp - out["R"]["value"].get<double>() - out["s"]["value"].get<double>()) <
            1e-9);
    bool lowerBound = false;
    for (const auto& w : ped["warnings"])
        lowerBound = lowerBound || w.get<std::string>().find("lower bound") != std::string::npos;
    QVERIFY(lowerBound);
}

void TestCli::deterministic()
{
    const QStringList args{
        "run", example("arc-csi-2017-s8.trajecta.json"), "--seed", "42", "--samples", "500"};
    const CliRun a = runCli(args);
    const CliRun b = runCli(args);
    QCOMPARE(a.exitCode, 0);
    QVERIFY(!a.out.isEmpty());
    QCOMPARE(a.out, b.out);
}

void TestCli::checkListsEveryProblem()
{
    json d = s8Json();
    d["pedestrian"]["inputs"]["h"] = 3.5;
    d["pedestrian"]["inputs"]["theta"] = "16 ft";
    d["pedestrian"]["measured"]["spp"] = "70 ft";
    d["titel"] = "typo";
    const QString path = writeFile(m_dir, "many.trajecta.json", d.dump());
    const CliRun r = runCli({"check", path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    const QString err = QString::fromUtf8(r.err);
    for (const char* pointer : {": /pedestrian/inputs/h: ", ": /pedestrian/inputs/theta: ",
                                ": /pedestrian/measured/spp: ", ": /titel: "})
        QVERIFY2(err.contains(path + pointer), qPrintable(err));
    QCOMPARE(err.trimmed().split('\n').size(), 4);
}

void TestCli::checkGoodFile()
{
    for (const char* name : {"arc-csi-2017-s8.trajecta.json", "arc-csi-2017-m6.trajecta.json",
                             "arc-csi-2017-s2a.trajecta.json"}) {
        const CliRun r = runCli({"check", example(name)});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QString::fromUtf8(r.out).contains("no problems"));
    }
}

void TestCli::helpAndVersion()
{
    CliRun r = runCli({"--help"});
    QCOMPARE(r.exitCode, 0);
    const QString help = QString::fromUtf8(r.out);
    for (const char* word : {"run CASE", "check CASE", "--units", "--samples", "--seed", "Exit"})
        QVERIFY2(help.contains(word), word);
    r = runCli({"--version"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(QString::fromUtf8(r.out).startsWith("trajecta-cli " TRAJECTA_VERSION));
}

void TestCli::commandHelp_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("usage"); // in the output
    QTest::addColumn<QString>("other"); // another command's usage, not in it
    QTest::newRow("help run") << QStringList{"help", "run"} << "run CASE"
                              << "map CASE";
    QTest::newRow("run --help") << QStringList{"run", "--help"} << "run CASE"
                                << "map CASE";
    QTest::newRow("run CASE -h") << QStringList{"run", example("arc-csi-2017-s8.trajecta.json"),
                                                "-h"}
                                 << "--samples"
                                 << "check CASE";
    QTest::newRow("help map") << QStringList{"help", "map"} << "--modification"
                              << "run CASE";
    QTest::newRow("map --help") << QStringList{"map", "--help"} << "--preset"
                                << "check CASE";
    QTest::newRow("check --help") << QStringList{"check", "--help"} << "check CASE"
                                  << "--seed";
    // The report's usage comes from trajecta-cli itself: it needs no trajecta-report.
    QTest::newRow("help report") << QStringList{"help", "report"} << "--paper"
                                 << "run CASE";
    QTest::newRow("report --help") << QStringList{"report", "--help"} << "--paper"
                                   << "map CASE";
    QTest::newRow("help") << QStringList{"help"} << "map CASE"
                          << "";
    QTest::newRow("help help") << QStringList{"help", "help"} << "help [COMMAND]"
                               << "run CASE";
}

void TestCli::commandHelp()
{
    QFETCH(QStringList, args);
    QFETCH(QString, usage);
    QFETCH(QString, other);
    const CliRun r = runCli(args);
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains(usage), qPrintable(out));
    QVERIFY2(other.isEmpty() || !out.contains(other), qPrintable(out));
    QVERIFY2(out.contains("Exit status"), qPrintable(out));
    // An unknown command after help is a usage error naming the nearest one.
    const CliRun bad = runCli({"help", "rnu"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.out.isEmpty());
    QVERIFY2(QString::fromUtf8(bad.err).contains("did you mean 'run'"), bad.err.constData());
}

void TestCli::doubleDashEndsOptions()
{
    // A case file whose name starts with '-': an option before "--", the case after it.
    QFile::remove(m_dir.filePath("-s8.trajecta.json"));
    QVERIFY(
        QFile::copy(example("arc-csi-2017-s8.trajecta.json"), m_dir.filePath("-s8.trajecta.json")));
    trajecta::testing::CliSetup inDir;
    inDir.workingDirectory = m_dir.path();
    const auto env = QProcessEnvironment::systemEnvironment();
    const CliRun asOption = runCli({"run", "-s8.trajecta.json"}, env, inDir);
    QCOMPARE(asOption.exitCode, 2);
    QVERIFY2(QString::fromUtf8(asOption.err).contains("unknown option '-s8.trajecta.json'"),
             asOption.err.constData());
    const CliRun r = runCli({"run", "--samples", "300", "--", "-s8.trajecta.json"}, env, inDir);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const CliRun direct =
        runCli({"run", example("arc-csi-2017-s8.trajecta.json"), "--samples", "300"});
    QCOMPARE(r.out, direct.out);
    QCOMPARE(runCli({"check", "--", "-s8.trajecta.json"}, env, inDir).exitCode, 0);
    // After "--" an option name is a file name, and --help is no longer help.
    const CliRun late = runCli({"run", "--", "--help"}, env, inDir);
    QCOMPARE(late.exitCode, 2);
    QVERIFY2(QString::fromUtf8(late.err).contains("--help"), late.err.constData());
}

void TestCli::dashIsStandardOutput()
{
    trajecta::testing::CliSetup inDir;
    inDir.workingDirectory = m_dir.path();
    const auto env = QProcessEnvironment::systemEnvironment();
    QFile::remove(m_dir.filePath("-"));
    const QString iptm = example("iptm2018-test3.trajecta.json");
    const CliRun map = runCli({"map", iptm, "-o", "-", "--nx", "8", "--ny", "4"}, env, inDir);
    QVERIFY2(map.exitCode == 0, map.err.constData());
    QVERIFY2(map.out.startsWith("# "), map.out.constData());
    QVERIFY(map.out.count('\n') > 4);
    const CliRun run = runCli({"run", iptm, "-o", "-", "--samples", "500"}, env, inDir);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.out, runCli({"run", iptm, "--samples", "500"}).out);
    QVERIFY2(!QFile::exists(m_dir.filePath("-")), "a file named '-' was written");
}

void TestCli::outputFileIsTheDocument()
{
    const QString s8 = example("arc-csi-2017-s8.trajecta.json");
    const QString path = m_dir.filePath("s8-run.json");
    const CliRun r = runCli({"run", s8, "-o", path, "--samples", "400"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.isEmpty());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), runCli({"run", s8, "--samples", "400"}).out);
    // Permissions of a new file as any program's (0666 less the umask), not the temporary
    // file's 0600; no temporary file left beside it.
    QVERIFY(QFileInfo(path).permissions() & QFileDevice::ReadOther);
    QCOMPARE(QDir(m_dir.path()).entryList({".s8-run.json*"}, QDir::Files | QDir::Hidden).size(), 0);
    // An output folder that does not exist: exit 2 before the analysis, nothing written.
    const CliRun nowhere = runCli({"run", s8, "-o", m_dir.filePath("absent/out.json")});
    QCOMPARE(nowhere.exitCode, 2);
    QVERIFY2(QString::fromUtf8(nowhere.err).contains("absent/out.json: cannot write"),
             nowhere.err.constData());
}

void TestCli::writeErrorOnStandardOutput_data()
{
    QTest::addColumn<QStringList>("args");
    const QString s8 = example("arc-csi-2017-s8.trajecta.json");
    QTest::newRow("run") << QStringList{"run", s8, "--samples", "200"};
    QTest::newRow("run -o -") << QStringList{"run", s8, "--samples", "200", "-o", "-"};
    QTest::newRow("check") << QStringList{"check", s8};
    QTest::newRow("map -o -") << QStringList{
        "map", example("iptm2018-test3.trajecta.json"), "-o", "-", "--nx", "8", "--ny", "4"};
    QTest::newRow("--version") << QStringList{"--version"};
    QTest::newRow("--help") << QStringList{"--help"};
    QTest::newRow("help run") << QStringList{"help", "run"};
}

void TestCli::writeErrorOnStandardOutput()
{
    QFETCH(QStringList, args);
    if (!QFileInfo::exists("/dev/full"))
        QSKIP("no /dev/full");
    trajecta::testing::CliSetup full;
    full.standardOutputFile = QStringLiteral("/dev/full");
    const CliRun r = runCli(args, QProcessEnvironment::systemEnvironment(), full);
    QVERIFY2(r.exitCode != 0 && r.exitCode != -1, qPrintable(QString::number(r.exitCode)));
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains("standard output: cannot write: No space left on device"),
             qPrintable(err));
}

void TestCli::fullDiskKeepsPreviousFile_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("output");
    const QString iptm = example("iptm2018-test3.trajecta.json");
    QTest::newRow("run -o") << QStringList{"run", iptm, "--samples", "300", "-o"} << "full.json";
    QTest::newRow("map -o") << QStringList{"map", iptm, "--nx", "60", "--ny", "24", "-o"}
                            << "full.csv";
    // trajecta-report, when this build has it (the GUI's): the hand-over keeps the exit code.
    if (QFileInfo::exists(
            QFileInfo(QStringLiteral(TRAJECTA_CLI_PATH)).dir().filePath("trajecta-report")))
        QTest::newRow("report -o")
            << QStringList{"report", example("arc-csi-2017-s8.trajecta.json"), "--samples", "200",
                           "-o"}
            << "full.pdf";
}

void TestCli::fullDiskKeepsPreviousFile()
{
    QFETCH(QStringList, args);
    QFETCH(QString, output);
    // A full disk without mounting one: a file-size limit of 2 kB (RLIMIT_FSIZE, with SIGXFSZ
    // ignored, so that the write fails with EFBIG as it fails with ENOSPC on a full disk).
    // Every output of these runs is larger.
    const QString path = m_dir.filePath(output);
    const QByteArray previous = "the previous file, which must survive\n";
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(previous);
    }
    trajecta::testing::CliSetup limited;
    limited.childModifier = [] {
        const rlimit limit{2048, 2048};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::signal(SIGXFSZ, SIG_IGN);
    };
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    const CliRun r = runCli(args << path, env, limited);
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains("cannot write") && err.contains("File too large"), qPrintable(err));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), previous);
    const QStringList left =
        QDir(m_dir.path()).entryList({"." + output + "*"}, QDir::Files | QDir::Hidden);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(' ')));
    // Without the limit the same command replaces the file.
    const CliRun ok = runCli(args, env);
    QVERIFY2(ok.exitCode == 0, ok.err.constData());
    QVERIFY(QFileInfo(path).size() > 2048);
}

void TestCli::sameBytesWhateverThreads_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("samples");
    // The EDR Monte Carlo of four recorders, and the pedestrian one over S8's uncertain h,
    // theta, mu and fp.
    QTest::newRow("IPTM") << "iptm2018-test3.trajecta.json"
                          << "20000";
    QTest::newRow("S8") << "arc-csi-2017-s8.trajecta.json"
                        << "3000";
}

void TestCli::sameBytesWhateverThreads()
{
    QFETCH(QString, file);
    QFETCH(QString, samples);
    const QStringList args{"run",  example(file.toUtf8().constData()), "--seed", "7", "--samples",
                           samples};
    const CliRun one = runCli(QStringList(args) << "--threads"
                                                << "1");
    const CliRun four = runCli(QStringList(args) << "--threads"
                                                 << "4");
    QVERIFY2(one.exitCode == 0, one.err.constData());
    QCOMPARE(four.exitCode, 0);
    QVERIFY(one.out.contains("\"montecarlo\"") || one.out.contains("\"uncertainty\""));
    QCOMPARE(one.out, four.out);
    QCOMPARE(one.out, runCli(args).out);
    QCOMPARE(runCli({"run", example(file.toUtf8().constData()), "--threads", "0"}).exitCode, 2);
}

void TestCli::linksNoQt()
{
    // run, check and map start without the GUI stack: no Qt library, not even indirectly.
    QProcess ldd;
    ldd.start("ldd", {QStringLiteral(TRAJECTA_CLI_PATH)});
    if (!ldd.waitForFinished(30000) || ldd.exitCode() != 0)
        QSKIP("ldd is not available");
    const QString libs = QString::fromUtf8(ldd.readAllStandardOutput());
    QVERIFY2(libs.contains("libc.so"), qPrintable(libs));
    QVERIFY2(!libs.contains("libQt"), qPrintable(libs));
}

void TestCli::reportWithoutTrajectaReport()
{
    // A trajecta-cli without trajecta-report next to it (the trajecta-cli package alone).
    if (QFileInfo::exists("/usr/bin/trajecta-report") ||
        QFileInfo::exists("/usr/local/bin/trajecta-report"))
        QSKIP("a trajecta-report is installed on this machine");
    const QString alone = m_dir.filePath("alone/trajecta-cli");
    QVERIFY(QDir(m_dir.path()).mkpath("alone"));
    QFile::remove(alone);
    QVERIFY(QFile::copy(QStringLiteral(TRAJECTA_CLI_PATH), alone));
    QProcess p;
    p.start(alone, {"report", example("arc-csi-2017-s8.trajecta.json"), "-o",
                    m_dir.filePath("alone/s8.pdf")});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 1);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.contains("trajecta-cli report needs the trajecta package"), qPrintable(err));
    QVERIFY(!QFile::exists(m_dir.filePath("alone/s8.pdf")));
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
