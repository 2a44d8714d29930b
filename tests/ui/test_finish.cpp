// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The desktop's fit and finish (issue 10), offscreen: the window fits a 1366 x 768 screen and
// a readout never widens it; typed values with units; every view follows undo and unit
// switches; legible tables and a dark-palette legend; the fit's words; files that keep their
// layout and precision; Case Details, the manual, table and figure export, the locale.

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/unitformat.h"
#include "edr/edrresultspanel.h"
#include "edr/edrworkspace.h"
#include "i18n/i18n.h"
#include "mainwindow.h"
#include "panels/fitpanel.h"
#include "panels/parameterpanel.h"
#include "panels/plotspanel.h"
#include "panels/quantityrow.h"
#include "panels/resultspanel.h"
#include "panels/solvepanel.h"
#include "panels/tableactions.h"
#include "render/figurestyle.h"
#include "render/throwplotfigure.h"
#include "views/liveplot.h"
#include "views/sceneview.h"
#include "views/throwplot.h"
#include "views/timeplot.h"

#include "casefile/casefile.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QMenuBar>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QValueAxis>

#include <cmath>

using namespace trajecta;

namespace {
QString readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// Lines of `b` that differ from `a`, position by position (equal line counts), or -1.
int changedLines(const QString& a, const QString& b)
{
    const QStringList la = a.split(QLatin1Char('\n')), lb = b.split(QLatin1Char('\n'));
    if (la.size() != lb.size())
        return -1;
    int n = 0;
    for (qsizetype i = 0; i < la.size(); ++i)
        n += la[i] != lb[i];
    return n;
}

QAction* findAction(QWidget* w, const QString& text)
{
    for (QAction* a : w->findChildren<QAction*>())
        if (a->text().remove(QLatin1Char('&')) == text)
            return a;
    return nullptr;
}

void moveMouse(QWidget* w, QPointF pos)
{
    QMouseEvent e(QEvent::MouseMove, pos, w->mapToGlobal(pos), Qt::NoButton, Qt::NoButton,
                  Qt::NoModifier);
    QCoreApplication::sendEvent(w, &e);
}

/// Types `text` into a spin box and presses Enter, as a user would.
void typeInto(QAbstractSpinBox* spin, const QString& text)
{
    spin->setFocus();
    QLineEdit* edit = spin->findChild<QLineEdit*>();
    edit->selectAll();
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}
} // namespace

class TestFinish : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    // 1 window size
    void fitsA1366x768Screen();
    void readoutDoesNotWidenTheWindow();
    void parameterPanelFitsItsDock();
    void resetLayoutShowsEveryPanel();
    // 2 typed values
    void typedValueWithUnitIsConverted();
    void nonsenseIsRefusedWithAReason();
    void implausibleValueWarnsWithPublishedRange();
    void typeOneCurvesStayWhenTheModelFails();
    // 3 stale state
    void readoutFollowsUndoAndUnits();
    void messagesFollowUnitSwitch();
    void fitForOtherFreeInputsCannotBeApplied();
    void solveNoteInDisplayUnits();
    void useThisSpeedKeepsTheTypedTarget();
    // 4 legibility
    void darkPaletteLegendContrasts();
    void throwPlotTicksAndLegendStayLegible();
    void resultColumnsShowTheirNumbers();
    void tableColumnsAreReadableInEnglishAndGerman();
    // 5 fit words
    void singularIsNotDetermined();
    // 6 files
    void saveReopenSaveIsAFixedPoint();
    void oneEditIsOneLine();
    void unitSwitchMarksModified();
    void saveAsNameAndShortcut();
    void everyExampleOpensWithoutError();
    // 7 missing pieces
    void caseDetailsAreUndoable();
    void manualIsBundled();
    void tablesCopyAsTsvAndCsv();
    void figuresExportAsPngSvgPdf();
    void interfaceFollowsLocaleFilesKeepPoint();

private:
    ui::MainWindow* m_window = nullptr;
};

void TestFinish::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestFinish::init()
{
    m_window = new ui::MainWindow;
    QVERIFY(m_window->openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
}

void TestFinish::cleanup()
{
    delete m_window;
    m_window = nullptr;
    QLocale::setDefault(QLocale::c());
}

// 1 ---------------------------------------------------------------------------------------

void TestFinish::fitsA1366x768Screen()
{
    // A 1366 x 768 laptop has about 1366 x 738 for windows (a 30 px panel).
    const QSize available(1366, 738);
    const QSize start = ui::MainWindow::defaultSize(available);
    QVERIFY(start.width() <= available.width() && start.height() <= available.height());
    QCOMPARE(ui::MainWindow::defaultSize(QSize(2560, 1400)), QSize(1600, 1000));
    m_window->resize(start);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    const QSize minimum = m_window->minimumSizeHint().expandedTo(m_window->minimumSize());
    QVERIFY2(minimum.width() <= start.width(), qPrintable(QString::number(minimum.width())));
    QVERIFY2(minimum.height() <= start.height(), qPrintable(QString::number(minimum.height())));
    QCOMPARE(m_window->size(), start);
}

void TestFinish::readoutDoesNotWidenTheWindow()
{
    m_window->resize(1366, 738);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    const int before = m_window->minimumSizeHint().width();
    ui::ThrowPlot* plot = m_window->plotsPanel()->throwPlot();
    moveMouse(plot, QPointF(plot->width() * 0.7, plot->height() * 0.4));
    QVERIFY(!m_window->plotsPanel()->throwReadout()->text().isEmpty());
    // The longest readout there is: every part of it.
    m_window->plotsPanel()->throwReadout()->setText(QString(400, QLatin1Char('x')));
    QCoreApplication::processEvents();
    QCOMPARE(m_window->minimumSizeHint().width(), before);
    QVERIFY(m_window->width() <= 1366);
}

void TestFinish::parameterPanelFitsItsDock()
{
    m_window->resize(1366, 738);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    auto* scroll = m_window->findChild<QScrollArea*>(QStringLiteral("ParametersScroll"));
    QVERIFY(scroll);
    // The panel is never wider than the room it is given: nothing clipped, nothing scrolled.
    QVERIFY2(m_window->parameterPanel()->minimumSizeHint().width() <= scroll->viewport()->width(),
             qPrintable(QStringLiteral("%1 > %2")
                            .arg(m_window->parameterPanel()->minimumSizeHint().width())
                            .arg(scroll->viewport()->width())));
    QCOMPARE(m_window->parameterPanel()->width(), scroll->viewport()->width());
}

void TestFinish::resetLayoutShowsEveryPanel()
{
    m_window->show();
    auto* fit = m_window->findChild<QDockWidget*>(QStringLiteral("FitDock"));
    auto* params = m_window->findChild<QDockWidget*>(QStringLiteral("ParametersDock"));
    fit->hide();
    params->setFloating(true);
    QVERIFY(findAction(m_window, QStringLiteral("Reset Layout")));
    m_window->resetLayout();
    QVERIFY(!fit->isHidden());
    QVERIFY(!params->isFloating());
    QCOMPARE(m_window->dockWidgetArea(params), Qt::LeftDockWidgetArea);
}

// 2 ---------------------------------------------------------------------------------------

void TestFinish::typedValueWithUnitIsConverted()
{
    m_window->show();
    ui::QuantityRow* row = m_window->parameterPanel()->inputRow("vc0");
    typeInto(row->spinBox(), QStringLiteral("30 mph"));
    // 30 mph = 44 ft/s exactly.
    QVERIFY2(std::abs(row->spinBox()->value() - 44.0) < 1e-9,
             qPrintable(QString::number(row->spinBox()->value())));
    QVERIFY(std::abs(m_window->document()->inputSI("vc0") - core::toSI(30.0, "mph")) < 1e-9);
    QVERIFY(row->refusal().isEmpty());
    // An exponent is a number, not "19".
    ui::QuantityRow* h = m_window->parameterPanel()->inputRow("h");
    typeInto(h->spinBox(), QStringLiteral("1e1"));
    QCOMPARE(h->spinBox()->value(), 10.0);
    typeInto(h->spinBox(), QStringLiteral("1 m"));
    QVERIFY(std::abs(m_window->document()->inputSI("h") - 1.0) < 1e-9);
}

void TestFinish::nonsenseIsRefusedWithAReason()
{
    m_window->show();
    ui::QuantityRow* row = m_window->parameterPanel()->inputRow("vc0");
    const double before = m_window->document()->inputSI("vc0");
    const int steps = m_window->document()->undoStack()->count();
    typeInto(row->spinBox(), QStringLiteral("abc"));
    QVERIFY(!row->refusal().isEmpty());
    QVERIFY2(row->message().contains(QStringLiteral("abc")), qPrintable(row->message()));
    QCOMPARE(m_window->document()->inputSI("vc0"), before);
    QCOMPARE(m_window->document()->undoStack()->count(), steps);
    // A length is not a speed: the parser's reason.
    typeInto(row->spinBox(), QStringLiteral("30 ft"));
    QVERIFY(!row->refusal().isEmpty());
    QCOMPARE(m_window->document()->inputSI("vc0"), before);
    // The next good value clears the message.
    typeInto(row->spinBox(), QStringLiteral("45"));
    QVERIFY(row->refusal().isEmpty());
}

void TestFinish::implausibleValueWarnsWithPublishedRange()
{
    m_window->show();
    ui::QuantityRow* row = m_window->parameterPanel()->inputRow("s0");
    typeInto(row->spinBox(), QStringLiteral("30 ft"));
    // The core's rule table: s0 was 5 - 14 ft in the published tests.
    QVERIFY2(!row->message().isEmpty(), "no warning for s0 = 30 ft");
    QVERIFY2(row->message().contains(QStringLiteral("14")), qPrintable(row->message()));
    // Far beyond the physical limit: an error, not a silently clamped value.
    ui::QuantityRow* v = m_window->parameterPanel()->inputRow("vc0");
    typeInto(v->spinBox(), QStringLiteral("99999"));
    QCOMPARE(v->spinBox()->value(), 99999.0);
    QVERIFY(!m_window->document()->isValid());
    QVERIFY(!v->message().isEmpty());
}

void TestFinish::typeOneCurvesStayWhenTheModelFails()
{
    ui::CaseDocument* doc = m_window->document();
    doc->setInputValue("vc0", 0.0);
    QVERIFY(!doc->isValid());
    const auto* figure =
        static_cast<const render::ThrowPlotFigure*>(m_window->plotsPanel()->throwPlot()->figure());
    QVERIFY(figure->hanBrachPoints().isEmpty());
    int typeOnePoints = 0;
    for (QAbstractSeries* s : figure->chart()->series())
        if (auto* line = qobject_cast<QLineSeries*>(s);
            line && (line->name().contains(QStringLiteral("Wood")) ||
                     line->name().contains(QStringLiteral("Searle"))))
            typeOnePoints += int(line->count());
    QVERIFY2(typeOnePoints > 0, "the Wood and Searle curves vanished");
    // ... and so do their legend entries, under the plot.
    const QStringList legend = figure->legendTexts();
    QVERIFY2(legend.contains(QStringLiteral("Wood min / max")), qPrintable(legend.join('|')));
    QVERIFY(!legend.contains(QStringLiteral("Han-Brach")));
}

// 3 ---------------------------------------------------------------------------------------

void TestFinish::readoutFollowsUndoAndUnits()
{
    m_window->resize(1366, 738);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    ui::CaseDocument* doc = m_window->document();
    ui::ThrowPlot* plot = m_window->plotsPanel()->throwPlot();
    QLabel* label = m_window->plotsPanel()->throwReadout();
    const QPointF at(plot->width() * 0.6, plot->height() * 0.5);
    moveMouse(plot, at);
    const QString original = label->text();
    QVERIFY(original.contains(QStringLiteral("ft")));
    doc->setInputValue("fp", 0.9); // another Han-Brach curve under the same cursor
    const QString edited = label->text();
    QVERIFY(edited != original);
    doc->undoStack()->undo();
    // The readout is of the case after the undo: what the same cursor reads afresh.
    const QString afterUndo = label->text();
    QVERIFY(afterUndo != edited);
    moveMouse(plot, at);
    QCOMPARE(label->text(), afterUndo);
    doc->setUnitSystem(core::UnitSystem::Metric);
    QVERIFY2(!label->text().contains(QStringLiteral("ft")), qPrintable(label->text()));
    QVERIFY(label->text().contains(QStringLiteral(" m")));
    // The cursor leaves: the next change clears the readout rather than keep an old one.
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(plot, &leave);
    doc->setInputValue("fp", 0.8);
    QVERIFY(label->text().isEmpty());
}

void TestFinish::messagesFollowUnitSwitch()
{
    ui::CaseDocument* doc = m_window->document();
    doc->setInputValue("s0", core::toSI(30.0, "ft"));
    ui::QuantityRow* row = m_window->parameterPanel()->inputRow("s0");
    QVERIFY2(row->message().contains(QStringLiteral("ft")), qPrintable(row->message()));
    doc->setUnitSystem(core::UnitSystem::Metric);
    QVERIFY2(!row->message().contains(QStringLiteral("ft")), qPrintable(row->message()));
    QVERIFY(row->message().contains(QStringLiteral(" m")));
    for (const QString& w : doc->warnings())
        QVERIFY2(!w.contains(QStringLiteral(" ft")), qPrintable(w));
}

void TestFinish::fitForOtherFreeInputsCannotBeApplied()
{
    ui::CaseDocument* doc = m_window->document();
    ui::FitPanel* fit = m_window->fitPanel();
    QSignalSpy finished(fit, &ui::FitPanel::fitFinished);
    QVERIFY(fit->runFit());
    QVERIFY(finished.wait(120000));
    QVERIFY(fit->applyButton()->isEnabled());
    // Free one input fewer: the result is of another fit.
    core::PedestrianFitSpec spec = *doc->pedestrian().fit;
    spec.free.erase("a0");
    doc->setFitSpec(spec);
    QVERIFY(!fit->applyButton()->isEnabled());
    const int steps = doc->undoStack()->count();
    fit->applyFit();
    QCOMPARE(doc->undoStack()->count(), steps);
    doc->undoStack()->undo(); // the same free inputs again
    QVERIFY(fit->applyButton()->isEnabled());
}

void TestFinish::solveNoteInDisplayUnits()
{
    ui::CaseDocument* doc = m_window->document();
    QVERIFY(doc->unitSystem() == core::UnitSystem::Imperial);
    core::PedestrianSolveSpec spec;
    spec.unknown = "vc0";
    spec.target = "sp";
    spec.targetValue = core::Quantity::fromText("80 ft", core::Dimension::Length);
    doc->setSolveSpec(spec);
    QSignalSpy finished(doc, &ui::CaseDocument::fullAnalysisFinished);
    QVERIFY(doc->startFullAnalysis());
    QVERIFY(finished.wait(120000));
    for (const QString& t : doc->diagnosticTexts())
        QVERIFY2(!t.contains(QStringLiteral("m/s")), qPrintable(t));
}

void TestFinish::useThisSpeedKeepsTheTypedTarget()
{
    ui::SolvePanel* solve = m_window->solvePanel();
    ui::CaseDocument* doc = m_window->document();
    solve->setMode(ui::SolvePanel::Mode::SpeedFromThrow);
    solve->targetBox()->setValue(90.0); // another distance than the measured 74.9 ft
    QSignalSpy finished(solve, &ui::SolvePanel::solveFinished);
    QVERIFY(solve->runSolve());
    QVERIFY(finished.wait(120000));
    QVERIFY(finished.first().first().toBool());
    const double v = solve->solvedSpeed();
    solve->applySpeed();
    QCOMPARE(doc->inputSI("vc0"), v);
    QCOMPARE(solve->targetBox()->value(), 90.0);
    // The same physical value in the new unit, to the box's two decimals.
    doc->setUnitSystem(core::UnitSystem::Metric);
    QVERIFY2(std::abs(solve->targetBox()->value() - core::fromSI(core::toSI(90.0, "ft"), "m")) <
                 0.005,
             qPrintable(QString::number(solve->targetBox()->value(), 'f', 6)));
    // Back again: the case's target at full precision, not the rounded metric box.
    doc->setUnitSystem(core::UnitSystem::Imperial);
    QCOMPARE(solve->targetBox()->value(), 90.0);
    // A target typed but not solved yet keeps its physical value through a unit switch.
    solve->targetBox()->setValue(100.0);
    doc->setUnitSystem(core::UnitSystem::Metric);
    QVERIFY2(std::abs(solve->targetBox()->value() - core::fromSI(core::toSI(100.0, "ft"), "m")) <
                 0.005,
             qPrintable(QString::number(solve->targetBox()->value(), 'f', 6)));
}

// 4 ---------------------------------------------------------------------------------------

void TestFinish::darkPaletteLegendContrasts()
{
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2b, 0x2b));
    dark.setColor(QPalette::Base, QColor(0x1e, 0x1e, 0x1e));
    dark.setColor(QPalette::Text, QColor(0xe8, 0xe8, 0xe8));
    dark.setColor(QPalette::WindowText, QColor(0xe8, 0xe8, 0xe8));
    const render::FigureStyle style = render::FigureStyle::screen(dark);
    QVERIFY2(
        render::contrastRatio(style.legendFill(), style.foreground()) >= 4.5,
        qPrintable(QString::number(render::contrastRatio(style.legendFill(), style.foreground()))));
    // The scene painted under that palette: its legend box is dark, not a white card.
    ui::SceneView* scene = m_window->sceneView();
    scene->setPalette(dark);
    scene->resize(800, 400);
    QImage image(scene->size(), QImage::Format_ARGB32);
    scene->render(&image);
    QVERIFY(render::relativeLuminance(image.pixelColor(12, 12)) < 0.3);
    // An exported figure is on paper whatever the theme.
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("scene.png"));
    QVERIFY(scene->exportFigure(png));
    const QImage exported(png);
    QVERIFY(render::relativeLuminance(
                exported.pixelColor(exported.width() - 4, exported.height() - 4)) > 0.8);
}

void TestFinish::throwPlotTicksAndLegendStayLegible()
{
    // The throw plot at the narrowest the window gives it and at a wide size, in metres
    // and in feet (labels past 100): every tick label has its share of the axis (Qt Charts
    // cuts a longer one to "10..."), and the legend lies outside the data.
    m_window->document()->setInputValue("vc0", core::toSI(90.0, "mph"));
    for (const core::UnitSystem units : {core::UnitSystem::Imperial, core::UnitSystem::Metric})
        for (const QSize size : {QSize(260, 220), QSize(330, 300), QSize(900, 600)}) {
            render::ThrowPlotFigure figure(render::FigureStyle::screen(QPalette()));
            figure.setData(ui::pedestrianFigureData(*m_window->document()), units);
            QImage image(size, QImage::Format_ARGB32);
            QPainter p(&image);
            figure.paint(&p, QRectF(QPointF(0, 0), size));
            p.end();
            const QRectF plot = figure.plotArea();
            const QRectF legend = figure.legendRect();
            QVERIFY(!legend.isEmpty());
            QVERIFY2(!legend.intersects(plot),
                     qPrintable(QStringLiteral("%1x%2").arg(size.width()).arg(size.height())));
            QVERIFY(QRectF(QPointF(0, 0), QSizeF(size)).contains(legend));
            auto* x = static_cast<QValueAxis*>(figure.chart()->axes(Qt::Horizontal).first());
            QVERIFY(x->max() > 100.0 || units == core::UnitSystem::Metric);
            const int ticks = int(std::floor((x->max() - x->min()) / x->tickInterval())) + 1;
            const QFontMetricsF fm(x->labelsFont());
            const double widest = std::max(
                fm.horizontalAdvance(QString::asprintf(qPrintable(x->labelFormat()), x->min())),
                fm.horizontalAdvance(QString::asprintf(qPrintable(x->labelFormat()), x->max())));
            QVERIFY2(plot.width() / ticks - 4.0 >= widest,
                     qPrintable(QStringLiteral("%1 ticks over %2 px, labels %3 px")
                                    .arg(ticks)
                                    .arg(plot.width())
                                    .arg(widest)));
        }
}

void TestFinish::resultColumnsShowTheirNumbers()
{
    m_window->resize(1366, 738);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    QTableWidget* t = m_window->resultsPanel()->table();
    const QFontMetrics fm(t->font());
    for (int r = 0; r < t->rowCount(); ++r)
        for (int c : {2, 3, 4}) {
            if (t->isRowHidden(r) || !t->item(r, c))
                continue;
            const int need = fm.horizontalAdvance(t->item(r, c)->text());
            QVERIFY2(t->columnWidth(c) >= need,
                     qPrintable(QStringLiteral("column %1 row %2: %3 < %4")
                                    .arg(c)
                                    .arg(r)
                                    .arg(t->columnWidth(c))
                                    .arg(need)));
        }
}

namespace {
/// Why a column of `t` is not readable ("" when every one is): a word of a visible cell or
/// of its header wider than its column (Qt then breaks it letter by letter), or columns
/// wider together than the table (it scrolls sideways).
QString unreadable(QTableWidget* t)
{
    // Twice: row labels that wrap narrow the vertical header, and so widen the viewport.
    for (int pass = 0; pass < 2; ++pass) {
        ui::refitColumns(t);
        QCoreApplication::processEvents();
    }
    const QFontMetrics fm(t->font());
    const QFontMetrics hfm(t->horizontalHeader()->font());
    static const QRegularExpression breaks(QStringLiteral("(?<=[-/\\x{2013}\\x{00AD}])|\\s+"));
    int total = 0;
    for (int c = 0; c < t->columnCount(); ++c) {
        if (t->isColumnHidden(c))
            continue;
        total += t->columnWidth(c);
        auto check = [&](const QFontMetrics& m, const QString& text, int row) -> QString {
            for (const QString& w : text.split(breaks, Qt::SkipEmptyParts))
                if (m.horizontalAdvance(w) + 4 > t->columnWidth(c))
                    return QStringLiteral("%1: column %2 row %3 is %4 px, '%5' needs %6")
                        .arg(t->accessibleName())
                        .arg(c)
                        .arg(row)
                        .arg(t->columnWidth(c))
                        .arg(w)
                        .arg(m.horizontalAdvance(w) + 4);
            return {};
        };
        if (const QTableWidgetItem* h = t->horizontalHeaderItem(c))
            if (QString why = check(hfm, h->text(), -1); !why.isEmpty())
                return why;
        for (int r = 0; r < t->rowCount(); ++r) {
            const QTableWidgetItem* it = t->item(r, c);
            if (!it || t->isRowHidden(r) || t->columnSpan(r, c) > 1)
                continue;
            if (QString why = check(fm, it->text(), r); !why.isEmpty())
                return why;
        }
    }
    if (total > t->viewport()->width())
        return QStringLiteral("%1: columns %2 px in a %3 px table")
            .arg(t->accessibleName())
            .arg(total)
            .arg(t->viewport()->width());
    return {};
}
} // namespace

void TestFinish::tableColumnsAreReadableInEnglishAndGerman()
{
    // The Results, Fit and EDR results tables at 1366 x 738 in English and German: no word
    // broken inside ("Ausgabe" was 30 px wide and broke "Fahrzeuggeschwindigkeit" letter by
    // letter), no table scrolling sideways.
    const auto english = qScopeGuard([] { ui::installTranslators(QStringLiteral("en")); });
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("de")}) {
        delete m_window;
        ui::installTranslators(language);
        m_window = new ui::MainWindow;
        QVERIFY(m_window->openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
        m_window->resize(1366, 738);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        QTest::qWait(50);
        QTableWidget* results = m_window->resultsPanel()->table();
        QString why = unreadable(results);
        QVERIFY2(why.isEmpty(), qPrintable(language + QStringLiteral(": ") + why));
        QVERIFY(m_window->raisePanel(QStringLiteral("fit")));
        QSignalSpy finished(m_window->fitPanel(), &ui::FitPanel::fitFinished);
        QVERIFY(m_window->fitPanel()->runFit());
        QVERIFY(finished.wait(60000));
        QTest::qWait(50);
        const QList<QTableWidget*> fitTables = m_window->fitPanel()->findChildren<QTableWidget*>();
        QCOMPARE(fitTables.size(), 2);
        for (QTableWidget* t : fitTables) {
            QVERIFY(t->rowCount() > 0);
            why = unreadable(t);
            QVERIFY2(why.isEmpty(), qPrintable(language + QStringLiteral(": ") + why));
            // Every row shows (the panel scrolls as a whole, not the table).
            int rows = t->horizontalHeader()->height();
            for (int r = 0; r < t->rowCount(); ++r)
                rows += t->rowHeight(r);
            QVERIFY2(t->height() >= rows, qPrintable(QStringLiteral("%1: %2 px for %3 px of rows")
                                                         .arg(language)
                                                         .arg(t->height())
                                                         .arg(rows)));
        }
        QVERIFY(m_window->openExample(QStringLiteral("iptm2018-test3.trajecta.json")));
        QTest::qWait(100);
        QTableWidget* edr = m_window->edrWorkspace()->results()->table();
        QVERIFY(edr->isVisible());
        why = unreadable(edr);
        QVERIFY2(why.isEmpty(), qPrintable(language + QStringLiteral(": ") + why));
    }
}

// 5 ---------------------------------------------------------------------------------------

void TestFinish::singularIsNotDetermined()
{
    core::FitParameterResult p;
    p.determined = true;
    p.stdError = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(!ui::fitParameterDetermined(p));
    QCOMPARE(ui::fitDeterminedText(p), QStringLiteral("no"));
    p.stdError = 0.1;
    p.atBound = true;
    QVERIFY(ui::fitParameterDetermined(p));
    QCOMPARE(ui::fitDeterminedText(p), QStringLiteral("yes, at a bound"));
}

// 6 ---------------------------------------------------------------------------------------

void TestFinish::saveReopenSaveIsAFixedPoint()
{
    // Each bundled example opened and saved unchanged, byte for byte; the pulse tables go
    // along (a case reads them from beside itself).
    QTemporaryDir dir;
    const QDir examples(QStringLiteral(TRAJECTA_EXAMPLES_DIR));
    for (const QString& name : examples.entryList(QDir::Files))
        QVERIFY(QFile::copy(examples.filePath(name), dir.filePath(name)));
    const QStringList cases = examples.entryList({QStringLiteral("*.trajecta.json")});
    QVERIFY(cases.size() >= 5);
    for (const QString& name : cases) {
        const QString source = examples.filePath(name);
        const QString copy = dir.filePath(name);
        QVERIFY2(m_window->openFile(copy, true), qPrintable(name));
        QString error;
        QVERIFY2(m_window->document()->save(copy, &error), qPrintable(error));
        // The bundled examples are written as the writer writes: a save changes nothing.
        QVERIFY2(readAll(copy) == readAll(source), qPrintable(name));
    }
}

void TestFinish::oneEditIsOneLine()
{
    QTemporaryDir dir;
    const QString source = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/rider-vault-2017.trajecta.json");
    const QString copy = dir.filePath(QStringLiteral("rv.trajecta.json"));
    QVERIFY(QFile::copy(source, copy));
    QVERIFY(m_window->openFile(copy, true));
    ui::CaseDocument* doc = m_window->document();
    // A value converted from another unit: 3.3 ft typed as 1.01 m.
    doc->setInputValue("h", core::toSI(41.3, "in"));
    QString error;
    QVERIFY2(doc->save(copy, &error), qPrintable(error));
    const QString after = readAll(copy);
    QCOMPARE(changedLines(readAll(source), after), 1);
    QVERIFY2(after.contains(QStringLiteral("\"h\": \"3.44167 ft\"")), qPrintable(after));
}

void TestFinish::unitSwitchMarksModified()
{
    ui::CaseDocument* doc = m_window->document();
    QVERIFY(!doc->isModified());
    QSignalSpy modified(doc, &ui::CaseDocument::modifiedChanged);
    doc->setUnitSystem(core::UnitSystem::Metric);
    QVERIFY(doc->isModified());
    QVERIFY(m_window->isWindowModified());
    QCOMPARE(modified.count(), 1);
    doc->setUnitSystem(core::UnitSystem::Imperial); // back as the file has it
    QVERIFY(!doc->isModified());
    doc->setUnitSystem(core::UnitSystem::Metric);
    QTemporaryDir dir;
    QString error;
    QVERIFY(doc->save(dir.filePath(QStringLiteral("m.trajecta.json")), &error));
    QVERIFY(!doc->isModified());
    QVERIFY(!m_window->isWindowModified());
}

void TestFinish::saveAsNameAndShortcut()
{
    ui::CaseDocument* doc = m_window->document();
    doc->setDetails({QStringLiteral("S8: wrap / 2017?"), {}, {}, {}, {}});
    const QString name = m_window->suggestedFileName();
    for (QChar bad : QStringLiteral(":/\\*?\"<>|"))
        QVERIFY2(!name.contains(bad), qPrintable(name));
    QCOMPARE(name, QStringLiteral("S8 - wrap - 2017"));
    QAction* saveAs = findAction(m_window, QStringLiteral("Save As\u2026"));
    QVERIFY(saveAs);
    QVERIFY(saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
}

void TestFinish::everyExampleOpensWithoutError()
{
    for (const QString& name : QDir(QStringLiteral(TRAJECTA_EXAMPLES_DIR))
                                   .entryList({QStringLiteral("*.trajecta.json")})) {
        QVERIFY2(m_window->openFile(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + name, true),
                 qPrintable(name));
        ui::CaseDocument* doc = m_window->document();
        if (doc->isAnalysing()) {
            QSignalSpy finished(doc, &ui::CaseDocument::fullAnalysisFinished);
            QVERIFY(finished.wait(120000));
        }
        QVERIFY2(doc->errors().isEmpty(),
                 qPrintable(name + QStringLiteral(": ") + doc->errors().join(QLatin1Char('\n'))));
    }
}

// 7 ---------------------------------------------------------------------------------------

void TestFinish::caseDetailsAreUndoable()
{
    ui::CaseDocument* doc = m_window->document();
    const ui::CaseDocument::Details before = doc->details();
    const ui::CaseDocument::Details after{QStringLiteral("Case 17-0042"),
                                          QStringLiteral("A. Reyes"),
                                          QStringLiteral("County Sheriff's Office"),
                                          QStringLiteral("2017-06-14"), QStringLiteral("Dry road.")};
    doc->setDetails(after);
    QVERIFY(doc->isModified());
    QCOMPARE(doc->details(), after);
    QCOMPARE(QString::fromStdString(doc->caseData().investigator), QStringLiteral("A. Reyes"));
    QCOMPARE(QString::fromStdString(doc->caseData().agency),
             QStringLiteral("County Sheriff's Office"));
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("Case 17-0042")) ||
            !doc->filePath().isEmpty());
    doc->undoStack()->undo();
    QCOMPARE(doc->details(), before);
    doc->undoStack()->redo();
    // The report prints them.
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("r.pdf"));
    QString error;
    QVERIFY2(m_window->exportReport(pdf, &error), qPrintable(error));
    QVERIFY(QFileInfo(pdf).size() > 1000);
    // And the file keeps them.
    QVERIFY(doc->save(dir.filePath(QStringLiteral("d.trajecta.json")), &error));
    const core::Case back =
        core::readCaseFile(dir.filePath(QStringLiteral("d.trajecta.json")).toStdString());
    QCOMPARE(QString::fromStdString(back.notes), QStringLiteral("Dry road."));
    QCOMPARE(QString::fromStdString(back.date), QStringLiteral("2017-06-14"));
}

void TestFinish::manualIsBundled()
{
    QVERIFY(QFile::exists(QStringLiteral(":/manual/README.md")));
    QVERIFY(QFile::exists(QStringLiteral(":/manual/pedestrian-throw.md")));
    QVERIFY(findAction(m_window, QStringLiteral("Manual")));
    m_window->showManual();
    auto* browser = m_window->findChild<QTextBrowser*>(QStringLiteral("ManualBrowser"));
    QVERIFY(browser);
    QVERIFY(browser->toPlainText().contains(QStringLiteral("Trajecta documentation")));
    browser->close();
}

void TestFinish::tablesCopyAsTsvAndCsv()
{
    QTableWidget table(2, 2);
    table.setHorizontalHeaderLabels({QStringLiteral("Output"), QStringLiteral("Model")});
    table.setItem(0, 0, new QTableWidgetItem(QStringLiteral("throw, total")));
    table.setItem(0, 1, new QTableWidgetItem(QStringLiteral("12.5 ft")));
    table.setItem(1, 0, new QTableWidgetItem(QStringLiteral("say \"hi\"")));
    table.setItem(1, 1, new QTableWidgetItem(QStringLiteral("1 s")));
    QCOMPARE(ui::tableText(&table, QLatin1Char('\t')),
             QStringLiteral("Output\tModel\nthrow, total\t12.5 ft\nsay \"hi\"\t1 s\n"));
    QCOMPARE(ui::tableText(&table, QLatin1Char(',')),
             QStringLiteral("Output,Model\n\"throw, total\",12.5 ft\n\"say \"\"hi\"\"\",1 s\n"));
    // The results panel's table: every visible output, and a CSV file.
    QTableWidget* results = m_window->resultsPanel()->table();
    const QString tsv = ui::tableText(results, QLatin1Char('\t'));
    int visible = 0; // outputs shown (each under its name's caption row)
    for (int r = 0; r < results->rowCount(); ++r)
        visible += !results->isRowHidden(r) &&
                   !results->item(r, 0)->data(ui::kCaptionRowRole).toBool();
    QCOMPARE(int(tsv.count(QLatin1Char('\n'))), visible + 1);
    QTemporaryDir dir;
    QString error;
    QVERIFY(ui::exportTableCsv(results, dir.filePath(QStringLiteral("r.csv")), &error));
    QVERIFY(readAll(dir.filePath(QStringLiteral("r.csv")))
                .startsWith(QStringLiteral("Symbol,Output,Model,Measured,Residual\n")));
    QVERIFY(!ui::exportTableCsv(results, QStringLiteral("/nonexistent/dir/r.csv"), &error));
    QVERIFY(!error.isEmpty());
    // Both actions are in the table's context menu.
    QStringList texts;
    for (QAction* a : results->actions())
        texts << a->text().remove(QLatin1Char('&'));
    QVERIFY(texts.contains(QStringLiteral("Copy (TSV)")));
    QVERIFY(texts.contains(QStringLiteral("Export CSV\u2026")));
}

void TestFinish::figuresExportAsPngSvgPdf()
{
    QTemporaryDir dir;
    const QList<ui::FigureView*> views{m_window->sceneView(), m_window->plotsPanel()->throwPlot(),
                                       m_window->plotsPanel()->timePlot()};
    for (ui::FigureView* v : views) {
        v->resize(640, 400);
        for (const char* suffix : {"png", "svg", "pdf"}) {
            const QString path =
                dir.filePath(v->objectName() + QLatin1Char('.') + QLatin1String(suffix));
            QString error;
            QVERIFY2(v->exportFigure(path, &error), qPrintable(error));
            QVERIFY2(QFileInfo(path).size() > 500, qPrintable(path));
        }
        const QImage png(dir.filePath(v->objectName() + QStringLiteral(".png")));
        QCOMPARE(png.size(), QSize(1280, 800));
        QVERIFY(readAll(dir.filePath(v->objectName() + QStringLiteral(".svg")))
                    .contains(QStringLiteral("<svg")));
        QVERIFY(readAll(dir.filePath(v->objectName() + QStringLiteral(".pdf")))
                    .startsWith(QStringLiteral("%PDF")));
    }
    QString error;
    QVERIFY(!m_window->sceneView()->exportFigure(dir.filePath(QStringLiteral("x.bmp")), &error));
    QVERIFY(error.contains(QStringLiteral(".png")));
}

void TestFinish::interfaceFollowsLocaleFilesKeepPoint()
{
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    QCOMPARE(ui::formatDisplay(core::toSI(12.5, "ft"), core::Dimension::Length,
                               core::UnitSystem::Imperial, 2),
             QStringLiteral("12,50 ft"));
    ui::CaseDocument* doc = m_window->document();
    doc->setInputValue("h", core::toSI(3.25, "ft"));
    QTableWidget* results = m_window->resultsPanel()->table();
    bool comma = false;
    for (int r = 0; r < results->rowCount(); ++r)
        comma = comma ||
                (results->item(r, 2) && results->item(r, 2)->text().contains(QLatin1Char(',')));
    QVERIFY(comma);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("de.trajecta.json"));
    QString error;
    QVERIFY(doc->save(path, &error));
    const QString text = readAll(path);
    // S8's h carries an uncertainty: its value is the object's "value".
    QVERIFY2(text.contains(QStringLiteral("\"3.25 ft\"")), qPrintable(text));
    QVERIFY(core::readCaseFile(path.toStdString()).pedestrian.has_value());
}

QTEST_MAIN(TestFinish)
#include "test_finish.moc"
