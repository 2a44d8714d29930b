// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The interactive views over the figures, offscreen: the document views repaint from their
// figures and read out the values under the cursor; the scene zooms about the cursor, pans
// by dragging and fits again; the tornado, heat map and histogram views paint their figures
// and read out the row, cell or bin under the cursor; a dark palette reaches the figure.

#include "document/casedocument.h"
#include "figurefixtures.h"
#include "render/displayunits.h"
#include "render/scenefigure.h"
#include "render/throwplotfigure.h"
#include "render/timeplotfigure.h"
#include "views/heatmapview.h"
#include "views/histogramview.h"
#include "views/sceneview.h"
#include "views/throwplot.h"
#include "views/timeplot.h"
#include "views/tornadoview.h"

#include <QFile>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace trajecta;

namespace {

void showOffscreen(QWidget* w, QSize size)
{
    w->resize(size);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
}

/// A mouse move over `w` at `pos` (QTest::mouseMove does not send move events offscreen
/// without a button).
void moveMouse(QWidget* w, QPointF pos)
{
    QMouseEvent e(QEvent::MouseMove, pos, w->mapToGlobal(pos), Qt::NoButton, Qt::NoButton,
                  Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

} // namespace

class TestFigureViews : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void documentViewsFollowTheDocument();
    void sceneZoomsPansAndFits();
    void plotsReadOut();
    void tornadoView();
    void heatMapViewReadsOutTheCell();
    void histogramView();
    void darkPaletteReachesTheFigure();

private:
    std::unique_ptr<ui::CaseDocument> m_doc;
};

void TestFigureViews::initTestCase()
{
    m_doc = std::make_unique<ui::CaseDocument>();
    QFile f(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QString error;
    QVERIFY2(m_doc->openText(f.readAll(), QStringLiteral("s8"), &error), qPrintable(error));
}

void TestFigureViews::documentViewsFollowTheDocument()
{
    ui::SceneView scene(m_doc.get());
    ui::ThrowPlot throwPlot(m_doc.get());
    ui::TimePlot timePlot(m_doc.get());
    showOffscreen(&scene, QSize(900, 360));
    showOffscreen(&throwPlot, QSize(640, 420));
    showOffscreen(&timePlot, QSize(640, 420));
    const quint64 s = scene.rebuildCount(), t = throwPlot.refreshCount(),
                  p = timePlot.refreshCount();
    const double vc0 = m_doc->inputSI("vc0");
    m_doc->setInputValue("vc0", vc0 * 1.1);
    QVERIFY(scene.rebuildCount() > s && throwPlot.refreshCount() > t &&
            timePlot.refreshCount() > p);
    const QString spLabel =
        QStringLiteral("s_p = ") +
        QString::fromStdString(core::formatQuantity(m_doc->outputs().sp, "ft", 2));
    QVERIFY2(scene.dimensionLabels().contains(spLabel),
             qPrintable(scene.dimensionLabels().join('|')));
    for (QWidget* w : {static_cast<QWidget*>(&scene), static_cast<QWidget*>(&throwPlot),
                       static_cast<QWidget*>(&timePlot)})
        QVERIFY2(testing::imageStats(w->grab().toImage()).colours > 40,
                 w->metaObject()->className());
    m_doc->undoStack()->undo();
    QCOMPARE(m_doc->inputSI("vc0"), vc0);
}

void TestFigureViews::sceneZoomsPansAndFits()
{
    ui::SceneView scene(m_doc.get());
    showOffscreen(&scene, QSize(900, 360));
    scene.grab();
    const render::SceneFigure* f = scene.sceneFigure();
    const double fitted = f->pixelsPerMetre();
    const QPointF cursor(420, 180);
    const QPointF road = f->toRoad(cursor);
    QWheelEvent wheel(cursor, scene.mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&scene, &wheel);
    QVERIFY(std::abs(f->pixelsPerMetre() - fitted * 1.15 * 1.15) < 1e-9 * fitted);
    const QPointF still = f->toPixel(road.x(), road.y());
    QVERIFY(std::hypot(still.x() - cursor.x(), still.y() - cursor.y()) < 1e-6);
    QTest::mousePress(&scene, Qt::LeftButton, Qt::NoModifier, cursor.toPoint());
    QMouseEvent drag(QEvent::MouseMove, cursor + QPointF(50, 10), scene.mapToGlobal(cursor),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&scene, &drag);
    QTest::mouseRelease(&scene, Qt::LeftButton, Qt::NoModifier,
                        (cursor + QPointF(50, 10)).toPoint());
    const QPointF dragged = f->toPixel(road.x(), road.y());
    QVERIFY(std::hypot(dragged.x() - cursor.x() - 50, dragged.y() - cursor.y() - 10) < 1e-6);
    // A pan survives an edit; "0" fits again.
    m_doc->setInputValue("h", m_doc->inputSI("h") + 0.01);
    QVERIFY(!f->isFitted());
    m_doc->undoStack()->undo();
    QVERIFY(!f->isFitted());
    QTest::keyClick(&scene, Qt::Key_0);
    QVERIFY(f->isFitted());
    QCOMPARE(f->pixelsPerMetre(), fitted);
}

void TestFigureViews::plotsReadOut()
{
    ui::ThrowPlot throwPlot(m_doc.get());
    ui::TimePlot timePlot(m_doc.get());
    showOffscreen(&throwPlot, QSize(640, 420));
    showOffscreen(&timePlot, QSize(640, 420));
    QSignalSpy throwSpy(&throwPlot, &ui::ThrowPlot::readout);
    QSignalSpy timeSpy(&timePlot, &ui::TimePlot::readout);
    const QRectF area = throwPlot.throwFigure()->plotArea();
    moveMouse(&throwPlot, throwPlot.throwFigure()->toPixel(m_doc->inputSI("vc0"), 10.0));
    QCOMPARE(throwSpy.count(), 1);
    const QString text = throwSpy.first().first().toString();
    QVERIFY2(text.startsWith(QStringLiteral("v_c0 = 49.9 ft/s")) &&
                 text.contains("Han-Brach: s_p = 74.9 ft"),
             qPrintable(text));
    QVERIFY(area.isValid());
    moveMouse(&timePlot, timePlot.timeFigure()->toPixel(0.5, 0.0));
    QCOMPARE(timeSpy.count(), 1);
    QVERIFY2(timeSpy.first().first().toString().startsWith(QStringLiteral("t = 0.500 s")),
             qPrintable(timeSpy.first().first().toString()));
}

void TestFigureViews::tornadoView()
{
    ui::TornadoView view;
    const render::TornadoFigureData data = testing::s8Tornado();
    QVERIFY(!data.result.rows.empty());
    view.setData(data, core::UnitSystem::Imperial);
    showOffscreen(&view, QSize(700, 360));
    QVERIFY(testing::imageStats(view.grab().toImage()).colours > 20);
    QSignalSpy spy(&view, &ui::TornadoView::readout);
    const QRectF plot = view.tornadoFigure()->plotRect();
    // The first row: the largest swing.
    const double rowH = plot.height() / data.result.rows.size();
    moveMouse(&view, QPointF(plot.center().x(), plot.top() + rowH / 2));
    QCOMPARE(spy.count(), 1);
    const core::TornadoRow& r = data.result.rows.front();
    const QString atLow =
        render::formatDisplay(r.atLow, data.result.dimension, core::UnitSystem::Imperial, 2);
    QVERIFY2(spy.first().first().toString().contains(atLow),
             qPrintable(spy.first().first().toString()));
}

void TestFigureViews::heatMapViewReadsOutTheCell()
{
    ui::HeatMapView view;
    const render::EdrHeatMapData data = testing::iptmHeatMap();
    view.setData(data, core::UnitSystem::Imperial);
    showOffscreen(&view, QSize(900, 480));
    QVERIFY(testing::imageStats(view.grab().toImage()).colours > 100);
    QSignalSpy spy(&view, &ui::HeatMapView::readout);
    // Over recorder A: its position and the map's estimate there.
    const core::Vec2 a = data.recorders.front().position;
    moveMouse(&view, view.heatMapFigure()->toPixel(a));
    QCOMPARE(spy.count(), 1);
    const QString text = spy.first().first().toString();
    const auto cell = view.heatMapFigure()->cellAt(view.heatMapFigure()->toPixel(a));
    QVERIFY(cell.has_value());
    QVERIFY(std::abs(cell->position.x - a.x) <=
            (data.map->grid().xMax - data.map->grid().xMin) / data.map->grid().nx);
    QVERIFY2(
        text.contains(render::formatDisplay(cell->value, core::Dimension::Speed,
                                            core::UnitSystem::Imperial, 2, core::SpeedStyle::Road)),
        qPrintable(text));
    // Outside the map: an empty readout.
    moveMouse(&view, QPointF(2, 2));
    QCOMPARE(spy.count(), 2);
    QVERIFY(spy.last().first().toString().isEmpty());
}

void TestFigureViews::histogramView()
{
    ui::HistogramView view;
    const render::HistogramFigureData data = testing::iptmClosingSpeed();
    view.setData(data, core::UnitSystem::Imperial);
    showOffscreen(&view, QSize(640, 400));
    QVERIFY(testing::imageStats(view.grab().toImage()).colours > 40);
    QSignalSpy spy(&view, &ui::HistogramView::readout);
    moveMouse(&view, view.histogramFigure()->toPixel(data.p50, 0.0) - QPointF(0, 5));
    QCOMPARE(spy.count(), 1);
    QVERIFY2(spy.first().first().toString().contains(QStringLiteral("samples")),
             qPrintable(spy.first().first().toString()));
    // The true 27 mph is among the marks, and the p05-p95 range of the run brackets it
    // loosely (docs/edr-offaxis.md: the closing speed brackets 27 mph).
    QVERIFY(data.trueValue.has_value());
    QVERIFY(data.min < *data.trueValue && *data.trueValue < data.max);
}

void TestFigureViews::darkPaletteReachesTheFigure()
{
    ui::ThrowPlot plot(m_doc.get());
    QPalette dark = plot.palette();
    dark.setColor(QPalette::Base, QColor(0x20, 0x20, 0x20));
    dark.setColor(QPalette::Text, QColor(0xee, 0xee, 0xee));
    plot.setPalette(dark);
    QVERIFY(plot.figure()->style().isDark());
    showOffscreen(&plot, QSize(640, 420));
    const QImage image = plot.grab().toImage();
    QVERIFY(render::relativeLuminance(QColor::fromRgb(image.pixel(3, 3))) < 0.05);
}

QTEST_MAIN(TestFigureViews)
#include "test_figureviews.moc"
