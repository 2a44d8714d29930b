// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/scenefigure.h"

#include "pedestrian/trajectory.h"
#include "render/displayunits.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace trajecta::render {

namespace {

const QColor kRoad(0x80, 0x80, 0x80);
const QColor kContact(0xe6, 0x7e, 0x22);
const QColor kFlight(0xc0, 0x39, 0x2b);
const QColor kSlide(0x8e, 0x44, 0xad);
const QColor kVehicleFirst(0x95, 0xa5, 0xa6);
const QColor kVehicleSeparation(0x29, 0x80, 0xb9);
const QColor kVehicleRest(0x2c, 0x3e, 0x50);
const QColor kMeasured(0x27, 0xae, 0x60);

constexpr double kCarLength = 4.5;   ///< m, the drawn vehicle
constexpr double kGroundDepth = 4.2; ///< m of ground under the road, for the dimension rows

struct LegendEntry {
    QColor colour;
    Qt::PenStyle pen;
    const char* text;
};

const LegendEntry kLegend[] = {
    {kContact, Qt::SolidLine, QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "CG in contact")},
    {kFlight, Qt::SolidLine, QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "CG in flight")},
    {kSlide, Qt::DashLine, QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "slide / tumble")},
    {kVehicleFirst, Qt::DashLine,
     QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "vehicle at first contact")},
    {kVehicleSeparation, Qt::DotLine,
     QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "vehicle at separation")},
    {kVehicleRest, Qt::SolidLine,
     QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "vehicle at rest")},
    {kMeasured, Qt::DashDotLine,
     QT_TRANSLATE_NOOP("trajecta::render::SceneFigure", "measured rest positions")},
};
constexpr int kLegendEntries = static_cast<int>(std::size(kLegend));

QPen roundPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(c, width, style);
    p.setCapStyle(Qt::RoundCap);
    p.setJoinStyle(Qt::RoundJoin);
    return p;
}

} // namespace

SceneFigure::SceneFigure(const FigureStyle& style) : Figure(core::UnitSystem::Imperial, style) {}

QPointF SceneFigure::world(double x, double y) const
{
    return QPointF(x * m_cos - y * m_sin, x * m_sin + y * m_cos);
}

void SceneFigure::addStroke(QPainterPath path, const QColor& c, double widthPt, Qt::PenStyle pen,
                            int fillAlpha)
{
    m_strokes.push_back({std::move(path), c, widthPt, pen, fillAlpha});
}

void SceneFigure::setData(const PedestrianFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    m_strokes.clear();
    m_marks.clear();
    m_labels.clear();
    m_obstacles.clear();
    m_lines.clear();
    m_dimensionLabels.clear();
    m_message.clear();
    invalidate();
    if (!data.valid) {
        m_message = tr("The model cannot be evaluated: %1").arg(QString::fromStdString(data.error));
        m_content = QRectF(0, 0, 10, 2);
        return;
    }
    const core::PedestrianInputs in = data.appliedInputs();
    const core::PedestrianOutputs& out = data.outputs;
    m_cos = std::cos(in.phi);
    m_sin = std::sin(in.phi);
    const bool vehicle = out.vehicleOutputs;
    const auto measuredSp = data.measuredSI("sp"), measuredSc = data.measuredSI("sc");
    const double xMin = -kCarLength - 1.0;
    // Room on the right for the rest labels.
    double xMax = std::max(out.sp, vehicle ? out.sc : 0.0) + 6.0;
    xMax = std::max({xMax, measuredSp.value_or(0.0) + 6.0, measuredSc.value_or(0.0) + 6.0});

    // Road surface and a band of ground under it.
    QPainterPath ground;
    ground.addPolygon(QPolygonF{world(xMin, 0), world(xMax, 0), world(xMax, -kGroundDepth),
                                world(xMin, -kGroundDepth)});
    ground.closeSubpath();
    addStroke(ground, QColor(), 0.0, Qt::NoPen, 255);
    QPainterPath road(world(xMin, 0));
    road.lineTo(world(xMax, 0));
    addStroke(road, kRoad, 1.5);
    // A text across the road line reads as neither above nor under it.
    m_lines.push_back({QLineF(world(xMin, 0), world(xMax, 0)), 1.0});
    m_labels.push_back(
        {world(xMin + 0.2, -3.45),
         tr("road grade \u03c6 = %1").arg(formatDisplay(in.phi, core::Dimension::Angle, units, 1)),
         kRoad,
         false,
         {},
         {}});

    if (vehicle) {
        addCar(0.0, kVehicleFirst, Qt::DashLine);
        addCar(in.s0, kVehicleSeparation, Qt::DotLine);
        addCar(out.sc, kVehicleRest, Qt::SolidLine);
        if (measuredSc)
            addCar(*measuredSc, kMeasured, Qt::DashDotLine);
        else if (const auto measuredD = data.measuredSI("d"))
            // A measured rest separation places the vehicle from the pedestrian's rest.
            addCar(measuredSp.value_or(out.sp) + *measuredD, kMeasured, Qt::DashDotLine);
    }
    addPedestrian(in);
    addPath(data, in);
    addMarks(data, in);
    addDimensions(in, out);
}

void SceneFigure::addCar(double front, const QColor& c, Qt::PenStyle pen)
{
    const QPointF pts[] = {world(front, 0.3),
                           world(front, 0.75),
                           world(front - 0.9, 0.95),
                           world(front - 1.7, 1.0),
                           world(front - 2.4, 1.42),
                           world(front - 3.7, 1.42),
                           world(front - 4.3, 1.0),
                           world(front - kCarLength, 0.95),
                           world(front - kCarLength, 0.3)};
    QPainterPath body(pts[0]);
    for (const QPointF& q : pts)
        body.lineTo(q);
    body.closeSubpath();
    addStroke(body, c, 1.2, pen, 28);
    m_obstacles.push_back({body.boundingRect(), 3.0});
    QPainterPath wheels;
    for (double wx : {front - 0.95, front - 3.55})
        wheels.addEllipse(world(wx, 0.31), 0.31, 0.31);
    addStroke(wheels, c, 1.05, pen);
}

void SceneFigure::addPedestrian(const core::PedestrianInputs& in)
{
    // Standing at first contact: CG at about 55 % of the stature.
    const double stature = std::clamp(in.h / 0.55, 0.8, 2.1);
    const double x = 0.15;
    QPainterPath body;
    auto line = [&](double x0, double y0, double x1, double y1) {
        body.moveTo(world(x0, y0));
        body.lineTo(world(x1, y1));
    };
    line(x, 0, x, stature * 0.5);
    line(x + 0.2, 0, x, stature * 0.5);
    line(x, stature * 0.5, x, stature * 0.85);
    line(x, stature * 0.8, x + 0.25, stature * 0.55);
    body.addEllipse(world(x, stature * 0.93), 0.1, 0.1);
    addStroke(body, kContact, 1.05);
    m_obstacles.push_back({body.boundingRect(), 3.0});
}

void SceneFigure::addPath(const PedestrianFigureData& data, const core::PedestrianInputs& in)
{
    const std::vector<core::TrajectoryPoint> path =
        core::pedestrianPath(in, data.outputs, data.type, 160);
    QPainterPath contact, flight, slide;
    double yMax = in.h;
    for (size_t i = 0; i < path.size(); ++i) {
        const QPointF p = world(path[i].x, path[i].y);
        yMax = std::max(yMax, path[i].y);
        QPainterPath* target = path[i].phase == core::PedestrianPhase::Contact  ? &contact
                               : path[i].phase == core::PedestrianPhase::Flight ? &flight
                                                                                : &slide;
        // Each phase starts where the previous one ended, so that the path is unbroken.
        if (target->elementCount() == 0)
            target->moveTo(i > 0 ? world(path[i - 1].x, path[i - 1].y) : p);
        target->lineTo(p);
    }
    addStroke(contact, kContact, 1.65);
    addStroke(flight, kFlight, 1.65);
    addStroke(slide, kSlide, 1.65, Qt::DashLine);
    // The drawing's extent: ground under the road to just above the highest CG point.
    const double xMin = -kCarLength - 1.0;
    double xMax = std::max(data.outputs.sp, data.outputs.vehicleOutputs ? data.outputs.sc : 0.0);
    xMax =
        std::max({xMax, data.measuredSI("sp").value_or(0.0), data.measuredSI("sc").value_or(0.0)});
    xMax += 6.0;
    const QPolygonF corners{world(xMin, -kGroundDepth), world(xMax, -kGroundDepth),
                            world(xMax, yMax + 0.6), world(xMin, yMax + 0.6)};
    m_content = corners.boundingRect();
}

void SceneFigure::addMarks(const PedestrianFigureData& data, const core::PedestrianInputs& in)
{
    const core::PedestrianOutputs& out = data.outputs;
    using Shape = Mark::Shape;
    m_marks.push_back({world(in.xL, in.h), kContact, Shape::Open, tr("launch"), {4.5, -16.5}});
    m_marks.push_back(
        {world(in.xL + out.R, 0.0), kFlight, Shape::Open, tr("landing"), {-15.0, 3.0}});
    // The pedestrian at rest, lying along the road.
    QPainterPath lying(world(out.sp - 1.6, 0.12));
    lying.lineTo(world(out.sp, 0.12));
    addStroke(lying, kSlide, 2.25);
    m_marks.push_back({world(out.sp, 0.12), kSlide, Shape::Filled, tr("rest"), {4.5, -16.5}});
    if (const auto sp = data.measuredSI("sp"))
        m_marks.push_back(
            {world(*sp, 0.12), kMeasured, Shape::Cross, tr("measured rest"), {6.0, 3.0}});
    if (const auto r = data.measuredSI("R"))
        m_marks.push_back({world(in.xL + *r, 0.0), kMeasured, Shape::Open, QString(), {}});
}

void SceneFigure::addDimension(double x0, double x1, int level, const QString& symbol,
                               double length, Qt::PenStyle pen)
{
    if (std::abs(x1 - x0) < 1e-9)
        return;
    const double y = -0.75 - 0.85 * level;
    QPainterPath p(world(x0, y));
    p.lineTo(world(x1, y));
    for (double x : {x0, x1}) {
        p.moveTo(world(x, y - 0.18));
        p.lineTo(world(x, y + 0.18));
    }
    addStroke(p, QColor(), 0.75, pen); // an invalid colour: the style's muted text colour
    const QString label = QStringLiteral("%1 = %2").arg(
        symbol, formatDisplay(length, core::Dimension::Length, units(), 2));
    m_dimensionLabels << label;
    // A label on another dimension's line reads as that line's.
    m_lines.push_back({QLineF(world(x0, y), world(x1, y)), 0.5});
    m_labels.push_back(
        {world(0.5 * (x0 + x1), y), label, QColor(), true, world(x0, y), world(x1, y)});
}

void SceneFigure::addDimensions(const core::PedestrianInputs& in,
                                const core::PedestrianOutputs& out)
{
    addDimension(0.0, in.xL, 0, QStringLiteral("x_L"), in.xL);
    addDimension(in.xL, in.xL + out.R, 0, QStringLiteral("R"), out.R);
    addDimension(in.xL + out.R, out.sp, 0, QStringLiteral("s"), out.sp - in.xL - out.R);
    addDimension(0.0, out.sp, 1, QStringLiteral("s_p"), out.sp);
    if (!out.vehicleOutputs)
        return;
    addDimension(0.0, in.s0, 2, QStringLiteral("s0"), in.s0);
    addDimension(in.s0, in.s0 + in.s1, 2, QStringLiteral("s1"), in.s1);
    addDimension(in.s0 + in.s1, out.sc, 2, QStringLiteral("s2"), out.sc - in.s0 - in.s1);
    // d = s_c - s_p, drawn from the pedestrian's rest to the vehicle's.
    addDimension(out.sp, out.sc, 3, QStringLiteral("d"), out.d, Qt::DashLine);
}

void SceneFigure::layoutLegend()
{
    const QFontMetricsF fm(style().font(style().smallPt, unitsPerPoint()));
    double textWidth = 0.0;
    for (const LegendEntry& e : kLegend)
        textWidth = std::max(textWidth, fm.horizontalAdvance(tr(e.text)));
    m_legendColumnWidth = pt(25.5) + textWidth + pt(9);
    m_legendColumns =
        std::clamp(static_cast<int>((size().width() - pt(18)) / m_legendColumnWidth), 1, 4);
    const int rows = (kLegendEntries + m_legendColumns - 1) / m_legendColumns;
    const double line = fm.height() + pt(1.5);
    m_legend =
        QRectF(pt(6), pt(6), m_legendColumnWidth * m_legendColumns + pt(6), rows * line + pt(7.5));
}

void SceneFigure::fit()
{
    const QSizeF s = size();
    const QRectF avail(pt(6), m_legend.bottom() + pt(6), s.width() - pt(12),
                       s.height() - m_legend.bottom() - pt(12));
    const double w = m_content.width() + 1.0, h = m_content.height() + 0.3;
    m_scale = std::max(
        1e-3, std::min(std::max(avail.width(), 1.0) / w, std::max(avail.height(), 1.0) / h));
    // Centred across; at the top of the room under the legend, so that a long, flat scene
    // fitted by its width sits under the legend rather than in the middle of a tall view.
    const double top = m_content.bottom() + 0.15; // world y up: bottom() is the highest y
    m_centre = QPointF(m_content.center().x(), top - (s.height() / 2 - avail.top()) / m_scale);
}

void SceneFigure::fitToView()
{
    m_fit = true;
    invalidate();
    ensureLayout();
}

void SceneFigure::zoomBy(double factor, const QPointF& anchor)
{
    ensureLayout();
    if (!(factor > 0.0))
        return;
    const QPointF w = transform().inverted().map(anchor);
    m_fit = false;
    m_scale = std::clamp(m_scale * factor, 1e-3, 1e6);
    const QSizeF s = size();
    m_centre = QPointF(w.x() - (anchor.x() - s.width() / 2) / m_scale,
                       w.y() + (anchor.y() - s.height() / 2) / m_scale);
}

void SceneFigure::panBy(const QPointF& delta)
{
    ensureLayout();
    m_fit = false;
    m_centre -= QPointF(delta.x() / m_scale, -delta.y() / m_scale);
}

QTransform SceneFigure::transform() const
{
    const QSizeF s = size();
    return QTransform(m_scale, 0, 0, -m_scale, s.width() / 2 - m_scale * m_centre.x(),
                      s.height() / 2 + m_scale * m_centre.y());
}

QPointF SceneFigure::toPixel(double x, double y) const
{
    return transform().map(world(x, y));
}

QPointF SceneFigure::toRoad(const QPointF& px) const
{
    const QPointF w = transform().inverted().map(px);
    // The inverse rotation of world().
    return QPointF(w.x() * m_cos + w.y() * m_sin, -w.x() * m_sin + w.y() * m_cos);
}

double SceneFigure::preferredAspect() const
{
    const double content = (m_content.height() + 0.3) / (m_content.width() + 1.0);
    return std::clamp(content + 0.12, 0.25, 0.9);
}

void SceneFigure::relayout()
{
    layoutLegend();
    if (m_fit)
        fit();
}

void SceneFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    p->fillRect(QRectF(QPointF(0, 0), size()), st.background());
    if (!m_message.isEmpty()) {
        p->setPen(st.foreground());
        p->setFont(st.font(st.fontPt, unitsPerPoint()));
        p->drawText(QRectF(QPointF(0, 0), size()).adjusted(pt(8), pt(8), -pt(8), -pt(8)),
                    Qt::AlignCenter | Qt::TextWordWrap, m_message);
        return;
    }
    const QTransform t = transform();
    const double lineScale = st.linePt / 1.2; // the widths below are for the screen's 1.2 pt
    for (const Stroke& s : m_strokes) {
        const QColor c = s.colour.isValid() ? st.ink(s.colour) : st.muted();
        p->setPen(s.pen == Qt::NoPen
                      ? QPen(Qt::NoPen)
                      : st.dataPen(roundPen(c, pt(s.widthPt * lineScale), s.pen), unitsPerPoint()));
        if (s.fillAlpha == 255 && !s.colour.isValid())
            p->setBrush(st.subtle()); // the ground
        else if (s.fillAlpha > 0) {
            QColor fill = c;
            fill.setAlpha(s.fillAlpha);
            p->setBrush(fill);
        } else
            p->setBrush(Qt::NoBrush);
        p->drawPath(t.map(s.path));
    }
    drawMarks(p, t);
    drawLegend(p);
    drawScaleBar(p);
}

std::vector<SceneFigure::PlacedText> SceneFigure::placeTexts(const QTransform& t) const
{
    // Each text has candidate places around what it names (its mark or its dimension line),
    // each also moved up and down by half lines and, when what it names is in view, pulled
    // inside the figure. It takes the candidate that covers the least - another text or a
    // place outside the figure above all, then the legend and the scale bar, the marks, the
    // vehicles and the pedestrian, other dimension lines - counting the distance from its
    // first place too, so that a text stays by its mark where it can (the marks crowd at very
    // low and high speeds; German words are long).
    const FigureStyle& st = style();
    const QFontMetricsF fm(st.font(st.smallPt, unitsPerPoint()));
    const double h = fm.height();
    const QRectF figure(QPointF(0, 0), size());
    struct Cover {
        QRectF box;
        double weight;
    };
    std::vector<Cover> covers;
    covers.push_back({m_legend, 50.0});
    // The scale bar, bottom right (at most 90 pt long, its value above it).
    covers.push_back({QRectF(figure.right() - pt(15) - pt(96), figure.bottom() - pt(16.5) - h,
                             pt(105), pt(19.5) + h),
                      50.0});
    for (const Mark& m : m_marks)
        covers.push_back(
            {QRectF(t.map(m.world) - QPointF(pt(4.5), pt(4.5)), QSizeF(pt(9), pt(9))), 4.0});
    for (const Obstacle& o : m_obstacles)
        covers.push_back({t.mapRect(o.world), o.weight});
    std::vector<QLineF> lines;
    for (const LineObstacle& l : m_lines)
        lines.push_back(t.map(l.world));
    // The length of `l` inside `box` (Liang-Barsky clipping).
    const auto lengthInside = [](const QLineF& l, const QRectF& box) {
        double t0 = 0.0, t1 = 1.0;
        const double d[2] = {l.dx(), l.dy()};
        const double p0[2] = {l.x1(), l.y1()};
        const double lo[2] = {box.left(), box.top()}, hi[2] = {box.right(), box.bottom()};
        for (int k = 0; k < 2; ++k) {
            if (std::abs(d[k]) < 1e-12) {
                if (p0[k] < lo[k] || p0[k] > hi[k])
                    return 0.0;
                continue;
            }
            double a = (lo[k] - p0[k]) / d[k], b = (hi[k] - p0[k]) / d[k];
            if (a > b)
                std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
        }
        return t1 > t0 ? (t1 - t0) * l.length() : 0.0;
    };
    constexpr double kText = 1000.0; // per square pixel covered: another text, or off the figure
    const double perPixelAway = 0.6 * h;
    // Which side of the road `p` is on: > 0 above it (pixel y grows downwards).
    const auto aboveRoad = [&](const QPointF& p) {
        if (lines.empty())
            return false;
        const QLineF& r = lines.front();
        const double cross = r.dx() * (p.y() - r.y1()) - r.dy() * (p.x() - r.x1());
        return (r.dx() >= 0 ? -cross : cross) > 0;
    };
    const auto cost = [&](const QRectF& box, const QPointF& first, bool below) {
        double c = 0.0;
        for (size_t k = 0; k < lines.size(); ++k)
            c += m_lines[k].weight * pt(1.5) * lengthInside(lines[k], box);
        // A dimension's value belongs under the road, with its line.
        if (below && aboveRoad(box.center()))
            c += 6.0 * box.width() * box.height();
        for (const Cover& k : covers) {
            const QRectF i = box.intersected(k.box);
            c += k.weight * i.width() * i.height();
        }
        const QRectF inside = box.intersected(figure);
        c += kText * (box.width() * box.height() - inside.width() * inside.height());
        return c + perPixelAway * QLineF(box.topLeft(), first).length();
    };
    const auto pullInside = [&](QRectF box) {
        box.moveLeft(std::clamp(box.left(), 0.0, std::max(0.0, figure.width() - box.width())));
        box.moveTop(std::clamp(box.top(), 0.0, std::max(0.0, figure.height() - box.height())));
        return box;
    };
    static constexpr double kShifts[] = {0.0,  -0.55, 0.55,  -1.1, 1.1,  -1.65, 1.65,
                                         -2.2, 2.2,   -2.75, 2.75, -3.3, 3.3};
    // The best of `bases` (top-left corners; the first is the text's own place).
    const auto place = [&](const std::vector<QPointF>& bases, QSizeF boxSize, bool inView,
                           bool below = false) {
        QRectF best;
        double bestCost = 0.0;
        bool any = false;
        const auto consider = [&](const QRectF& box) {
            const double c = cost(box, bases.front(), below);
            if (!any || c < bestCost - 1e-9) {
                best = box;
                bestCost = c;
                any = true;
            }
        };
        for (const QPointF& base : bases)
            for (double shift : kShifts) {
                const QRectF box(base + QPointF(0.0, shift * h), boxSize);
                consider(box);
                if (inView)
                    consider(pullInside(box));
            }
        covers.push_back({best, kText});
        return best;
    };

    // The marks' names first: they are few and say what the drawing shows.
    std::vector<PlacedText> named;
    for (const Mark& m : m_marks) {
        if (m.text.isEmpty())
            continue;
        const QPointF at = t.map(m.world);
        const QSizeF boxSize(fm.horizontalAdvance(m.text) + pt(2), h);
        const double w = boxSize.width(), g = pt(4.5);
        // Its own place, then right, left, above and below of the mark.
        const std::vector<QPointF> bases{at + QPointF(pt(m.offsetPt.x()), pt(m.offsetPt.y())),
                                         at + QPointF(g, -g - h),
                                         at + QPointF(g, g),
                                         at + QPointF(-g - w, -g - h),
                                         at + QPointF(-g - w, g),
                                         at + QPointF(g + pt(2), -h / 2),
                                         at + QPointF(-g - w - pt(2), -h / 2),
                                         at + QPointF(-w / 2, -g - h - pt(2)),
                                         at + QPointF(-w / 2, g + pt(2))};
        named.push_back({place(bases, boxSize, figure.contains(at)), m.text, m.colour, true});
    }
    std::vector<PlacedText> out;
    for (const Label& l : m_labels) {
        const QPointF at = t.map(l.world);
        const QSizeF boxSize(fm.horizontalAdvance(l.text) + pt(2), h);
        const double w = boxSize.width();
        std::vector<QPointF> bases;
        bool inView = figure.contains(at);
        if (l.centredAbove) {
            // Above or below its line, along it, or just past either end.
            const QPointF a = t.map(l.start), b = t.map(l.end);
            inView = figure.intersects(QRectF(a, b).normalized().adjusted(-1, -1, 1, 1));
            for (double f : {0.5, 0.35, 0.65, 0.2, 0.8, 0.05, 0.95}) {
                const QPointF c = a + f * (b - a) - QPointF(w / 2, 0.0);
                bases.push_back(c - QPointF(0.0, h + pt(0.75)));
            }
            for (double f : {0.5, 0.35, 0.65, 0.2, 0.8})
                bases.push_back(a + f * (b - a) + QPointF(-w / 2, pt(0.75)));
            const QPointF left = a.x() < b.x() ? a : b, right = a.x() < b.x() ? b : a;
            bases.push_back(left - QPointF(w + pt(3), h / 2));
            bases.push_back(right + QPointF(pt(3), -h / 2));
        } else {
            for (double k : {0.0, 1.0, 2.0, 3.0})
                bases.push_back(at + QPointF(k * w, 0.0));
        }
        out.push_back({place(bases, boxSize, inView, l.centredAbove), l.text, l.colour, false});
    }
    out.insert(out.end(), named.begin(), named.end());
    return out;
}

std::vector<QRectF> SceneFigure::labelRects() const
{
    std::vector<QRectF> out;
    if (!m_message.isEmpty())
        return out;
    for (const PlacedText& p : placeTexts(transform()))
        out.push_back(p.box);
    return out;
}

void SceneFigure::drawMarks(QPainter* p, const QTransform& t) const
{
    const FigureStyle& st = style();
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    const std::vector<PlacedText> texts = placeTexts(t);
    for (const PlacedText& l : texts) {
        if (l.mark)
            continue;
        p->setPen(l.colour.isValid() ? st.ink(l.colour) : st.foreground());
        p->drawText(l.box, Qt::AlignLeft | Qt::AlignTop, l.text);
    }
    for (const Mark& m : m_marks) {
        const QPointF at = t.map(m.world);
        const QColor c = st.ink(m.colour);
        if (m.shape == Mark::Shape::Cross) {
            p->setPen(roundPen(c, pt(1.65)));
            const double a = pt(4.5);
            p->drawLine(at + QPointF(-a, -a), at + QPointF(a, a));
            p->drawLine(at + QPointF(-a, a), at + QPointF(a, -a));
        } else {
            p->setPen(roundPen(c, pt(1.1)));
            p->setBrush(m.shape == Mark::Shape::Filled ? QBrush(c) : QBrush(st.background()));
            p->drawEllipse(at, pt(3), pt(3));
        }
    }
    for (const PlacedText& l : texts) {
        if (!l.mark)
            continue;
        const QColor c = st.ink(l.colour);
        p->setPen(st.isDark() ? c : c.darker(130));
        p->drawText(l.box, Qt::AlignLeft | Qt::AlignTop, l.text);
    }
}

void SceneFigure::drawLegend(QPainter* p) const
{
    const FigureStyle& st = style();
    const QFont font = st.font(st.smallPt, unitsPerPoint());
    const QFontMetricsF fm(font);
    const double line = fm.height() + pt(1.5);
    const int rows = (kLegendEntries + m_legendColumns - 1) / m_legendColumns;
    p->setPen(QPen(st.muted(), pt(st.thinPt)));
    p->setBrush(st.legendFill());
    p->drawRoundedRect(m_legend, pt(3), pt(3));
    p->setFont(font);
    for (int i = 0; i < kLegendEntries; ++i) {
        const double x = m_legend.left() + pt(6) + (i / rows) * m_legendColumnWidth;
        const double y = m_legend.top() + pt(3.75) + (i % rows) * line + line / 2;
        p->setPen(QPen(st.ink(kLegend[i].colour), pt(1.5), kLegend[i].pen));
        p->drawLine(QPointF(x, y), QPointF(x + pt(19.5), y));
        p->setPen(st.foreground());
        p->drawText(QRectF(x + pt(24), y - line / 2, m_legendColumnWidth, line),
                    Qt::AlignLeft | Qt::AlignVCenter, tr(kLegend[i].text));
    }
}

void SceneFigure::drawScaleBar(QPainter* p) const
{
    // A round length in the display unit, about 90 pt long.
    if (!(m_scale > 0.0))
        return;
    const FigureStyle& st = style();
    const core::Dimension L = core::Dimension::Length;
    const double target = toDisplay(pt(90) / m_scale, L, units());
    const double mag = std::pow(10.0, std::floor(std::log10(target)));
    double nice = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag <= target)
            nice = m * mag;
    const double px = fromDisplay(nice, L, units()) * m_scale;
    const double x0 = size().width() - pt(15) - px, y0 = size().height() - pt(12);
    p->setPen(QPen(st.foreground(), pt(1.5)));
    p->drawLine(QPointF(x0, y0), QPointF(x0 + px, y0));
    p->drawLine(QPointF(x0, y0 - pt(3)), QPointF(x0, y0 + pt(3)));
    p->drawLine(QPointF(x0 + px, y0 - pt(3)), QPointF(x0 + px, y0 + pt(3)));
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    p->drawText(QPointF(x0, y0 - pt(4.5)),
                QStringLiteral("%1 %2").arg(nice).arg(unitLabel(L, units())));
}

} // namespace trajecta::render
