// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The figure layer offscreen: every figure paints a non-blank picture at two sizes; the heat
// map's R0 overlay lies where the engine puts the R0 line; the viridis table has the
// published values; a dark palette gives a dark legend box with contrasting text; text and
// lines are sized in points whatever the device's resolution; data <-> pixel mappings invert.

#include "figurefixtures.h"
#include "render/edrheatmapfigure.h"
#include "render/histogramfigure.h"
#include "render/scenefigure.h"
#include "render/throwplotfigure.h"
#include "render/timeplotfigure.h"
#include "render/tornadofigure.h"
#include "render/viridis.h"

#include <QLineSeries>
#include <QPainter>
#include <QPicture>
#include <QTest>
#include <QTextDocument>
#include <QTranslator>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace trajecta;

namespace {

/// An image of `size` at `dpi`, painted by `figure`.
QImage paintFigure(render::Figure& figure, QSize size, double dpi = 96.0)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.setDotsPerMeterX(static_cast<int>(std::lround(dpi / 0.0254)));
    image.setDotsPerMeterY(static_cast<int>(std::lround(dpi / 0.0254)));
    image.fill(Qt::magenta); // a figure must paint over all of it
    QPainter p(&image);
    figure.paint(&p, QRectF(QPointF(0, 0), size));
    p.end();
    return image;
}

QPalette darkPalette()
{
    QPalette p;
    for (auto g : {QPalette::Active, QPalette::Inactive, QPalette::Disabled}) {
        p.setColor(g, QPalette::Base, QColor(0x1e, 0x1e, 0x1e));
        p.setColor(g, QPalette::Window, QColor(0x2b, 0x2b, 0x2b));
        p.setColor(g, QPalette::Text, QColor(0xe8, 0xe8, 0xe8));
        p.setColor(g, QPalette::WindowText, QColor(0xe8, 0xe8, 0xe8));
    }
    return p;
}

/// The most common colour of `image` inside `r` (the box behind a legend's entries).
QColor dominantColour(const QImage& image, const QRect& r)
{
    QHash<QRgb, int> counts;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            ++counts[image.pixel(x, y)];
    QRgb best = 0;
    int n = -1;
    for (auto it = counts.cbegin(); it != counts.cend(); ++it)
        if (it.value() > n) {
            best = it.key();
            n = it.value();
        }
    return QColor::fromRgb(best);
}

/// The largest contrast of a pixel in `r` against `box`: the text's strokes.
double strongestContrast(const QImage& image, const QRect& r, const QColor& box)
{
    double best = 1.0;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            best = std::max(best, render::contrastRatio(QColor::fromRgb(image.pixel(x, y)), box));
    return best;
}

/// The scene's German words, as translations/trajecta_de.ts has them (the longest labels the
/// scene draws in any language the program ships).
class GermanScene : public QTranslator {
public:
    QString translate(const char* context, const char* source, const char* = nullptr,
                      int = -1) const override
    {
        if (qstrcmp(context, "trajecta::render::SceneFigure") != 0)
            return {};
        static const QHash<QByteArray, QString> words{
            {"CG in contact", QStringLiteral("Schwerpunkt im Kontakt")},
            {"CG in flight", QStringLiteral("Schwerpunkt im Flug")},
            {"slide / tumble", QStringLiteral("Rutschen / Rollen")},
            {"vehicle at first contact", QStringLiteral("Fahrzeug beim Erstkontakt")},
            {"vehicle at separation", QStringLiteral("Fahrzeug bei der Trennung")},
            {"vehicle at rest", QStringLiteral("Fahrzeug in Endlage")},
            {"measured rest positions", QStringLiteral("gemessene Endlagen")},
            {"road grade \u03c6 = %1", QStringLiteral("Fahrbahnneigung \u03c6 = %1")},
            {"launch", QStringLiteral("Abwurf")},
            {"landing", QStringLiteral("Landung")},
            {"rest", QStringLiteral("Endlage")},
            {"measured rest", QStringLiteral("gemessene Endlage")}};
        return words.value(QByteArray(source));
    }
};

} // namespace

class TestFigures : public QObject {
    Q_OBJECT
private slots:
    void viridisHasThePublishedValues();
    void everyFigureRendersAtTwoSizes();
    void heatMapR0OverlayLiesOnTheEnginesLine();
    void heatMapVectorCellsMatchTheRasterOnes();
    void darkPaletteLegendContrastsWithItsBox();
    void textAndLinesAreSizedInPoints();
    void mappingsInvert();
    void sceneZoomKeepsTheAnchorAndFitRestores();
    void impossibleCaseShowsWhy();
    void sceneLabelsAvoidEachOtherAndTheEdges();
    void chartLegendsLieUnderTheirPlots();
    void histogramKeyFitsASmallFigure();
    void longAxisTitlesBreakOntoTwoLines();
};

void TestFigures::viridisHasThePublishedValues()
{
    QCOMPARE(render::viridisEntry(0).name(), QStringLiteral("#440154"));
    QCOMPARE(render::viridisEntry(128).name(), QStringLiteral("#21918c"));
    QCOMPARE(render::viridisEntry(255).name(), QStringLiteral("#fde725"));
    QCOMPARE(render::viridis(0.0).name(), QStringLiteral("#440154"));
    QCOMPARE(render::viridis(0.5).name(), QStringLiteral("#21918c"));
    QCOMPARE(render::viridis(1.0).name(), QStringLiteral("#fde725"));
    // Out of range and NaN clamp to the ends instead of reading outside the table.
    QCOMPARE(render::viridis(7.0).name(), QStringLiteral("#fde725"));
    QCOMPARE(render::viridis(std::nan("")).name(), QStringLiteral("#440154"));
    // The map is ordered in lightness: each entry is lighter than the one two before it (a
    // mistyped entry would break this; neighbours can tie once rounded to 8 bits), which is
    // why it reads in grey.
    for (int i = 2; i < render::kViridisSize; ++i)
        QVERIFY2(render::relativeLuminance(render::viridisEntry(i)) >
                     render::relativeLuminance(render::viridisEntry(i - 2)),
                 qPrintable(QString::number(i)));
}

void TestFigures::everyFigureRendersAtTwoSizes()
{
    const render::PedestrianFigureData s8 = testing::s8Data();
    QVERIFY(s8.valid);
    render::SceneFigure scene;
    scene.setData(s8, core::UnitSystem::Imperial);
    render::ThrowPlotFigure throwPlot;
    throwPlot.setData(s8, core::UnitSystem::Imperial);
    render::TimePlotFigure timePlot;
    timePlot.setData(s8, core::UnitSystem::Metric);
    render::TornadoFigure tornado;
    tornado.setData(testing::s8Tornado(), core::UnitSystem::Imperial);
    render::EdrHeatMapFigure heatMap;
    heatMap.setData(testing::iptmHeatMap(), core::UnitSystem::Imperial);
    render::HistogramFigure pedestrianHistogram, edrHistogram;
    pedestrianHistogram.setData(testing::s8Histogram(), core::UnitSystem::Imperial);
    edrHistogram.setData(testing::iptmClosingSpeed(), core::UnitSystem::Metric);
    const std::pair<const char*, render::Figure*> figures[] = {
        {"scene", &scene},
        {"throw plot", &throwPlot},
        {"time plot", &timePlot},
        {"tornado", &tornado},
        {"heat map", &heatMap},
        {"S8 histogram", &pedestrianHistogram},
        {"EDR histogram", &edrHistogram},
    };
    for (const auto& [name, figure] : figures)
        for (const QSize size : {QSize(480, 300), QSize(1400, 900)}) {
            const QImage image = paintFigure(*figure, size);
            const testing::ImageStats s = testing::imageStats(image);
            const QString what = QStringLiteral("%1 at %2x%3: %4 colours, %5 drawn")
                                     .arg(QLatin1String(name))
                                     .arg(size.width())
                                     .arg(size.height())
                                     .arg(s.colours)
                                     .arg(s.notBackground);
            QVERIFY2(s.colours > 40, qPrintable(what));
            QVERIFY2(s.notBackground > 0.02, qPrintable(what));
            // Nothing of the fill shows through: the figure paints its whole box.
            QVERIFY2(image.pixel(size.width() - 1, size.height() - 1) != QColor(Qt::magenta).rgb(),
                     qPrintable(what));
        }
}

void TestFigures::heatMapR0OverlayLiesOnTheEnginesLine()
{
    const render::EdrHeatMapData data = testing::iptmHeatMap();
    const core::EdrMapOverlays& o = data.map->overlays();
    QVERIFY(o.r0Line.exists);
    render::EdrHeatMapFigure figure;
    figure.setData(data, core::UnitSystem::Imperial);
    const QImage image = paintFigure(figure, QSize(1200, 640));
    // Walk the engine's R0 line through the figure's mapping: the overlay's ink is there,
    // and the map's estimates blow up under it (docs/edr-offaxis.md: "blows up near the R0
    // line"), far above their typical value.
    std::vector<double> under, all;
    for (int j = 0; j < data.map->grid().ny; ++j)
        for (int i = 0; i < data.map->grid().nx; ++i)
            if (std::isfinite(data.map->dvyAt(i, j)))
                all.push_back(data.map->dvyAt(i, j));
    int inked = 0, probes = 0;
    const QRectF map = figure.mapRect().adjusted(4, 4, -4, -4);
    for (int k = 1; k < 40; ++k) {
        const double t = k / 40.0;
        const core::Vec2 v = o.r0LineEnds[0] + t * (o.r0LineEnds[1] - o.r0LineEnds[0]);
        const QPointF px = figure.toPixel(v);
        if (!map.contains(px))
            continue;
        ++probes;
        // The darkest pixel next to the point: the line is antialiased over two pixels.
        double nearest = 21.0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const QColor c = QColor::fromRgb(image.pixel(px.toPoint() + QPoint(dx, dy)));
                nearest = std::min(
                    nearest, render::contrastRatio(c, render::EdrHeatMapFigure::overlayInk()));
            }
        inked += nearest < 1.5;
        const auto cell = figure.cellAt(px);
        QVERIFY(cell.has_value());
        under.push_back(std::isfinite(cell->value) ? cell->value : 1e9);
        // The mapping agrees with itself: the cell under the pixel is the line's point.
        const core::Vec2 back = figure.toVehicle(px);
        QVERIFY(std::abs(back.x - v.x) < 1e-9 && std::abs(back.y - v.y) < 1e-9);
    }
    QVERIFY2(probes >= 10, qPrintable(QString::number(probes)));
    QVERIFY2(inked >= probes * 9 / 10,
             qPrintable(QStringLiteral("%1 of %2").arg(inked).arg(probes)));
    std::nth_element(under.begin(), under.begin() + under.size() / 2, under.end());
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    QVERIFY2(under[under.size() / 2] > 3.0 * all[all.size() / 2],
             qPrintable(
                 QStringLiteral("%1 vs %2").arg(under[under.size() / 2]).arg(all[all.size() / 2])));
    // Off the line (12 pt across it) the map shows the cell's own viridis colour.
    const QPointF a = figure.toPixel(o.r0LineEnds[0]), b = figure.toPixel(o.r0LineEnds[1]);
    const QPointF along = (b - a) / std::hypot((b - a).x(), (b - a).y());
    const QPointF across = QPointF(-along.y(), along.x()) * 12.0 * 96.0 / 72.0;
    int cellColoured = 0, offProbes = 0;
    for (double t : {0.1, 0.2, 0.8, 0.9})
        for (double side : {-1.0, 1.0}) {
            const QPointF off = a + t * (b - a) + side * across;
            const auto cell = figure.cellAt(off);
            if (!map.contains(off) || !cell || !std::isfinite(cell->value))
                continue;
            ++offProbes;
            const QColor want = render::viridis(cell->value / figure.scaleMax());
            const QColor got = QColor::fromRgb(image.pixel(off.toPoint()));
            cellColoured += std::abs(want.red() - got.red()) +
                                std::abs(want.green() - got.green()) +
                                std::abs(want.blue() - got.blue()) <=
                            12;
        }
    QVERIFY2(offProbes >= 4 && cellColoured >= offProbes - 1,
             qPrintable(QStringLiteral("%1 of %2").arg(cellColoured).arg(offProbes)));
    if (o.r0Point && map.contains(figure.toPixel(*o.r0Point))) {
        const QColor c = QColor::fromRgb(image.pixel(figure.toPixel(*o.r0Point).toPoint()));
        QVERIFY(render::contrastRatio(c, render::EdrHeatMapFigure::overlayInk()) < 1.5);
    }
}

void TestFigures::heatMapVectorCellsMatchTheRasterOnes()
{
    // Vector targets (PDF, pictures) get the cells as rectangles, raster ones as an image:
    // the two must show the same colours.
    render::EdrHeatMapFigure figure;
    figure.setData(testing::iptmHeatMap(120, 48), core::UnitSystem::Metric);
    const QSize size(900, 480);
    const QImage raster = paintFigure(figure, size);
    QPicture picture;
    {
        QPainter p(&picture);
        figure.paint(&p, QRectF(QPointF(0, 0), size));
    }
    QImage replayed(size, QImage::Format_ARGB32_Premultiplied);
    replayed.fill(Qt::magenta);
    {
        QPainter p(&replayed);
        picture.play(&p);
    }
    figure.setSize(size);
    const core::EdrMapGrid& g = figure.data().map->grid();
    int same = 0, probes = 0;
    for (int j = 3; j < g.ny; j += 7)
        for (int i = 3; i < g.nx; i += 11) {
            const QPoint px = figure.toPixel({g.x(i), g.y(j)}).toPoint();
            const QColor a = QColor::fromRgb(raster.pixel(px)),
                         b = QColor::fromRgb(replayed.pixel(px));
            ++probes;
            same += std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
                        std::abs(a.blue() - b.blue()) <=
                    6;
        }
    // Overlays cover a few probes the same way on both; cells must agree nearly everywhere.
    QVERIFY2(same >= probes * 95 / 100,
             qPrintable(QStringLiteral("%1 of %2").arg(same).arg(probes)));
}

void TestFigures::darkPaletteLegendContrastsWithItsBox()
{
    const render::PedestrianFigureData s8 = testing::s8Data();
    const render::FigureStyle dark = render::FigureStyle::screen(darkPalette());
    QVERIFY(dark.isDark());
    render::ThrowPlotFigure throwPlot(dark);
    throwPlot.setData(s8, core::UnitSystem::Imperial);
    render::SceneFigure scene(dark);
    scene.setData(s8, core::UnitSystem::Imperial);
    const QImage throwImage = paintFigure(throwPlot, QSize(800, 520));
    const QImage sceneImage = paintFigure(scene, QSize(900, 400));
    for (const auto& [image, legend] : {std::pair{throwImage, throwPlot.legendRect()},
                                        std::pair{sceneImage, scene.legendRect()}}) {
        QVERIFY(!legend.isEmpty());
        const QRect inside = legend.toAlignedRect().adjusted(3, 3, -3, -3);
        const QColor box = dominantColour(image, inside);
        // A dark box (no white box behind light text) ...
        QVERIFY2(render::relativeLuminance(box) < 0.05, qPrintable(box.name()));
        // ... whose labels (right of the line samples) stand out from it.
        const QRect labels = inside.adjusted(inside.width() * 2 / 5, 0, 0, 0);
        const double contrast = strongestContrast(image, labels, box);
        QVERIFY2(contrast >= 7.0, qPrintable(QString::number(contrast)));
    }
    // The same figure on paper: a light box with dark text.
    render::ThrowPlotFigure paper;
    paper.setData(s8, core::UnitSystem::Imperial);
    const QImage light = paintFigure(paper, QSize(800, 520));
    const QRect inside = paper.legendRect().toAlignedRect().adjusted(3, 3, -3, -3);
    QVERIFY(render::relativeLuminance(dominantColour(light, inside)) > 0.8);
}

void TestFigures::textAndLinesAreSizedInPoints()
{
    // The same 6.67 x 4.17 in figure at 96 and at 300 dpi: text and lines keep their size in
    // points, so in pixels they grow with the resolution (Qt Charts' own padding does not).
    const render::PedestrianFigureData s8 = testing::s8Data();
    render::ThrowPlotFigure screen, print;
    screen.setData(s8, core::UnitSystem::Imperial);
    print.setData(s8, core::UnitSystem::Imperial);
    paintFigure(screen, QSize(640, 400), 96.0);
    paintFigure(print, QSize(2000, 1250), 300.0);
    QCOMPARE(print.unitsPerPoint(), 300.0 / 72.0);
    const double expected = 300.0 / 96.0;
    // The legend strip: the same rows of text in points, so its height grows likewise.
    const double font = print.legendRect().height() / screen.legendRect().height();
    QVERIFY2(std::abs(font - expected) < 0.12 * expected, qPrintable(QString::number(font)));
    const auto* curve = [](const render::ThrowPlotFigure& f) {
        for (QAbstractSeries* s : f.chart()->series())
            if (s->name() == QStringLiteral("Han-Brach"))
                return static_cast<QLineSeries*>(s);
        return static_cast<QLineSeries*>(nullptr);
    }(print);
    QVERIFY(curve);
    QCOMPARE(curve->pen().widthF(), print.style().boldPt * 300.0 / 72.0);
    // The legend's strip lies under the plot at both resolutions, outside the data, and
    // inside the figure.
    for (const render::ThrowPlotFigure* f : {&screen, &print}) {
        const QRectF legend = f->legendRect();
        QVERIFY(!legend.isEmpty());
        QVERIFY(!f->plotArea().intersects(legend));
        QVERIFY(legend.top() > f->plotArea().bottom());
        QVERIFY(QRectF(QPointF(0, 0), f->size()).contains(legend));
    }
    // A scaled painter counts its scale: painting in points on a 300 dpi page.
    QImage page(QSize(2000, 1250), QImage::Format_ARGB32_Premultiplied);
    page.setDotsPerMeterX(std::lround(300 / 0.0254));
    page.setDotsPerMeterY(std::lround(300 / 0.0254));
    QPainter p(&page);
    p.scale(300.0 / 72.0, 300.0 / 72.0);
    QCOMPARE(render::unitsPerPoint(&p), 1.0);
}

void TestFigures::mappingsInvert()
{
    const render::PedestrianFigureData s8 = testing::s8Data();
    render::ThrowPlotFigure throwPlot;
    throwPlot.setData(s8, core::UnitSystem::Metric);
    throwPlot.setSize(QSizeF(700, 450));
    const QRectF plot = throwPlot.plotArea();
    const QPointF px = plot.center() + QPointF(37, -21);
    const QPointF data = throwPlot.toData(px);
    const QPointF back = throwPlot.toPixel(data.x(), data.y());
    QVERIFY(std::hypot(back.x() - px.x(), back.y() - px.y()) < 1e-6);
    // The current inputs' point lies on the plotted Han-Brach curve.
    const auto sp = throwPlot.hanBrachAt(s8.inputs.vc0);
    QVERIFY(sp.has_value());
    QVERIFY2(std::abs(*sp - s8.outputs.sp) < 0.01 * s8.outputs.sp,
             qPrintable(QString::number(*sp)));
    QVERIFY(plot.contains(throwPlot.toPixel(s8.inputs.vc0, s8.outputs.sp)));
    // The solved speed from the measured 74.9 ft is the published 49.867 ft/s.
    QVERIFY(std::abs(core::fromSI(throwPlot.solvedSpeed(), "ft/s") - 49.867) < 0.05);

    render::TimePlotFigure timePlot;
    timePlot.setData(s8, core::UnitSystem::Imperial);
    timePlot.setSize(QSizeF(700, 450));
    const QPointF at = timePlot.toPixel(1.25, 10.0);
    QVERIFY(std::abs(timePlot.timeAt(at) - 1.25) < 1e-9);
}

void TestFigures::sceneZoomKeepsTheAnchorAndFitRestores()
{
    render::SceneFigure scene;
    scene.setData(testing::s8Data(), core::UnitSystem::Imperial);
    scene.setSize(QSizeF(900, 360));
    QVERIFY(scene.isFitted());
    const double fitted = scene.pixelsPerMetre();
    const QPointF road = scene.toRoad(QPointF(300, 200));
    const QPointF back = scene.toPixel(road.x(), road.y());
    QVERIFY(std::hypot(back.x() - 300, back.y() - 200) < 1e-6);
    // The whole drawing fits: first contact and the rest position are inside the figure.
    const QRectF box(QPointF(0, 0), scene.size());
    QVERIFY(box.contains(scene.toPixel(0.0, 0.0)));
    QVERIFY(box.contains(scene.toPixel(testing::s8Data().outputs.sp, 0.0)));
    scene.zoomBy(2.0, QPointF(300, 200));
    QVERIFY(!scene.isFitted());
    QCOMPARE(scene.pixelsPerMetre(), 2.0 * fitted);
    const QPointF anchored = scene.toPixel(road.x(), road.y());
    QVERIFY(std::hypot(anchored.x() - 300, anchored.y() - 200) < 1e-6);
    scene.panBy(QPointF(40, -10));
    const QPointF moved = scene.toPixel(road.x(), road.y());
    QVERIFY(std::hypot(moved.x() - 340, moved.y() - 190) < 1e-6);
    scene.fitToView();
    QVERIFY(scene.isFitted());
    QCOMPARE(scene.pixelsPerMetre(), fitted);
    // A grade turns the road: its end is higher than its start on the figure.
    render::PedestrianFigureData uphill = testing::s8Data();
    uphill.inputs.phi = core::toSI(5.0, "deg");
    uphill.outputs = core::evaluatePedestrianChecked(uphill.appliedInputs(), uphill.type);
    scene.setData(uphill, core::UnitSystem::Imperial);
    scene.setSize(QSizeF(900, 360));
    QVERIFY(scene.toPixel(20.0, 0.0).y() < scene.toPixel(0.0, 0.0).y());
}

void TestFigures::impossibleCaseShowsWhy()
{
    render::PedestrianFigureData bad = testing::s8Data();
    bad.valid = false;
    bad.error = "vc0: the vehicle stops before separation";
    render::ThrowPlotFigure throwPlot;
    throwPlot.setData(bad, core::UnitSystem::Imperial);
    QVERIFY(throwPlot.message().contains(QStringLiteral("stops before separation")));
    QVERIFY(throwPlot.hanBrachPoints().isEmpty());
    render::SceneFigure scene;
    scene.setData(bad, core::UnitSystem::Imperial);
    QVERIFY(scene.dimensionLabels().isEmpty());
    // The message is drawn: the pictures are not blank.
    QVERIFY(testing::imageStats(paintFigure(scene, QSize(600, 300))).notBackground > 0.001);
    QVERIFY(testing::imageStats(paintFigure(throwPlot, QSize(600, 300))).colours > 10);
}

void TestFigures::chartLegendsLieUnderTheirPlots()
{
    // Every chart's legend is the one strip of ChartFigure: under the plot and its axis
    // titles, inside the figure, at the narrowest the window gives a plot and at a wide
    // size (the time plot's inset box covered its curves at 1366 px).
    const render::PedestrianFigureData s8 = testing::s8Data();
    render::ThrowPlotFigure throwPlot;
    throwPlot.setData(s8, core::UnitSystem::Imperial);
    render::TimePlotFigure timePlot;
    timePlot.setData(s8, core::UnitSystem::Metric);
    render::HistogramFigure histogram;
    histogram.setData(testing::s8Histogram(), core::UnitSystem::Imperial);
    const std::pair<const char*, render::ChartFigure*> figures[] = {
        {"throw plot", &throwPlot}, {"time plot", &timePlot}, {"histogram", &histogram}};
    for (const auto& [name, figure] : figures)
        for (const QSize size : {QSize(240, 280), QSize(480, 300), QSize(1400, 900)}) {
            paintFigure(*figure, size);
            const QRectF legend = figure->legendRect(), plot = figure->plotArea();
            const QString what = QStringLiteral("%1 at %2x%3: legend %4,%5 %6x%7, plot bottom %8")
                                     .arg(QLatin1String(name))
                                     .arg(size.width())
                                     .arg(size.height())
                                     .arg(legend.x())
                                     .arg(legend.y())
                                     .arg(legend.width())
                                     .arg(legend.height())
                                     .arg(plot.bottom());
            QVERIFY2(!legend.isEmpty(), qPrintable(what));
            QVERIFY2(legend.top() > plot.bottom(), qPrintable(what));
            QVERIFY2(QRectF(QPointF(0, 0), QSizeF(size)).contains(legend), qPrintable(what));
            QVERIFY2(!figure->legendTexts().isEmpty(), qPrintable(what));
        }
    // The time plot names each of its series once, in the order they were added.
    QCOMPARE(timePlot.legendTexts(),
             (QStringList{QStringLiteral("pedestrian x"), QStringLiteral("vehicle front"),
                          QStringLiteral("measured"), QStringLiteral("CG height")}));
    // A wide figure sets the throw plot's entries on fewer rows than a narrow one.
    paintFigure(throwPlot, QSize(240, 280));
    const double narrow = throwPlot.legendRect().height();
    paintFigure(throwPlot, QSize(1400, 900));
    QVERIFY(throwPlot.legendRect().height() < narrow);
}

void TestFigures::histogramKeyFitsASmallFigure()
{
    // At 1366 x 768 the EDR Monte Carlo panel's histograms are about 190 x 175 pixels, and
    // in German the six marks' key went one a row ("Bestwert 1,62"), which had left the
    // bars a thin strip (the English labels do so at 160 pixels). There p05 and p95, and
    // min and max, share an entry (drawn alike): four rows, at most 40 % of the height (six
    // took 51 %, leaving the plot 16 %), the plot a quarter of it at least; a larger figure
    // keeps the six entries.
    render::HistogramFigure histogram;
    histogram.setData(testing::s8Histogram(), core::UnitSystem::Imperial);
    QImage full = paintFigure(histogram, QSize(480, 300));
    QCOMPARE(histogram.legendTexts().size(), 6);
    const QImage small = paintFigure(histogram, QSize(160, 175));
    const QStringList key = histogram.legendTexts();
    const QString what = key.join(QStringLiteral(" | ")) +
                         QStringLiteral("; legend height %1, plot height %2")
                             .arg(histogram.legendRect().height())
                             .arg(histogram.plotArea().height());
    QCOMPARE(key.size(), 4);
    QVERIFY2(key[0].startsWith(QStringLiteral("best ")) && key[1].startsWith(QStringLiteral("p50 ")),
             qPrintable(what));
    QVERIFY2(key[2].startsWith(QStringLiteral("p05 / p95 ")), qPrintable(what));
    QVERIFY2(key[3].startsWith(QStringLiteral("min / max ")), qPrintable(what));
    QVERIFY2(histogram.legendRect().height() <= 0.4 * 175.0, qPrintable(what));
    QVERIFY2(histogram.plotArea().height() >= 0.25 * 175.0, qPrintable(what));
    QVERIFY(testing::imageStats(small).colours > 10);
    (void)full;
}

void TestFigures::longAxisTitlesBreakOntoTwoLines()
{
    // A German axis title longer than its axis is broken at a space onto two lines, each
    // as wide as the axis allows (Qt Charts would cut it: "Aufprallgeschwindigkeit v_c0 ...").
    const render::PedestrianFigureData s8 = testing::s8Data();
    render::ThrowPlotFigure figure;
    figure.setData(s8, core::UnitSystem::Imperial);
    auto* x = static_cast<QValueAxis*>(figure.chart()->axes(Qt::Horizontal).first());
    const QString german = QStringLiteral("Aufprallgeschwindigkeit v_c0 (ft/s)");
    figure.setAxisTitle(x, german);
    QCOMPARE(figure.axisTitle(x), german);
    for (const QSize size : {QSize(220, 260), QSize(240, 280)}) {
        paintFigure(figure, size);
        const QString shown = x->titleText();
        QVERIFY2(shown.contains(QStringLiteral("<br>")), qPrintable(shown));
        QTextDocument html;
        html.setHtml(shown);
        const QFontMetricsF fm(x->titleFont());
        for (const QString& line :
             html.toPlainText().replace(QChar::LineSeparator, u'\n').split(u'\n')) {
            QVERIFY2(fm.horizontalAdvance(line) <= figure.plotArea().width(),
                     qPrintable(QStringLiteral("'%1' %2 px on a %3 px axis")
                                    .arg(line)
                                    .arg(fm.horizontalAdvance(line))
                                    .arg(figure.plotArea().width())));
        }
    }
    // Where it fits, it stays on one line.
    paintFigure(figure, QSize(1400, 900));
    QCOMPARE(x->titleText(), german.toHtmlEscaped());
}

void TestFigures::sceneLabelsAvoidEachOtherAndTheEdges()
{
    // The main window's scene at 1366 x 738 and at 1600 x 1000, the S8 (wrap) and M6 cases
    // at their own impact speed, at a low one (6 m/s: S8 stops in contact below 5.5 m/s) and a
    // high one (30 m/s), in English and in German.
    GermanScene german;
    const QSize sizes[] = {QSize(520, 230), QSize(700, 330)};
    for (const bool de : {false, true}) {
        if (de)
            QCoreApplication::installTranslator(&german);
        for (const char* file : {"arc-csi-2017-s8.trajecta.json", "arc-csi-2017-m6.trajecta.json"})
            for (const double vc0 : {0.0, 6.0, 30.0}) {
                core::PedestrianCase pc = *testing::exampleCase(file).pedestrian;
                if (vc0 > 0.0) {
                    core::PedestrianInputs in = pc.modelInputs();
                    in.vc0 = vc0;
                    pc.setModelInputs(in);
                }
                const auto data = render::PedestrianFigureData::fromCase(pc);
                QVERIFY2(data.valid, qPrintable(QStringLiteral("%1 at %2 m/s: %3")
                                                    .arg(QLatin1String(file))
                                                    .arg(vc0)
                                                    .arg(QString::fromStdString(data.error))));
                render::SceneFigure scene;
                scene.setData(data, core::UnitSystem::Imperial);
                for (const QSize size : sizes) {
                    scene.setSize(size);
                    const std::vector<QRectF> rects = scene.labelRects();
                    const QString where =
                        QStringLiteral("%1, %2, v_c0 %3, %4 x %5")
                            .arg(QLatin1String(file), QLatin1String(de ? "de" : "en"))
                            .arg(vc0)
                            .arg(size.width())
                            .arg(size.height());
                    // The grade, the dimensions and the marks' names are all there.
                    QVERIFY2(rects.size() >=
                                 static_cast<size_t>(1 + scene.dimensionLabels().size() + 3),
                             qPrintable(where));
                    const QRectF figure(QPointF(0, 0), QSizeF(size));
                    for (size_t i = 0; i < rects.size(); ++i) {
                        QVERIFY2(figure.contains(rects[i]),
                                 qPrintable(QStringLiteral("%1: label %2 leaves the figure")
                                                .arg(where)
                                                .arg(i)));
                        QVERIFY2(!rects[i].intersects(scene.legendRect()),
                                 qPrintable(QStringLiteral("%1: label %2 covers the legend")
                                                .arg(where)
                                                .arg(i)));
                        for (size_t j = i + 1; j < rects.size(); ++j)
                            QVERIFY2(!rects[i].intersects(rects[j]),
                                     qPrintable(QStringLiteral("%1: labels %2 and %3 overlap")
                                                    .arg(where)
                                                    .arg(i)
                                                    .arg(j)));
                    }
                }
            }
        if (de)
            QCoreApplication::removeTranslator(&german);
    }
}

QTEST_MAIN(TestFigures)
#include "test_figures.moc"
