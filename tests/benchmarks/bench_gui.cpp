// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Desktop application speed (issue 5): an input edit must reach the outputs, the scene
// diagram and both plots, painted, within 16 ms; start to first paint within 1 s.
// Run offscreen: QT_QPA_PLATFORM=offscreen bench_gui

#include "document/casedocument.h"
#include "edr/edrmapspanel.h"
#include "edr/edrworkspace.h"
#include "edr/vehiclediagramview.h"
#include "mainwindow.h"
#include "panels/plotspanel.h"
#include "views/heatmapview.h"
#include "views/sceneview.h"
#include "views/throwplot.h"
#include "views/timeplot.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QProcess>
#include <QSet>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>

namespace {

trajecta::ui::MainWindow* g_window = nullptr;

/// Counts paint events of the watched viewports.
class PaintWatcher : public QObject {
public:
    explicit PaintWatcher(QList<QWidget*> widgets) : m_widgets(std::move(widgets))
    {
        for (QWidget* w : m_widgets)
            w->installEventFilter(this);
    }
    ~PaintWatcher() override
    {
        for (QWidget* w : m_widgets)
            w->removeEventFilter(this);
    }
    void reset() { m_painted.clear(); }
    bool allPainted() const { return m_painted.size() == m_widgets.size(); }
    bool eventFilter(QObject* o, QEvent* e) override
    {
        if (e->type() == QEvent::Paint)
            m_painted.insert(o);
        return false;
    }

private:
    QList<QWidget*> m_widgets;
    QSet<QObject*> m_painted;
};

PaintWatcher* watchWindow()
{
    auto* plots = g_window->plotsPanel();
    return new PaintWatcher({g_window->sceneView()->viewport(), plots->throwPlot()->viewport(),
                             plots->timePlot()->viewport()});
}

/// One edit of vc0, then events until the scene and both plots have painted.
void editAndWait(trajecta::ui::CaseDocument* doc, PaintWatcher& watcher, double vc0)
{
    watcher.reset();
    doc->setInputValue("vc0", vc0);
    while (!watcher.allPainted())
        QCoreApplication::processEvents(QEventLoop::AllEvents);
}

void BM_SliderDragToRepaint(benchmark::State& state)
{
    auto* doc = g_window->document();
    std::unique_ptr<PaintWatcher> watcher(watchWindow());
    const double v0 = doc->inputSI("vc0");
    int i = 0;
    doc->beginInteractiveEdit(); // a drag: every step merges into one undo command
    for (auto _ : state)
        editAndWait(doc, *watcher, v0 * (1.0 + 0.002 * (1 + i++ % 50)));
    doc->endInteractiveEdit();
    doc->undoStack()->undo();
}
BENCHMARK(BM_SliderDragToRepaint)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_SpinBoxEditToRepaint(benchmark::State& state)
{
    auto* doc = g_window->document();
    std::unique_ptr<PaintWatcher> watcher(watchWindow());
    const double v0 = doc->inputSI("vc0");
    int i = 0;
    for (auto _ : state)
        editAndWait(doc, *watcher, v0 * (1.0 + 0.002 * (1 + i++ % 50)));
    doc->undoStack()->clear();
}
BENCHMARK(BM_SpinBoxEditToRepaint)->Unit(benchmark::kMillisecond)->MinTime(1.0);

/// The synchronous part alone: the document re-evaluates and every panel refreshes.
void BM_EditWithoutPaint(benchmark::State& state)
{
    auto* doc = g_window->document();
    const double v0 = doc->inputSI("vc0");
    int i = 0;
    doc->beginInteractiveEdit();
    for (auto _ : state)
        doc->setInputValue("vc0", v0 * (1.0 + 0.002 * (1 + i++ % 50)));
    doc->endInteractiveEdit();
    doc->undoStack()->undo();
    QCoreApplication::processEvents();
}
BENCHMARK(BM_EditWithoutPaint)->Unit(benchmark::kMillisecond)->MinTime(0.5);

/// The EDR workspace on the IPTM test (issue 9): a mouse move of a drag of recorder A in the
/// vehicle diagram to the repaint of the diagram and both maps (|dv_x^CG| and |dv_y^CG| at
/// 200 x 80 cells): the edit through the document, the best-estimate analysis of the four
/// recorders, both maps recomputed, the results and editors refreshed, and the paint.
void BM_EdrDragToRepaint(benchmark::State& state)
{
    trajecta::ui::MainWindow w;
    if (!w.openFile(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json"), true)) {
        state.SkipWithError("cannot open the IPTM example");
        return;
    }
    w.resize(1600, 1000);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) {
        state.SkipWithError("window not exposed");
        return;
    }
    auto* ws = w.edrWorkspace();
    auto* diagram = ws->diagram();
    PaintWatcher watcher({diagram->viewport(), ws->maps()->longitudinalView()->viewport(),
                          ws->maps()->lateralView()->viewport()});
    QCoreApplication::processEvents();
    const auto at = diagram->recorderPixel(0);
    if (!at || ws->maps()->map() == nullptr) {
        state.SkipWithError("no recorder A or no map");
        return;
    }
    const auto send = [diagram](QEvent::Type type, QPointF p, Qt::MouseButtons buttons) {
        QMouseEvent e(type, p, diagram->mapToGlobal(p), Qt::LeftButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(diagram, &e);
    };
    send(QEvent::MouseButtonPress, *at, Qt::LeftButton);
    int i = 0;
    for (auto _ : state) {
        watcher.reset();
        // Towards the R0 line and back, a pixel a step.
        const double dx = (i++ % 40 < 20) ? (i % 20) : 20 - (i % 20);
        send(QEvent::MouseMove, *at + QPointF(dx, 0.5 * dx), Qt::LeftButton);
        while (!watcher.allPainted())
            QCoreApplication::processEvents(QEventLoop::AllEvents);
    }
    send(QEvent::MouseButtonRelease, *at, Qt::NoButton);
    state.counters["map_cells"] =
        double(ws->maps()->map()->grid().nx * ws->maps()->map()->grid().ny);
}
BENCHMARK(BM_EdrDragToRepaint)->Unit(benchmark::kMillisecond)->MinTime(1.0);

/// The whole program, launched offscreen, from exec to its first paint (it prints the time
/// from main() and quits); the wall time includes process start and exit.
void BM_StartupToFirstPaint(benchmark::State& state)
{
    double firstPaintMs = 0.0;
    int runs = 0;
    for (auto _ : state) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(TRAJECTA_GUI_EXE), {QStringLiteral("--measure-startup")});
        if (!p.waitForFinished(30000) || p.exitCode() != 0) {
            state.SkipWithError("trajecta --measure-startup failed");
            return;
        }
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        const QStringList words = out.split(QLatin1Char(' '));
        if (words.size() >= 4)
            firstPaintMs += words[3].toDouble();
        ++runs;
    }
    if (runs > 0)
        state.counters["main_to_first_paint_ms"] = firstPaintMs / runs;
}
BENCHMARK(BM_StartupToFirstPaint)->Unit(benchmark::kMillisecond)->Iterations(5);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen")
                                                                    : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    trajecta::ui::MainWindow window;
    window.openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json"));
    window.resize(1600, 1000);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return 1;
    g_window = &window;
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
