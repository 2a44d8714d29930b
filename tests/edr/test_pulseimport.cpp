// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Pulse-table import (core/edr/pulseimport.h): the published recorder-A table of the 2018
// IPTM crash test 3 as the example ships it and as spreadsheets and CDR report viewers write
// it (semicolons, decimal commas, a byte-order mark, quoted headers with units in brackets,
// tabs), the column-mapping step, and bad tables refused naming the row and the column.
#include "edr/pulse.h"
#include "edr/pulseimport.h"
#include "units/units.h"

#include <QFile>
#include <QtTest>

#include <string>

using namespace trajecta::core;

namespace {

std::string readExample(const char* name)
{
    QFile f(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + QString::fromLatin1(name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", name);
    return f.readAll().toStdString();
}

/// The example's table rewritten as a European spreadsheet exports it: BOM, quoted headers
/// with the unit in brackets, semicolons, decimal commas, CR LF line ends, no comments.
std::string european(const std::string& csv, char sep)
{
    std::string out = "\xEF\xBB\xBF";
    out += std::string("\"Time (msec)\"") + sep + "\"Longitudinal (MPH)\"" + sep +
           "\"Lateral (MPH)\"\r\n";
    bool header = true;
    std::size_t pos = 0;
    while (pos < csv.size()) {
        std::size_t end = csv.find('\n', pos);
        if (end == std::string::npos)
            end = csv.size();
        std::string line = csv.substr(pos, end - pos);
        pos = end + 1;
        if (line.empty() || line[0] == '#')
            continue;
        if (header) {
            header = false;
            continue;
        }
        for (char& c : line)
            c = c == ',' ? sep : c == '.' ? ',' : c;
        out += line + "\r\n";
    }
    return out;
}

void compareSamples(const EdrPulse& a, const EdrPulse& b)
{
    QCOMPARE(a.samples().size(), b.samples().size());
    for (std::size_t i = 0; i < a.samples().size(); ++i) {
        QCOMPARE(a.samples()[i].time, b.samples()[i].time);
        QCOMPARE(a.samples()[i].longitudinal, b.samples()[i].longitudinal);
        QCOMPARE(a.samples()[i].lateral, b.samples()[i].lateral);
    }
}

} // namespace

class TestPulseImport : public QObject {
    Q_OBJECT
private slots:
    void publishedTablePicks100ms()
    {
        const std::string csv = readExample("iptm2018-test3-edr-A.csv");
        const EdrPulse p = importPulseText(csv, "edr-A.csv");
        QCOMPARE(p.samples().size(), std::size_t(30));
        const std::size_t end = p.automaticEndIndex();
        QCOMPARE(p.samples()[end].time, 0.100);
        QCOMPARE(p.readingAt(end).x, toSI(24.19, "mph"));
        QCOMPARE(p.readingAt(end).y, toSI(5.09, "mph"));
        // The same samples as the case reader's own CSV reader.
        compareSamples(p, EdrPulse::parseCsv(csv, "edr-A.csv"));
    }

    void semicolonDecimalCommaBomGiveTheSame()
    {
        const std::string csv = readExample("iptm2018-test3-edr-A.csv");
        const EdrPulse reference = importPulseText(csv, "a");
        const std::string text = european(csv, ';');
        const EdrPulseTable t = splitPulseTable(text, "b");
        QCOMPARE(t.separator, ';');
        QVERIFY(t.decimalComma);
        QCOMPARE(t.headers.front(), std::string("Time (msec)"));
        const auto columns = guessPulseColumns(t);
        QVERIFY(columns.has_value());
        QCOMPARE(columns->timeUnit, std::string("ms"));
        QCOMPARE(columns->speedUnit, std::string("mph"));
        const EdrPulse p = importPulseText(text, "b");
        compareSamples(p, reference);
        QCOMPARE(p.samples()[p.automaticEndIndex()].time, 0.100);
        // Tab-separated, as a table pasted from a CDR report.
        const EdrPulse tabbed = importPulseText(european(csv, '\t'), "c");
        compareSamples(tabbed, reference);
    }

    void headerSpellings()
    {
        QCOMPARE(normalisePulseUnit("msec"), std::string("ms"));
        QCOMPARE(normalisePulseUnit("km/h"), std::string("kph"));
        QCOMPARE(normalisePulseUnit("MPH"), std::string("mph"));
        QCOMPARE(normalisePulseUnit("furlong"), std::string());
        const EdrPulse p = importPulseText(
            "Time [s],\"Long. dV, km/h\",Lateral dV [km/h]\n0.01,1.0,0\n0.02,3.6,-3.6\n", "k");
        QCOMPARE(p.samples()[1].time, 0.02);
        QCOMPARE(p.samples()[1].longitudinal, toSI(3.6, "kph"));
        QCOMPARE(p.samples()[1].lateral, -1.0);
    }

    void columnMappingStep()
    {
        // Headers that say nothing: the guess declines and the caller maps the columns.
        const std::string text = "a;b;c;d\n10;0,5;9;1,5\n20;1,0;9;2,5\n";
        const EdrPulseTable t = splitPulseTable(text, "m");
        QVERIFY(!guessPulseColumns(t).has_value());
        QVERIFY_THROWS_EXCEPTION(EdrPulseError, importPulseText(text, "m"));
        EdrPulseColumns c;
        c.time = 0;
        c.longitudinal = 3;
        c.lateral = 1;
        c.timeUnit = "ms";
        c.speedUnit = "m/s";
        const EdrPulse p = importPulse(t, c, "m");
        QCOMPARE(p.samples()[1].time, 0.020);
        QCOMPARE(p.samples()[1].longitudinal, 2.5);
        QCOMPARE(p.samples()[1].lateral, 1.0);
        c.speedUnit = "ms";
        QVERIFY_THROWS_EXCEPTION(EdrPulseError, importPulse(t, c, "m"));
    }

    void badTablesNameRowAndColumn()
    {
        const auto message = [](const std::string& text) -> std::string {
            try {
                importPulseText(text, "pasted");
            } catch (const EdrPulseError& e) {
                return e.what();
            }
            return {};
        };
        const std::string notNumber =
            message("Time (msec);Longitudinal (mph);Lateral (mph)\n10;1,0;0\n20;x2;0\n");
        QVERIFY2(notNumber.find("row 3") != std::string::npos, notNumber.c_str());
        QVERIFY2(notNumber.find("column 'Longitudinal (mph)'") != std::string::npos,
                 notNumber.c_str());
        QVERIFY2(notNumber.find("'x2'") != std::string::npos, notNumber.c_str());
        const std::string shortRow =
            message("time_ms,longitudinal_mph,lateral_mph\n10,1,0\n20,1\n");
        QVERIFY2(shortRow.find("row 3") != std::string::npos, shortRow.c_str());
        const std::string backwards =
            message("time_ms,longitudinal_mph,lateral_mph\n10,1,0\n# note\n10,2,0\n");
        QVERIFY2(backwards.find("row 4, column 'time_ms'") != std::string::npos, backwards.c_str());
        QVERIFY(message("# only a comment\n").find("no header") != std::string::npos);
        QVERIFY(message("time_ms,longitudinal_mph,lateral_mph\n").find("no rows") !=
                std::string::npos);
        QVERIFY(
            message("time_ms,longitudinal_mph,lateral_mph\n10,1e999,0\n").find("not a number") !=
            std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestPulseImport)
#include "test_pulseimport.moc"
