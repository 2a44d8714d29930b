// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/edrheatmapfigure.h"

#include "render/displayunits.h"
#include "render/viridis.h"

#include <QFontMetricsF>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
constexpr core::Dimension kLength = core::Dimension::Length;
constexpr core::Dimension kSpeed = core::Dimension::Speed;
constexpr core::SpeedStyle kRoad = core::SpeedStyle::Road;

/// The target an overlay line is drawn for: its style's data pens at its resolution.
struct OverlayTarget {
    const FigureStyle& style;
    double unitsPerPoint;
};

/// A line drawn twice, wide white under narrow black, so that it reads on any map colour.
/// The black line is a data pen of the style: on paper at least 0.75 pt wide, and a dotted
/// or dashed one with its pattern in points, like every other figure's bounds.
void haloLine(QPainter* p, const OverlayTarget& t, const QLineF& l, double width,
              Qt::PenStyle style = Qt::SolidLine)
{
    const QPen top = t.style.dataPen(
        QPen(EdrHeatMapFigure::overlayInk(), width, style, Qt::FlatCap), t.unitsPerPoint);
    p->setPen(QPen(Qt::white, top.widthF() * 2.6, Qt::SolidLine, Qt::FlatCap));
    p->drawLine(l);
    p->setPen(top);
    p->drawLine(l);
}
} // namespace

EdrHeatMapFigure::EdrHeatMapFigure(const FigureStyle& style)
    : Figure(core::UnitSystem::Imperial, style)
{
}

core::EdrOutline EdrHeatMapFigure::outline() const
{
    if (m_data.outline)
        return *m_data.outline;
    core::EdrOutline o;
    if (m_data.map) {
        const core::EdrMapGrid& g = m_data.map->grid();
        o.front = g.xMax;
        o.rear = -g.xMin;
        o.halfWidth = 0.5 * (g.yMax - g.yMin);
    }
    return o;
}

void EdrHeatMapFigure::setData(const EdrHeatMapData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    invalidate();
    if (!m_data.map)
        return;
    const core::EdrMapGrid& g = m_data.map->grid();
    const core::EdrOutline o = outline();
    m_xMin = std::min(g.xMin, -o.rear);
    m_xMax = std::max(g.xMax, o.front);
    m_yMin = std::min(g.yMin, -o.halfWidth);
    m_yMax = std::max(g.yMax, o.halfWidth);
    const core::Vec2 dv = m_data.map->scenario().dvCg;
    const double component = m_data.component == EdrHeatMapData::Component::Lateral ? dv.y : dv.x;
    m_top =
        m_data.scaleMax.value_or(std::max({2.0 * std::abs(component), 0.5 * core::norm(dv), 0.1}));
    buildImage();
}

float EdrHeatMapFigure::valueAt(int i, int j) const
{
    return m_data.component == EdrHeatMapData::Component::Lateral ? m_data.map->dvyAt(i, j)
                                                                  : m_data.map->dvxAt(i, j);
}

void EdrHeatMapFigure::buildImage()
{
    const core::EdrMapGrid& g = m_data.map->grid();
    m_image = QImage(std::max(1, g.nx), std::max(1, g.ny), QImage::Format_RGB32);
    const unsigned int none = style().muted().rgb();
    for (int j = 0; j < g.ny; ++j) {
        auto* line = reinterpret_cast<unsigned int*>(m_image.scanLine(j));
        for (int i = 0; i < g.nx; ++i) {
            const float v = valueAt(i, j);
            line[i] = std::isfinite(v) ? viridisRgb(v / m_top) : none;
        }
    }
}

void EdrHeatMapFigure::relayout()
{
    const QFontMetricsF fm(style().font(style().smallPt, unitsPerPoint()));
    const double h = fm.height();
    const double left = pt(6) + 1.3 * h + fm.horizontalAdvance(QStringLiteral("-88.8")) + pt(6);
    const double top = 2.4 * h + pt(6);
    const double bottom = 2.7 * h + pt(8);
    const double right = pt(27) + fm.horizontalAdvance(QStringLiteral("88.8+")) + pt(6);
    const double w = std::max(1.0, size().width() - left - right);
    const double hh = std::max(1.0, size().height() - top - bottom);
    const double gx = m_xMax - m_xMin, gy = m_yMax - m_yMin;
    // To scale: one metre is as long across as along.
    m_scale = std::max(1e-6, std::min(w / gx, hh / gy));
    m_plot = QRectF(left + (w - gx * m_scale) / 2, top + (hh - gy * m_scale) / 2, gx * m_scale,
                    gy * m_scale);
    m_bar = QRectF(m_plot.right() + pt(9), m_plot.top(), pt(9), m_plot.height());
    if (!m_image.isNull())
        buildImage(); // the "no estimate" colour follows the style
}

double EdrHeatMapFigure::preferredAspect() const
{
    const double gx = m_xMax - m_xMin, gy = m_yMax - m_yMin;
    // For a figure about 480 pt wide with the margins above at print sizes.
    return std::clamp((gy / gx * 400.0 + 62.0) / 480.0, 0.3, 1.2);
}

QPointF EdrHeatMapFigure::toPixel(core::Vec2 v) const
{
    return QPointF(m_plot.left() + (v.x - m_xMin) * m_scale,
                   m_plot.top() + (v.y - m_yMin) * m_scale);
}

core::Vec2 EdrHeatMapFigure::toVehicle(const QPointF& px) const
{
    return {m_xMin + (px.x() - m_plot.left()) / m_scale,
            m_yMin + (px.y() - m_plot.top()) / m_scale};
}

std::optional<EdrHeatMapFigure::Cell> EdrHeatMapFigure::cellAt(const QPointF& px) const
{
    if (!m_data.map)
        return std::nullopt;
    const core::EdrMapGrid& g = m_data.map->grid();
    const core::Vec2 v = toVehicle(px);
    const int i = static_cast<int>(std::floor((v.x - g.xMin) / (g.xMax - g.xMin) * g.nx));
    const int j = static_cast<int>(std::floor((v.y - g.yMin) / (g.yMax - g.yMin) * g.ny));
    if (i < 0 || j < 0 || i >= g.nx || j >= g.ny)
        return std::nullopt;
    return Cell{i, j, {g.x(i), g.y(j)}, static_cast<double>(valueAt(i, j))};
}

void EdrHeatMapFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    p->fillRect(QRectF(QPointF(0, 0), size()), st.background());
    if (!m_data.map) {
        p->setPen(st.foreground());
        p->setFont(st.font(st.fontPt, unitsPerPoint()));
        p->drawText(QRectF(QPointF(0, 0), size()), Qt::AlignCenter, tr("No map to show."));
        return;
    }
    drawCells(p);
    p->save();
    p->setClipRect(m_plot, Qt::IntersectClip);
    drawOverlays(p);
    p->restore();
    drawMarks(p);
    drawAxes(p);
    drawColourBar(p);
}

void EdrHeatMapFigure::drawCells(QPainter* p) const
{
    const core::EdrMapGrid& g = m_data.map->grid();
    const QRectF cells(toPixel({g.xMin, g.yMin}), toPixel({g.xMax, g.yMax}));
    const QPaintEngine* e = p->paintEngine();
    const bool vector = e && (e->type() == QPaintEngine::Pdf ||
                              e->type() == QPaintEngine::Picture || e->type() == QPaintEngine::SVG);
    if (!vector) {
        p->save();
        p->setRenderHint(QPainter::SmoothPixmapTransform, false);
        p->drawImage(cells, m_image);
        p->restore();
        return;
    }
    // Runs of equal colour per row as rectangles: lossless in a PDF (an image might be
    // stored as JPEG and is smoothed by viewers), and small, since neighbours share colours.
    p->save();
    p->setRenderHint(QPainter::Antialiasing, false);
    p->setPen(Qt::NoPen);
    const double cw = cells.width() / g.nx, ch = cells.height() / g.ny;
    for (int j = 0; j < g.ny; ++j) {
        const auto* line = reinterpret_cast<const unsigned int*>(m_image.constScanLine(j));
        int start = 0;
        for (int i = 1; i <= g.nx; ++i) {
            if (i < g.nx && line[i] == line[start])
                continue;
            p->setBrush(QColor::fromRgb(line[start]));
            // Half a device pixel of overlap, so that no hairline shows between cells.
            p->drawRect(QRectF(cells.left() + start * cw, cells.top() + j * ch,
                               (i - start) * cw + 0.5, ch + 0.5));
            start = i;
        }
    }
    p->restore();
}

void EdrHeatMapFigure::drawOverlays(QPainter* p) const
{
    const core::EdrMapOverlays& o = m_data.map->overlays();
    const OverlayTarget target{style(), unitsPerPoint()};
    const double w = pt(1.0);
    p->setBrush(Qt::NoBrush);
    if (o.zero) {
        // The zero corridors as thin dotted bands, the zero box (their product) dashed.
        const core::EdrZeroCorridors& z = *o.zero;
        for (double x : {z.rxLo, z.rxHi})
            haloLine(p, target, QLineF(toPixel({x, m_yMin}), toPixel({x, m_yMax})), w * 0.5,
                     Qt::DotLine);
        for (double y : {z.ryLo, z.ryHi})
            haloLine(p, target, QLineF(toPixel({m_xMin, y}), toPixel({m_xMax, y})), w * 0.5,
                     Qt::DotLine);
        const QRectF box(toPixel({z.rxLo, z.ryLo}), toPixel({z.rxHi, z.ryHi}));
        for (const QLineF& l :
             {QLineF(box.topLeft(), box.topRight()), QLineF(box.topRight(), box.bottomRight()),
              QLineF(box.bottomRight(), box.bottomLeft()), QLineF(box.bottomLeft(), box.topLeft())})
            haloLine(p, target, l, w * 0.8, Qt::DashLine);
    }
    if (o.r0Line.exists)
        haloLine(p, target, QLineF(toPixel(o.r0LineEnds[0]), toPixel(o.r0LineEnds[1])), w * 1.3);
    if (o.r0Point) {
        const QPointF c = toPixel(*o.r0Point);
        const double a = pt(4);
        haloLine(p, target, QLineF(c + QPointF(-a, -a), c + QPointF(a, a)), w * 1.2);
        haloLine(p, target, QLineF(c + QPointF(-a, a), c + QPointF(a, -a)), w * 1.2);
    }
}

void EdrHeatMapFigure::drawMarks(QPainter* p) const
{
    const core::EdrMapOverlays& o = m_data.map->overlays();
    const FigureStyle& st = style();
    const OverlayTarget target{st, unitsPerPoint()};
    const double u = pt(1.0);
    // The vehicle outline with its axles, and the CG.
    const core::EdrOutline ol = outline();
    const QRectF body(toPixel({-ol.rear, -ol.halfWidth}), toPixel({ol.front, ol.halfWidth}));
    p->setBrush(Qt::NoBrush);
    p->setPen(QPen(st.foreground(), pt(st.thinPt * 1.3)));
    p->drawRect(body);
    for (double ax : {ol.frontAxle, ol.rearAxle})
        if (ax != 0.0)
            p->drawLine(toPixel({ax, -ol.halfWidth}), toPixel({ax, -ol.halfWidth + 0.25}));
    for (double ax : {ol.frontAxle, ol.rearAxle})
        if (ax != 0.0)
            p->drawLine(toPixel({ax, ol.halfWidth}), toPixel({ax, ol.halfWidth - 0.25}));
    const QPointF cg = toPixel({0.0, 0.0});
    haloLine(p, target, QLineF(cg + QPointF(-4 * u, 0), cg + QPointF(4 * u, 0)), u);
    haloLine(p, target, QLineF(cg + QPointF(0, -4 * u), cg + QPointF(0, 4 * u)), u);
    // The impulse centroid and the direction of the true CG delta-V (the PDOF).
    const QPointF c = toPixel(o.impulseCentroid);
    const QPointF d(o.impulseDirection.x, o.impulseDirection.y);
    haloLine(p, target, QLineF(c, c + d * pt(22)), u * 1.2);
    const QPointF tip = c + d * pt(22), side(-d.y(), d.x());
    haloLine(p, target, QLineF(tip, tip - d * pt(5) + side * pt(3)), u * 1.2);
    haloLine(p, target, QLineF(tip, tip - d * pt(5) - side * pt(3)), u * 1.2);
    const double r = pt(4);
    p->setPen(QPen(Qt::black, u * 0.8));
    p->setBrush(QColor(0xff, 0x8c, 0x00));
    p->drawPolygon(
        QPolygonF{c + QPointF(0, -r), c + QPointF(r, 0), c + QPointF(0, r), c + QPointF(-r, 0)});
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    for (size_t k = 0; k < m_data.recorders.size(); ++k) {
        const QPointF at = toPixel(m_data.recorders[k].position);
        p->setPen(QPen(Qt::black, u * 0.8));
        p->setBrush(Qt::white);
        p->drawEllipse(at, pt(2.5), pt(2.5));
        // Neighbours (A and B in a trunk) take turns above and below their dot.
        const QString name = QString::fromStdString(m_data.recorders[k].name);
        const QPointF textAt = at + QPointF(pt(3.5), k % 2 == 0 ? -pt(3.5) : pt(9));
        QPainterPath text;
        text.addText(textAt, p->font(), name);
        p->setPen(QPen(Qt::white, u * 1.6));
        p->setBrush(Qt::NoBrush);
        p->drawPath(text);
        p->fillPath(text, Qt::black);
    }
}

void EdrHeatMapFigure::drawAxes(QPainter* p) const
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(p->font());
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setBrush(Qt::NoBrush);
    p->drawRect(m_plot);
    const core::UnitSystem u = units();
    const QString lu = unitLabel(kLength, u);
    auto ticks = [&](double lo, double hi, bool along) {
        const double dLo = toDisplay(lo, kLength, u), dHi = toDisplay(hi, kLength, u);
        const double step = niceStep((dHi - dLo) / (along ? 8.0 : 4.0));
        for (double v = std::ceil(dLo / step) * step; v <= dHi + 1e-9 * step; v += step) {
            const double si = fromDisplay(v, kLength, u);
            const QPointF at = along ? toPixel({si, m_yMax}) : toPixel({m_xMin, si});
            const QPointF out = along ? QPointF(0, pt(3)) : QPointF(-pt(3), 0);
            p->drawLine(at, at + out);
            const QRectF box =
                along ? QRectF(at.x() - pt(20), at.y() + pt(3.5), pt(40), fm.height())
                      : QRectF(at.x() - pt(44), at.y() - fm.height() / 2, pt(40), fm.height());
            p->drawText(box, (along ? Qt::AlignHCenter : Qt::AlignRight) | Qt::AlignVCenter,
                        tickText(v, step));
        }
    };
    ticks(m_xMin, m_xMax, true);
    ticks(m_yMin, m_yMax, false);
    // Axis titles centred on the plot but as wide as the figure allows either side of that
    // centre: a map drawn to scale is often narrower (or lower) than its title.
    const double xHalf = std::min(m_plot.center().x(), size().width() - m_plot.center().x());
    p->drawText(QRectF(m_plot.center().x() - xHalf, m_plot.bottom() + pt(4) + fm.height(),
                       2 * xHalf, fm.height() * 1.3),
                Qt::AlignHCenter | Qt::AlignTop,
                tr("recorder x from the CG (%1), forward \u2192").arg(lu));
    const double yHalf = std::min(m_plot.center().y(), size().height() - m_plot.center().y());
    p->save();
    p->translate(pt(4), m_plot.center().y());
    p->rotate(-90);
    p->drawText(QRectF(-yHalf, 0, 2 * yHalf, fm.height() * 1.2), Qt::AlignCenter,
                tr("y (%1), right \u2193").arg(lu));
    p->restore();
    const bool lateral = m_data.component == EdrHeatMapData::Component::Lateral;
    const core::EdrMapScenario& s = m_data.map->scenario();
    QString title = tr("|\u0394v_%1^CG| estimated at each recorder position; reading: %2")
                        .arg(lateral ? QStringLiteral("y") : QStringLiteral("x"),
                             QString::fromStdString(core::edrMapModificationName(s.modification)));
    if (s.corrections)
        title += tr(", corrected");
    // Above the map, however the map is centred in the figure.
    const double titleY = m_plot.top() - 2.4 * fm.height() - pt(4);
    p->drawText(QRectF(0, titleY, size().width(), fm.height() * 1.2),
                Qt::AlignHCenter | Qt::AlignTop, title);
}

void EdrHeatMapFigure::drawColourBar(QPainter* p) const
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(p->font());
    // The bar as bands of the table's own entries, top value at the top.
    const int bands = std::max(1, std::min(kViridisSize, static_cast<int>(m_bar.height())));
    const double bh = m_bar.height() / bands;
    p->setPen(Qt::NoPen);
    for (int k = 0; k < bands; ++k)
        p->fillRect(QRectF(m_bar.left(), m_bar.bottom() - (k + 1) * bh, m_bar.width(), bh + 0.5),
                    viridis((k + 0.5) / bands));
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setBrush(Qt::NoBrush);
    p->drawRect(m_bar);
    const core::UnitSystem u = units();
    const double dTop = toDisplay(m_top, kSpeed, u, kRoad);
    const double step = niceStep(dTop / 4.0);
    for (double v = 0.0; v <= dTop + 1e-9 * step; v += step) {
        const double y = m_bar.bottom() - m_bar.height() * v / dTop;
        p->drawLine(QPointF(m_bar.right(), y), QPointF(m_bar.right() + pt(3), y));
        p->drawText(QRectF(m_bar.right() + pt(4), y - fm.height() / 2, pt(40), fm.height()),
                    Qt::AlignLeft | Qt::AlignVCenter, tickText(v, step));
    }
    // Values above the top take the top colour.
    p->drawText(QRectF(m_bar.right() + pt(4), m_bar.top() - fm.height() * 1.2, pt(40), fm.height()),
                Qt::AlignLeft | Qt::AlignVCenter,
                QStringLiteral("%1+").arg(numberText(dTop, dTop < 10 ? 2 : 1)));
    p->drawText(QRectF(m_bar.left() - pt(6), m_bar.bottom() + pt(4), pt(50), fm.height()),
                Qt::AlignLeft | Qt::AlignTop, unitLabel(kSpeed, u, kRoad));
}

} // namespace trajecta::render
