// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/throwplotfigure.h"

#include "pedestrian/solve.h"
#include "pedestrian/trajectory.h"
#include "pedestrian/typeone.h"
#include "render/displayunits.h"

#include <QAreaSeries>
#include <QFontMetricsF>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajecta::render {

namespace {
// Enough for smooth curves; Qt Charts strokes every series' outline on each update, so more
// points cost repaint time (the 16 ms budget of a live edit).
constexpr int kPoints = 61;
constexpr int kBandPoints = 31;
constexpr int kBandSamples = 100;
constexpr int kTypeOnePoints = 25;
constexpr core::Dimension V = core::Dimension::Speed;
constexpr core::Dimension L = core::Dimension::Length;

struct TypeOneLine {
    core::TypeOneFormula formula;
    const char* name;
    QColor colour;
    Qt::PenStyle pen;
};
const TypeOneLine kTypeOne[] = {
    {core::TypeOneFormula::WoodMinimum,
     QT_TRANSLATE_NOOP("trajecta::render::ThrowPlotFigure", "Wood min"), QColor(0x95, 0xa5, 0xa6),
     Qt::DashLine},
    {core::TypeOneFormula::WoodMean,
     QT_TRANSLATE_NOOP("trajecta::render::ThrowPlotFigure", "Wood mean"), QColor(0x55, 0x5f, 0x60),
     Qt::DashLine},
    {core::TypeOneFormula::WoodMaximum,
     QT_TRANSLATE_NOOP("trajecta::render::ThrowPlotFigure", "Wood max"), QColor(0x95, 0xa5, 0xa6),
     Qt::DashLine},
    {core::TypeOneFormula::Searle1983Min,
     QT_TRANSLATE_NOOP("trajecta::render::ThrowPlotFigure", "Searle min"), QColor(0x27, 0xae, 0x60),
     Qt::DotLine},
    {core::TypeOneFormula::Searle1983Max,
     QT_TRANSLATE_NOOP("trajecta::render::ThrowPlotFigure", "Searle max"), QColor(0x1e, 0x84, 0x49),
     Qt::DotLine},
};
} // namespace

ThrowPlotFigure::ThrowPlotFigure(const FigureStyle& style)
    : ChartFigure(core::UnitSystem::Imperial, style, tr("Throw distance vs impact speed")),
      m_solved(std::numeric_limits<double>::quiet_NaN())
{
    m_x = addAxis(Qt::AlignBottom);
    m_y = addAxis(Qt::AlignLeft);

    m_bandLo = new QLineSeries;
    m_bandHi = new QLineSeries;
    m_band = new QAreaSeries(m_bandHi, m_bandLo);
    m_bandLo->setParent(m_band);
    m_bandHi->setParent(m_band);
    m_band->setName(tr("Han-Brach 5\u2013"
                       "95 % band"));
    addSeries(m_band, QColor(0x29, 0x80, 0xb9, 50), Stroke::Area);
    for (const TypeOneLine& t : kTypeOne) {
        auto* s = new QLineSeries;
        s->setName(tr(t.name));
        s->setProperty("source", QString::fromStdString(core::typeOneSource(t.formula)));
        addSeries(s, t.colour, Stroke::Line, t.pen);
        m_typeOne.push_back(s);
    }
    m_hanBrach = new QLineSeries;
    m_hanBrach->setName(tr("Han-Brach"));
    addSeries(m_hanBrach, QColor(0x29, 0x80, 0xb9), Stroke::Bold);
    m_solvedLine = new QLineSeries;
    m_solvedLine->setName(tr("solved v_c0"));
    addSeries(m_solvedLine, QColor(0xd3, 0x54, 0x00), Stroke::Line, Qt::DashLine);
    m_current = new QScatterSeries;
    m_current->setName(tr("current v_c0"));
    addSeries(m_current, QColor(0x2c, 0x3e, 0x50), Stroke::Marker, Qt::SolidLine, 6.75);
    m_measured = new QScatterSeries;
    m_measured->setName(tr("measured s_p"));
    m_measured->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    addSeries(m_measured, QColor(0xd3, 0x54, 0x00), Stroke::Marker, Qt::SolidLine, 7.5);
    for (QAbstractSeries* s : chart()->series()) {
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }
    // A min/max pair of bounds shares one entry of the legend strip.
    setLegendEntries({{m_hanBrach, m_hanBrach->name()},
                      {m_band, m_band->name()},
                      {m_current, m_current->name()},
                      {m_measured, m_measured->name()},
                      {m_solvedLine, m_solvedLine->name()},
                      {m_typeOne[0], tr("Wood min / max")},
                      {m_typeOne[1], m_typeOne[1]->name()},
                      {m_typeOne[3], tr("Searle min / max")}});
}

ThrowPlotFigure::~ThrowPlotFigure() = default;

QList<QPointF> ThrowPlotFigure::hanBrachPoints() const
{
    return m_hanBrach->points();
}

QPointF ThrowPlotFigure::toData(const QPointF& px) const
{
    const QPointF v = toValue(px, m_hanBrach);
    return QPointF(fromDisplay(v.x(), V, units()), fromDisplay(v.y(), L, units()));
}

QPointF ThrowPlotFigure::toPixel(double speed, double throwDistance) const
{
    return toPosition(QPointF(toDisplay(speed, V, units()), toDisplay(throwDistance, L, units())),
                      m_hanBrach);
}

std::optional<Figure::ReferencePlace> ThrowPlotFigure::referenceX(double speed) const
{
    // The speed axis has its range whenever a plot is drawn, the Type I curves alone too.
    if (!(m_x->max() > m_x->min()))
        return std::nullopt;
    return ReferencePlace{toPixel(speed, 0.0).x(), plotArea()};
}

std::optional<double> ThrowPlotFigure::hanBrachAt(double speed) const
{
    for (size_t i = 1; i < m_speed.size(); ++i) {
        if (m_speed[i - 1] <= speed && speed <= m_speed[i] && std::isfinite(m_sp[i - 1]) &&
            std::isfinite(m_sp[i])) {
            const double f = (speed - m_speed[i - 1]) / (m_speed[i] - m_speed[i - 1]);
            return m_sp[i - 1] + f * (m_sp[i] - m_sp[i - 1]);
        }
    }
    return std::nullopt;
}

void ThrowPlotFigure::clearSeries()
{
    for (QXYSeries* s :
         {static_cast<QXYSeries*>(m_hanBrach), static_cast<QXYSeries*>(m_bandLo),
          static_cast<QXYSeries*>(m_bandHi), static_cast<QXYSeries*>(m_current),
          static_cast<QXYSeries*>(m_measured), static_cast<QXYSeries*>(m_solvedLine)})
        s->clear();
    for (QLineSeries* s : m_typeOne)
        s->clear();
    m_speed.clear();
    m_sp.clear();
}

void ThrowPlotFigure::setData(const PedestrianFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    setAxisTitle(m_x, tr("impact speed v_c0 (%1)").arg(unitLabel(V, units)));
    setAxisTitle(m_y, tr("throw distance s_p (%1)").arg(unitLabel(L, units)));
    m_solved = std::numeric_limits<double>::quiet_NaN();
    if (!data.valid) {
        clearSeries();
        setMessage(tr("The model cannot be evaluated: %1").arg(QString::fromStdString(data.error)));
        // The Wood and Searle curves need only f_p and g: they stay while the Han-Brach
        // inputs are out of order (a speed of 0, a negative mass).
        const core::PedestrianInputs& in = data.inputs;
        if (std::isfinite(in.fp) && in.fp > 0.0 && std::isfinite(in.g) && in.g > 0.0) {
            const double vHi =
                std::isfinite(in.vc0) && in.vc0 > 1.0 ? std::max(2.0 * in.vc0, 5.0) : 30.0;
            setRange(m_x, 0.0, toDisplay(vHi, V, units));
            fillTypeOne(in, 0.5, vHi);
            double yMax = 1.0;
            for (QLineSeries* series : m_typeOne)
                for (const QPointF& pt : series->points())
                    yMax = std::max(yMax, pt.y());
            setRange(m_y, 0.0, yMax * 1.1);
        }
        updateLegend();
        return;
    }
    setMessage(QString());
    const core::PedestrianInputs applied = data.appliedInputs();
    const double vMinModel =
        data.type == core::ImpactType::RiderVault ? 0.0 : core::minimumSeparationSpeed(applied);
    computeSolved(data, vMinModel);
    const double vc0 = data.inputs.vc0;
    double vHi = 2.0 * vc0;
    if (std::isfinite(m_solved))
        vHi = std::max(vHi, 1.25 * m_solved);
    double vLo = std::max({vMinModel * 1.001, 0.2 * vc0, 0.5});
    if (vHi <= vLo)
        vHi = vLo * 2.0;
    // The curves fill the axis as shown (which is kept steady during a drag).
    setRange(m_x, toDisplay(vLo, V, units), toDisplay(vHi, V, units));
    vLo = std::max({vMinModel * 1.001, fromDisplay(m_x->min(), V, units), 0.1});
    vHi = std::max(vLo * 1.01, fromDisplay(m_x->max(), V, units));

    double yMax = fillBand(data, vLo, vHi);
    fillTypeOne(data.inputs, vLo, vHi);
    yMax = std::max(yMax, fillMarks(data, vLo));
    setRange(m_y, 0.0, std::max(1.0, yMax * 1.1));
    updateLegend();
}

void ThrowPlotFigure::computeSolved(const PedestrianFigureData& data, double vMinModel)
{
    // The speed the measured throw distance gives with the other inputs as they are.
    const auto measuredSp = data.measuredSI("sp");
    if (!measuredSp)
        return;
    core::PedestrianInputs work = data.appliedInputs();
    core::PedestrianOutputs out;
    double root = 0.0;
    if (core::solveMonotone(work, data.type, &core::PedestrianInputs::vc0,
                            &core::PedestrianOutputs::sp, *measuredSp, vMinModel * 1.000001 + 1e-6,
                            150.0, root, out))
        m_solved = root;
}

double ThrowPlotFigure::fillBand(const PedestrianFigureData& data, double vLo, double vHi)
{
    std::vector<core::UncertainInput> uncertain;
    for (const auto& [name, q] : data.inputUncertainty) {
        if (!q.uncertain() || name == "vc0")
            continue;
        const auto* info = core::findPedestrianInput(name);
        if (!info)
            continue;
        core::UncertainInput u;
        u.member = info->member;
        u.mean = q.si();
        u.lo = q.lowerSI();
        u.hi = q.upperSI();
        u.sd = q.distribution == core::Distribution::Normal ? q.sd.si : 0.0;
        uncertain.push_back(u);
    }
    const core::ThrowBand curve =
        core::throwDistanceBand(data.inputs, data.type, vLo, vHi, kPoints);
    m_speed = curve.speed;
    m_sp = curve.sp;
    const core::UnitSystem u = units();
    QList<QPointF> hb, lo, hi;
    double yMax = 0.0;
    for (size_t i = 0; i < curve.speed.size(); ++i) {
        if (!std::isfinite(curve.sp[i]))
            continue;
        hb << QPointF(toDisplay(curve.speed[i], V, u), toDisplay(curve.sp[i], L, u));
        yMax = std::max(yMax, hb.back().y());
    }
    if (!uncertain.empty()) {
        const core::ThrowBand band = core::throwDistanceBand(data.inputs, data.type, vLo, vHi,
                                                             kBandPoints, uncertain, kBandSamples);
        for (size_t i = 0; i < band.speed.size(); ++i) {
            if (!(std::isfinite(band.lo[i]) && std::isfinite(band.hi[i])))
                continue;
            const double x = toDisplay(band.speed[i], V, u);
            lo << QPointF(x, toDisplay(band.lo[i], L, u));
            hi << QPointF(x, toDisplay(band.hi[i], L, u));
            yMax = std::max(yMax, hi.back().y());
        }
    }
    m_hanBrach->replace(hb);
    m_bandLo->replace(lo);
    m_bandHi->replace(hi);
    return yMax;
}

void ThrowPlotFigure::fillTypeOne(const core::PedestrianInputs& in, double vLo, double vHi)
{
    core::TypeOneParameters p1;
    p1.mu = in.fp;
    p1.g = in.g;
    const core::UnitSystem u = units();
    for (size_t k = 0; k < m_typeOne.size(); ++k) {
        const core::TypeOneCurve c =
            core::typeOneCurve(kTypeOne[k].formula, vLo, vHi, kTypeOnePoints, p1);
        QList<QPointF> pts;
        for (size_t i = 0; i < c.speed.size(); ++i)
            if (std::isfinite(c.throwDistance[i]))
                pts << QPointF(toDisplay(c.speed[i], V, u), toDisplay(c.throwDistance[i], L, u));
        m_typeOne[k]->replace(pts);
    }
}

double ThrowPlotFigure::fillMarks(const PedestrianFigureData& data, double vLo)
{
    const core::UnitSystem u = units();
    auto vx = [&](double v) { return toDisplay(v, V, u); };
    auto ly = [&](double s) { return toDisplay(s, L, u); };
    m_current->replace({QPointF(vx(data.inputs.vc0), ly(data.outputs.sp))});
    const auto measuredSp = data.measuredSI("sp");
    if (!measuredSp) {
        m_measured->clear();
        m_solvedLine->clear();
        return 0.0;
    }
    if (std::isfinite(m_solved)) {
        m_measured->replace({QPointF(vx(m_solved), ly(*measuredSp))});
        m_solvedLine->replace({QPointF(vx(m_solved), 0.0), QPointF(vx(m_solved), ly(*measuredSp))});
    } else {
        // No speed gives the measured distance: the mark sits at the left edge.
        m_measured->replace({QPointF(vx(vLo), ly(*measuredSp))});
        m_solvedLine->clear();
    }
    return ly(*measuredSp);
}

namespace {
/// The next 1-2-5 step above `step`.
double coarserStep(double step)
{
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / decade;
    return (m < 1.5 ? 2.0 : m < 3.5 ? 5.0 : 10.0) * decade;
}
} // namespace

void ThrowPlotFigure::fitAxes(const QRectF& plot)
{
    fitTicks(m_x, plot.width(), true);
    fitTicks(m_y, plot.height(), false);
}

void ThrowPlotFigure::setRange(QValueAxis* axis, double lo, double hi)
{
    // A wider range at the old interval of dynamic ticks would make thousands of ticks (a
    // typed 99999 ft/s): the interval is coarsened for the new range first, and fitTicks
    // refines it.
    if (axis->tickType() == QValueAxis::TicksDynamic && std::isfinite(lo) && std::isfinite(hi) &&
        hi > lo) {
        const double step = niceStep((hi - lo) / 5.0);
        if (axis->tickInterval() < step)
            axis->setTickInterval(step);
    }
    setStableRange(axis, lo, hi);
}

void ThrowPlotFigure::fitTicks(QValueAxis* axis, double pixels, bool horizontal)
{
    const double lo = axis->min(), hi = axis->max();
    if (!(hi > lo) || !(pixels > 0.0))
        return;
    // Qt Charts gives each tick label an equal share of the axis less its padding and text
    // margins (about 18 pixels, whatever the resolution) and cuts a longer one ("10…" for
    // 100): the ticks are thinned until the widest label has its room.
    const QFontMetricsF fm(axis->labelsFont());
    const QByteArray format = axis->labelFormat().toLatin1();
    auto labelWidth = [&](double v) {
        return fm.horizontalAdvance(QString::asprintf(format.constData(), v));
    };
    const double need =
        horizontal ? std::max(labelWidth(lo), labelWidth(hi)) + 20.0 + pt(4) : fm.height() * 1.6;
    double step = axis->tickType() == QValueAxis::TicksDynamic || axis->tickCount() < 2
                      ? (hi - lo) / 5.0
                      : (hi - lo) / (axis->tickCount() - 1);
    // The step of ChartFigure::setStableRange (1-2-5), coarsened while the labels crowd.
    step = niceStep(step * 0.999);
    // At the axis' span only its ends remain: a figure too small for two labels stops there.
    while (step < hi - lo && pixels / ((hi - lo) / step + 1.0) < need)
        step = coarserStep(step);
    // The interval before the type: dynamic ticks at the default interval would be many.
    if (axis->tickInterval() != step)
        axis->setTickInterval(step);
    if (axis->tickAnchor() != 0.0)
        axis->setTickAnchor(0.0);
    if (axis->tickType() != QValueAxis::TicksDynamic)
        axis->setTickType(QValueAxis::TicksDynamic);
}

} // namespace trajecta::render
