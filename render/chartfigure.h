// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The base of the figures drawn with Qt Charts (throw plot, time plot, histogram): a QChart
// in a QGraphicsScene the figure owns, so that no view is needed to paint it. The chart is
// resized to the target and rendered 1:1, with fonts and pens sized in points at the
// target's resolution, and coloured from the style's palette. The legend is a strip under
// the plot, outside the data, that the figure draws itself: each entry with its series' own
// pen (a dashed bound as a dashed line, a point as its marker), flowed into rows or set in
// columns as wide as the figure allows (Qt's own legend is an inset box that covers the
// curves of a narrow plot, and cannot wrap its entries where the figure needs them).

#include "render/figure.h"

#include <QChart>
#include <QGraphicsScene>
#include <QPen>
#include <QStringList>

#include <utility>
#include <vector>

class QAbstractSeries;
class QAreaSeries;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace trajecta::render {

class ChartFigure : public Figure {
public:
    ~ChartFigure() override;

    /// The chart (tests; the figure owns it).
    QChart* chart() const { return m_chart; }
    /// The figure's title (set through here, not on the chart: it is fitted to the width).
    void setTitle(const QString& title);
    /// The plot area in figure coordinates.
    QRectF plotArea() const;
    /// The legend's strip in figure coordinates: under the plot and its axis titles, inside
    /// the figure (empty when no entry is shown).
    QRectF legendRect() const { return m_legendRect; }
    /// The legend's entries as drawn, in order (those whose series have points).
    QStringList legendTexts() const;
    /// Figure pixel -> value in the units of `series`' axes (display units), and back.
    QPointF toValue(const QPointF& px, QAbstractSeries* series) const;
    QPointF toPosition(const QPointF& value, QAbstractSeries* series) const;
    /// A message drawn over an empty plot ("the model cannot be evaluated: ...").
    QString message() const { return m_message; }

    /// Shows at least [lo, hi] on `axis`, rounded out to 1-2-5 steps; keeps the range while
    /// the data stay inside and fill 60 % of it, so that a drag does not re-layout the chart.
    static void setStableRange(QValueAxis* axis, double lo, double hi);
    /// Sets an axis title, broken onto two lines when it is longer than its axis (Qt Charts
    /// would cut it with an ellipsis); the chart is re-laid out only when it changes.
    void setAxisTitle(QValueAxis* axis, const QString& title);
    /// The axis title as set (unbroken), empty for an axis without one.
    QString axisTitle(const QValueAxis* axis) const;

protected:
    /// How a series is stroked: a pen width role and a dash style, or a filled area.
    enum class Stroke { Line, Bold, Area, Marker };
    ChartFigure(core::UnitSystem units, const FigureStyle& style, const QString& title);

    QValueAxis* addAxis(Qt::Alignment alignment);
    /// Adds `series` to the chart with its colour and stroke; the figure restyles it when the
    /// style or resolution changes. `markerPt` sizes scatter markers.
    void addSeries(QAbstractSeries* series, const QColor& colour, Stroke stroke,
                   Qt::PenStyle pen = Qt::SolidLine, double markerPt = 7.0);
    void setMessage(const QString& text);
    /// One legend entry: the series whose pen it shows, and its label (a min/max pair of
    /// bounds can share one entry, drawn with the pair's pen).
    struct LegendEntry {
        QAbstractSeries* series;
        QString label;
    };
    /// The legend's entries, in order. Without a call, every named series is an entry.
    void setLegendEntries(std::vector<LegendEntry> entries);
    /// Fewer, longer entries (pairs of marks drawn alike, one entry each), shown instead
    /// when the entries of setLegendEntries would take more than a third of the figure's
    /// height: at 1366 x 768 a histogram's six rows had left its bars a thin strip.
    void setCompactLegendEntries(std::vector<LegendEntry> entries);
    /// Entries in equal columns, centred (a histogram's marks and their values), rather than
    /// flowed into rows from the left.
    void setLegendInColumns(bool columns) { m_legendColumns = columns; }
    /// Lays out the legend (entries whose series have points) and the axis titles anew;
    /// call after the data changed.
    void updateLegend();
    /// Called with the plot area once the legend has its room, before the axis titles are
    /// fitted: a figure thins its ticks here.
    virtual void fitAxes(const QRectF& plot);

    void relayout() override;
    void draw(QPainter* p) override;

private:
    struct Styled {
        QAbstractSeries* series;
        QColor colour;
        Stroke stroke;
        Qt::PenStyle pen;
        double markerPt;
    };
    void applyStyle();
    void styleSeries(const Styled& s);
    /// The title on one line, or on two when one is wider than the figure (a German title
    /// is; Qt Charts would cut it with an ellipsis).
    void fitTitle();
    /// The legend's rows, the chart's room for them, the axes, then the axis titles.
    void layoutDecorations();
    void layoutLegend();
    void fitAxisTitles();
    void drawLegend(QPainter* p) const;
    std::vector<LegendEntry> shownEntries(const std::vector<LegendEntry>& custom) const;

    QGraphicsScene m_scene;
    QChart* m_chart;
    std::vector<Styled> m_series;
    QString m_message;
    QString m_title;
    std::vector<std::pair<QValueAxis*, QString>> m_axisTitles;
    bool m_customLegend = false;
    bool m_legendColumns = false;
    std::vector<LegendEntry> m_legend, m_compactLegend;
    QRectF m_legendRect;
    std::vector<std::pair<LegendEntry, QRectF>> m_legendLayout; ///< shown entries and boxes
};

} // namespace trajecta::render
