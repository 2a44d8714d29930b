// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/tornadofigure.h"

#include "render/displayunits.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
bool defined(const core::TornadoRow& r)
{
    return std::isfinite(r.atLow) && std::isfinite(r.atHigh);
}
} // namespace

TornadoFigure::TornadoFigure(const FigureStyle& style) : Figure(core::UnitSystem::Imperial, style)
{
}

void TornadoFigure::setData(const TornadoFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    const double best = data.result.best;
    double lo = std::isfinite(best) ? best : 0.0, hi = lo;
    for (const core::TornadoRow& r : data.result.rows) {
        if (!defined(r))
            continue;
        lo = std::min({lo, r.atLow, r.atHigh});
        hi = std::max({hi, r.atLow, r.atHigh});
    }
    const double span = hi > lo ? hi - lo : std::max(std::abs(lo) * 0.1, 1e-3);
    m_lo = lo - 0.05 * span;
    m_hi = hi + 0.05 * span;
    invalidate();
}

QString TornadoFigure::rowLabel(const core::TornadoRow& row) const
{
    const auto* info = core::findPedestrianInput(row.input);
    const QString symbol = symbolText(QString::fromStdString(info ? info->symbol : row.input));
    return QStringLiteral("%1  %2 \u2026 %3")
        .arg(symbol, formatDisplay(row.inputLow, row.inputDimension, units(), 2),
             formatDisplay(row.inputHigh, row.inputDimension, units(), 2));
}

void TornadoFigure::relayout()
{
    const QFontMetricsF fm(style().font(style().smallPt, unitsPerPoint()));
    m_labelWidth = 0.0;
    for (const core::TornadoRow& r : m_data.result.rows)
        m_labelWidth = std::max(m_labelWidth, fm.horizontalAdvance(rowLabel(r)));
    m_labelWidth = std::min(m_labelWidth + pt(8), size().width() * 0.45);
    const double legendH = fm.height() + pt(6);
    const double axisH = 2.4 * fm.height() + pt(8);
    m_plot =
        QRectF(m_labelWidth, pt(4) + legendH, std::max(1.0, size().width() - m_labelWidth - pt(12)),
               std::max(1.0, size().height() - legendH - axisH - pt(4)));
}

double TornadoFigure::toPixelX(double value) const
{
    return m_plot.left() + (value - m_lo) / (m_hi - m_lo) * m_plot.width();
}

double TornadoFigure::toValue(double px) const
{
    return m_lo + (px - m_plot.left()) / m_plot.width() * (m_hi - m_lo);
}

std::optional<size_t> TornadoFigure::rowAt(double py) const
{
    const size_t n = m_data.result.rows.size();
    if (n == 0 || py < m_plot.top() || py >= m_plot.bottom())
        return std::nullopt;
    return std::min(n - 1, static_cast<size_t>((py - m_plot.top()) / m_plot.height() * n));
}

double TornadoFigure::preferredAspect() const
{
    const size_t n = std::max<size_t>(m_data.result.rows.size(), 1);
    return std::clamp(0.16 + 0.06 * static_cast<double>(n), 0.25, 0.9);
}

void TornadoFigure::draw(QPainter* p)
{
    const FigureStyle& st = style();
    p->fillRect(QRectF(QPointF(0, 0), size()), st.background());
    const QFont font = st.font(st.smallPt, unitsPerPoint());
    p->setFont(font);
    const auto& rows = m_data.result.rows;
    if (rows.empty()) {
        p->setPen(st.foreground());
        p->drawText(QRectF(QPointF(0, 0), size()), Qt::AlignCenter,
                    tr("No input carries an uncertainty."));
        return;
    }
    const double rowH = m_plot.height() / rows.size();
    const double best = m_data.result.best;
    const double xBest = toPixelX(std::isfinite(best) ? best : m_lo);
    for (size_t k = 0; k < rows.size(); ++k) {
        const core::TornadoRow& r = rows[k];
        const double y = m_plot.top() + k * rowH;
        p->setPen(st.foreground());
        p->drawText(QRectF(0, y, m_labelWidth - pt(6), rowH), Qt::AlignRight | Qt::AlignVCenter,
                    rowLabel(r));
        if (!defined(r)) {
            p->setPen(st.muted());
            p->drawText(QRectF(m_plot.left() + pt(4), y, m_plot.width() - pt(4), rowH),
                        Qt::AlignLeft | Qt::AlignVCenter,
                        tr("undefined: %1").arg(QString::fromStdString(r.note)));
            continue;
        }
        const QRectF bar(0, y + rowH * 0.2, 0, rowH * 0.6);
        for (const auto& [value, colour] :
             {std::pair{r.atLow, lowColour()}, std::pair{r.atHigh, highColour()}}) {
            const double x = toPixelX(value);
            QRectF b = bar;
            b.setLeft(std::min(x, xBest));
            b.setRight(std::max(x, xBest));
            if (b.width() < pt(0.75)) // a zero swing still shows as a sliver
                b.setWidth(pt(0.75));
            p->fillRect(b, st.ink(colour));
        }
    }
    p->setPen(QPen(st.foreground(), pt(st.thinPt * 1.4)));
    p->drawLine(QPointF(xBest, m_plot.top()), QPointF(xBest, m_plot.bottom()));
    drawAxis(p);
    drawLegend(p);
}

void TornadoFigure::drawAxis(QPainter* p) const
{
    const FigureStyle& st = style();
    const core::Dimension d = m_data.result.dimension;
    const core::SpeedStyle ss = m_data.speedStyle;
    const QFontMetricsF fm(p->font());
    p->setPen(QPen(st.foreground(), pt(st.thinPt)));
    p->drawLine(m_plot.bottomLeft(), m_plot.bottomRight());
    const double dLo = toDisplay(m_lo, d, units(), ss), dHi = toDisplay(m_hi, d, units(), ss);
    const double step = niceStep((dHi - dLo) / 5.0);
    for (double v = std::ceil(dLo / step) * step; v <= dHi + 1e-9 * step; v += step) {
        const double x = toPixelX(fromDisplay(v, d, units(), ss));
        p->drawLine(QPointF(x, m_plot.bottom()), QPointF(x, m_plot.bottom() + pt(3)));
        p->drawText(QRectF(x - pt(30), m_plot.bottom() + pt(3.5), pt(60), fm.height()),
                    Qt::AlignHCenter | Qt::AlignTop, tickText(v, step));
    }
    const QString name = m_data.quantityLabel.isEmpty()
                             ? symbolText(QString::fromStdString(m_data.result.quantity))
                             : m_data.quantityLabel;
    const QString unit = unitLabel(d, units(), ss);
    p->drawText(QRectF(m_plot.left(), m_plot.bottom() + pt(4) + fm.height(), m_plot.width(),
                       fm.height() * 1.3),
                Qt::AlignHCenter | Qt::AlignTop,
                unit.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, unit));
}

void TornadoFigure::drawLegend(QPainter* p) const
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(p->font());
    const double h = fm.height();
    double x = m_plot.left();
    const double y = pt(3);
    const QString best = tr("best estimate %1")
                             .arg(formatDisplay(m_data.result.best, m_data.result.dimension,
                                                units(), 2, m_data.speedStyle));
    for (const auto& [colour, text] :
         {std::pair{lowColour(), tr("input at its low end")},
          std::pair{highColour(), tr("input at its high end")}, std::pair{QColor(), best}}) {
        if (colour.isValid())
            p->fillRect(QRectF(x, y + h * 0.2, h * 1.2, h * 0.6), st.ink(colour));
        else {
            p->setPen(QPen(st.foreground(), pt(st.thinPt * 1.4)));
            p->drawLine(QPointF(x + h * 0.6, y), QPointF(x + h * 0.6, y + h));
        }
        p->setPen(st.foreground());
        p->drawText(QPointF(x + h * 1.5, y + fm.ascent()), text);
        x += h * 1.5 + fm.horizontalAdvance(text) + pt(12);
    }
}

} // namespace trajecta::render
