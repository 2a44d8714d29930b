// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/histogramfigure.h"

#include "render/displayunits.h"

#include <QAreaSeries>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <span>

namespace trajecta::render {

HistogramFigureData HistogramFigureData::fromMonteCarlo(const core::MonteCarloResult& r,
                                                        const QString& quantity)
{
    HistogramFigureData d;
    d.quantity = quantity;
    d.dimension = r.dimension;
    d.edges = r.binEdges;
    d.counts.assign(r.binCounts.begin(), r.binCounts.end());
    d.samples = r.valid;
    d.best = r.best;
    d.min = r.min;
    d.max = r.max;
    d.p05 = r.p05.value;
    d.p50 = r.p50.value;
    d.p95 = r.p95.value;
    return d;
}

HistogramFigureData HistogramFigureData::fromEdr(const core::EdrMonteCarloResult& r,
                                                 core::EdrOutput output)
{
    static const char* const names[] = {
        QT_TRANSLATE_NOOP("trajecta::render::HistogramFigure", "\u0394v_x^CG"),
        QT_TRANSLATE_NOOP("trajecta::render::HistogramFigure", "\u0394v_y^CG"),
        QT_TRANSLATE_NOOP("trajecta::render::HistogramFigure", "|\u0394v^CG|"),
        QT_TRANSLATE_NOOP("trajecta::render::HistogramFigure", "PDOF"),
        QT_TRANSLATE_NOOP("trajecta::render::HistogramFigure", "closing speed"),
    };
    const core::EdrDistribution& dist = r[output];
    HistogramFigureData d;
    d.quantity = HistogramFigure::tr(names[static_cast<int>(output)]);
    d.dimension = output == core::EdrOutput::Pdof ? core::Dimension::Angle : core::Dimension::Speed;
    d.speedStyle = core::SpeedStyle::Road;
    const size_t bins = dist.histogram.counts.size();
    for (size_t i = 0; i <= bins; ++i)
        d.edges.push_back(dist.histogram.lo +
                          (dist.histogram.hi - dist.histogram.lo) * double(i) / double(bins));
    d.counts = dist.histogram.counts;
    d.samples = r.accepted;
    d.best = dist.best;
    d.min = dist.min;
    d.max = dist.max;
    d.p05 = dist.p05;
    d.p50 = dist.p50;
    d.p95 = dist.p95;
    return d;
}

namespace {
const QColor kBars(0x29, 0x80, 0xb9);
} // namespace

HistogramFigure::HistogramFigure(const FigureStyle& style)
    : ChartFigure(core::UnitSystem::Imperial, style, QString())
{
    m_x = addAxis(Qt::AlignBottom);
    m_y = addAxis(Qt::AlignLeft);
    m_upper = new QLineSeries;
    m_lower = new QLineSeries;
    m_bars = new QAreaSeries(m_upper, m_lower);
    m_upper->setParent(m_bars);
    m_lower->setParent(m_bars);
    m_bars->setName(tr("samples"));
    addSeries(m_bars, QColor(kBars.red(), kBars.green(), kBars.blue(), 120), Stroke::Area);
    const struct {
        double HistogramFigureData::*value;
        const char* name;
        QColor colour;
        Qt::PenStyle pen;
    } marks[] = {
        {&HistogramFigureData::best, QT_TR_NOOP("best"), QColor(0xc0, 0x39, 0x2b), Qt::SolidLine},
        {&HistogramFigureData::min, QT_TR_NOOP("min"), QColor(0x7f, 0x8c, 0x8d), Qt::DotLine},
        {&HistogramFigureData::max, QT_TR_NOOP("max"), QColor(0x7f, 0x8c, 0x8d), Qt::DotLine},
        {&HistogramFigureData::p05, QT_TR_NOOP("p05"), QColor(0x2c, 0x3e, 0x50), Qt::DashLine},
        {&HistogramFigureData::p50, QT_TR_NOOP("p50"), QColor(0x2c, 0x3e, 0x50), Qt::SolidLine},
        {&HistogramFigureData::p95, QT_TR_NOOP("p95"), QColor(0x2c, 0x3e, 0x50), Qt::DashLine},
    };
    for (const auto& m : marks) {
        auto* s = new QLineSeries;
        addSeries(s, m.colour, m.value == &HistogramFigureData::best ? Stroke::Bold : Stroke::Line,
                  m.pen);
        m_markers.push_back({s, m.value, m.name});
    }
    m_true = new QLineSeries;
    addSeries(m_true, QColor(0x27, 0xae, 0x60), Stroke::Bold, Qt::DashDotLine);
    for (QAbstractSeries* s : chart()->series()) {
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }
    setLegendInColumns(true);
    setLegendEntries({});
}

HistogramFigure::~HistogramFigure() = default;

QString HistogramFigure::valueText(double si) const
{
    return numberText(toDisplay(si, m_data.dimension, units(), m_data.speedStyle), 2);
}

std::vector<ChartFigure::LegendEntry> HistogramFigure::keyEntries(bool paired) const
{
    // Row by row in pairs (best and p50, p05 and p95, min and max) when two columns fit;
    // the values without their unit, which the axis title gives. Paired, p05 and p95, and
    // min and max, share an entry each ("p05 / p95 1.24 / 2.00", drawn alike); a pair is
    // shown when both of its marks are.
    const std::pair<const char*, const char*> single[] = {
        {"best", nullptr}, {"p50", nullptr}, {"p05", nullptr},
        {"p95", nullptr},  {"min", nullptr}, {"max", nullptr}};
    const std::pair<const char*, const char*> pairs[] = {
        {"best", nullptr}, {"p50", nullptr}, {"p05", "p95"}, {"min", "max"}};
    const auto marker = [&](const char* name) -> const Marker* {
        for (const Marker& m : m_markers)
            if (qstrcmp(m.name, name) == 0 && m.series->count() > 0)
                return &m;
        return nullptr;
    };
    const auto value = [&](const Marker* m) { return valueText(m_data.*(m->value)); };
    std::vector<LegendEntry> out;
    using Order = std::span<const std::pair<const char*, const char*>>;
    for (const auto& [first, second] : paired ? Order(pairs) : Order(single)) {
        const Marker* a = marker(first);
        const Marker* b = second ? marker(second) : nullptr;
        if (!a || (second && !b))
            continue;
        out.push_back({a->series, b ? QStringLiteral("%1 / %2 %3 / %4")
                                          .arg(tr(a->name), tr(b->name), value(a), value(b))
                                    : tr("%1 %2").arg(tr(a->name), value(a))});
    }
    if (m_true->count() > 0 && m_data.trueValue)
        out.push_back({m_true, tr("true %1").arg(valueText(*m_data.trueValue))});
    return out;
}

void HistogramFigure::setData(const HistogramFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    const core::Dimension d = data.dimension;
    const core::SpeedStyle ss = data.speedStyle;
    auto x = [&](double si) { return toDisplay(si, d, units, ss); };
    const QString unit = unitLabel(d, units, ss);
    setTitle(tr("%1: %n samples", nullptr, static_cast<int>(data.samples)).arg(data.quantity));
    setAxisTitle(m_x, unit.isEmpty() ? data.quantity
                                     : QStringLiteral("%1 (%2)").arg(data.quantity, unit));
    setAxisTitle(m_y, tr("samples per bin"));
    const bool ok = data.counts.size() + 1 == data.edges.size() && !data.counts.empty();
    setMessage(ok ? QString() : tr("No sample to show."));
    QList<QPointF> upper, lower;
    double top = 0.0;
    if (ok) {
        // The bars as one stepped outline over a zero baseline.
        for (size_t i = 0; i < data.counts.size(); ++i) {
            const double c = double(data.counts[i]);
            upper << QPointF(x(data.edges[i]), c) << QPointF(x(data.edges[i + 1]), c);
            top = std::max(top, c);
        }
        lower << QPointF(upper.first().x(), 0.0) << QPointF(upper.last().x(), 0.0);
    }
    m_upper->replace(upper);
    m_lower->replace(lower);
    top = std::max(1.0, top * 1.15);
    double lo = ok ? data.edges.front() : 0.0, hi = ok ? data.edges.back() : 1.0;
    for (const Marker& m : m_markers) {
        const double v = data.*(m.value);
        m.series->setName(tr("%1 %2").arg(tr(m.name), formatDisplay(v, d, units, 2, ss)));
        if (ok && std::isfinite(v)) {
            m.series->replace({QPointF(x(v), 0.0), QPointF(x(v), top)});
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        } else
            m.series->clear();
    }
    if (data.trueValue && std::isfinite(*data.trueValue)) {
        const double v = *data.trueValue;
        m_true->setName(tr("true %1").arg(formatDisplay(v, d, units, 2, ss)));
        m_true->replace({QPointF(x(v), 0.0), QPointF(x(v), top)});
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    } else
        m_true->clear();
    // A fresh range for each data set: the histogram is not dragged.
    m_x->setRange(0.0, 0.0);
    m_y->setRange(0.0, 0.0);
    const double pad = 0.04 * (hi - lo);
    setStableRange(m_x, x(lo - pad), x(hi + pad));
    setStableRange(m_y, 0.0, top);
    // The key under the chart; its size follows the values.
    setLegendEntries(keyEntries(false));
    setCompactLegendEntries(keyEntries(true));
    updateLegend();
    invalidate();
}

double HistogramFigure::valueAt(const QPointF& px) const
{
    const double v = toValue(px, m_bars).x();
    return fromDisplay(v, m_data.dimension, units(), m_data.speedStyle);
}

std::optional<Figure::ReferencePlace> HistogramFigure::referenceX(double value) const
{
    if (m_data.samples == 0)
        return std::nullopt;
    return ReferencePlace{toPixel(value, 0.0).x(), plotArea()};
}

QPointF HistogramFigure::toPixel(double value, double count) const
{
    return toPosition(
        QPointF(toDisplay(value, m_data.dimension, units(), m_data.speedStyle), count), m_bars);
}

std::optional<size_t> HistogramFigure::binAt(const QPointF& px) const
{
    const double v = valueAt(px);
    const auto& e = m_data.edges;
    if (e.size() < 2 || v < e.front() || v > e.back())
        return std::nullopt;
    const auto it = std::upper_bound(e.begin(), e.end(), v);
    return std::min(e.size() - 2, static_cast<size_t>(std::max<std::ptrdiff_t>(
                                      0, std::distance(e.begin(), it) - 1)));
}

} // namespace trajecta::render
