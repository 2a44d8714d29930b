// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/edrsummaryfigure.h"

#include "render/displayunits.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
constexpr core::Dimension kSpeed = core::Dimension::Speed;
constexpr core::SpeedStyle kRoad = core::SpeedStyle::Road;
const QColor kEstimate(0x1f, 0x77, 0xb4);
const QColor kReading(0x7f, 0x7f, 0x7f);
const QColor kReference(0x2c, 0xa0, 0x2c);
} // namespace

EdrSummaryData EdrSummaryData::fromAnalysis(const core::EdrAnalysis& analysis,
                                            const core::EdrAnalysis* monteCarlo)
{
    const core::EdrAnalysis& mc = monteCarlo ? *monteCarlo : analysis;
    EdrSummaryData data;
    for (std::size_t k = 0; k < analysis.recorders.size(); ++k) {
        const core::EdrRecorderAnalysis& r = analysis.recorders[k];
        if (r.status == core::EdrStatus::OnR0Line)
            continue;
        Row row;
        row.name = QString::fromStdString(r.name);
        row.best = core::norm(r.chain.dvCg[static_cast<std::size_t>(r.vehicle - 1)]);
        row.reading = core::norm(r.readingVehicle);
        if (k < mc.recorders.size() && mc.recorders[k].montecarlo &&
            mc.recorders[k].montecarlo->accepted > 0) {
            const core::EdrDistribution& d = (*mc.recorders[k].montecarlo)[core::EdrOutput::DvCg];
            row.p05 = d.p05;
            row.p95 = d.p95;
            row.min = d.min;
            row.max = d.max;
        }
        data.rows.push_back(row);
    }
    return data;
}

EdrSummaryFigure::EdrSummaryFigure(const FigureStyle& style)
    : Figure(core::UnitSystem::Imperial, style)
{
}

void EdrSummaryFigure::setData(const EdrSummaryData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    double hi = m_data.reference.value_or(0.0);
    for (const auto& r : m_data.rows)
        hi = std::max({hi, r.best, r.reading, r.max.value_or(0.0), r.p95.value_or(0.0)});
    const double top = toDisplay(std::max(hi, 0.1), kSpeed, units, kRoad) * 1.08;
    m_step = niceStep(top / 6.0);
    m_hi = std::ceil(top / m_step) * m_step;
    invalidate();
}

double EdrSummaryFigure::preferredAspect() const
{
    return std::clamp(0.18 + 0.09 * static_cast<double>(m_data.rows.size()), 0.3, 0.9);
}

void EdrSummaryFigure::relayout()
{
    const QFontMetricsF fm(style().font(style().smallPt, unitsPerPoint()));
    double names = fm.horizontalAdvance(QStringLiteral("EDR X"));
    for (const auto& r : m_data.rows)
        names = std::max(names, fm.horizontalAdvance(r.name));
    const double left = names + pt(10), right = pt(14);
    const double top = 2.6 * fm.height(), bottom = 2.6 * fm.height();
    m_plot = QRectF(left, top, std::max(1.0, size().width() - left - right),
                    std::max(1.0, size().height() - top - bottom));
    m_rowH = m_plot.height() / std::max<std::size_t>(1, m_data.rows.size());
}

double EdrSummaryFigure::xAt(double si) const
{
    return m_plot.left() + m_plot.width() * toDisplay(si, kSpeed, units(), kRoad) / m_hi;
}

std::optional<Figure::ReferencePlace> EdrSummaryFigure::referenceX(double dv) const
{
    if (m_data.rows.empty())
        return std::nullopt;
    return ReferencePlace{xAt(dv), m_plot};
}

double EdrSummaryFigure::rowY(int k) const
{
    return m_plot.top() + (k + 0.5) * m_rowH;
}

void EdrSummaryFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    p->fillRect(QRectF(QPointF(0, 0), size()), st.background());
    p->setRenderHint(QPainter::Antialiasing, true);
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    const QFontMetricsF fm(p->font());
    // Grid and ticks.
    for (double v = 0.0; v <= m_hi + 1e-9 * m_step; v += m_step) {
        const double x = m_plot.left() + m_plot.width() * v / m_hi;
        p->setPen(QPen(st.grid(), pt(st.thinPt)));
        p->drawLine(QPointF(x, m_plot.top()), QPointF(x, m_plot.bottom()));
        p->setPen(st.foreground());
        p->drawText(QRectF(x - pt(20), m_plot.bottom() + pt(2), pt(40), fm.height()),
                    Qt::AlignHCenter, tickText(v, m_step));
    }
    p->drawText(
        QRectF(m_plot.left(), m_plot.bottom() + fm.height() + pt(3), m_plot.width(), fm.height()),
        Qt::AlignHCenter, tr("|\u0394v| (%1)").arg(unitLabel(kSpeed, units(), kRoad)));
    p->drawText(QRectF(0, pt(2), size().width(), fm.height() * 1.2), Qt::AlignHCenter,
                tr("|\u0394v^CG| per recorder: estimate \u25cf, 5\u2013"
                   "95 % bar, min\u2013max "
                   "whiskers; raw reading \u25c7"));
    for (int k = 0; k < static_cast<int>(m_data.rows.size()); ++k) {
        const auto& r = m_data.rows[static_cast<size_t>(k)];
        const double y = rowY(k);
        p->setPen(st.foreground());
        p->drawText(QRectF(0, y - fm.height() / 2, m_plot.left() - pt(6), fm.height()),
                    Qt::AlignRight | Qt::AlignVCenter, r.name);
        const QColor ink = st.ink(kEstimate);
        if (r.min && r.max) {
            p->setPen(QPen(ink, pt(st.thinPt)));
            p->drawLine(QPointF(xAt(*r.min), y), QPointF(xAt(*r.max), y));
            for (double v : {*r.min, *r.max})
                p->drawLine(QPointF(xAt(v), y - pt(3)), QPointF(xAt(v), y + pt(3)));
        }
        if (r.p05 && r.p95) {
            QColor fill = ink;
            fill.setAlphaF(0.35);
            p->setPen(QPen(ink, pt(st.thinPt)));
            p->setBrush(fill);
            p->drawRect(QRectF(QPointF(xAt(*r.p05), y - pt(4)), QPointF(xAt(*r.p95), y + pt(4))));
        }
        p->setPen(QPen(st.foreground(), pt(st.thinPt)));
        p->setBrush(ink);
        p->drawEllipse(QPointF(xAt(r.best), y), pt(3.2), pt(3.2));
        // The raw reading just below the row's bar.
        const QPointF c(xAt(r.reading), y + pt(7));
        const double s = pt(3.2);
        p->setPen(QPen(st.ink(kReading), pt(1.0)));
        p->setBrush(Qt::NoBrush);
        p->drawPolygon(QPolygonF{c + QPointF(0, -s), c + QPointF(s, 0), c + QPointF(0, s),
                                 c + QPointF(-s, 0)});
    }
    if (m_data.reference) {
        const double x = xAt(*m_data.reference);
        p->setPen(
            st.dataPen(QPen(st.ink(kReference), pt(st.linePt), Qt::DashLine), unitsPerPoint()));
        p->drawLine(QPointF(x, m_plot.top()), QPointF(x, m_plot.bottom()));
        p->drawText(QPointF(x + pt(3), m_plot.top() + fm.ascent()), tr("reference"));
    }
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->setBrush(Qt::NoBrush);
    p->drawRect(m_plot);
}

} // namespace trajecta::render
