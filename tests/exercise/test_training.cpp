// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Student mode in the desktop application (docs/exercises.md): Help > Training Gallery lists
// the bundled exercises; opening one gives the document the student's case, so that no
// widget of the window shows a hidden value or a truth before Reveal; the task panel checks,
// hints, reveals and exports the score.
#include "exercise/secretsearch.h"

#include "document/casedocument.h"
#include "edr/edrmontecarlopanel.h"
#include "edr/edrresultspanel.h"
#include "edr/edrworkspace.h"
#include "edr/pulseimportdialog.h"
#include "mainwindow.h"
#include "panels/parameterpanel.h"
#include "panels/quantityrow.h"
#include "report/reportwriter.h"
#include "training/taskpanel.h"
#include "training/traininggallery.h"
#include "views/histogramview.h"
#include "views/sceneview.h"
#include "views/throwplot.h"
#include "render/evidencescenefigure.h"
#include "render/histogramfigure.h"
#include "render/throwplotfigure.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

namespace core = trajecta::core;
namespace ui = trajecta::ui;
using trajecta::testing::foundForm;
using trajecta::testing::Secret;
using trajecta::testing::secretsOf;

namespace {

/// Every text the window shows: labels, fields, buttons, window titles, and each cell of
/// every item view (display text and tooltip).
QByteArray windowTexts(QWidget* window)
{
    QStringList texts{window->windowTitle()};
    for (QWidget* w : window->findChildren<QWidget*>()) {
        if (!w->isVisible())
            continue;
        if (auto* l = qobject_cast<QLabel*>(w))
            texts << l->text();
        else if (auto* e = qobject_cast<QLineEdit*>(w))
            texts << e->text();
        else if (auto* b = qobject_cast<QAbstractButton*>(w))
            texts << b->text();
        texts << w->toolTip() << w->windowTitle();
        if (auto* v = qobject_cast<QAbstractItemView*>(w); v && v->model()) {
            const QAbstractItemModel* m = v->model();
            for (int r = 0; r < m->rowCount(); ++r)
                for (int c = 0; c < m->columnCount(); ++c)
                    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
                        texts << m->data(m->index(r, c), role).toString();
        }
    }
    return texts.join('\n').toUtf8();
}

/// Every text of every widget of `window`, shown or not (a tab or dock behind another),
/// with the item views' cells and the histograms' keys.
QByteArray allTexts(QWidget* window)
{
    QStringList texts;
    for (QWidget* w : window->findChildren<QWidget*>()) {
        if (auto* l = qobject_cast<QLabel*>(w))
            texts << l->text();
        else if (auto* e = qobject_cast<QLineEdit*>(w))
            texts << e->text();
        else if (auto* b = qobject_cast<QAbstractButton*>(w))
            texts << b->text();
        texts << w->toolTip() << w->windowTitle() << w->accessibleName();
        if (auto* v = qobject_cast<QAbstractItemView*>(w); v && v->model()) {
            const QAbstractItemModel* m = v->model();
            for (int r = 0; r < m->rowCount(); ++r)
                for (int c = 0; c < m->columnCount(); ++c)
                    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
                        texts << m->data(m->index(r, c), role).toString();
        }
        if (auto* h = qobject_cast<ui::HistogramView*>(w))
            texts << h->histogramFigure()->keyTexts();
    }
    return texts.join('\n').toUtf8();
}

/// The first expected answer of `e` shown in `texts` (in any unit of its dimension), as
/// "task: form", or "".
QString shownAnswer(const core::Exercise& e, const std::vector<double>& expected,
                    const QByteArray& texts)
{
    for (std::size_t i = 0; i < e.spec.tasks.size(); ++i) {
        const QString found = foundForm(texts, expected[i], e.spec.tasks[i].ask.dimension);
        if (!found.isEmpty())
            return QString::fromStdString(e.spec.tasks[i].id) + ": " + found;
    }
    return {};
}

/// The text of the report the window exports (File > Export Report), by pdftotext.
QByteArray reportText(ui::MainWindow& window, const QTemporaryDir& dir)
{
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    QString error;
    if (!window.exportReport(pdf, &error))
        qFatal("report: %s", qPrintable(error));
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-raw"), pdf, QStringLiteral("-")});
    p.waitForFinished(60000);
    return p.readAllStandardOutput().simplified();
}

bool isEdrExercise(const core::Exercise& e)
{
    for (const auto& t : e.spec.tasks)
        if (t.ask.kind == core::ExerciseAsk::Kind::Edr)
            return true;
    return false;
}

const core::Exercise& exerciseNamed(const std::vector<core::Exercise>& all, const char* title)
{
    for (const auto& e : all)
        if (e.spec.title.find(title) != std::string::npos)
            return e;
    qFatal("no exercise titled %s", title);
}

} // namespace

class TestTraining : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void galleryListsTheBundledExercises();
    void studentModeHidesTheSecrets();
    void taskPanelChecksHintsRevealsAndExports();
    void trainerSaveKeepsTheBlock();
    void edrStudentModeConcealsTheAnswers();
    void pulseImportLeavesTheEndToTheStudent();
    void revealMarksThePlots();
    void reportHasTheWorkAndNoSecret();
};

void TestTraining::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestTraining::galleryListsTheBundledExercises()
{
    QString error;
    const std::vector<core::Exercise> all = ui::bundledExercises(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(all.size() >= 10);
    ui::TrainingGallery gallery(all);
    QCOMPARE(gallery.cards()->count(), int(all.size()));
    const QString card = gallery.cards()->item(0)->text();
    QVERIFY(card.contains(QString::fromStdString(all[0].spec.title)));
    // The topic as its label ("Impact speed from the throw distance"), not its key.
    QVERIFY(card.contains(ui::topicText(all[0].spec.topic)));
    QVERIFY(gallery.chosen() && gallery.chosen()->spec.title == all[0].spec.title);
}

void TestTraining::studentModeHidesTheSecrets()
{
    const std::vector<core::Exercise> all = ui::bundledExercises();
    // Every exercise: the hidden inputs show "?" and are locked, their published ranges
    // (whose ends are the ARC-CSI tests' own fitted values) are not shown, and the document
    // does not run the solve or fit that would find them.
    for (const core::Exercise& e : all) {
        ui::MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QString error;
        QVERIFY2(ui::startStudentMode(&window, window.document(), e, &error), qPrintable(error));
        QCoreApplication::processEvents();
        for (const auto& name : e.spec.hidden)
            QVERIFY(!window.document()->caseData().pedestrian->inputs.count(name));
        QVERIFY(window.findChild<ui::TaskPanel*>());
        QVERIFY(window.document()->isStudentMode());
        QVERIFY(!window.document()->isAnalysing() && !window.document()->hasFullAnalysis());
        QCOMPARE(window.document()->hiddenInputs(), e.spec.hidden);
        for (const auto& name : e.spec.hidden) {
            const ui::QuantityRow* row = window.findChild<ui::ParameterPanel*>()->inputRow(name);
            QVERIFY(row && row->isConcealed());
            QCOMPARE(row->spinBox()->text(), QStringLiteral("?"));
            QVERIFY(!row->spinBox()->isEnabled());
        }
        const QByteArray texts = windowTexts(&window);
        for (const Secret& s : secretsOf(e)) {
            const QString found = foundForm(texts, s.si, s.dimension);
            if (!found.isEmpty())
                for (const QByteArray& line : texts.split('\n'))
                    if (line.contains(found.toUtf8()))
                        qWarning("%s", line.constData());
            QVERIFY2(found.isEmpty(),
                     qPrintable(QString::fromStdString(e.spec.title + ": " + s.what) +
                                " shown as " + found));
        }
        // Without the hidden inputs the scene shows the measured evidence, not the model's
        // "cannot be evaluated", and none of its texts gives a secret away.
        if (window.document()->caseData().pedestrian && !window.document()->isValid()) {
            auto* scene = window.findChild<ui::SceneView*>();
            QVERIFY(scene && scene->showsEvidence());
            const QStringList sceneTexts = scene->evidenceFigure()->texts();
            QVERIFY(!sceneTexts.isEmpty());
            const QByteArray joined = sceneTexts.join('\n').toUtf8();
            for (const Secret& s : secretsOf(e))
                QVERIFY2(foundForm(joined, s.si, s.dimension).isEmpty(),
                         qPrintable(QString::fromStdString(e.spec.title + ": scene shows " +
                                                           s.what)));
            // Export Figure writes what is on screen: the evidence, not the scene's "The
            // model cannot be evaluated".
            QCOMPARE(scene->shownFigure(),
                     static_cast<const trajecta::render::Figure*>(scene->evidenceFigure()));
            QTemporaryDir dir;
            const QString svg = dir.filePath(QStringLiteral("scene.svg"));
            QVERIFY2(scene->exportFigure(svg, &error), qPrintable(error));
            QFile file(svg);
            QVERIFY(file.open(QIODevice::ReadOnly));
            // The SVG's texts in drawing order (a label may be drawn in pieces: "τ_", "c = 2.1 s").
            QString drawn;
            static const QRegularExpression text(QStringLiteral(">([^<]*)</text>"));
            for (auto it = text.globalMatch(QString::fromUtf8(file.readAll())); it.hasNext();)
                drawn += it.next().captured(1);
            for (const QString& t : sceneTexts)
                QVERIFY2(drawn.contains(t.toHtmlEscaped()),
                         qPrintable(QString::fromStdString(e.spec.title) + ": no " + t));
            QVERIFY2(!drawn.contains(QStringLiteral("cannot be evaluated")),
                     qPrintable(QString::fromStdString(e.spec.title)));
        }
        // Discard without the close prompt.
        while (window.document()->undoStack()->canUndo())
            window.document()->undoStack()->undo();
    }
}

void TestTraining::taskPanelChecksHintsRevealsAndExports()
{
    const std::vector<core::Exercise> all = ui::bundledExercises();
    const core::Exercise& e = exerciseNamed(all, "test M6 from the throw distance");
    ui::TaskPanel panel(e);
    panel.show();
    const double expected = core::expectedAnswers(e).at(0);
    panel.answerField(0)->setText("fast");
    panel.check(0);
    QVERIFY(panel.feedback(0)->text().contains("answer 'speed'"));
    panel.answerField(0)->setText(QString::number(core::fromSI(1.5 * expected, "mph")) + " mph");
    panel.check(0);
    QVERIFY(!panel.feedback(0)->text().contains("Correct"));
    panel.answerField(0)->setText(QString::number(core::fromSI(expected, "km/h")) + " km/h");
    panel.check(0);
    QCOMPARE(panel.feedback(0)->text(), QStringLiteral("Correct."));
    panel.hint(0);
    QVERIFY(windowTexts(&panel).contains(QByteArray::fromStdString(e.spec.tasks[0].hints[0])));
    // Before Reveal the truth is nowhere; after it, the truth and its source are shown.
    const Secret truth = secretsOf(e).back();
    QVERIFY(foundForm(windowTexts(&panel), truth.si, truth.dimension).isEmpty());
    QSignalSpy revealed(&panel, &ui::TaskPanel::revealed);
    panel.reveal(0);
    QCOMPARE(revealed.count(), 1);
    QVERIFY(!foundForm(windowTexts(&panel), truth.si, truth.dimension).isEmpty());
    QVERIFY(panel.feedback(0)->text().contains("ARC-CSI"));

    QTemporaryDir dir;
    const QString path = dir.filePath("score.json");
    QString error;
    QVERIFY2(panel.exportScore(path, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto doc = nlohmann::json::parse(f.readAll().toStdString());
    QCOMPARE(doc["score"]["correct"].get<int>(), 1);
    QVERIFY(doc["tasks"][0]["correct"].get<bool>());

    // A student's copy cannot be graded here either.
    ui::TaskPanel student(core::stripExercise(e));
    student.answerField(0)->setText("31 mph");
    student.check(0);
    QVERIFY(student.feedback(0)->text().contains("trainer's copy"));
}

void TestTraining::trainerSaveKeepsTheBlock()
{
    // A trainer opens an exercise file as a case, edits it and saves: the exercise block
    // is written back byte for byte, and the file is still the exercise, graded as before.
    QTemporaryDir dir;
    for (const char* name : {"m6-throw-distance", "iptm-pulse-end"}) {
        const QString source =
            QStringLiteral(TRAJECTA_SOURCE_DIR "/resources/exercises/%1.trajecta.json").arg(name);
        QFile in(source);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray original = in.readAll();
        const QByteArray block = original.mid(original.indexOf("\n  \"exercise\": {"));
        ui::CaseDocument doc;
        QString error;
        QVERIFY2(doc.open(source, &error), qPrintable(error));
        QVERIFY(!doc.isStudentMode() && doc.hiddenInputs().empty());
        doc.setDetails({QStringLiteral("Edited exercise"), QStringLiteral("A. Trainer"), {},
                        QStringLiteral("2026-12-16"), QString()});
        const QString saved = dir.filePath(QStringLiteral("%1.trajecta.json").arg(name));
        QVERIFY2(doc.save(saved, &error), qPrintable(error));
        QFile out(saved);
        QVERIFY(out.open(QIODevice::ReadOnly));
        const QByteArray bytes = out.readAll();
        QVERIFY(bytes.contains("A. Trainer"));
        QVERIFY2(bytes.endsWith(block), bytes.right(200).constData());
        const core::Exercise before = core::readExerciseFile(source.toStdString());
        const core::Exercise after = core::readExerciseFile(saved.toStdString());
        QCOMPARE(after.c.title, std::string("Edited exercise"));
        QCOMPARE(core::expectedAnswers(after), core::expectedAnswers(before));
    }
}

void TestTraining::edrStudentModeConcealsTheAnswers()
{
    // Every EDR exercise: on open, no task's expected answer (in any unit, 1 to 3 decimals)
    // nor truth is in any widget, shown or behind another tab; the results panel offers
    // Compute Results, after which the answers are there (the search can find them).
    int exercises = 0;
    for (const core::Exercise& e : ui::bundledExercises()) {
        if (!isEdrExercise(e))
            continue;
        ++exercises;
        const std::vector<double> expected = core::expectedAnswers(e);
        ui::MainWindow window;
        window.resize(1366, 738);
        window.show();
        QString error;
        QVERIFY2(ui::startStudentMode(&window, window.document(), e, &error), qPrintable(error));
        window.workspaces()->setCurrentIndex(1);
        QCoreApplication::processEvents();
        ui::EdrWorkspace* edr = window.edrWorkspace();
        QVERIFY(edr->isConcealed());
        QVERIFY(edr->results()->isConcealed() && edr->monteCarlo()->isConcealed());
        QVERIFY(edr->results()->computeButton()->isVisible());
        QCOMPARE(edr->results()->table()->rowCount(), 0);
        QVERIFY(edr->monteCarlo()->summaryView()->summaryFigure()->referenceMarks().empty());
        // Every recorder in the editor, as the student may pick it.
        for (int k = 0; k < int(window.document()->edr()->recorders.size()); ++k) {
            edr->selectRecorder(k);
            const QByteArray texts = allTexts(&window);
            const QString shown = shownAnswer(e, expected, texts);
            QVERIFY2(shown.isEmpty(),
                     qPrintable(QString::fromStdString(e.spec.title) + " shows " + shown));
            for (const Secret& s : secretsOf(e))
                QVERIFY2(foundForm(texts, s.si, s.dimension).isEmpty(), s.what.c_str());
        }
        edr->selectRecorder(0);
        QTest::mouseClick(edr->results()->computeButton(), Qt::LeftButton);
        QVERIFY(!edr->isConcealed() && !edr->results()->isConcealed());
        QVERIFY(edr->results()->table()->rowCount() > 0);
        QVERIFY2(!shownAnswer(e, expected, allTexts(&window)).isEmpty(),
                 e.spec.title.c_str());
        if (exercises == 1) {
            // The window rebuilt for a language switch keeps them shown.
            QEvent change(QEvent::LanguageChange);
            QCoreApplication::sendEvent(&window, &change);
            QTRY_VERIFY(window.edrWorkspace() != edr);
            edr = window.edrWorkspace();
            QVERIFY(!edr->isConcealed() && edr->results()->table()->rowCount() > 0);
        }
        // A case opened anew conceals them again.
        window.document()->undoStack()->clear();
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        QVERIFY(edr->isConcealed());
        QVERIFY(shownAnswer(e, expected, allTexts(&window)).isEmpty());
    }
    QCOMPARE(exercises, 4);
}

void TestTraining::pulseImportLeavesTheEndToTheStudent()
{
    // The pulse-end exercise: the import's marker starts at the last row, not at the
    // automatic end (the answer, 100 ms for recorder A), and says it is the student's choice.
    const std::vector<core::Exercise> all = ui::bundledExercises();
    const core::Exercise& e = exerciseNamed(all, "the end of the crash pulse");
    const double end = core::expectedAnswers(e).at(0);
    QFile csv(QStringLiteral(TRAJECTA_SOURCE_DIR "/resources/exercises/iptm2018-test3-edr-A.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QString table = QString::fromUtf8(csv.readAll());
    const core::EdrRecorder& recorder = e.c.edr->recorders.at(0).recorder;
    for (bool conceal : {true, false}) {
        ui::PulseImportDialog dialog(recorder, core::UnitSystem::Imperial);
        dialog.setConcealAutomaticEnd(conceal);
        dialog.setText(table, QStringLiteral("A.csv"));
        QVERIFY(dialog.pulse());
        const std::size_t last = dialog.pulse()->samples().size() - 1;
        QCOMPARE(dialog.endIndex(), conceal ? last : dialog.pulse()->automaticEndIndex());
        const QByteArray texts = allTexts(&dialog);
        const QString found = foundForm(texts, end, core::Dimension::Time);
        if (conceal && !found.isEmpty())
            for (const QByteArray& line : texts.split('\n'))
                if (line.contains(found.toUtf8()))
                    qWarning("%s", line.constData());
        QCOMPARE(found.isEmpty(), conceal);
    }
}

void TestTraining::revealMarksThePlots()
{
    // Pedestrian: Reveal marks the expected speed and the measured truth on the throw plot
    // (drawn: the figure's pixels change at the expected speed's x); none before.
    const std::vector<core::Exercise> all = ui::bundledExercises();
    {
        const core::Exercise& e = exerciseNamed(all, "test M6 from the throw distance");
        ui::MainWindow window;
        window.resize(1366, 738);
        window.show();
        QString error;
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        QCoreApplication::processEvents();
        auto* plot = window.findChild<ui::ThrowPlot*>();
        auto* panel = window.findChild<ui::TaskPanel*>();
        QVERIFY(plot && panel);
        QVERIFY(plot->throwFigure()->referenceMarks().empty());
        const auto render = [plot] {
            QImage image(600, 400, QImage::Format_ARGB32);
            QPainter p(&image);
            const_cast<trajecta::render::ThrowPlotFigure*>(plot->throwFigure())
                ->paint(&p, QRectF(0, 0, 600, 400));
            return image;
        };
        const QImage before = render();
        panel->reveal(0);
        QVERIFY(panel->isRevealed(0));
        const auto& marks = plot->throwFigure()->referenceMarks();
        QCOMPARE(marks.size(), std::size_t(2));
        const double expected = core::expectedAnswers(e).at(0);
        QCOMPARE(marks[0].kind, trajecta::render::ReferenceMark::Kind::Expected);
        QCOMPARE(marks[0].si, expected);
        QCOMPARE(marks[1].kind, trajecta::render::ReferenceMark::Kind::Truth);
        QCOMPARE(marks[1].si, e.spec.tasks[0].truth->value.si);
        QVERIFY(marks[1].label.contains("measured"));
        const QImage after = render();
        const int x = qRound(plot->throwFigure()->toPixel(expected, 0.0).x());
        const QRectF area = plot->throwFigure()->plotArea();
        int changed = 0;
        for (int y = int(area.top()); y < int(area.bottom()); ++y)
            changed += before.pixel(x, y) != after.pixel(x, y);
        QVERIFY2(changed > area.height() / 2,
                 qPrintable(QStringLiteral("%1 at x %2 in %3..%4")
                                .arg(changed)
                                .arg(x)
                                .arg(area.left())
                                .arg(area.right())));
        // A new exercise takes the marks away with the old panel.
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QVERIFY(plot->throwFigure()->referenceMarks().empty());
        while (window.document()->undoStack()->canUndo())
            window.document()->undoStack()->undo();
    }
    // EDR: the corrected |dv^CG| on the summary chart, the lateral one on recorder A's
    // Delta-v_y histogram, once the Monte Carlo has run.
    {
        const core::Exercise& e = exerciseNamed(all, "correcting");
        ui::MainWindow window;
        window.resize(1366, 738);
        window.show();
        QString error;
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        window.workspaces()->setCurrentIndex(1);
        auto* panel = window.findChild<ui::TaskPanel*>();
        ui::EdrMonteCarloPanel* mc = window.edrWorkspace()->monteCarlo();
        QVERIFY(mc->referenceMarks().empty());
        panel->reveal(0);
        panel->reveal(1);
        QCOMPARE(mc->referenceMarks().size(), std::size_t(3)); // lateral + truth, magnitude
        window.edrWorkspace()->computeResults();
        QCOMPARE(mc->summaryView()->summaryFigure()->referenceMarks().size(), std::size_t(1));
        // Not run: recorder A's histogram holds the marks but has no axis to place them on.
        QVERIFY(!mc->histogram(1)->histogramFigure()->referenceX(0.0));
        QVERIFY(mc->start());
        QTRY_VERIFY_WITH_TIMEOUT(mc->result() != nullptr, 60000);
        mc->recorderBox()->setCurrentIndex(0);
        QCOMPARE(mc->histogram(1)->histogramFigure()->referenceMarks().size(), std::size_t(2));
        QVERIFY(mc->histogram(1)->histogramFigure()->referenceX(0.0));
        QVERIFY(mc->histogram(2)->histogramFigure()->referenceMarks().empty());
        mc->recorderBox()->setCurrentIndex(1);
        QVERIFY(mc->histogram(1)->histogramFigure()->referenceMarks().empty());
    }
}

void TestTraining::reportHasTheWorkAndNoSecret()
{
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
        QSKIP("pdftotext (poppler-utils) is needed to read the report");
    QTemporaryDir dir;
    const std::vector<core::Exercise> all = ui::bundledExercises();
    {
        // Pedestrian: no hidden value nor truth before Reveal (the report does not run the
        // solve the student has not run); the Exercise section with the task, the answer and,
        // after Check, its grade and the score; the truth only once revealed.
        const core::Exercise& e = exerciseNamed(all, "test M6 from the throw distance");
        ui::MainWindow window;
        window.resize(1366, 738);
        window.show();
        QString error;
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        auto* panel = window.findChild<ui::TaskPanel*>();
        const auto noSecret = [&e](const QByteArray& text) {
            for (const Secret& s : secretsOf(e))
                QVERIFY2(foundForm(text, s.si, s.dimension).isEmpty(), s.what.c_str());
        };
        QByteArray text = reportText(window, dir);
        QVERIFY(text.contains("Exercise"));
        QVERIFY(text.simplified().contains(
            QByteArray::fromStdString(e.spec.tasks[0].question).left(30)));
        QVERIFY2(text.contains("not answered") && text.contains("not checked"),
                 text.mid(text.indexOf("\nExercise"), 1500).constData());
        QVERIFY(text.contains("0 of 1 correct (0 checked)"));
        noSecret(text);
        const double expected = core::expectedAnswers(e).at(0);
        const double answer = expected + 0.6 * e.spec.tasks[0].tolerance.at(expected);
        panel->answerField(0)->setText(QString::number(core::fromSI(answer, "mph"), 'f', 2) +
                                       " mph");
        panel->check(0);
        text = reportText(window, dir);
        QVERIFY2(text.contains("correct, within the tolerance"), text.constData());
        QVERIFY(text.contains("1 of 1 correct (1 checked)"));
        QVERIFY(!foundForm(text, answer, core::Dimension::Speed).isEmpty());
        noSecret(text);
        panel->reveal(0);
        text = reportText(window, dir);
        QVERIFY(text.contains("the model's answer"));
        QVERIFY(!foundForm(text, e.spec.tasks[0].truth->value.si, core::Dimension::Speed)
                     .isEmpty());
        while (window.document()->undoStack()->canUndo())
            window.document()->undoStack()->undo();
    }
    {
        // A report made from a student's copy (trajecta-report) lists its tasks unanswered.
        const core::Exercise e = core::stripExercise(exerciseNamed(all, "closing speed from"));
        ui::ReportOptions o;
        o.run.samples = 1000;
        ui::ReportWriter writer(e.c, o);
        const QString pdf = dir.filePath(QStringLiteral("student.pdf"));
        QString error;
        QVERIFY2(writer.writePdf(pdf, &error), qPrintable(error));
        QProcess p;
        p.start(QStringLiteral("pdftotext"), {QStringLiteral("-raw"), pdf, QStringLiteral("-")});
        QVERIFY(p.waitForFinished(60000));
        const QByteArray text = p.readAllStandardOutput().simplified();
        QVERIFY(text.contains("Score: 0 of 2 correct (0 checked)"));
        QVERIFY(text.contains(QByteArray::fromStdString(e.spec.tasks[1].question).left(30)));
    }
    {
        // EDR: while the workspace conceals the results, the report has none of the answers.
        const core::Exercise& e = exerciseNamed(all, "correcting");
        const std::vector<double> expected = core::expectedAnswers(e);
        ui::MainWindow window;
        window.resize(1366, 738);
        window.show();
        QString error;
        QVERIFY(ui::startStudentMode(&window, window.document(), e, &error));
        QByteArray text = reportText(window, dir);
        QVERIFY(text.contains("Exercise"));
        QVERIFY2(shownAnswer(e, expected, text).isEmpty(), qPrintable(shownAnswer(e, expected, text)));
        window.edrWorkspace()->computeResults();
        text = reportText(window, dir);
        QVERIFY(!shownAnswer(e, expected, text).isEmpty());
    }
}

QTEST_MAIN(TestTraining)
#include "test_training.moc"
