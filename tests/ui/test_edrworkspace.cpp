// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The EDR workspace offscreen (issue 9): the IPTM example opens in it with its four
// recorders; dragging a recorder changes the results exactly as the engine computes them, is
// one undo step, and undo restores the previous values exactly; the maps are not blank and
// the R0 overlay lies where the engine puts the line; the Monte Carlo completes with the
// command line's numbers and can be cancelled; the pulse import of the published recorder-A
// table picks 100 ms however the table is written; File > New offers an EDR case; the
// editors refuse impossible values inline. Every bundled example opens from File > Open
// Example as an untitled case with the results `trajecta-cli run` gives for the file, and a
// save of the IPTM example takes its pulse tables along. The known true values of the Monte
// Carlo are saved in the case and come back with undo and on reopening. The EDR workspace
// fits a 1366 x 768 screen in English and in German, each panel inside its dock.

#include "clirunner.h"
#include "document/casedocument.h"
#include "edr/analysis.h"
#include "edr/edreditorpanel.h"
#include "edr/edrmapspanel.h"
#include "edr/edrmontecarlopanel.h"
#include "edr/edrresultspanel.h"
#include "edr/edrworkspace.h"
#include "edr/pulseimportdialog.h"
#include "edr/vehiclediagramview.h"
#include "i18n/i18n.h"
#include "mainwindow.h"
#include "panels/quantityrow.h"
#include "views/heatmapview.h"
#include "views/histogramview.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace trajecta;

namespace {

const QString kIptm = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");

void sendMouse(QWidget* w, QEvent::Type type, QPointF p, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, p, w->mapToGlobal(p), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

QString readFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

QString readText(const char* name)
{
    QFile f(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + QString::fromLatin1(name));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

/// The same analysis, computed by the core from the document's case, to compare with.
core::EdrAnalysis engine(const ui::CaseDocument* doc)
{
    core::EdrAnalysisOptions o;
    o.monteCarlo = false;
    return core::analyseEdr(*doc->edr(), o);
}

void compareRecorders(const core::EdrAnalysis& a, const core::EdrAnalysis& b)
{
    QCOMPARE(a.recorders.size(), b.recorders.size());
    for (std::size_t k = 0; k < a.recorders.size(); ++k) {
        const auto& x = a.recorders[k].chain;
        const auto& y = b.recorders[k].chain;
        QCOMPARE(x.R.det, y.R.det);
        QCOMPARE(x.dvCg[0].x, y.dvCg[0].x);
        QCOMPARE(x.dvCg[0].y, y.dvCg[0].y);
        QCOMPARE(x.dw[0], y.dw[0]);
        QCOMPARE(x.closingSpeed, y.closingSpeed);
    }
}

/// The `run` document of a case file.
QJsonObject cliRun(const QString& path)
{
    const trajecta::testing::CliRun r = trajecta::testing::runCli({QStringLiteral("run"), path});
    if (r.exitCode != 0)
        qWarning("trajecta-cli run %s: exit %d: %s", qPrintable(path), r.exitCode,
                 r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

/// `si` against a {value, unit} object of the CLI (12 significant digits): "" when equal.
QString differs(const char* what, double si, const QJsonValue& cli)
{
    const QJsonObject q = cli.toObject();
    const std::string unit = q.value(QStringLiteral("unit")).toString().toStdString();
    const double gui = unit.empty() ? si : core::fromSI(si, unit);
    const double value = q.value(QStringLiteral("value")).toDouble(std::nan(""));
    if (std::abs(gui - value) <= 1e-9 * std::max(std::abs(value), 1e-6))
        return {};
    return QStringLiteral("%1: GUI %2, CLI %3 %4")
        .arg(QString::fromLatin1(what))
        .arg(gui, 0, 'g', 15)
        .arg(value, 0, 'g', 15)
        .arg(QString::fromStdString(unit));
}

/// The document's results against the CLI's `run` of the same case: "" when the same.
QString compareWithCli(const ui::CaseDocument* doc, const QJsonObject& run)
{
    if (doc->hasPedestrian() != run.contains(QStringLiteral("pedestrian")) ||
        doc->hasEdr() != run.contains(QStringLiteral("edr")))
        return QStringLiteral("not the same sections");
    if (doc->hasPedestrian()) {
        const QJsonObject cli = run.value(QStringLiteral("pedestrian"))
                                    .toObject()
                                    .value(QStringLiteral("outputs"))
                                    .toObject();
        const core::PedestrianOutputs& out = doc->outputs();
        int n = 0;
        for (const core::PedestrianOutputRule& r : core::pedestrianOutputRules()) {
            if (r.vehicle && !out.vehicleOutputs)
                continue;
            ++n;
            const QString d = differs(r.name, out.*r.member, cli.value(QLatin1String(r.name)));
            if (!d.isEmpty())
                return d;
        }
        if (n == 0 || n != cli.size())
            return QStringLiteral("GUI %1 outputs, CLI %2").arg(n).arg(cli.size());
    }
    if (doc->hasEdr()) {
        const QJsonArray cli = run.value(QStringLiteral("edr"))
                                   .toObject()
                                   .value(QStringLiteral("recorders"))
                                   .toArray();
        const auto& recs = doc->edrAnalysis().recorders;
        if (static_cast<qsizetype>(recs.size()) != cli.size())
            return QStringLiteral("GUI %1 recorders, CLI %2").arg(recs.size()).arg(cli.size());
        for (qsizetype k = 0; k < cli.size(); ++k) {
            const core::EdrRecorderAnalysis& a = recs[static_cast<std::size_t>(k)];
            const QJsonObject c = cli[k].toObject();
            const core::Vec2& dv = a.chain.dvCg[static_cast<std::size_t>(a.vehicle - 1)];
            const QJsonArray cdv = c.value(QStringLiteral("dv_cg")).toArray();
            // A recorder on the R0 line has no estimate, here or there.
            if (a.status != core::EdrStatus::Ok) {
                if (c.contains(QStringLiteral("closing_speed")))
                    return QString::fromStdString(a.name) + QStringLiteral(": status differs");
                continue;
            }
            QString d = differs("dv_cg x", dv.x, cdv[0]);
            if (d.isEmpty())
                d = differs("dv_cg y", dv.y, cdv[1]);
            if (d.isEmpty())
                d = differs("closing_speed", a.chain.closingSpeed,
                            c.value(QStringLiteral("closing_speed")));
            if (!d.isEmpty())
                return QString::fromStdString(a.name) + QStringLiteral(" ") + d;
        }
    }
    return {};
}

/// The action of File > Open Example that opens `name`.
QAction* exampleAction(ui::MainWindow* w, const QString& name)
{
    for (QMenu* m : w->menuBar()->findChildren<QMenu*>())
        for (QAction* a : m->actions())
            if (a->text() == name && !a->menu())
                return a;
    return nullptr;
}

} // namespace

class TestEdrWorkspace : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }
    void init()
    {
        m_window = new ui::MainWindow;
        QVERIFY(m_window->openFile(kIptm, true));
        m_window->resize(1600, 1000);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
    }
    void cleanup()
    {
        while (m_window->document()->undoStack()->canUndo())
            m_window->document()->undoStack()->undo();
        delete m_window;
        m_window = nullptr;
    }

    void opensIptmInTheEdrWorkspace()
    {
        ui::CaseDocument* doc = m_window->document();
        QVERIFY(doc->hasEdr());
        QVERIFY(!doc->hasPedestrian());
        QCOMPARE(m_window->workspaces()->currentIndex(), 1);
        QVERIFY(!m_window->workspaces()->isTabEnabled(0));
        ui::EdrWorkspace* ws = m_window->edrWorkspace();
        QVERIFY(ws->isVisible());
        QCOMPARE(ws->diagram()->diagramFigure()->data().recorders.size(), std::size_t(4));
        QCOMPARE(ws->results()->table()->columnCount(), 4);
        QCOMPARE(ws->results()->table()->horizontalHeaderItem(0)->text(), QStringLiteral("EDR A"));
        QCOMPARE(ws->recorders()->selector()->count(), 4);
        // Recorder A read from its pulse: 100 ms, as the command line finds it.
        QCOMPARE(*doc->edrAnalysis().recorders[0].pulseEnd, 0.100);
        // The warnings are the core's diagnostics, one list entry each.
        QCOMPARE(ws->results()->diagnosticsList()->count(),
                 int(doc->edrAnalysis().allDiagnostics().size()));
        // The pedestrian docks are not shown over the EDR workspace.
        for (QDockWidget* d : m_window->findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly))
            QVERIFY2(!d->isVisible(), qPrintable(d->objectName()));
    }

    void dragIsExactAndOneUndoStep()
    {
        ui::CaseDocument* doc = m_window->document();
        ui::VehicleDiagramView* diagram = m_window->edrWorkspace()->diagram();
        const core::EdrAnalysis before = doc->edrAnalysis();
        const core::Vec2 startPos = doc->edr()->recorders[0].recorder.position();
        const auto at = diagram->recorderPixel(0);
        QVERIFY(at);
        const int steps = doc->undoStack()->count();
        const quint64 maps = m_window->edrWorkspace()->maps()->computeCount();
        sendMouse(diagram, QEvent::MouseButtonPress, *at, Qt::LeftButton);
        for (int i = 1; i <= 10; ++i)
            sendMouse(diagram, QEvent::MouseMove, *at + QPointF(2.0 * i, -1.0 * i), Qt::LeftButton);
        const QPointF end = *at + QPointF(20, -10);
        sendMouse(diagram, QEvent::MouseButtonRelease, end, Qt::NoButton);
        // One step for the whole drag, and the maps followed each move.
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QVERIFY(m_window->edrWorkspace()->maps()->computeCount() >= maps + 10);
        const core::Vec2 moved = doc->edr()->recorders[0].recorder.position();
        const core::Vec2 expected = diagram->diagramFigure()->toVehicle(end);
        QCOMPARE(moved.x, expected.x);
        QCOMPARE(moved.y, expected.y);
        QVERIFY(std::abs(moved.x - startPos.x) > 0.05);
        // The results are the engine's for the moved recorder, exactly.
        compareRecorders(doc->edrAnalysis(), engine(doc));
        QVERIFY(doc->edrAnalysis().recorders[0].chain.dvCg[0].x !=
                before.recorders[0].chain.dvCg[0].x);
        // The table shows them.
        const QString shown =
            m_window->edrWorkspace()->results()->table()->item(7, 0)->text(); // |dv^CG|
        QVERIFY(!shown.isEmpty());
        doc->undoStack()->undo();
        QCOMPARE(doc->edr()->recorders[0].recorder.position().x, startPos.x);
        QCOMPARE(doc->edr()->recorders[0].recorder.position().y, startPos.y);
        compareRecorders(doc->edrAnalysis(), before);
        QCOMPARE(m_window->edrWorkspace()->results()->table()->item(7, 0)->text() != shown, true);
    }

    void impulseCentroidDrag()
    {
        ui::CaseDocument* doc = m_window->document();
        ui::VehicleDiagramView* diagram = m_window->edrWorkspace()->diagram();
        const core::Vec2 r0 = doc->edr()->vehicles[0].impulseCentroid();
        const QPointF at = diagram->impulseCentroidPixel();
        sendMouse(diagram, QEvent::MouseButtonPress, at, Qt::LeftButton);
        sendMouse(diagram, QEvent::MouseMove, at + QPointF(-15, 0), Qt::LeftButton);
        sendMouse(diagram, QEvent::MouseButtonRelease, at + QPointF(-15, 0), Qt::NoButton);
        const core::Vec2 r1 = doc->edr()->vehicles[0].impulseCentroid();
        QVERIFY(r1.x < r0.x);
        QCOMPARE(r1.y, diagram->diagramFigure()->toVehicle(at + QPointF(-15, 0)).y);
        compareRecorders(doc->edrAnalysis(), engine(doc));
        // The maps use the new centroid.
        QVERIFY2(m_window->edrWorkspace()->maps()->statusText().isEmpty(),
                 qPrintable(m_window->edrWorkspace()->maps()->statusText()));
        QCOMPARE(m_window->edrWorkspace()->maps()->map()->scenario().impulseCentroid.x, r1.x);
    }

    void mapsNotBlankAndR0LineWhereTheEngineSaysIt()
    {
        ui::EdrMapsPanel* maps = m_window->edrWorkspace()->maps();
        QVERIFY(maps->map());
        QCOMPARE(maps->map()->grid().nx, 200);
        QCOMPARE(maps->map()->grid().ny, 80);
        // The overlay's line is the engine's R0 line of vehicle 1.
        const core::EdrR0Line& engineLine = m_window->document()->edrAnalysis().r0Lines[0];
        const core::EdrMapOverlays& o = maps->map()->overlays();
        QVERIFY(o.r0Line.exists);
        QVERIFY(std::abs(o.r0Line.foot.x - engineLine.foot.x) < 1e-12);
        QVERIFY(std::abs(o.r0Line.foot.y - engineLine.foot.y) < 1e-12);
        for (ui::HeatMapView* view : {maps->longitudinalView(), maps->lateralView()}) {
            QVERIFY(view->isVisible());
            const QImage img = view->grab().toImage();
            const auto* fig = view->heatMapFigure();
            const QRectF plot = fig->mapRect();
            QSet<QRgb> colours;
            for (int y = int(plot.top()) + 2; y < int(plot.bottom()) - 2; y += 3)
                for (int x = int(plot.left()) + 2; x < int(plot.right()) - 2; x += 3)
                    colours.insert(img.pixel(x, y));
            QVERIFY2(colours.size() > 20, "the map looks blank");
            // Along the R0 line, inside the map: the overlay's ink within a pixel.
            const core::Vec2 a = o.r0LineEnds[0], b = o.r0LineEnds[1];
            int onLine = 0, samples = 0;
            for (double t = 0.05; t < 0.96; t += 0.05) {
                const QPointF px = fig->toPixel({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
                if (!plot.adjusted(3, 3, -3, -3).contains(px))
                    continue;
                ++samples;
                bool dark = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const QColor c = img.pixelColor(int(px.x()) + dx, int(px.y()) + dy);
                        dark = dark || c.red() + c.green() + c.blue() < 90;
                    }
                onLine += dark ? 1 : 0;
            }
            QVERIFY2(samples >= 3, "the R0 line should cross the IPTM map");
            QCOMPARE(onLine, samples);
        }
        // Scenario selector: longitudinal only changes the map.
        const float before = maps->map()->dvyAt(20, 40);
        maps->modificationBox()->setCurrentIndex(3);
        QVERIFY(maps->map()->scenario().modification == core::EdrMapModification::LongitudinalOnly);
        QVERIFY(maps->map()->dvyAt(20, 40) != before);
        // A custom PDOF and magnitude.
        maps->scenarioBox()->setCurrentIndex(maps->scenarioBox()->count() - 1);
        QVERIFY(maps->map());
        QVERIFY(std::abs(core::norm(maps->map()->scenario().dvCg) - core::toSI(5.0, "mph")) < 1e-9);
    }

    void monteCarloCompletesAndCanBeCancelled()
    {
        ui::CaseDocument* doc = m_window->document();
        ui::EdrMonteCarloPanel* mc = m_window->edrWorkspace()->monteCarlo();
        // Fewer samples for the test (one undo step through the document).
        core::EdrCase c = *doc->edr();
        c.montecarlo->samples = 20000;
        doc->setEdr(c, QStringLiteral("samples"));
        QVERIFY(mc->start());
        QVERIFY(mc->isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!mc->isRunning(), 120000);
        QVERIFY(!mc->wasCancelled());
        QVERIFY(mc->result());
        // The command line's numbers: the same analysis by the core.
        const core::EdrAnalysis cli = core::analyseEdr(*doc->edr());
        for (std::size_t k = 0; k < cli.recorders.size(); ++k) {
            const auto& mine = (*mc->result()->recorders[k].montecarlo)[core::EdrOutput::DvCgY];
            const auto& theirs = (*cli.recorders[k].montecarlo)[core::EdrOutput::DvCgY];
            QCOMPARE(mine.p05, theirs.p05);
            QCOMPARE(mine.p95, theirs.p95);
        }
        QVERIFY(mc->histogram(1)->histogramFigure()->data().samples > 0);
        QVERIFY(!m_window->edrWorkspace()->results()->table()->item(14, 0)->text().contains(
            QStringLiteral("not run")));

        // Cancel: a run of many samples stops and adopts nothing.
        c.montecarlo->samples = 2'000'000;
        doc->setEdr(c, QStringLiteral("samples"));
        QVERIFY(!mc->result());
        QSignalSpy progress(mc, &ui::EdrMonteCarloPanel::progress);
        QVERIFY(mc->start());
        QTRY_VERIFY_WITH_TIMEOUT(progress.count() > 0, 60000);
        mc->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(!mc->isRunning(), 60000);
        QVERIFY(mc->wasCancelled());
        QVERIFY(!mc->result());
        QVERIFY(m_window->edrWorkspace()->results()->table()->item(14, 0)->text().contains(
            QStringLiteral("not run")));
    }

    void pulseImportPicks100ms()
    {
        ui::CaseDocument* doc = m_window->document();
        const core::EdrRecorder& a = doc->edr()->recorders[0].recorder;
        const QString csv = readText("iptm2018-test3-edr-A.csv");
        QVERIFY(!csv.isEmpty());
        ui::PulseImportDialog d(a, doc->unitSystem());
        d.setText(csv, QStringLiteral("edr-A.csv"));
        QVERIFY2(d.pulse(), qPrintable(d.errorText()));
        QCOMPARE(d.pulse()->samples()[d.endIndex()].time, 0.100);
        QVERIFY(!d.endOverridden());
        QVERIFY(d.warningsList()->count() > 0);
        // A semicolon table with decimal commas and a byte-order mark: the same pulse.
        QString european =
            QStringLiteral("\uFEFF\"Time (msec)\";\"Longitudinal (MPH)\";\"Lateral (MPH)\"\n");
        for (const QString& line : csv.split(QLatin1Char('\n'))) {
            if (line.isEmpty() || line.startsWith(QLatin1Char('#')) ||
                line.startsWith(QLatin1String("time")))
                continue;
            QString l = line;
            l.replace(QLatin1Char(','), QLatin1Char(';'))
                .replace(QLatin1Char('.'), QLatin1Char(','));
            european += l + QLatin1Char('\n');
        }
        ui::PulseImportDialog e(a, doc->unitSystem());
        e.setText(european, QStringLiteral("pasted"));
        QVERIFY2(e.pulse(), qPrintable(e.errorText()));
        QCOMPARE(e.pulse()->samples().size(), d.pulse()->samples().size());
        for (std::size_t i = 0; i < d.pulse()->samples().size(); ++i)
            QCOMPARE(e.pulse()->samples()[i].longitudinal, d.pulse()->samples()[i].longitudinal);
        QCOMPARE(e.pulse()->samples()[e.endIndex()].time, 0.100);
        // Drag the end marker to 90 ms: an override.
        ui::PulsePlot* plot = e.plot();
        plot->resize(600, 300);
        const double x90 = plot->timeToPixel(0.090);
        sendMouse(plot, QEvent::MouseButtonPress, QPointF(x90, 100), Qt::LeftButton);
        sendMouse(plot, QEvent::MouseButtonRelease, QPointF(x90, 100), Qt::NoButton);
        QCOMPARE(e.pulse()->samples()[e.endIndex()].time, 0.090);
        QVERIFY(e.endOverridden());
        // Applied to recorder B through the document: one step, the engine's reading.
        core::EdrCase c = *doc->edr();
        e.applyTo(c.recorders[1]);
        const int steps = doc->undoStack()->count();
        doc->setEdr(c, QStringLiteral("import"));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(*doc->edrAnalysis().recorders[1].pulseEnd, 0.090);
        QCOMPARE(doc->edrAnalysis().recorders[1].readingRecorder.x,
                 e.pulse()->samples()[e.endIndex()].longitudinal);
        compareRecorders(doc->edrAnalysis(), engine(doc));
        // A bad table names the row and the column, and nothing can be applied.
        ui::PulseImportDialog bad(a, doc->unitSystem());
        bad.setText(
            QStringLiteral("Time (msec);Longitudinal (mph);Lateral (mph)\n10;1;0\n20;abc;0\n"),
            QStringLiteral("pasted"));
        QVERIFY(!bad.pulse());
        QVERIFY2(bad.errorText().contains(QStringLiteral("row 3")), qPrintable(bad.errorText()));
        QVERIFY(bad.errorText().contains(QStringLiteral("Longitudinal (mph)")));
        // The column-mapping step for headers that say nothing.
        ui::PulseImportDialog mapped(a, doc->unitSystem());
        mapped.setText(QStringLiteral("c1\tc2\tc3\n10\t0\t1\n20\t0\t2\n"),
                       QStringLiteral("pasted"));
        QVERIFY(mapped.pulse()); // first three columns until the user maps them
        mapped.columnBox(1)->setCurrentIndex(2);
        emit mapped.columnBox(1)->activated(2);
        mapped.columnBox(2)->setCurrentIndex(1);
        emit mapped.columnBox(2)->activated(1);
        QVERIFY(mapped.pulse());
        QCOMPARE(mapped.pulse()->samples()[1].longitudinal, core::toSI(2.0, "mph"));
        QCOMPARE(mapped.pulse()->samples()[1].lateral, 0.0);
    }

    void newEdrCaseAndWorkspaceSwitching()
    {
        m_window->newEdrCase();
        ui::CaseDocument* doc = m_window->document();
        QVERIFY(doc->hasEdr());
        QVERIFY(!doc->hasPedestrian());
        QCOMPARE(m_window->workspaces()->currentIndex(), 1);
        QVERIFY(!core::hasError(doc->edrAnalysis().allDiagnostics()));
        QCOMPARE(m_window->edrWorkspace()->diagram()->diagramFigure()->data().recorders.size(),
                 std::size_t(1));
        m_window->openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json"));
        QCOMPARE(m_window->workspaces()->currentIndex(), 0);
        QVERIFY(!m_window->workspaces()->isTabEnabled(1));
        QVERIFY(m_window->findChild<QDockWidget*>(QStringLiteral("ParametersDock"))->isVisible());
    }

    void editorsRefuseImpossibleValuesInline()
    {
        ui::CaseDocument* doc = m_window->document();
        ui::EdrEditorPanel* vehicles = m_window->edrWorkspace()->vehicles();
        ui::QuantityRow* weight = vehicles->row(QStringLiteral("weight"));
        QVERIFY(weight);
        const double mass = doc->edr()->vehicles[0].mass.si();
        const int steps = doc->undoStack()->count();
        emit weight->valueEdited(-10.0);
        QCOMPARE(doc->undoStack()->count(), steps);
        QCOMPARE(doc->edr()->vehicles[0].mass.si(), mass);
        QVERIFY(!weight->message().isEmpty());
        emit weight->valueEdited(1500.0);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(doc->edr()->vehicles[0].mass.si(), 1500.0);
        compareRecorders(doc->edrAnalysis(), engine(doc));
        // A warning of the core shows under its field: the MacInnis estimate on the inertia.
        QVERIFY(!vehicles->row(QStringLiteral("yaw_inertia"))->message().isEmpty());
    }

    void everyBundledExampleFromTheMenuEqualsTheCli()
    {
        const QStringList files =
            QDir(QStringLiteral(TRAJECTA_EXAMPLES_DIR))
                .entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 5);
        QCOMPARE(ui::MainWindow::exampleNames(), files);
        ui::CaseDocument* doc = m_window->document();
        for (const QString& name : files) {
            QAction* a = exampleAction(m_window, name);
            QVERIFY2(a, qPrintable(name));
            a->trigger();
            // Untitled (Save asks for a name), unmodified, with no error of the reader.
            QVERIFY2(doc->filePath().isEmpty(), qPrintable(name));
            QVERIFY(!doc->isModified());
            QCOMPARE(m_window->workspaces()->currentIndex(), doc->hasPedestrian() ? 0 : 1);
            if (doc->hasPedestrian() && !doc->hasFullAnalysis() && doc->isAnalysing()) {
                QSignalSpy done(doc, &ui::CaseDocument::fullAnalysisFinished);
                QVERIFY(done.wait(120000));
            }
            const QJsonObject run = cliRun(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + name);
            QVERIFY2(!run.isEmpty(), qPrintable(name));
            const QString d = compareWithCli(doc, run);
            QVERIFY2(d.isEmpty(), qPrintable(name + QStringLiteral(": ") + d));
        }
        // The IPTM example read its two pulse tables (A at 100 ms, C at 90 ms).
        exampleAction(m_window, QStringLiteral("iptm2018-test3.trajecta.json"))->trigger();
        QCOMPARE(*doc->edrAnalysis().recorders[0].pulseEnd, 0.100);
        QCOMPARE(*doc->edrAnalysis().recorders[2].pulseEnd, 0.090);
    }

    void savedExampleTakesItsPulseTables()
    {
        ui::CaseDocument* doc = m_window->document();
        QVERIFY(m_window->openExample(QStringLiteral("iptm2018-test3.trajecta.json")));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("test3.trajecta.json"));
        QString error;
        QVERIFY2(doc->save(path, &error), qPrintable(error));
        for (const char* table : {"iptm2018-test3-edr-A.csv", "iptm2018-test3-edr-C.csv"}) {
            QFile copy(dir.filePath(QString::fromLatin1(table)));
            QVERIFY2(copy.open(QIODevice::ReadOnly), table);
            QCOMPARE(QString::fromUtf8(copy.readAll()), readText(table));
        }
        QCOMPARE(compareWithCli(doc, cliRun(path)), QString());
        // A second save into the same folder finds the same tables there.
        QVERIFY2(doc->save(path, &error), qPrintable(error));

        // Into a folder with another table of the same name: refused, nothing written.
        QTemporaryDir other;
        QFile clash(other.filePath(QStringLiteral("iptm2018-test3-edr-A.csv")));
        QVERIFY(clash.open(QIODevice::WriteOnly));
        clash.write("time_ms,longitudinal_mph,lateral_mph\n10,1,0\n");
        clash.close();
        const QString otherPath = other.filePath(QStringLiteral("test3.trajecta.json"));
        QVERIFY(!doc->save(otherPath, &error));
        QVERIFY2(error.contains(QStringLiteral("iptm2018-test3-edr-A.csv")), qPrintable(error));
        QVERIFY(!QFile::exists(otherPath));
        QCOMPARE(doc->filePath(), QFileInfo(path).absoluteFilePath());
    }

    void fitsA1366ScreenInEnglishAndGerman_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("de") << QStringLiteral("de");
    }
    void fitsA1366ScreenInEnglishAndGerman()
    {
        QFETCH(QString, language);
        QCOMPARE(ui::installTranslators(language).language, language);
        // A window made in that language, on the IPTM case, at a 1366 x 768 laptop's size.
        ui::MainWindow w;
        QVERIFY(w.openFile(kIptm, true));
        w.resize(1366, 738);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.workspaces()->currentIndex(), 1);
        const int minimum = w.minimumSizeHint().expandedTo(w.minimumSize()).width();
        const int workspace = w.edrWorkspace()->minimumSizeHint().width();
        // Who takes the room, for the message.
        QString parts = QStringLiteral("centre %1")
                            .arg(w.edrWorkspace()->centralWidget()->minimumSizeHint().width());
        for (auto* dock : w.edrWorkspace()->findChildren<QDockWidget*>())
            parts += QStringLiteral(", %1 %2/%3")
                         .arg(dock->objectName())
                         .arg(dock->minimumSizeHint().width())
                         .arg(dock->widget()->minimumSizeHint().width());
        QVERIFY2(minimum <= 1366 && workspace <= 1366,
                 qPrintable(QStringLiteral("window %1, EDR workspace %2: %3")
                                .arg(minimum)
                                .arg(workspace)
                                .arg(parts)));
        QVERIFY(w.width() <= 1366);
        // And the height of a 1366 x 768 screen less a 30-px panel.
        const int minimumHeight = w.minimumSizeHint().expandedTo(w.minimumSize()).height();
        QVERIFY2(
            minimumHeight <= 738,
            qPrintable(QStringLiteral("window height %1, EDR centre %2")
                           .arg(minimumHeight)
                           .arg(w.edrWorkspace()->centralWidget()->minimumSizeHint().height())));
        // Every panel within the room its dock gives it: nothing cut off by the scroll area.
        QStringList cut;
        for (auto* dock : w.edrWorkspace()->findChildren<QDockWidget*>()) {
            dock->show();
            dock->raise();
            QCoreApplication::processEvents();
            QWidget* panel = dock->widget();
            int room = dock->width();
            if (auto* scroll = qobject_cast<QScrollArea*>(panel)) {
                panel = scroll->widget();
                room = scroll->viewport()->width();
            }
            if (panel->minimumSizeHint().width() > room)
                cut << QStringLiteral("%1: %2 > %3")
                           .arg(dock->objectName())
                           .arg(panel->minimumSizeHint().width())
                           .arg(room);
        }
        ui::installTranslators(QStringLiteral("en"));
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral("; "))));
    }

    void knownTrueValuesSavedInTheCase()
    {
        ui::CaseDocument* doc = m_window->document();
        ui::EdrMonteCarloPanel* mc = m_window->edrWorkspace()->monteCarlo();
        auto* box = mc->findChildren<QCheckBox*>().at(0);
        const auto spins = mc->findChildren<QDoubleSpinBox*>();
        QVERIFY(spins.size() >= 4);
        QVERIFY(!box->isChecked());
        QVERIFY(!doc->edr()->known.dvCgX);
        const int steps = doc->undoStack()->count();
        box->setChecked(true);
        spins[0]->setValue(1.04);
        // One undo step for the box, one for the value: the case holds 1.04 mph.
        QCOMPARE(doc->undoStack()->count(), steps + 2);
        QVERIFY(doc->edr()->known.dvCgX);
        QCOMPARE(doc->edr()->known.dvCgX->si, core::toSI(1.04, "mph"));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("known.trajecta.json"));
        QString error;
        QVERIFY2(doc->save(path, &error), qPrintable(error));
        QVERIFY(readFile(path).contains(QStringLiteral("\"known\": {\"dv1_cg_x\": \"1.04 mph\"}")));
        // The command line accepts the field.
        QCOMPARE(trajecta::testing::runCli({QStringLiteral("check"), path}).exitCode, 0);
        QCOMPARE(compareWithCli(doc, cliRun(path)), QString());
        // Undo takes it away, and the field follows.
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QVERIFY(!doc->edr()->known.dvCgX);
        QVERIFY(!box->isChecked());
        // Reopened, the value is back in its field.
        QVERIFY(m_window->openFile(path, true));
        mc = m_window->edrWorkspace()->monteCarlo();
        QVERIFY(mc->findChildren<QCheckBox*>().at(0)->isChecked());
        QCOMPARE(mc->findChildren<QDoubleSpinBox*>().at(0)->value(), 1.04);
    }

    void knownValueEditKeepsTheMonteCarlo()
    {
        ui::CaseDocument* doc = m_window->document();
        core::EdrCase c = *doc->edr();
        c.montecarlo->samples = 2000;
        doc->setEdr(c, QStringLiteral("fewer samples"));
        ui::EdrMonteCarloPanel* mc = m_window->edrWorkspace()->monteCarlo();
        QSignalSpy done(mc, &ui::EdrMonteCarloPanel::finished);
        QVERIFY(mc->start());
        QVERIFY(done.wait(60000));
        QVERIFY(mc->result());
        // A known value changes no result: the histograms keep their run and show the mark.
        mc->findChildren<QCheckBox*>().at(2)->setChecked(true);
        mc->findChildren<QDoubleSpinBox*>().at(2)->setValue(27.0);
        QVERIFY(doc->edr()->known.closingSpeed);
        QVERIFY(mc->result());
        QVERIFY(mc->histogram(2)->histogramFigure()->data().trueValue);
        QCOMPARE(*mc->histogram(2)->histogramFigure()->data().trueValue, core::toSI(27.0, "mph"));
        // Any other edit does.
        c = *doc->edr();
        c.restitution->value.setSI(0.2);
        doc->setEdr(c, QStringLiteral("restitution"));
        QVERIFY(!mc->result());
    }

private:
    ui::MainWindow* m_window = nullptr;
};

QTEST_MAIN(TestEdrWorkspace)
#include "test_edrworkspace.moc"
