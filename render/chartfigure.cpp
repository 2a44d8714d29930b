// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/chartfigure.h"

#include "render/displayunits.h"
#include "render/textfit.h"

#include <QAreaSeries>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QLegend>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace trajecta::render {

ChartFigure::ChartFigure(core::UnitSystem units, const FigureStyle& style, const QString& title)
    : Figure(units, style), m_chart(new QChart), m_title(title)
{
    // The scene is rebuilt by the chart itself on every data change; an index would only be
    // maintained for nothing.
    m_scene.setItemIndexMethod(QGraphicsScene::NoIndex);
    m_scene.addItem(m_chart);
    m_chart->setTitle(title);
    m_chart->setAnimationOptions(QChart::NoAnimation);
    m_chart->setBackgroundRoundness(0);
    m_chart->setDropShadowEnabled(false);
    m_chart->layout()->setContentsMargins(0, 0, 0, 0);
    // The figure draws its own legend strip (drawLegend).
    m_chart->legend()->setVisible(false);
}

ChartFigure::~ChartFigure() = default;

QValueAxis* ChartFigure::addAxis(Qt::Alignment alignment)
{
    auto* axis = new QValueAxis;
    m_chart->addAxis(axis, alignment);
    return axis;
}

void ChartFigure::addSeries(QAbstractSeries* series, const QColor& colour, Stroke stroke,
                            Qt::PenStyle pen, double markerPt)
{
    m_chart->addSeries(series);
    m_series.push_back({series, colour, stroke, pen, markerPt});
    styleSeries(m_series.back());
}

void ChartFigure::styleSeries(const Styled& s)
{
    const QColor c = style().ink(s.colour);
    switch (s.stroke) {
    case Stroke::Line:
    case Stroke::Bold: {
        QPen pen(c, pt(s.stroke == Stroke::Bold ? style().boldPt : style().linePt), s.pen);
        pen.setCapStyle(Qt::FlatCap);
        static_cast<QXYSeries*>(s.series)->setPen(style().dataPen(pen, unitsPerPoint()));
        break;
    }
    case Stroke::Area: {
        auto* area = static_cast<QAreaSeries*>(s.series);
        QColor fill = c;
        fill.setAlpha(s.colour.alpha() < 255 ? s.colour.alpha() : 60);
        area->setBrush(fill);
        area->setPen(Qt::NoPen);
        break;
    }
    case Stroke::Marker: {
        auto* scatter = static_cast<QScatterSeries*>(s.series);
        scatter->setMarkerSize(pt(s.markerPt));
        scatter->setColor(c);
        scatter->setBorderColor(style().background());
        break;
    }
    }
}

void ChartFigure::applyStyle()
{
    const FigureStyle& st = style();
    const double upp = unitsPerPoint();
    m_chart->setBackgroundBrush(st.background());
    m_chart->setBackgroundPen(Qt::NoPen);
    m_chart->setPlotAreaBackgroundVisible(false);
    m_chart->setTitleFont(st.font(st.titlePt, upp, true));
    m_chart->setTitleBrush(st.foreground());
    m_chart->setMargins(QMargins(int(pt(3)), int(pt(3)), int(pt(3)), int(pt(3))));
    const QList<QAbstractAxis*> axes = m_chart->axes();
    for (QAbstractAxis* a : axes) {
        a->setLabelsFont(st.font(st.smallPt, upp));
        a->setLabelsBrush(st.foreground());
        a->setTitleFont(st.font(st.fontPt, upp));
        a->setTitleBrush(st.foreground());
        a->setLinePen(QPen(st.muted(), pt(st.thinPt)));
        a->setGridLinePen(QPen(st.grid(), pt(st.thinPt * 0.8)));
        a->setMinorGridLinePen(QPen(st.grid(), pt(st.thinPt * 0.5)));
    }
    for (const Styled& s : m_series)
        styleSeries(s);
}

void ChartFigure::setTitle(const QString& title)
{
    m_title = title;
    fitTitle();
}

void ChartFigure::fitTitle()
{
    const QString text =
        fittedTitle(m_title, QFontMetricsF(m_chart->titleFont()), size().width() - 2.0 * pt(6));
    if (m_chart->title() != text)
        m_chart->setTitle(text);
}

void ChartFigure::relayout()
{
    applyStyle();
    fitTitle();
    const QRectF r(QPointF(0, 0), size());
    m_scene.setSceneRect(r);
    m_chart->setGeometry(r);
    layoutDecorations();
}

void ChartFigure::draw(QPainter* p)
{
    ensureLayout();
    // Data changes invalidate the chart's layout (tick label widths, titles); lay it out now
    // rather than at the next event loop turn, so that an immediate paint is right.
    m_chart->layout()->activate();
    const QRectF r(QPointF(0, 0), size());
    m_scene.render(p, r, r, Qt::IgnoreAspectRatio);
    drawLegend(p);
    if (!m_message.isEmpty()) {
        p->setPen(style().foreground());
        p->setFont(style().font(style().fontPt, unitsPerPoint()));
        p->drawText(plotArea().adjusted(pt(8), pt(8), -pt(8), -pt(8)),
                    Qt::AlignCenter | Qt::TextWordWrap, m_message);
    }
}

QRectF ChartFigure::plotArea() const
{
    m_chart->layout()->activate();
    return m_chart->plotArea();
}

QPointF ChartFigure::toValue(const QPointF& px, QAbstractSeries* series) const
{
    m_chart->layout()->activate();
    return m_chart->mapToValue(px, series);
}

QPointF ChartFigure::toPosition(const QPointF& value, QAbstractSeries* series) const
{
    m_chart->layout()->activate();
    return m_chart->mapToPosition(value, series);
}

void ChartFigure::setMessage(const QString& text)
{
    m_message = text;
}

namespace {
bool hasPoints(QAbstractSeries* s)
{
    if (auto* area = qobject_cast<QAreaSeries*>(s))
        return area->upperSeries() && area->upperSeries()->count() > 0;
    auto* xy = qobject_cast<QXYSeries*>(s);
    return xy && xy->count() > 0;
}

// The legend's geometry in points: a line sample, the gap before its label, the space
// between entries in a row, and the padding inside the box.
constexpr double kSamplePt = 16.0, kGapPt = 3.0, kSpacingPt = 9.0, kPadPt = 3.0;
} // namespace

void ChartFigure::setLegendEntries(std::vector<LegendEntry> entries)
{
    m_legend = std::move(entries);
    m_customLegend = true;
}

void ChartFigure::setCompactLegendEntries(std::vector<LegendEntry> entries)
{
    m_compactLegend = std::move(entries);
}

std::vector<ChartFigure::LegendEntry>
ChartFigure::shownEntries(const std::vector<LegendEntry>& custom) const
{
    std::vector<LegendEntry> out;
    if (m_customLegend) {
        for (const LegendEntry& e : custom)
            if (hasPoints(e.series))
                out.push_back(e);
    } else {
        for (const Styled& s : m_series)
            if (!s.series->name().isEmpty() && hasPoints(s.series))
                out.push_back({s.series, s.series->name()});
    }
    return out;
}

QStringList ChartFigure::legendTexts() const
{
    QStringList out;
    for (const auto& [entry, box] : m_legendLayout)
        out << entry.label;
    return out;
}

void ChartFigure::updateLegend()
{
    layoutDecorations();
}

void ChartFigure::fitAxes(const QRectF&) {}

void ChartFigure::layoutDecorations()
{
    layoutLegend();
    m_chart->layout()->activate();
    fitAxes(m_chart->plotArea());
    m_chart->layout()->activate();
    fitAxisTitles();
}

void ChartFigure::layoutLegend()
{
    const FigureStyle& st = style();
    const QFontMetricsF fm(st.font(st.smallPt, unitsPerPoint()));
    const double rowHeight = fm.height() * 1.3, pad = pt(kPadPt), margin = pt(3);
    const double room = size().width() - 2 * margin - 2 * pad;
    // The strip for `entries`: their boxes, and its rectangle.
    const auto place = [&](const std::vector<LegendEntry>& entries) {
        std::vector<double> widths;
        for (const LegendEntry& e : entries)
            widths.push_back(pt(kSamplePt + kGapPt) + fm.horizontalAdvance(e.label));
        std::vector<QPointF> cells; // (x, row) from the strip's inner left edge
        double inner = 0.0;         // the widest row
        if (m_legendColumns && !widths.empty()) {
            const double cell = *std::max_element(widths.begin(), widths.end()) + pt(kSpacingPt);
            const int n = static_cast<int>(widths.size());
            const int columns = std::clamp(static_cast<int>((room + pt(kSpacingPt)) / cell), 1, n);
            for (int k = 0; k < n; ++k)
                cells.emplace_back((k % columns) * cell, k / columns);
            inner = columns * cell - pt(kSpacingPt);
        } else {
            cells = flowRows(widths, room, pt(kSpacingPt));
            for (size_t k = 0; k < cells.size(); ++k)
                inner = std::max(inner, cells[k].x() + widths[k]);
        }
        const int rows = cells.empty() ? 0 : static_cast<int>(cells.back().y()) + 1;
        const double height = rows > 0 ? rows * rowHeight + 2 * pad : 0.0;
        const double width = std::min(size().width() - 2 * margin, inner + 2 * pad);
        const double left = m_legendColumns ? (size().width() - width) / 2.0 : margin;
        const double top = size().height() - margin - height;
        std::vector<std::pair<LegendEntry, QRectF>> layout;
        for (size_t k = 0; k < entries.size(); ++k)
            layout.push_back({entries[k], QRectF(left + pad + cells[k].x(),
                                                 top + pad + cells[k].y() * rowHeight,
                                                 widths[k], rowHeight)});
        return std::pair{rows > 0 ? QRectF(left, top, width, height) : QRectF(), layout};
    };
    std::tie(m_legendRect, m_legendLayout) = place(shownEntries(m_legend));
    if (!m_compactLegend.empty() && m_legendRect.height() > size().height() / 3.0)
        std::tie(m_legendRect, m_legendLayout) = place(shownEntries(m_compactLegend));
    // The chart keeps the strip free: the x axis and its title end above it.
    const int m = int(pt(3));
    const double height = m_legendRect.height();
    const QMargins margins(m, m, m, m + (height > 0.0 ? int(std::ceil(height + pt(2))) : 0));
    if (m_chart->margins() != margins)
        m_chart->setMargins(margins);
}

void ChartFigure::drawLegend(QPainter* p) const
{
    if (m_legendRect.isEmpty())
        return;
    const FigureStyle& st = style();
    p->save();
    p->setRenderHint(QPainter::Antialiasing);
    p->setPen(QPen(st.muted(), pt(st.thinPt * 0.8)));
    p->setBrush(st.legendFill());
    p->drawRect(m_legendRect);
    p->setFont(st.font(st.smallPt, unitsPerPoint()));
    for (const auto& [entry, r] : m_legendLayout) {
        // Each entry drawn as its series is: the pen with its dashes, the band's fill, the
        // point's marker.
        const QRectF sample(r.left(), r.top(), pt(kSamplePt), r.height());
        const QPointF c = sample.center();
        if (auto* area = qobject_cast<QAreaSeries*>(entry.series)) {
            p->setPen(Qt::NoPen);
            p->setBrush(area->brush());
            p->drawRect(sample.adjusted(0.0, r.height() * 0.2, 0.0, -r.height() * 0.2));
        } else if (auto* scatter = qobject_cast<QScatterSeries*>(entry.series)) {
            const double d = scatter->markerSize();
            const QRectF mark(c.x() - d / 2, c.y() - d / 2, d, d);
            p->setPen(QPen(scatter->borderColor(), pt(0.5)));
            p->setBrush(scatter->color());
            if (scatter->markerShape() == QScatterSeries::MarkerShapeRectangle)
                p->drawRect(mark);
            else
                p->drawEllipse(mark);
        } else if (auto* line = qobject_cast<QXYSeries*>(entry.series)) {
            p->setPen(line->pen());
            p->setBrush(Qt::NoBrush);
            p->drawLine(QPointF(sample.left(), c.y()), QPointF(sample.right(), c.y()));
        }
        p->setPen(st.foreground());
        p->drawText(
            QRectF(sample.right() + pt(kGapPt), r.top(), r.right() - sample.right(), r.height()),
            Qt::AlignLeft | Qt::AlignVCenter, entry.label);
    }
    p->restore();
}

void ChartFigure::fitAxisTitles()
{
    const QRectF plot = m_chart->plotArea();
    bool changed = false;
    for (const auto& [axis, title] : m_axisTitles) {
        const bool horizontal = axis->orientation() == Qt::Horizontal;
        const QString text = fittedTitle(title, QFontMetricsF(axis->titleFont()),
                                         (horizontal ? plot.width() : plot.height()) - pt(4));
        if (axis->titleText() != text) {
            axis->setTitleText(text);
            changed = true;
        }
    }
    if (changed)
        m_chart->layout()->activate();
}

void ChartFigure::setStableRange(QValueAxis* axis, double lo, double hi)
{
    if (!(std::isfinite(lo) && std::isfinite(hi)))
        return;
    if (hi <= lo)
        hi = lo + 1.0;
    const double min = axis->min(), max = axis->max();
    if (min <= lo && max >= hi && (hi - lo) >= 0.6 * (max - min))
        return;
    const double step = niceStep((hi - lo) / 5.0);
    const double nlo = std::floor(lo / step + 1e-9) * step;
    const double nhi = std::ceil(hi / step - 1e-9) * step;
    axis->setTickCount(static_cast<int>(std::lround((nhi - nlo) / step)) + 1);
    const int decimals =
        step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
    axis->setRange(nlo, nhi);
}

void ChartFigure::setAxisTitle(QValueAxis* axis, const QString& title)
{
    for (auto& [a, t] : m_axisTitles)
        if (a == axis) {
            if (t == title)
                return;
            t = title;
            fitAxisTitles();
            return;
        }
    m_axisTitles.emplace_back(axis, title);
    fitAxisTitles();
}

QString ChartFigure::axisTitle(const QValueAxis* axis) const
{
    for (const auto& [a, t] : m_axisTitles)
        if (a == axis)
            return t;
    return {};
}

} // namespace trajecta::render
