// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The main window offscreen: a field edit reaches outputs, scene and plots; the unit switch
// changes the display only; slider drags are one undo step; fit in the worker with cancel;
// solve; keyboard order and accessible names; the window renders to a non-blank image.

#include "document/casedocument.h"
#include "document/settings.h"
#include "document/unitformat.h"
#include "mainwindow.h"
#include "panels/fitpanel.h"
#include "panels/parameterpanel.h"
#include "panels/plotspanel.h"
#include "panels/quantityrow.h"
#include "panels/resultspanel.h"
#include "panels/solvepanel.h"
#include "views/sceneview.h"
#include "views/throwplot.h"
#include "views/timeplot.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

using namespace trajecta;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void opensBundledExample();
    void editingAFieldUpdatesEverything();
    void sliderDragIsOneUndoStep();
    void unitSwitchChangesDisplayNotValues();
    void impactTypeShowsOnlyApplicableFields();
    void inlineErrorNextToTheField();
    void fitRunsInWorkerAndApplies();
    void fitCanBeCancelled();
    void solveSpeedFromThrowDistance();
    void pointOfImpactFromEdrSpeed();
    void keyboardAndAccessibility();
    void rendersOffscreen();
    void dirtyMarkerRecentFilesAndRevert();
    void dropOpensCaseFile();

private:
    ui::MainWindow* m_window = nullptr;
};

void TestMainWindow::initTestCase()
{
    // Settings (recent files, layout) go to a test location, not the user's.
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestMainWindow::init()
{
    m_window = new ui::MainWindow;
    QVERIFY(m_window->openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
    m_window->resize(1600, 1000);
}

void TestMainWindow::cleanup()
{
    // Discard changes without the close prompt.
    while (m_window->document()->undoStack()->canUndo())
        m_window->document()->undoStack()->undo();
    delete m_window;
    m_window = nullptr;
}

void TestMainWindow::opensBundledExample()
{
    QVERIFY(
        ui::MainWindow::exampleNames().contains(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("S8")));
    QVERIFY(m_window->document()->isValid());
}

void TestMainWindow::editingAFieldUpdatesEverything()
{
    ui::CaseDocument* doc = m_window->document();
    ui::QuantityRow* row = m_window->parameterPanel()->inputRow("vc0");
    QVERIFY(row);
    const quint64 scene = m_window->sceneView()->rebuildCount();
    const quint64 throwPlot = m_window->plotsPanel()->throwPlot()->refreshCount();
    const quint64 timePlot = m_window->plotsPanel()->timePlot()->refreshCount();
    const QList<QPointF> heightBefore = m_window->plotsPanel()->timePlot()->heightPoints();

    row->spinBox()->setValue(60.0); // as typed, in ft/s
    QCOMPARE(doc->inputSI("vc0"), core::toSI(60.0, "ft/s"));
    QCOMPARE(doc->undoStack()->count(), 1);

    // Results: the s_p row shows the new model value.
    const QString sp = QString::fromStdString(core::formatQuantity(doc->outputs().sp, "ft", 3));
    QTableWidget* table = m_window->resultsPanel()->table();
    bool found = false;
    for (int r = 0; r < table->rowCount(); ++r)
        found = found || (table->item(r, 0)->text() == QStringLiteral("s_p") &&
                          table->item(r, 2)->text() == sp);
    QVERIFY2(found, qPrintable(sp));
    // Scene and plots were rebuilt and show the new numbers.
    QVERIFY(m_window->sceneView()->rebuildCount() > scene);
    const QString spLabel =
        QStringLiteral("s_p = ") +
        QString::fromStdString(core::formatQuantity(doc->outputs().sp, "ft", 2));
    QVERIFY2(m_window->sceneView()->dimensionLabels().contains(spLabel),
             qPrintable(m_window->sceneView()->dimensionLabels().join(QLatin1Char('|'))));
    QVERIFY(m_window->plotsPanel()->throwPlot()->refreshCount() > throwPlot);
    QVERIFY(m_window->plotsPanel()->timePlot()->refreshCount() > timePlot);
    QVERIFY(m_window->plotsPanel()->timePlot()->heightPoints() != heightBefore);
    // The Han-Brach curve passes through the current inputs' point.
    const QList<QPointF> hb = m_window->plotsPanel()->throwPlot()->hanBrachPoints();
    QVERIFY(hb.size() > 10);
    QVERIFY(hb.first().x() < 60.0 && hb.last().x() > 60.0);
}

void TestMainWindow::sliderDragIsOneUndoStep()
{
    ui::CaseDocument* doc = m_window->document();
    QSlider* slider = m_window->parameterPanel()->inputRow("fp")->slider();
    QVERIFY(slider);
    const double fp = doc->inputSI("fp");
    slider->setSliderDown(true); // emits sliderPressed
    for (int i = 1; i <= 15; ++i)
        slider->setValue(slider->value() + 5);
    slider->setSliderDown(false); // emits sliderReleased
    QCOMPARE(doc->undoStack()->count(), 1);
    QVERIFY(doc->inputSI("fp") > fp);
    doc->undoStack()->undo();
    QCOMPARE(doc->inputSI("fp"), fp);
    QCOMPARE(m_window->parameterPanel()->inputRow("fp")->spinBox()->value(), 0.548);
}

void TestMainWindow::unitSwitchChangesDisplayNotValues()
{
    ui::CaseDocument* doc = m_window->document();
    QDoubleSpinBox* vc0 = m_window->parameterPanel()->inputRow("vc0")->spinBox();
    QDoubleSpinBox* h = m_window->parameterPanel()->inputRow("h")->spinBox();
    QCOMPARE(vc0->suffix(), QStringLiteral(" ft/s"));
    QCOMPARE(vc0->value(), 49.867);
    const double vc0SI = doc->inputSI("vc0");
    const double spSI = doc->outputs().sp;
    doc->setUnitSystem(core::UnitSystem::Metric);
    QCOMPARE(vc0->suffix(), QStringLiteral(" m/s"));
    QCOMPARE(vc0->value(), std::round(core::fromSI(vc0SI, "m/s") * 1000) / 1000);
    QCOMPARE(h->suffix(), QStringLiteral(" m"));
    QCOMPARE(doc->inputSI("vc0"), vc0SI);
    QCOMPARE(doc->outputs().sp, spSI);
    QCOMPARE(doc->undoStack()->count(), 0);
    QVERIFY(m_window->sceneView()
                ->dimensionLabels()
                .join(QLatin1Char(' '))
                .contains(QStringLiteral(" m")));
    doc->setUnitSystem(core::UnitSystem::Imperial);
    QCOMPARE(vc0->value(), 49.867);
    QCOMPARE(doc->inputSI("vc0"), vc0SI);
}

void TestMainWindow::impactTypeShowsOnlyApplicableFields()
{
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    ui::ParameterPanel* panel = m_window->parameterPanel();
    QVERIFY(panel->inputRow("xL")->isVisible());
    m_window->document()->setImpactType(core::ImpactType::RiderVault);
    QVERIFY(!panel->inputRow("xL")->isVisible());
    QVERIFY(!panel->inputRow("alpha")->isVisible());
    QVERIFY(!panel->inputRow("m")->isVisible());
    QVERIFY(panel->inputRow("fp")->isVisible());
    QVERIFY(panel->inputRow("theta")->isVisible());
    QVERIFY(!panel->measuredRow("sc")->isVisible());
    QCOMPARE(panel->impactTypeBox()->currentIndex(), 2);
    // The lower bound is stated: the core's warning, listed in the results panel.
    const ui::CaseDocument* doc = m_window->document();
    int lowerBound = -1;
    for (std::size_t i = 0; i < doc->diagnostics().size(); ++i)
        if (doc->diagnostics()[i].code == "pedestrian.rider_vault.lower_bound")
            lowerBound = static_cast<int>(i);
    QVERIFY(lowerBound >= 0);
    QCOMPARE(doc->diagnostics()[std::size_t(lowerBound)].severity, core::Severity::Warning);
    QVERIFY(doc->warnings().contains(doc->diagnosticTexts().at(lowerBound)));
    bool listed = false;
    QListWidget* list = m_window->resultsPanel()->warnings();
    for (int r = 0; r < list->count(); ++r)
        listed = listed || list->item(r)->text() == doc->diagnosticTexts().at(lowerBound);
    QVERIFY(listed);
    m_window->document()->undoStack()->undo();
    QVERIFY(panel->inputRow("xL")->isVisible());
}

void TestMainWindow::inlineErrorNextToTheField()
{
    ui::CaseDocument* doc = m_window->document();
    doc->setInputValue("s0", 30.0);
    QVERIFY(!doc->isValid());
    QVERIFY(m_window->parameterPanel()->inputRow("vc0")->message().contains(
        QStringLiteral("stops before separation")));
    doc->undoStack()->undo();
    QVERIFY(m_window->parameterPanel()->inputRow("vc0")->message().isEmpty());
    // A range warning sits next to its field: the core's diagnostic located at a0, in the
    // display units.
    doc->setInputValue("a0", 0.95);
    QString range;
    for (std::size_t i = 0; i < doc->diagnostics().size(); ++i)
        if (doc->diagnostics()[i].code == "pedestrian.input.range" &&
            doc->diagnostics()[i].location == "/pedestrian/inputs/a0")
            range = doc->diagnosticTexts().at(static_cast<qsizetype>(i));
    QVERIFY(range.contains(QStringLiteral("0.95")));
    QCOMPARE(m_window->parameterPanel()->inputRow("a0")->message(), range);
    QVERIFY(m_window->parameterPanel()->inputRow("h")->message().isEmpty());
    // A measurement the model misses by more than 10 % is flagged next to the measurement.
    doc->setInputValue("vc0", core::toSI(60.0, "ft/s"));
    QVERIFY2(m_window->parameterPanel()->measuredRow("sp")->message().contains(
                 QStringLiteral("74.9 ft")),
             qPrintable(m_window->parameterPanel()->measuredRow("sp")->message()));
}

void TestMainWindow::fitRunsInWorkerAndApplies()
{
    ui::CaseDocument* doc = m_window->document();
    ui::FitPanel* fit = m_window->fitPanel();
    QCOMPARE(fit->problem().free.size(), size_t(4)); // a0, theta, mu, fp in the S8 file
    QSignalSpy finished(fit, &ui::FitPanel::fitFinished);
    QSignalSpy progress(fit, &ui::FitPanel::fitProgress);
    QVERIFY(fit->runFit());
    QVERIFY(fit->isRunning());
    QVERIFY(!fit->runButton()->isEnabled());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY(progress.count() > 0);
    // docs/pedestrian-throw.md: a good global fit finds Q no larger than 0.355 for S8.
    QVERIFY2(fit->lastResult().Q <= 0.355 + 1e-3, qPrintable(QString::number(fit->lastResult().Q)));
    const int steps = doc->undoStack()->count();
    fit->applyFit();
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    for (const auto& p : fit->lastResult().parameters)
        QCOMPARE(doc->inputSI(p.name), p.value);
    doc->undoStack()->undo();
    QCOMPARE(doc->inputSI("a0"), 0.719);
}

void TestMainWindow::fitCanBeCancelled()
{
    ui::FitPanel* fit = m_window->fitPanel();
    QSignalSpy finished(fit, &ui::FitPanel::fitFinished);
    // Cancel as the fit starts, before the worker has taken it up: deterministic, where a
    // cancel after runFit() would race a fit that takes a few milliseconds.
    connect(fit, &ui::FitPanel::fitStarted, fit, &ui::FitPanel::cancelFit);
    QVERIFY(fit->runFit());
    QVERIFY(finished.wait(60000));
    QCOMPARE(fit->lastResult().status, core::PedestrianFitResult::Status::Cancelled);
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(!fit->isRunning());
    QVERIFY(fit->runButton()->isEnabled());
}

void TestMainWindow::solveSpeedFromThrowDistance()
{
    ui::SolvePanel* solve = m_window->solvePanel();
    ui::CaseDocument* doc = m_window->document();
    solve->setMode(ui::SolvePanel::Mode::SpeedFromThrow);
    QCOMPARE(solve->targetBox()->value(), 74.9); // the measured s_p
    QVERIFY(!doc->pedestrian().solve);
    QSignalSpy finished(solve, &ui::SolvePanel::solveFinished);
    QElapsedTimer timer;
    timer.start();
    QVERIFY(solve->runSolve());
    QVERIFY(finished.wait(60000));
    qInfo("the case's analysis with the solve and its Monte Carlo interval: %lld ms",
          static_cast<long long>(timer.elapsed()));
    QVERIFY(finished.first().first().toBool());
    // The solve is the case's `solve` block, written as one undo step.
    QVERIFY(doc->pedestrian().solve.has_value());
    QCOMPARE(doc->pedestrian().solve->target, std::string("sp"));
    QCOMPARE(doc->undoStack()->count(), 1);
    QVERIFY(doc->hasFullAnalysis());
    const double v = solve->solvedSpeed();
    // The published S8 inputs give s_p = 74.9 ft at 49.867 ft/s.
    QVERIFY2(std::abs(core::fromSI(v, "ft/s") - 49.867) < 0.05, qPrintable(QString::number(v)));
    // S8 carries uncertain h, theta, mu and fp: the speed comes with its interval.
    QVERIFY2(solve->resultLabel()->text().contains(QStringLiteral("95 %")),
             qPrintable(solve->resultLabel()->text()));
    // The report of the case as it is takes the document's analysis (no second fit or
    // Monte Carlo).
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("solved.pdf"));
    QString error;
    QVERIFY2(m_window->exportReport(pdf, &error), qPrintable(error));
    QVERIFY(QFileInfo(pdf).size() > 10000);
    solve->applySpeed();
    QCOMPARE(doc->inputSI("vc0"), v);
    QCOMPARE(doc->undoStack()->count(), 2);
    // Undoing the solve block removes it again.
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    QVERIFY(!doc->pedestrian().solve);
}

void TestMainWindow::pointOfImpactFromEdrSpeed()
{
    ui::SolvePanel* solve = m_window->solvePanel();
    ui::CaseDocument* doc = m_window->document();
    solve->setMode(ui::SolvePanel::Mode::PointOfImpact);
    // The EDR speed is the case's v_c0 and the rest position the impact_point block.
    solve->edrSpeedBox()->setValue(50.0);
    QCOMPARE(doc->inputSI("vc0"), core::toSI(50.0, "ft/s"));
    solve->restBox()->setValue(120.0);
    QVERIFY(doc->pedestrian().impactPoint.has_value());
    QCOMPARE(doc->pedestrian().impactPoint->restPosition.si, core::toSI(120.0, "ft"));
    QSignalSpy finished(solve, &ui::SolvePanel::solveFinished);
    QVERIFY(solve->runSolve());
    QVERIFY(finished.wait(60000));
    QVERIFY(finished.first().first().toBool());
    const auto& stage = doc->analysis().impactPoint;
    QVERIFY(stage && stage->result);
    QCOMPARE(stage->result->impact, core::toSI(120.0, "ft") - stage->result->sp);
    QVERIFY2(solve->resultLabel()->text().contains(ui::formatDisplay(
                 stage->result->impact, core::Dimension::Length, core::UnitSystem::Imperial, 2)),
             qPrintable(solve->resultLabel()->text()));
}

void TestMainWindow::keyboardAndAccessibility()
{
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    ui::ParameterPanel* panel = m_window->parameterPanel();
    panel->impactTypeBox()->setFocus();
    QTRY_VERIFY(panel->impactTypeBox()->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), panel->inputRow("vc0")->spinBox());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), panel->inputRow("vc0")->slider());
    // Editing from the keyboard: type a value and press Enter.
    QDoubleSpinBox* h = panel->inputRow("h")->spinBox();
    h->setFocus();
    h->selectAll();
    QTest::keyClicks(h, QStringLiteral("4"));
    QTest::keyClick(h, Qt::Key_Return);
    QCOMPARE(m_window->document()->inputSI("h"), core::toSI(4.0, "ft"));
    for (QWidget* w : panel->findChildren<QWidget*>()) {
        if (!w->isVisibleTo(panel) || w->focusPolicy() == Qt::NoFocus)
            continue;
        if (qobject_cast<QDoubleSpinBox*>(w) || qobject_cast<QSlider*>(w) ||
            qobject_cast<QComboBox*>(w))
            QVERIFY2(!w->accessibleName().isEmpty(), w->metaObject()->className());
    }
}

void TestMainWindow::rendersOffscreen()
{
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    QTest::qWait(50);
    const QImage image = m_window->grab().toImage();
    QVERIFY(image.width() >= 1000 && image.height() >= 700);
    QSet<QRgb> colours;
    qint64 notBackground = 0;
    const QRgb background = image.pixel(image.width() / 2, 2);
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3) {
            const QRgb p = image.pixel(x, y);
            colours.insert(p);
            notBackground += p != background;
        }
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
    QVERIFY(notBackground > image.width() * image.height() / 9 / 10);
    // The scene itself is drawn, not only the chrome around it.
    const QImage scene = m_window->sceneView()->viewport()->grab().toImage();
    QSet<QRgb> sceneColours;
    for (int y = 0; y < scene.height(); y += 2)
        for (int x = 0; x < scene.width(); x += 2)
            sceneColours.insert(scene.pixel(x, y));
    QVERIFY(sceneColours.size() > 30);
}

void TestMainWindow::dirtyMarkerRecentFilesAndRevert()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s8.trajecta.json"));
    QVERIFY(
        QFile::copy(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json"), path));
    QVERIFY(m_window->openFile(path, true));
    QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("s8.trajecta.json[*]")));
    QVERIFY(!m_window->isWindowModified());
    QCOMPARE(ui::settings::recentFiles.get().value(0), QFileInfo(path).absoluteFilePath());
    ui::CaseDocument* doc = m_window->document();
    const double h = doc->inputSI("h");
    doc->setInputValue("h", h + 0.1);
    QVERIFY(m_window->isWindowModified());
    QString error;
    QVERIFY(doc->revert(&error));
    QCOMPARE(doc->inputSI("h"), h);
    QVERIFY(!m_window->isWindowModified());
    QCOMPARE(doc->undoStack()->count(), 0);
}

void TestMainWindow::dropOpensCaseFile()
{
    const QString path = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-m6.trajecta.json");
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(m_window, &drop);
    QCOMPARE(m_window->document()->filePath(), QFileInfo(path).absoluteFilePath());
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("m6")));
    // A file that is not a case is not accepted for dropping.
    QMimeData other;
    other.setUrls({QUrl::fromLocalFile(QStringLiteral("/tmp/picture.png"))});
    QDragEnterEvent refused(QPoint(10, 10), Qt::CopyAction, &other, Qt::LeftButton, Qt::NoModifier);
    refused.setAccepted(false);
    QApplication::sendEvent(m_window, &refused);
    QVERIFY(!refused.isAccepted());
}

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
