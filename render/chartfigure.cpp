// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/chartfigure.h"

#include "render/displayunits.h"

#include <QAreaSeries>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <cmath>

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
    QLegend* legend = m_chart->legend();
    legend->setAlignment(Qt::AlignLeft);
    legend->detachFromChart();
    legend->setBackgroundVisible(true);
    // Each entry drawn with its series' own pen (a dashed bound as a dashed line, a point as
    // its marker), not a filled square: the Wood and Searle bounds must be told apart.
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    QObject::connect(m_chart, &QChart::plotAreaChanged, m_chart, [this] { placeLegend(); });
}

ChartFigure::~ChartFigure()
{
    // The chart goes with the scene; disconnect first so that no signal reaches a half
    // destroyed figure.
    QObject::disconnect(m_chart, nullptr, m_chart, nullptr);
}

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
    QLegend* legend = m_chart->legend();
    legend->setFont(st.font(st.smallPt, upp));
    legend->setLabelColor(st.foreground());
    legend->setBrush(st.legendFill());
    legend->setPen(QPen(st.muted(), pt(st.thinPt * 0.8)));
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
    const QFontMetricsF fm(m_chart->titleFont());
    const double room = size().width() - 2.0 * pt(6);
    QString text = m_title.toHtmlEscaped();
    if (fm.horizontalAdvance(m_title) > room) {
        // Break at the space nearest the middle, so that both lines are about as wide.
        const qsizetype middle = m_title.size() / 2;
        qsizetype best = -1;
        for (qsizetype i = m_title.indexOf(' '); i >= 0; i = m_title.indexOf(' ', i + 1))
            if (best < 0 || std::abs(i - middle) < std::abs(best - middle))
                best = i;
        if (best > 0)
            text = m_title.left(best).toHtmlEscaped() + QStringLiteral("<br>") +
                   m_title.mid(best + 1).toHtmlEscaped();
    }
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
    m_chart->layout()->activate();
    placeLegend();
}

void ChartFigure::draw(QPainter* p)
{
    ensureLayout();
    // Data changes invalidate the chart's layout (tick label widths, titles); lay it out now
    // rather than at the next event loop turn, so that an immediate paint is right.
    m_chart->layout()->activate();
    const QRectF r(QPointF(0, 0), size());
    m_scene.render(p, r, r, Qt::IgnoreAspectRatio);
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

QRectF ChartFigure::legendRect() const
{
    QLegend* legend = m_chart->legend();
    return legend->isVisible() ? legend->geometry() : QRectF();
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

void ChartFigure::updateLegend()
{
    int shown = 0;
    for (QLegendMarker* m : m_chart->legend()->markers()) {
        QAbstractSeries* s = m->series();
        bool empty = false;
        if (auto* xy = qobject_cast<QXYSeries*>(s))
            empty = xy->count() == 0;
        else if (auto* area = qobject_cast<QAreaSeries*>(s))
            empty = !area->upperSeries() || area->upperSeries()->count() == 0;
        m->setVisible(!empty);
        shown += !empty;
    }
    m_chart->legend()->setVisible(shown > 0);
    placeLegend();
}

QSizeF ChartFigure::legendSize() const
{
    // A detached legend is not sized by the chart, and its size hint does not count its
    // rows. Qt Charts gives each entry its text's line height plus about 10 pixels of fixed
    // padding (whatever the resolution), and a marker about a line high before the label.
    QLegend* legend = m_chart->legend();
    const QFontMetricsF fm(legend->font());
    double width = 0.0;
    int rows = 0;
    for (QLegendMarker* m : legend->markers())
        if (m->isVisible()) {
            width = std::max(width, fm.horizontalAdvance(m->label()));
            ++rows;
        }
    return QSizeF(width + 1.6 * fm.height() + 24.0 + pt(4),
                  rows * (fm.height() + 10.5) + 14.0 + pt(3));
}

QRectF ChartFigure::legendGeometry(const QRectF& plot, const QSizeF& size) const
{
    return QRectF(plot.topLeft() + QPointF(pt(4.5), pt(4.5)), size);
}

void ChartFigure::placeLegend()
{
    QLegend* legend = m_chart->legend();
    const QRectF g = legendGeometry(m_chart->plotArea(), legendSize());
    if (legend->geometry() != g) {
        legend->setGeometry(g);
        legend->update();
    }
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
    if (axis->titleText() != title)
        axis->setTitleText(title);
}

} // namespace trajecta::render
