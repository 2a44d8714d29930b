// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The base of the figures drawn with Qt Charts (throw plot, time plot, histogram): a QChart
// in a QGraphicsScene the figure owns, so that no view is needed to paint it. The chart is
// resized to the target and rendered 1:1, with fonts and pens sized in points at the
// target's resolution, and coloured from the style's palette. The legend is an inset box
// that each figure places where its curves leave room.

#include "render/figure.h"

#include <QChart>
#include <QGraphicsScene>
#include <QPen>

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
    /// The legend's box in figure coordinates (empty when no entry is shown).
    QRectF legendRect() const;
    /// Figure pixel -> value in the units of `series`' axes (display units), and back.
    QPointF toValue(const QPointF& px, QAbstractSeries* series) const;
    QPointF toPosition(const QPointF& value, QAbstractSeries* series) const;
    /// A message drawn over an empty plot ("the model cannot be evaluated: ...").
    QString message() const { return m_message; }

    /// Shows at least [lo, hi] on `axis`, rounded out to 1-2-5 steps; keeps the range while
    /// the data stay inside and fill 60 % of it, so that a drag does not re-layout the chart.
    static void setStableRange(QValueAxis* axis, double lo, double hi);
    /// Sets an axis title only when it changes (a change re-lays the chart out).
    static void setAxisTitle(QValueAxis* axis, const QString& title);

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
    /// Legend entries follow the series that have points; call after the data changed.
    void updateLegend();
    /// Where the legend of `size` goes inside `plot` (figure coordinates).
    virtual QRectF legendGeometry(const QRectF& plot, const QSizeF& size) const;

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
    void placeLegend();
    QSizeF legendSize() const;
    /// The title on one line, or on two when one is wider than the figure (a German title
    /// is; Qt Charts would cut it with an ellipsis).
    void fitTitle();

    QGraphicsScene m_scene;
    QChart* m_chart;
    std::vector<Styled> m_series;
    QString m_message;
    QString m_title;
};

} // namespace trajecta::render
