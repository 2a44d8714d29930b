// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// One case, one answer: the desktop application's document, `trajecta-cli run` and the
// report of the same case give the same outputs and the same findings. For every bundled
// pedestrian example and an edited S8 (vc0 raised until the evidence no longer fits), the
// document's outputs equal the CLI's to 1e-9 (relative) and its English words for every
// diagnostic equal the CLI's warnings and notes in the same unit system; the report lists the
// same warnings. A fit in the GUI of a case without a2 and a solve in the GUI equal the CLI's.

#include "clirunner.h"
#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "panels/fitpanel.h"
#include "panels/solvepanel.h"
#include "report/reportwriter.h"
#include "units/units.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace core = trajecta::core;
namespace ui = trajecta::ui;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;

namespace {

const QString kExamples = QStringLiteral(TRAJECTA_EXAMPLES_DIR);
const QString kS8 = kExamples + QStringLiteral("/arc-csi-2017-s8.trajecta.json");

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

bool writeJson(const QString& path, const QJsonObject& o)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(QJsonDocument(o).toJson()) > 0;
}

/// The `run` document of a case file (exit 0 or 3: an impossible case still has one).
QJsonObject cliRun(const QString& path)
{
    const CliRun r = runCli({QStringLiteral("run"), path});
    if (r.exitCode != 0 && r.exitCode != 3)
        qWarning("trajecta-cli run %s: exit %d: %s", qPrintable(path), r.exitCode,
                 r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

QStringList strings(const QJsonValue& v)
{
    QStringList out;
    for (const QJsonValue& x : v.toArray())
        out << x.toString();
    return out;
}

/// |a - b| <= 1e-9 |b| (absolute near zero).
bool close(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(b), 1e-6);
}

/// `out` against the CLI's {name: {value, unit}} object: the same names, values to 1e-9.
QString compareOutputs(const core::PedestrianOutputs& out, const QJsonObject& cli)
{
    QStringList names;
    for (const core::PedestrianOutputRule& r : core::pedestrianOutputRules()) {
        if (r.vehicle && !out.vehicleOutputs)
            continue;
        names << QString::fromLatin1(r.name);
        const QJsonObject q = cli.value(QLatin1String(r.name)).toObject();
        const std::string unit = q.value(QStringLiteral("unit")).toString().toStdString();
        const double gui = core::fromSI(out.*r.member, unit);
        const double value = q.value(QStringLiteral("value")).toDouble(std::nan(""));
        if (!close(gui, value))
            return QStringLiteral("%1: GUI %2 %4, CLI %3 %4")
                .arg(QString::fromLatin1(r.name))
                .arg(gui, 0, 'g', 15)
                .arg(value, 0, 'g', 15)
                .arg(QString::fromStdString(unit));
    }
    if (static_cast<qsizetype>(cli.keys().size()) != names.size())
        return QStringLiteral("CLI outputs %1, GUI %2")
            .arg(cli.keys().join(QLatin1Char(' ')), names.join(QLatin1Char(' ')));
    return {};
}

/// The lines the `run` document's "warnings" array holds for `a`, in the GUI's words: every
/// Warning and Error in order; errors as "<location>: <text>", the fit's, solve's and
/// uncertainty's with their section's prefix (docs/case-file-and-cli.md, "run output").
QStringList warningLines(const core::PedestrianAnalysis& a, core::UnitSystem units,
                         bool forwardOnly)
{
    QStringList out;
    const auto word = [units](const core::Diagnostic& d) {
        return ui::diagnosticMessage(d, units);
    };
    const auto add = [&](const core::Diagnostics& ds, const QString& prefix) {
        for (const core::Diagnostic& d : ds) {
            if (d.severity == core::Severity::Error)
                out << (d.location.empty()
                            ? word(d)
                            : QString::fromStdString(d.location) + QStringLiteral(": ") + word(d));
            else if (d.severity == core::Severity::Warning)
                out << prefix + word(d);
        }
    };
    add(a.forward, {});
    if (forwardOnly)
        return out;
    if (a.fit) {
        if (a.fit->error)
            add({*a.fit->error}, {});
        if (const auto& r = a.fit->result) {
            if (r->statusDiagnostic)
                out << QStringLiteral("fit: ") + word(*r->statusDiagnostic);
            for (const core::FitParameterResult& p : r->parameters)
                if (p.determination)
                    out << QStringLiteral("fit: %1 ").arg(QString::fromStdString(p.name)) +
                               word(*p.determination);
            add(r->diagnostics, QStringLiteral("fit: "));
        }
    }
    if (a.solve)
        add(a.solve->diagnostics, QStringLiteral("solve: "));
    if (a.uncertainty)
        add(a.uncertainty->diagnostics, QStringLiteral("uncertainty: "));
    if (a.impactPoint && a.impactPoint->error)
        add({*a.impactPoint->error}, {});
    if (a.skid && a.skid->error)
        add({*a.skid->error}, {});
    return out;
}

QStringList noteTexts(const core::Diagnostics& ds, core::UnitSystem units)
{
    QStringList out;
    for (const core::Diagnostic& d : ds)
        if (d.severity == core::Severity::Note)
            out << ui::diagnosticMessage(d, units);
    return out;
}

/// The PDF's text without any white space (wrapped lines and table cells break anywhere).
QString pdfLetters(const QString& pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    if (!p.waitForFinished(30000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput())
        .remove(QRegularExpression(QStringLiteral("\\s+")));
}

/// Waits for the document's full analysis (started on open, or now).
bool fullAnalysis(ui::CaseDocument& doc)
{
    if (doc.hasFullAnalysis())
        return true;
    QSignalSpy done(&doc, &ui::CaseDocument::fullAnalysisFinished);
    if (!doc.isAnalysing() && !doc.startFullAnalysis())
        return false;
    return done.wait(120000) && doc.hasFullAnalysis();
}

} // namespace

class TestSameAnswer : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void documentEqualsCli_data();
    void documentEqualsCli();
    void fitWithoutA2EqualsCli();
    void solveEqualsCli();

private:
    QTemporaryDir m_dir;
    QString m_editedS8;
};

void TestSameAnswer::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // S8 with v_c0 raised from 49.867 to 60 ft/s: every measured distance and time is now
    // more than 10 % from the model, so the measured-vs-model checks fire. Edited in the
    // document and saved as the user would.
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(kS8, &error), qPrintable(error));
    doc.setInputValue("vc0", core::toSI(60.0, "ft/s"));
    m_editedS8 = m_dir.filePath(QStringLiteral("s8-edited.trajecta.json"));
    QVERIFY2(doc.save(m_editedS8, &error), qPrintable(error));
    int differs = 0;
    for (const core::Diagnostic& d : doc.diagnostics())
        differs += d.code == "pedestrian.measured.differs";
    QCOMPARE(differs, 4); // s_p, s_c, t_p, t_c
}

void TestSameAnswer::documentEqualsCli_data()
{
    QTest::addColumn<QString>("file");
    const QStringList files =
        QDir(kExamples).entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name);
    int pedestrian = 0;
    for (const QString& f : files) {
        const QString path = kExamples + QLatin1Char('/') + f;
        if (!readJson(path).contains(QStringLiteral("pedestrian")))
            continue;
        QTest::newRow(qPrintable(f)) << path;
        ++pedestrian;
    }
    QVERIFY(pedestrian >= 4); // S8, M6, S2a, the rider vault
    QTest::newRow("S8 edited (vc0 = 60 ft/s)") << m_editedS8;
}

void TestSameAnswer::documentEqualsCli()
{
    QFETCH(QString, file);
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(file, &error), qPrintable(error));
    const core::UnitSystem units = doc.unitSystem();
    const QJsonObject run = cliRun(file);
    const QJsonObject ped = run.value(QStringLiteral("pedestrian")).toObject();
    QVERIFY2(!ped.isEmpty(), qPrintable(file));
    const QStringList cliWarnings = strings(ped.value(QStringLiteral("warnings")));

    // The live (forward) stage after the edit: the same outputs and forward findings, where
    // the case leaves no input to its fit or solve.
    const core::PedestrianAnalysis& live = doc.forwardAnalysis();
    if (live.outputs) {
        const QString diff =
            compareOutputs(*live.outputs, ped.value(QStringLiteral("outputs")).toObject());
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
        const QStringList forward = warningLines(live, units, true);
        QCOMPARE(cliWarnings.mid(0, forward.size()), forward);
        QCOMPARE(noteTexts(live.forward, units), strings(ped.value(QStringLiteral("notes"))));
    }

    // The full analysis in the document: every output, warning and note as `run`.
    QVERIFY(fullAnalysis(doc));
    const core::PedestrianAnalysis& full = doc.analysis();
    QCOMPARE(full.outputs.has_value(), ped.contains(QStringLiteral("outputs")));
    if (full.outputs) {
        const QString diff =
            compareOutputs(*full.outputs, ped.value(QStringLiteral("outputs")).toObject());
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
    }
    QCOMPARE(warningLines(full, units, false), cliWarnings);
    QCOMPARE(noteTexts(full.forward, units), strings(ped.value(QStringLiteral("notes"))));
    // The document's own list is these findings, worded once.
    QCOMPARE(doc.diagnosticTexts().size(), static_cast<qsizetype>(full.diagnostics.size()));

    // The report of the same case lists the same warnings.
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
        QSKIP("pdftotext (poppler-utils) is needed to read the report back");
    ui::ReportOptions o;
    o.run.units = units;
    const QString base = m_dir.filePath(QFileInfo(file).completeBaseName());
    // The report as `trajecta-cli report` makes it (it analyses the case) and as the GUI
    // exports it (from the document's analysis).
    core::CaseAnalysis fromDocument;
    fromDocument.pedestrian = full;
    fromDocument.diagnostics = full.diagnostics;
    const QString own = base + QStringLiteral("-report.pdf");
    const QString gui = base + QStringLiteral("-gui.pdf");
    QVERIFY2(ui::ReportWriter(doc.caseData(), o).writePdf(own, &error), qPrintable(error));
    QVERIFY2(ui::ReportWriter(doc.caseData(), fromDocument, o).writePdf(gui, &error),
             qPrintable(error));
    for (const QString& pdf : {own, gui}) {
        const QString letters = pdfLetters(pdf);
        QVERIFY(!letters.isEmpty());
        for (const QString& w : warningLines(full, units, false)) {
            QString bare = w;
            bare.remove(QRegularExpression(QStringLiteral("\\s+")));
            QVERIFY2(letters.contains(bare),
                     qPrintable(QStringLiteral("not in %1: %2").arg(pdf, w)));
        }
    }
}

void TestSameAnswer::fitWithoutA2EqualsCli()
{
    // S8 without a2 and without its fit's explicit a2 = a0 tie: a2 follows a0 only by the
    // rule table's default, which the GUI's fit must apply as the CLI's does.
    QJsonObject c = readJson(kS8);
    QJsonObject ped = c.value(QStringLiteral("pedestrian")).toObject();
    QJsonObject inputs = ped.value(QStringLiteral("inputs")).toObject();
    inputs.remove(QStringLiteral("a2"));
    ped[QStringLiteral("inputs")] = inputs;
    QJsonObject fit = ped.value(QStringLiteral("fit")).toObject();
    fit.remove(QStringLiteral("tie"));
    ped[QStringLiteral("fit")] = fit;
    c[QStringLiteral("pedestrian")] = ped;
    const QString path = m_dir.filePath(QStringLiteral("s8-no-a2.trajecta.json"));
    QVERIFY(writeJson(path, c));

    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(path, &error), qPrintable(error));
    ui::FitPanel panel(&doc);
    bool tied = false;
    for (const core::FitTie& t : panel.problem().ties)
        tied = tied || (t.input == "a2" && t.source == "a0");
    QVERIFY(tied);
    QSignalSpy finished(&panel, &ui::FitPanel::fitFinished);
    QVERIFY(panel.runFit());
    QVERIFY(finished.wait(120000));
    QVERIFY(finished.first().first().toBool());
    const core::PedestrianFitResult& r = panel.lastResult();
    QCOMPARE(r.inputs.a2, r.inputs.a0);

    const QJsonObject cliFit = cliRun(path)
                                   .value(QStringLiteral("pedestrian"))
                                   .toObject()
                                   .value(QStringLiteral("fit"))
                                   .toObject();
    QCOMPARE(cliFit.value(QStringLiteral("status")).toString(), QStringLiteral("ok"));
    const double q = cliFit.value(QStringLiteral("Q")).toDouble(std::nan(""));
    QVERIFY2(close(r.Q, q), qPrintable(QStringLiteral("GUI Q %1, CLI Q %2").arg(r.Q).arg(q)));
    const QJsonObject params = cliFit.value(QStringLiteral("parameters")).toObject();
    QCOMPARE(static_cast<qsizetype>(r.parameters.size()), params.size());
    for (const core::FitParameterResult& p : r.parameters) {
        const QJsonObject cp = params.value(QString::fromStdString(p.name)).toObject();
        const std::string unit = cp.value(QStringLiteral("unit")).toString().toStdString();
        const double gui = core::fromSI(p.value, unit);
        const double cli = cp.value(QStringLiteral("value")).toDouble(std::nan(""));
        QVERIFY2(close(gui, cli), qPrintable(QStringLiteral("%1: GUI %2, CLI %3")
                                                 .arg(QString::fromStdString(p.name))
                                                 .arg(gui, 0, 'g', 15)
                                                 .arg(cli, 0, 'g', 15)));
    }
}

void TestSameAnswer::solveEqualsCli()
{
    // The solve panel writes the case's `solve` block; the case saved from the GUI gives the
    // CLI the same speed and the same Monte Carlo interval.
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(kS8, &error), qPrintable(error));
    ui::SolvePanel panel(&doc);
    panel.setMode(ui::SolvePanel::Mode::SpeedFromThrow);
    QSignalSpy finished(&panel, &ui::SolvePanel::solveFinished);
    QVERIFY(panel.runSolve());
    QVERIFY(finished.wait(120000));
    QVERIFY(finished.first().first().toBool());
    QVERIFY(doc.pedestrian().solve.has_value());
    const QString path = m_dir.filePath(QStringLiteral("s8-solve.trajecta.json"));
    QVERIFY2(doc.save(path, &error), qPrintable(error));

    const QJsonObject ped = cliRun(path).value(QStringLiteral("pedestrian")).toObject();
    const QJsonObject vc0 =
        ped.value(QStringLiteral("solve")).toObject().value(QStringLiteral("vc0")).toObject();
    const std::string unit = vc0.value(QStringLiteral("unit")).toString().toStdString();
    QVERIFY(close(core::fromSI(panel.solvedSpeed(), unit),
                  vc0.value(QStringLiteral("value")).toDouble(std::nan(""))));
    const auto& mc = doc.analysis().uncertainty->montecarlo;
    QVERIFY(mc.has_value());
    const QJsonObject cliMc = ped.value(QStringLiteral("uncertainty"))
                                  .toObject()
                                  .value(QStringLiteral("montecarlo"))
                                  .toObject();
    QVERIFY2(!cliMc.isEmpty(), "the CLI's uncertainty section has a Monte Carlo");
    const QString mcUnit = cliMc.value(QStringLiteral("unit")).toString();
    const auto percentile = [&](const char* key) {
        return cliMc.value(QLatin1String(key)).toDouble(std::nan(""));
    };
    QVERIFY(close(core::fromSI(mc->p05.value, mcUnit.toStdString()), percentile("p05")));
    QVERIFY(close(core::fromSI(mc->p50.value, mcUnit.toStdString()), percentile("p50")));
    QVERIFY(close(core::fromSI(mc->p95.value, mcUnit.toStdString()), percentile("p95")));
    // The panel shows that interval.
    QVERIFY2(panel.resultLabel()->text().contains(QStringLiteral("95 %")),
             qPrintable(panel.resultLabel()->text()));
}

QTEST_MAIN(TestSameAnswer)
#include "test_sameanswer.moc"
