// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// trajecta-cli on EDR cases (docs/case-file-and-cli.md): the "edr" key of `run` for the bundled
// 2018 IPTM test 3, `check`, `map ... -o FILE.csv`, and the exit statuses: 2 for a bad
// edr section (with its JSON location), 3 for a recorder on the R0 line.
#include "clirunner.h"
#include "units/units.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

using nlohmann::json;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;

namespace {

const QString kExample = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");

json example()
{
    QFile f(kExample);
    if (!f.open(QIODevice::ReadOnly))
        return json::object();
    return json::parse(f.readAll().toStdString());
}

// Writes a case next to copies of the pulse tables, so that its relative paths resolve.
QString writeCase(const QTemporaryDir& dir, const json& doc)
{
    for (const char* csv : {"iptm2018-test3-edr-A.csv", "iptm2018-test3-edr-C.csv"})
        QFile::copy(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + csv, dir.filePath(csv));
    const QString path = dir.filePath("case.trajecta.json");
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(QByteArray::fromStdString(doc.dump(2)));
    return path;
}

} // namespace

class TestEdrCli : public QObject {
    Q_OBJECT
private slots:
    void runExample();
    void checkExample();
    void badEdrSection();
    void recorderOnR0Line();
    void map();
    void mapErrors_data();
    void mapErrors();
};

void TestEdrCli::runExample()
{
    const CliRun r = runCli({"run", kExample});
    QCOMPARE(r.exitCode, 0);
    const json out = json::parse(r.out.toStdString());
    const json& recs = out.at("edr").at("recorders");
    QCOMPARE(recs.size(), size_t(4));
    const json& a = recs.at(0);
    QCOMPARE(a.at("name").get<std::string>(), std::string("EDR A"));
    QVERIFY(std::abs(a.at("closing_speed").at("value").get<double>() - 25.82) < 0.006);
    QVERIFY(std::abs(a.at("dv_cg").at(1).at("value").get<double>() - -6.169) < 0.0006);
    const json& mc = a.at("montecarlo").at("closing_speed");
    QVERIFY(mc.at("min").get<double>() <= 27.0 && mc.at("max").get<double>() >= 27.0);
    QVERIFY(out.at("edr").contains("r0_line"));
    // Same case and seed, same bytes.
    QCOMPARE(runCli({"run", kExample}).out, r.out);
    const CliRun si = runCli({"run", kExample, "--units", "si"});
    QCOMPARE(si.exitCode, 0);
    const json sj = json::parse(si.out.toStdString());
    QCOMPARE(sj.at("edr").at("recorders").at(0).at("dv_cg").at(0).at("unit").get<std::string>(),
             std::string("m/s"));
    // --samples and --seed on the command line win over the case's montecarlo block.
    QCOMPARE(a.at("montecarlo").at("samples").get<std::size_t>(), std::size_t(100000));
    const CliRun few = runCli({"run", kExample, "--samples", "2000", "--seed", "9"});
    QCOMPARE(few.exitCode, 0);
    const json fj = json::parse(few.out.toStdString());
    const json& fa = fj.at("edr").at("recorders").at(0).at("montecarlo");
    QCOMPARE(fa.at("samples").get<std::size_t>(), std::size_t(2000));
    QVERIFY(fa.at("closing_speed") != mc);
}

void TestEdrCli::checkExample()
{
    const CliRun r = runCli({"check", kExample});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
}

void TestEdrCli::badEdrSection()
{
    QTemporaryDir dir;
    json doc = example();
    doc["edr"]["recorders"][1]["position"][0] = -6.98;
    const QString path = writeCase(dir, doc);
    for (const char* cmd : {"run", "check"}) {
        const CliRun r = runCli({cmd, path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.contains("/edr/recorders/1/position/0") && r.err.contains("no unit"),
                 r.err.constData());
    }
}

void TestEdrCli::recorderOnR0Line()
{
    // Vehicle 1's R0 line passes k^2/|r| from the CG, opposite the impulse centroid r:
    // its foot is -k^2 r / |r|^2 with k^2 = 0.1478 L WB.
    using trajecta::core::toSI;
    const double k2 = 0.1478 * toSI(190.0, "in") * toSI(107.0, "in");
    const double rx = toSI(-8.2, "ft"), ry = toSI(1.46, "ft"), rr = rx * rx + ry * ry;
    QTemporaryDir dir;
    json doc = example();
    doc["edr"]["recorders"][3]["position"] = {
        trajecta::core::formatQuantityExact(-k2 * rx / rr, "m"),
        trajecta::core::formatQuantityExact(-k2 * ry / rr, "m")};
    doc["edr"].erase("montecarlo");
    const QString path = writeCase(dir, doc);
    const CliRun r = runCli({"run", path});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.err.contains("/edr/recorders/3/position") && r.err.contains("R0 line"),
             r.err.constData());
    const json out = json::parse(r.out.toStdString());
    QVERIFY(out.at("edr").at("recorders").at(0).contains("closing_speed"));
    QCOMPARE(runCli({"check", path}).exitCode, 3);
    const CliRun m = runCli({"map", path, "--recorder", "EDR D", "-o", dir.filePath("m.csv")});
    QCOMPARE(m.exitCode, 3);
}

void TestEdrCli::map()
{
    QTemporaryDir dir;
    const QString csv = dir.filePath("map.csv");
    const CliRun r =
        runCli({"map", kExample, "--recorder", "EDR A", "--nx", "50", "--ny", "20", "-o", csv});
    QCOMPARE(r.exitCode, 0);
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    int rows = 0;
    bool header = false;
    for (const auto& l : lines) {
        if (l.isEmpty() || l.startsWith('#'))
            continue;
        if (!header) {
            QCOMPARE(l, QByteArray("x_ft,y_ft,dvx_cg_mph,dvy_cg_mph"));
            header = true;
        } else {
            ++rows;
        }
    }
    QCOMPARE(rows, 50 * 20);
    const CliRun p = runCli({"map", kExample, "--preset", "pdof-135", "--modification",
                             "corridor-upper", "--corrections", "--units", "metric", "-o", csv});
    QCOMPARE(p.exitCode, 0);
}

void TestEdrCli::mapErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no output") << QStringList{"map", kExample} << "-o";
    QTest::newRow("unknown recorder")
        << QStringList{"map", kExample, "--recorder", "EDR Q", "-o", "x.csv"} << "EDR Q";
    QTest::newRow("unknown preset")
        << QStringList{"map", kExample, "--preset", "pdof-30", "-o", "x.csv"} << "pdof-30";
    QTest::newRow("bad grid") << QStringList{"map", kExample, "--nx", "1", "-o", "x.csv"} << "grid";
    QTest::newRow("bad modification")
        << QStringList{"map", kExample, "--modification", "clip", "-o", "x.csv"}
        << "threshold-offset";
}

void TestEdrCli::mapErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    QTemporaryDir dir;
    for (auto& a : args)
        if (a == "x.csv")
            a = dir.filePath("x.csv");
    const CliRun r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    QVERIFY(!QFile::exists(dir.filePath("x.csv")));
}

QTEST_GUILESS_MAIN(TestEdrCli)
#include "test_edrcli.moc"
