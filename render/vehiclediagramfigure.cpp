// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/vehiclediagramfigure.h"

#include "render/displayunits.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
constexpr core::Dimension kLength = core::Dimension::Length;
const QColor kImpulse(0xff, 0x8c, 0x00);
const QColor kRecorder(0x1f, 0x77, 0xb4);
const QColor kWarning(0xd6, 0x27, 0x28);
} // namespace

VehicleDiagramData VehicleDiagramData::fromAnalysis(const core::EdrCase& edr,
                                                    const core::EdrAnalysis& a, int vehicle,
                                                    int selected)
{
    const int nRec = static_cast<int>(a.recorders.size());
    VehicleDiagramData d;
    vehicle = vehicle == 1 ? 1 : 0;
    const core::EdrVehicle& v = edr.vehicles[static_cast<std::size_t>(vehicle)];
    d.vehicleName = v.name.empty()
                        ? VehicleDiagramFigure::tr("Vehicle %1").arg(vehicle + 1).toStdString()
                        : v.name;
    d.outline = v.outline();
    d.impulseCentroid = v.impulseCentroid();
    d.r0Line = a.r0Lines[static_cast<std::size_t>(vehicle)];
    // The PDOF of the selected recorder's estimate, else of the first that has one.
    std::vector<int> order;
    if (selected >= 0)
        order.push_back(selected);
    for (int k = 0; k < nRec; ++k)
        order.push_back(k);
    for (int k : order) {
        if (k >= nRec)
            continue;
        const core::EdrRecorderAnalysis& r = a.recorders[static_cast<std::size_t>(k)];
        if (r.status != core::EdrStatus::Ok && r.status != core::EdrStatus::Sideswipe)
            continue;
        const core::Vec2 dv = r.chain.dvCg[static_cast<std::size_t>(vehicle)];
        const double n = core::norm(dv);
        if (n > 0) {
            d.pdof = core::Vec2{dv.x / n, dv.y / n};
            if (r.vehicle == vehicle + 1)
                d.r0Point = r.r0Point;
            break;
        }
    }
    for (int k = 0; k < static_cast<int>(edr.recorders.size()); ++k) {
        const core::EdrRecorder& rec = edr.recorders[static_cast<std::size_t>(k)].recorder;
        if (rec.vehicle != vehicle + 1)
            continue;
        Recorder r;
        r.name = rec.name;
        r.position = rec.position();
        r.yaw = rec.mounting.yawSI();
        r.mirrored = rec.mounting.mirrored;
        r.caseIndex = k;
        if (k < nRec) {
            const core::EdrRecorderAnalysis& ra = a.recorders[static_cast<std::size_t>(k)];
            r.zero = ra.zero;
            r.inZeroBox = ra.zero && ra.zero->contains(r.position);
            r.onR0Line = ra.status == core::EdrStatus::OnR0Line;
        }
        if (k == selected)
            d.selected = static_cast<int>(d.recorders.size());
        d.recorders.push_back(std::move(r));
    }
    return d;
}

VehicleDiagramFigure::VehicleDiagramFigure(const FigureStyle& style)
    : Figure(core::UnitSystem::Imperial, style)
{
}

void VehicleDiagramFigure::setData(const VehicleDiagramData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    // The outline with a margin of a fifth of its width, and every handle, so that a recorder
    // or the impulse centroid dragged outside the body stays in view.
    const core::EdrOutline& o = m_data.outline;
    const double half = o.halfWidth > 0 ? o.halfWidth : 0.25 * (o.front + o.rear);
    const double margin = std::max(0.3, 0.4 * half);
    m_xMin = -o.rear - margin;
    m_xMax = o.front + margin;
    m_yMin = -half - margin;
    m_yMax = half + margin;
    auto include = [&](core::Vec2 v) {
        m_xMin = std::min(m_xMin, v.x - 0.2);
        m_xMax = std::max(m_xMax, v.x + 0.2);
        m_yMin = std::min(m_yMin, v.y - 0.2);
        m_yMax = std::max(m_yMax, v.y + 0.2);
    };
    include(m_data.impulseCentroid);
    for (const auto& r : m_data.recorders)
        include(r.position);
    invalidate();
}

void VehicleDiagramFigure::relayout()
{
    const QFontMetricsF fm(style().font(style().smallPt, unitsPerPoint()));
    const double top = 1.6 * fm.height() + pt(4), bottom = 2.4 * fm.height() + pt(4);
    const double side = pt(8);
    const double w = std::max(1.0, size().width() - 2 * side);
    const double h = std::max(1.0, size().height() - top - bottom);
    const double gx = m_xMax - m_xMin, gy = m_yMax - m_yMin;
    m_scale = std::max(1e-6, std::min(w / gx, h / gy));
    m_plot = QRectF(side + (w - gx * m_scale) / 2, top + (h - gy * m_scale) / 2, gx * m_scale,
                    gy * m_scale);
}

double VehicleDiagramFigure::preferredAspect() const
{
    return std::clamp((m_yMax - m_yMin) / (m_xMax - m_xMin) + 0.12, 0.3, 1.2);
}

QPointF VehicleDiagramFigure::toPixel(core::Vec2 v) const
{
    return QPointF(m_plot.left() + (v.x - m_xMin) * m_scale,
                   m_plot.top() + (v.y - m_yMin) * m_scale);
}

core::Vec2 VehicleDiagramFigure::toVehicle(const QPointF& px) const
{
    return {m_xMin + (px.x() - m_plot.left()) / m_scale,
            m_yMin + (px.y() - m_plot.top()) / m_scale};
}

std::optional<VehicleDiagramFigure::Handle> VehicleDiagramFigure::handleAt(const QPointF& px) const
{
    const double reach = pt(7);
    std::optional<Handle> best;
    double bestDistance = reach;
    for (int k = 0; k < static_cast<int>(m_data.recorders.size()); ++k) {
        const QPointF d = toPixel(m_data.recorders[static_cast<size_t>(k)].position) - px;
        const double dist = std::hypot(d.x(), d.y());
        if (dist <= bestDistance) {
            bestDistance = dist;
            best = Handle{Handle::Recorder, k};
        }
    }
    if (best)
        return best;
    const QPointF d = toPixel(m_data.impulseCentroid) - px;
    if (std::hypot(d.x(), d.y()) <= reach)
        return Handle{Handle::ImpulseCentroid, -1};
    return std::nullopt;
}

void VehicleDiagramFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    p->fillRect(QRectF(QPointF(0, 0), size()), st.background());
    p->setRenderHint(QPainter::Antialiasing, true);
    drawVehicle(p);
    p->save();
    p->setClipRect(m_plot);
    drawOverlays(p);
    p->restore();
    drawImpulse(p);
    drawRecorders(p);
    drawScale(p);
}

void VehicleDiagramFigure::drawVehicle(QPainter* p) const
{
    const FigureStyle& st = style();
    const core::EdrOutline& o = m_data.outline;
    const double half = o.halfWidth > 0 ? o.halfWidth : 0.25 * (o.front + o.rear);
    const QRectF body(toPixel({-o.rear, -half}), toPixel({o.front, half}));
    p->setPen(st.dataPen(
        QPen(st.foreground(), pt(st.linePt), o.halfWidth > 0 ? Qt::SolidLine : Qt::DashLine),
        unitsPerPoint()));
    p->setBrush(st.subtle());
    p->drawRoundedRect(body, pt(6), pt(6));
    // Axles with their wheels.
    p->setPen(QPen(st.muted(), pt(st.thinPt)));
    const double tyre = 0.33, tyreW = 0.2;
    for (double ax : {o.frontAxle, o.rearAxle}) {
        if (ax == 0.0)
            continue;
        p->drawLine(toPixel({ax, -half}), toPixel({ax, half}));
        for (double side : {-1.0, 1.0}) {
            const double y = side * (half - tyreW / 2);
            p->fillRect(
                QRectF(toPixel({ax - tyre, y - tyreW / 2}), toPixel({ax + tyre, y + tyreW / 2})),
                st.muted());
        }
    }
    // The CG: a quartered disc.
    const QPointF cg = toPixel({0, 0});
    const double r = pt(5);
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setBrush(st.background());
    p->drawEllipse(cg, r, r);
    p->setBrush(st.foreground());
    p->drawPie(QRectF(cg.x() - r, cg.y() - r, 2 * r, 2 * r), 0, 90 * 16);
    p->drawPie(QRectF(cg.x() - r, cg.y() - r, 2 * r, 2 * r), 180 * 16, 90 * 16);
    // SAE axes from the CG.
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    p->drawLine(cg, cg + QPointF(pt(28), 0));
    p->drawLine(cg, cg + QPointF(0, pt(28)));
    p->drawText(cg + QPointF(pt(30), pt(3)), QStringLiteral("x"));
    p->drawText(cg + QPointF(-pt(3), pt(38)), QStringLiteral("y"));
}

void VehicleDiagramFigure::drawOverlays(QPainter* p) const
{
    const FigureStyle& st = style();
    // Each recorder's zero box, dashed in its colour.
    p->setBrush(Qt::NoBrush);
    for (const auto& r : m_data.recorders)
        if (r.zero) {
            p->setPen(
                st.dataPen(QPen(st.ink(kRecorder), pt(st.thinPt), Qt::DashLine), unitsPerPoint()));
            p->drawRect(QRectF(toPixel({r.zero->rxLo, r.zero->ryLo}),
                               toPixel({r.zero->rxHi, r.zero->ryHi})));
        }
    if (m_data.r0Line.exists) {
        const std::array<core::Vec2, 2> ends =
            core::clipR0Line(m_data.r0Line, m_xMin, m_xMax, m_yMin, m_yMax);
        p->setPen(QPen(st.ink(kWarning), pt(st.boldPt)));
        p->drawLine(toPixel(ends[0]), toPixel(ends[1]));
        const QPointF label = toPixel(ends[0]) + (toPixel(ends[1]) - toPixel(ends[0])) * 0.08;
        p->setFont(st.font(st.smallPt, unitsPerPoint()));
        p->drawText(label + QPointF(pt(4), -pt(3)), tr("R0 line"));
    }
    if (m_data.r0Point) {
        const QPointF c = toPixel(*m_data.r0Point);
        const double a = pt(4);
        p->setPen(QPen(st.ink(kWarning), pt(st.linePt)));
        p->drawLine(c + QPointF(-a, -a), c + QPointF(a, a));
        p->drawLine(c + QPointF(-a, a), c + QPointF(a, -a));
        p->drawText(c + QPointF(a + pt(2), -a), tr("R0 point"));
    }
}

void VehicleDiagramFigure::drawImpulse(QPainter* p) const
{
    const FigureStyle& st = style();
    const QPointF c = toPixel(m_data.impulseCentroid);
    if (m_data.pdof) {
        // The PDOF arrow ends at the impulse centroid, as the impulse acts on the vehicle.
        const QPointF d(m_data.pdof->x, m_data.pdof->y);
        const QPointF tail = c - d * pt(40);
        p->setPen(QPen(st.ink(kImpulse), pt(st.boldPt)));
        p->drawLine(tail, c);
        const QPointF side(-d.y(), d.x());
        p->setBrush(st.ink(kImpulse));
        p->drawPolygon(QPolygonF{c, c - d * pt(8) + side * pt(4), c - d * pt(8) - side * pt(4)});
        p->setFont(st.font(st.smallPt, unitsPerPoint()));
        p->drawText(tail + QPointF(-pt(10), -pt(4)), tr("PDOF"));
    }
    const double r = pt(5);
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setBrush(st.ink(kImpulse));
    p->drawPolygon(
        QPolygonF{c + QPointF(0, -r), c + QPointF(r, 0), c + QPointF(0, r), c + QPointF(-r, 0)});
}

std::vector<QRectF> VehicleDiagramFigure::recorderNameRects() const
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(st.font(st.smallPt, unitsPerPoint()));
    // What a name must not cover: every recorder's mark and axes, and the names placed so far.
    std::vector<QRectF> taken;
    for (const auto& r : m_data.recorders) {
        const QPointF at = toPixel(r.position);
        const QPointF ax(std::cos(r.yaw), std::sin(r.yaw));
        const QPointF lat = QPointF(-ax.y(), ax.x()) * (r.mirrored ? -1.0 : 1.0);
        const double s = pt(5.5);
        taken.push_back(QRectF(at.x() - s, at.y() - s, 2 * s, 2 * s));
        taken.push_back(QRectF(at, at + ax * pt(16)).normalized().adjusted(-pt(2.5), -pt(2.5),
                                                                            pt(2.5), pt(2.5)));
        taken.push_back(QRectF(at, at + lat * pt(9)).normalized().adjusted(-pt(1), -pt(1), pt(1),
                                                                           pt(1)));
    }
    const auto overlap = [&](const QRectF& box) {
        double area = 0;
        for (const QRectF& t : taken) {
            const QRectF i = box.intersected(t);
            area += i.width() * i.height();
        }
        return area;
    };
    std::vector<QRectF> out;
    for (size_t k = 0; k < m_data.recorders.size(); ++k) {
        const auto& r = m_data.recorders[k];
        const QPointF at = toPixel(r.position);
        // Above, below, right or left of its mark, where the name covers the least (the first
        // of equals in that order; neighbours such as A and B in a trunk then take turns).
        // Sideways the gap clears the lateral axis (9 pt long).
        const double w = fm.horizontalAdvance(QString::fromStdString(r.name)), h = fm.height();
        const double gap = pt(7), side = pt(11);
        const QRectF boxes[] = {
            QRectF(at.x() - w / 2, at.y() - gap - h, w, h), // above
            QRectF(at.x() - w / 2, at.y() + gap, w, h),     // below
            QRectF(at.x() + side, at.y() - h / 2, w, h),    // right
            QRectF(at.x() - side - w, at.y() - h / 2, w, h)}; // left
        QRectF chosen = boxes[k % 2];
        double best = -1;
        for (const QRectF& b : boxes) {
            const double o = overlap(b);
            if (best < 0 || o < best - 1e-9) {
                best = o;
                chosen = b;
            }
        }
        taken.push_back(chosen);
        out.push_back(chosen);
    }
    return out;
}

void VehicleDiagramFigure::drawRecorders(QPainter* p) const
{
    const FigureStyle& st = style();
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    const QFontMetricsF fm(p->font());
    const std::vector<QRectF> names = recorderNameRects();
    for (size_t k = 0; k < m_data.recorders.size(); ++k) {
        const auto& r = m_data.recorders[k];
        const QPointF at = toPixel(r.position);
        const bool selected = static_cast<int>(k) == m_data.selected;
        const QColor colour = st.ink(r.onR0Line ? kWarning : kRecorder);
        // The module's longitudinal axis (its mounting), and its lateral axis shorter.
        const QPointF ax(std::cos(r.yaw), std::sin(r.yaw));
        const QPointF lat = QPointF(-ax.y(), ax.x()) * (r.mirrored ? -1.0 : 1.0);
        p->setPen(QPen(colour, pt(st.linePt)));
        p->drawLine(at, at + ax * pt(16));
        p->drawLine(at + ax * pt(16), at + ax * pt(12) + lat * pt(2.5));
        p->drawLine(at + ax * pt(16), at + ax * pt(12) - lat * pt(2.5));
        p->setPen(QPen(colour, pt(st.thinPt)));
        p->drawLine(at, at + lat * pt(9));
        const double s = pt(selected ? 5.5 : 4.5);
        p->setPen(QPen(selected ? st.foreground() : colour, pt(selected ? 1.6 : 1.0)));
        p->setBrush(r.inZeroBox ? st.background() : colour);
        p->drawRect(QRectF(at.x() - s, at.y() - s, 2 * s, 2 * s));
        QPainterPath text;
        text.addText(names[k].topLeft() + QPointF(0, fm.ascent()), p->font(),
                     QString::fromStdString(r.name));
        p->setPen(QPen(st.background(), pt(2.2)));
        p->setBrush(Qt::NoBrush);
        p->drawPath(text);
        p->fillPath(text, st.foreground());
    }
}

void VehicleDiagramFigure::drawScale(QPainter* p) const
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(st.font(st.smallPt, unitsPerPoint()));
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    // A scale bar of a round length, bottom left.
    const core::UnitSystem u = units();
    const double span = toDisplay(m_xMax - m_xMin, kLength, u);
    const double step = niceStep(span / 5.0);
    const double len = fromDisplay(step, kLength, u) * m_scale;
    const QPointF a(m_plot.left() + pt(4), m_plot.bottom() + pt(4) + fm.height() * 0.5);
    p->drawLine(a, a + QPointF(len, 0));
    for (double x : {0.0, len})
        p->drawLine(a + QPointF(x, -pt(3)), a + QPointF(x, pt(3)));
    p->drawText(a + QPointF(len + pt(4), fm.ascent() / 2),
                QStringLiteral("%1 %2").arg(tickText(step, step), unitLabel(kLength, u)));
    const QString title = m_data.vehicleName.empty()
                              ? tr("Vehicle to scale, SAE axes (x forward, y right)")
                              : tr("%1 to scale, SAE axes (x forward, y right)")
                                    .arg(QString::fromStdString(m_data.vehicleName));
    p->drawText(QRectF(0, pt(2), size().width(), fm.height() * 1.3), Qt::AlignHCenter, title);
}

} // namespace trajecta::render
