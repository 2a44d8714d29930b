// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// CaseDocument: edits re-evaluate the model, undo/redo, slider merge, save/open round trip,
// the unit switch as a view, inline errors; the analysis is the core's (its forward stage
// after every edit, the full one on request) and its words are the core's diagnostics,
// translated and in the display units.

#include "diagnostics/text.h"
#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "pedestrian/analysis.h"
#include "pedestrian/model.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

using namespace trajecta;

namespace {
const QString kS8 = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json");
const QString kS2a = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s2a.trajecta.json");
} // namespace

class TestCaseDocument : public QObject {
    Q_OBJECT
private slots:
    void opensExample_data();
    void opensExample();
    void editReevaluates();
    void undoRedo();
    void sliderDragMergesIntoOneStep();
    void separateEditsAreSeparateSteps();
    void saveOpenRoundTrip();
    void unitSwitchKeepsValues();
    void impossibleInputNamesTheField();
    void badFileIsAnError();
    void newCaseComputes();
    void analysisIsTheCoresForwardStage();
    void warningsAreTheCoresDiagnostics();
    void unitSwitchRewordsDiagnostics();
    void diagnosticsAreTranslated();
    void argumentsAsTheCoreWritesThem();
    void fullAnalysisOnRequestAndStale();
    void caseLeavingInputsToTheFitIsAnalysedOnOpen();
};

void TestCaseDocument::opensExample_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("spFt"); // published model s_p (docs/pedestrian-throw.md)
    QTest::newRow("S8") << kS8 << 74.900;
    QTest::newRow("M6") << QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-m6.trajecta.json")
                        << 57.100;
    QTest::newRow("S2a") << kS2a << 69.100;
}

void TestCaseDocument::opensExample()
{
    QFETCH(QString, file);
    QFETCH(double, spFt);
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(file, &error), qPrintable(error));
    QVERIFY(doc.isValid());
    QVERIFY(!doc.isModified());
    // Inputs are published to three decimals: agreement to about 0.03 ft.
    QVERIFY(std::abs(core::fromSI(doc.outputs().sp, "ft") - spFt) < 0.03);
}

void TestCaseDocument::editReevaluates()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    QSignalSpy evaluated(&doc, &ui::CaseDocument::evaluated);
    QSignalSpy changed(&doc, &ui::CaseDocument::inputChanged);
    const double before = doc.outputs().sp;
    const double v = core::toSI(60.0, "ft/s");
    doc.setInputValue("vc0", v);
    QCOMPARE(evaluated.count(), 1);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.first().first().toString(), QStringLiteral("vc0"));
    QCOMPARE(doc.inputSI("vc0"), v);
    QVERIFY(doc.outputs().sp > before);
    // The document's outputs are the model's at the new inputs.
    core::PedestrianInputs in = doc.pedestrian().modelInputs();
    const core::PedestrianOutputs direct = core::evaluatePedestrianChecked(in, doc.impactType());
    QCOMPARE(doc.outputs().sp, direct.sp);
    QCOMPARE(doc.outputs().d, direct.d);
    QVERIFY(doc.isModified());
    // The unit written in the file stays the user's.
    QCOMPARE(QString::fromStdString(doc.input("vc0")->value.unit), QStringLiteral("ft/s"));
}

void TestCaseDocument::undoRedo()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    const double vc0 = doc.inputSI("vc0");
    const double sp = doc.outputs().sp;
    doc.setInputValue("vc0", vc0 * 1.1);
    doc.setImpactType(core::ImpactType::ForwardProjection);
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.impactType(), core::ImpactType::Wrap);
    doc.undoStack()->undo();
    QCOMPARE(doc.inputSI("vc0"), vc0);
    QCOMPARE(doc.outputs().sp, sp);
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    QCOMPARE(doc.inputSI("vc0"), vc0 * 1.1);
    QVERIFY(doc.outputs().sp > sp);
    QVERIFY(doc.isModified());
}

void TestCaseDocument::sliderDragMergesIntoOneStep()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    const double h = doc.inputSI("h");
    doc.beginInteractiveEdit();
    for (int i = 1; i <= 20; ++i)
        doc.setInputValue("h", h + 0.01 * i);
    doc.endInteractiveEdit();
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.inputSI("h"), h + 0.2);
    doc.undoStack()->undo();
    QCOMPARE(doc.inputSI("h"), h);
    // A second drag is a second step.
    doc.undoStack()->redo();
    doc.beginInteractiveEdit();
    doc.setInputValue("h", h + 0.3);
    doc.endInteractiveEdit();
    QCOMPARE(doc.undoStack()->count(), 2);
}

void TestCaseDocument::separateEditsAreSeparateSteps()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    const double h = doc.inputSI("h");
    doc.setInputValue("h", h + 0.1);
    doc.setInputValue("h", h + 0.2);
    QCOMPARE(doc.undoStack()->count(), 2);
    // An edit to the same value is no step at all.
    doc.setInputValue("h", h + 0.2);
    QCOMPARE(doc.undoStack()->count(), 2);
}

void TestCaseDocument::saveOpenRoundTrip()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("round.trajecta.json"));
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    doc.setInputValue("vc0", core::toSI(52.5, "ft/s"));
    core::UncertainQuantity s0 = *doc.input("s0");
    s0.distribution = core::Distribution::Range;
    s0.lo = core::Quantity::fromSI(core::toSI(6.0, "ft"), core::Dimension::Length, "ft");
    s0.hi = core::Quantity::fromSI(core::toSI(8.0, "ft"), core::Dimension::Length, "ft");
    doc.setInput("s0", s0);
    core::UncertainQuantity d;
    d.value = core::Quantity::fromSI(core::toSI(-23.0, "ft"), core::Dimension::Length, "ft");
    doc.setMeasured("d", d);
    doc.setImpactType(core::ImpactType::ForwardProjection);
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.filePath(), path);

    ui::CaseDocument back;
    QVERIFY2(back.open(path, &error), qPrintable(error));
    QCOMPARE(back.impactType(), core::ImpactType::ForwardProjection);
    for (const auto& info : core::pedestrianInputInfo()) {
        QCOMPARE(back.inputSI(info.name), doc.inputSI(info.name));
        const auto a = doc.input(info.name), b = back.input(info.name);
        QCOMPARE(a.has_value(), b.has_value());
        if (a) {
            QCOMPARE(static_cast<int>(b->distribution), static_cast<int>(a->distribution));
            QCOMPARE(b->lowerSI(), a->lowerSI());
            QCOMPARE(b->upperSI(), a->upperSI());
            QCOMPARE(b->value.unit, a->value.unit);
        }
    }
    QCOMPARE(back.pedestrian().measured.size(), doc.pedestrian().measured.size());
    QCOMPARE(back.measured("d")->si(), d.si());
    QVERIFY(back.pedestrian().fit.has_value());
    QCOMPARE(back.pedestrian().fit->free.size(), doc.pedestrian().fit->free.size());
    QCOMPARE(back.outputs().sp, doc.outputs().sp);
    QCOMPARE(QString::fromStdString(back.caseData().title),
             QString::fromStdString(doc.caseData().title));
}

void TestCaseDocument::unitSwitchKeepsValues()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    QSignalSpy units(&doc, &ui::CaseDocument::unitSystemChanged);
    const core::PedestrianOutputs before = doc.outputs();
    const double vc0 = doc.inputSI("vc0");
    doc.setUnitSystem(core::UnitSystem::Metric);
    QCOMPARE(units.count(), 1);
    QCOMPARE(doc.unitSystem(), core::UnitSystem::Metric);
    QCOMPARE(doc.inputSI("vc0"), vc0);
    QCOMPARE(doc.outputs().sp, before.sp);
    QCOMPARE(doc.outputs().tc, before.tc);
    QCOMPARE(doc.undoStack()->count(), 0);
    // The file keeps the units each value was written in.
    QCOMPARE(QString::fromStdString(doc.input("vc0")->value.unit), QStringLiteral("ft/s"));
}

void TestCaseDocument::impossibleInputNamesTheField()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    // 30 m of contact at 0.719 g: the vehicle stops before separation.
    doc.setInputValue("s0", 30.0);
    QVERIFY(!doc.isValid());
    QCOMPARE(doc.errorField(), QStringLiteral("vc0"));
    QVERIFY(doc.errorMessage().contains(QStringLiteral("stops before separation")));
    doc.undoStack()->undo();
    QVERIFY(doc.isValid());
    QVERIFY(doc.errorField().isEmpty());
}

void TestCaseDocument::badFileIsAnError()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.trajecta.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"trajecta": 1, "pedestrian": {"impact": "wrap", "inputs": {"h": "3 furlongs"}}})");
    f.close();
    ui::CaseDocument doc;
    QString error;
    QVERIFY(!doc.open(path, &error));
    QVERIFY2(error.contains(QStringLiteral("/pedestrian/inputs/h")), qPrintable(error));
    // The document still holds a usable case.
    QVERIFY(doc.pedestrian().inputs.size() > 0);
}

void TestCaseDocument::newCaseComputes()
{
    ui::CaseDocument doc;
    doc.newCase();
    QVERIFY2(doc.isValid(), qPrintable(doc.errorMessage()));
    QVERIFY(doc.outputs().sp > 0.0);
    QVERIFY(doc.filePath().isEmpty());
    QVERIFY(!doc.isModified());
}

void TestCaseDocument::analysisIsTheCoresForwardStage()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    doc.setInputValue("vc0", core::toSI(55.0, "ft/s"));
    core::AnalysisOptions o;
    o.stages = core::AnalysisStages::Forward;
    const core::PedestrianAnalysis direct = core::analysePedestrian(doc.pedestrian(), o);
    const core::PedestrianAnalysis& a = doc.analysis();
    QCOMPARE(a.stages, core::AnalysisStages::Forward);
    QVERIFY(!doc.hasFullAnalysis());
    QVERIFY(a.outputs && direct.outputs);
    QCOMPARE(a.outputs->sp, direct.outputs->sp);
    QCOMPARE(doc.outputs().tc, direct.outputs->tc);
    QCOMPARE(doc.inputs().vc0, direct.inputs->vc0);
    QVERIFY(a.diagnostics == direct.diagnostics);
    // The fit is posed by the core from the case (with the case's a2 = a0 tie).
    QVERIFY(a.fit && a.fit->problem && !a.fit->result);
    QCOMPARE(a.fit->problem->free.size(), size_t(4));
}

void TestCaseDocument::warningsAreTheCoresDiagnostics()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    QVERIFY(doc.warnings().isEmpty()); // the published S8 inputs fit their evidence
    // 60 ft/s: s_p, s_c, t_p and t_c all miss the evidence by more than 10 %.
    doc.setInputValue("vc0", core::toSI(60.0, "ft/s"));
    QStringList differs;
    const core::Diagnostics& d = doc.diagnostics();
    QCOMPARE(doc.diagnosticTexts().size(), static_cast<qsizetype>(d.size()));
    for (std::size_t i = 0; i < d.size(); ++i) {
        QCOMPARE(doc.diagnosticTexts().at(static_cast<qsizetype>(i)),
                 ui::diagnosticMessage(d[i], doc.unitSystem()));
        if (d[i].code == "pedestrian.measured.differs") {
            QCOMPARE(d[i].severity, core::Severity::Warning);
            differs << QString::fromStdString(d[i].location);
        }
    }
    differs.sort();
    QCOMPARE(differs, QStringList({"/pedestrian/measured/sc", "/pedestrian/measured/sp",
                                   "/pedestrian/measured/tc", "/pedestrian/measured/tp"}));
    QCOMPARE(doc.warnings().size(), 4);
    QVERIFY2(doc.warnings().first().startsWith(QStringLiteral("measured ")),
             qPrintable(doc.warnings().first()));
    // The method note is a note, not a warning.
    QCOMPARE(doc.notes().size(), 1);
    QVERIFY(doc.errors().isEmpty());
    doc.undoStack()->undo();
    QVERIFY(doc.warnings().isEmpty());
}

void TestCaseDocument::unitSwitchRewordsDiagnostics()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    doc.setInputValue("vc0", core::toSI(60.0, "ft/s"));
    const QString imperial = doc.warnings().join(QLatin1Char('\n'));
    QVERIFY(imperial.contains(QStringLiteral(" ft ")));
    const quint64 evaluations = doc.evaluationCount();
    doc.setUnitSystem(core::UnitSystem::Metric);
    QCOMPARE(doc.evaluationCount(), evaluations); // a view: nothing is recomputed
    const QString metric = doc.warnings().join(QLatin1Char('\n'));
    QVERIFY2(!metric.contains(QStringLiteral(" ft")), qPrintable(metric));
    // 74.9 ft measured = 22.83 m.
    QVERIFY2(metric.contains(QStringLiteral("22.83 m")), qPrintable(metric));
}

namespace {
/// A translator with one German sentence for the catalogue's "measured differs" template.
class GermanDiagnostics : public QTranslator {
public:
    QString translate(const char* context, const char* source, const char* = nullptr,
                      int = -1) const override
    {
        if (qstrcmp(context, "Diagnostic") == 0 &&
            QByteArray(source).startsWith("measured {symbol} = {measured} differs"))
            return QStringLiteral("gemessenes {symbol} = {measured} weicht vom Modellwert "
                                  "{model} um mehr als 10 % ab");
        return {};
    }
    bool isEmpty() const override { return false; }
};
} // namespace

void TestCaseDocument::diagnosticsAreTranslated()
{
    GermanDiagnostics german;
    QVERIFY(QCoreApplication::installTranslator(&german));
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    doc.setInputValue("vc0", core::toSI(60.0, "ft/s"));
    QCoreApplication::removeTranslator(&german);
    bool found = false;
    for (const QString& w : doc.warnings())
        found = found || w.startsWith(QStringLiteral("gemessenes s_p = 74.9 ft weicht vom "
                                                     "Modellwert "));
    QVERIFY2(found, qPrintable(doc.warnings().join(QLatin1Char('\n'))));
    // An argument keeps its kind: a plain number is no quantity.
    core::Diagnostic d{"pedestrian.input.ratio",
                       core::Severity::Warning,
                       "/pedestrian/inputs/mu",
                       {core::DiagnosticArg::number("ratio", 1.25),
                        core::DiagnosticArg::number("lo", 0.5),
                        core::DiagnosticArg::number("hi", 1.0)}};
    QCOMPARE(ui::diagnosticMessage(d, core::UnitSystem::Metric),
             QStringLiteral("mu/fp = 1.25 is outside the published 0.5 to 1"));
    QCOMPARE(ui::diagnosticInput(d), QStringLiteral("mu"));
}

void TestCaseDocument::argumentsAsTheCoreWritesThem()
{
    // In the C locale the GUI writes every kind of argument with the digits the command
    // line writes (the same-answer test compares whole sentences).
    using A = core::DiagnosticArg;
    using D = core::Dimension;
    const A fixedFt = A::quantity("x", core::toSI(2.9902, "ft"), D::Length).fixed(2);
    const A fixedMs = A::quantity("t", 0.1, D::Time).fixed(0, "ms");
    const std::vector<A> args{
        A::quantity("v", core::toSI(49.867, "ft/s"), D::Speed),
        A::quantity("v", core::toSI(36.8, "mph"), D::Speed, core::SpeedStyle::Road),
        A::quantity("x", core::toSI(12.3, "ft"), D::Length),
        A::quantity("x", -1e-9, D::Length),
        A::quantity("x", 0.0, D::Length),
        A::quantity("f", 1e-308, D::None),
        fixedFt,
        fixedMs,
        A::quantity("a", core::toSI(15.996, "deg"), D::Angle),
        A::quantity("m", core::toSI(86.871, "slug"), D::Mass),
        A::number("w", 0.548),
        A::number("w", 1.0),
        A::number("w", 1e-7),
        A::number("w", 0.25).fixed(2),
        A::count("n", 10000),
        A::textArg("s", "wrap")};
    for (const core::UnitSystem u : {core::UnitSystem::Imperial, core::UnitSystem::Metric})
        for (const A& a : args)
            QCOMPARE(ui::diagnosticArgument(a, u),
                     QString::fromStdString(core::diagnosticArgText(a, u)));
    QCOMPARE(ui::diagnosticArgument(fixedFt, core::UnitSystem::Imperial),
             QStringLiteral("2.99 ft"));
    QCOMPARE(ui::diagnosticArgument(fixedMs, core::UnitSystem::Metric), QStringLiteral("100 ms"));
    // In German the decimal comma; never a group separator.
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    QCOMPARE(ui::diagnosticArgument(A::number("w", 0.548), core::UnitSystem::SI),
             QStringLiteral("0,548"));
    QCOMPARE(ui::diagnosticArgument(A::quantity("x", 1234.5, D::Length), core::UnitSystem::SI),
             QStringLiteral("1234,5 m"));
    QCOMPARE(ui::diagnosticArgument(A::count("n", 10000), core::UnitSystem::SI),
             QStringLiteral("10000"));
    QLocale::setDefault(before);
}

void TestCaseDocument::fullAnalysisOnRequestAndStale()
{
    ui::CaseDocument doc;
    QVERIFY(doc.open(kS8, nullptr));
    QSignalSpy finished(&doc, &ui::CaseDocument::fullAnalysisFinished);
    QSignalSpy evaluated(&doc, &ui::CaseDocument::evaluated);
    QVERIFY(doc.startFullAnalysis());
    QVERIFY(doc.isAnalysing());
    QVERIFY(!doc.startFullAnalysis()); // one at a time
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    QCOMPARE(evaluated.count(), 1);
    QVERIFY(doc.hasFullAnalysis());
    QCOMPARE(doc.analysis().stages, core::AnalysisStages::Full);
    QVERIFY(doc.analysis().fit->result.has_value());
    QVERIFY(doc.analysis().uncertainty.has_value()); // S8's inputs are uncertain
    // The fit's findings are now among the document's.
    bool fitFinding = false;
    for (const core::Diagnostic& d : doc.diagnostics())
        fitFinding = fitFinding || d.code.rfind("pedestrian.fit.", 0) == 0;
    QVERIFY(fitFinding);
    // An edit makes it stale: the document is back to the edit's forward stage.
    doc.setInputValue("h", doc.inputSI("h") + 0.01);
    QVERIFY(!doc.hasFullAnalysis());
    QCOMPARE(doc.analysis().stages, core::AnalysisStages::Forward);
    QVERIFY(doc.lastFullAnalysis() != nullptr);
    // A result that arrives after an edit is kept but is not the document's analysis.
    QVERIFY(doc.startFullAnalysis());
    doc.setInputValue("h", doc.inputSI("h") + 0.01);
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.last().first().toBool(), false);
    QVERIFY(!doc.hasFullAnalysis());
}

void TestCaseDocument::caseLeavingInputsToTheFitIsAnalysedOnOpen()
{
    // The rider-vault example leaves vc0 and fp to its fit: the forward outputs exist only
    // after the fit, so the document runs the full analysis on open, as `run` does.
    ui::CaseDocument doc;
    QSignalSpy finished(&doc, &ui::CaseDocument::fullAnalysisFinished);
    QVERIFY(
        doc.open(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/rider-vault-2017.trajecta.json"), nullptr));
    QVERIFY(!doc.forwardAnalysis().outputs);
    QVERIFY(!doc.isValid());
    QVERIFY(!doc.errorMessage().isEmpty());
    QVERIFY(doc.isAnalysing());
    QVERIFY(finished.wait(60000));
    QVERIFY(doc.isValid());
    QCOMPARE(doc.analysis().inputSource("vc0"), core::InputSource::Fit);
    QCOMPARE(doc.inputSI("vc0"), doc.analysis().fit->result->inputs.vc0);
    // The published 53.9 ft/s (docs/pedestrian-throw.md, rider vault).
    QVERIFY(std::abs(core::fromSI(doc.inputSI("vc0"), "ft/s") - 53.9) < 0.5);
}

QTEST_MAIN(TestCaseDocument)
#include "test_casedocument.moc"
