// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The scene to scale: the road with its grade, the vehicle at first contact, separation and
// rest, the pedestrian's CG path through contact, flight, landing and slide, the measured
// rest positions, dimension lines with their values, a legend and a scale bar. Geometry is
// kept in metres (road axes turned by the grade) and mapped to pixels at paint time, so that
// lines stay thin and text stays readable at any zoom. Fitted to the figure unless a view
// zooms or pans it.

#include "render/figure.h"
#include "render/pedestrianfiguredata.h"

#include <QColor>
#include <QLineF>
#include <QPainterPath>
#include <QStringList>
#include <QTransform>

#include <vector>

namespace trajecta::render {

class SceneFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::SceneFigure)
public:
    explicit SceneFigure(const FigureStyle& style = FigureStyle::print());

    void setData(const PedestrianFigureData& data, core::UnitSystem units);
    /// The dimension labels drawn ("x_L = 5.00 ft", ...).
    QStringList dimensionLabels() const { return m_dimensionLabels; }

    /// Fitted to the figure (the default; resizes and new data refit).
    bool isFitted() const { return m_fit; }
    void fitToView();
    /// Zooms by `factor` keeping the road point under `anchor` (figure pixels) in place.
    void zoomBy(double factor, const QPointF& anchor);
    /// Moves the drawing by `delta` figure pixels.
    void panBy(const QPointF& delta);

    /// Road axes (x along the road from first contact, y normal to it; m) -> figure pixel.
    QPointF toPixel(double x, double y) const;
    /// Figure pixel -> road axes (m).
    QPointF toRoad(const QPointF& px) const;
    /// The drawing's scale, pixels per metre.
    double pixelsPerMetre() const { return m_scale; }
    /// The legend box in figure pixels.
    QRectF legendRect() const { return m_legend; }
    /// The boxes of the texts drawn in the scene, in figure pixels: the road grade and the
    /// dimension labels, then the marks' names ("launch", ...), in the order they were added.
    std::vector<QRectF> labelRects() const;
    double preferredAspect() const override;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    struct Stroke {
        QPainterPath path; ///< world coordinates (m, y up)
        QColor colour;
        double widthPt;
        Qt::PenStyle pen = Qt::SolidLine;
        int fillAlpha = 0; ///< 0: no fill
    };
    struct Mark {
        QPointF world;
        QColor colour;
        enum class Shape { Open, Filled, Cross } shape;
        QString text;
        QPointF offsetPt; ///< text's top-left from the mark, in points
    };
    struct Label {
        QPointF world;
        QString text;
        QColor colour;
        bool centredAbove = false; ///< else the text's top-left at the point
        QPointF start, end;        ///< a dimension label's line (world), when centredAbove
    };
    /// What a label should not cover (world), and how much covering it costs per pixel.
    struct Obstacle {
        QRectF world;
        double weight;
    };

    QPointF world(double x, double y) const;
    void addStroke(QPainterPath path, const QColor& c, double widthPt,
                   Qt::PenStyle pen = Qt::SolidLine, int fillAlpha = 0);
    void addCar(double front, const QColor& c, Qt::PenStyle pen);
    void addPedestrian(const core::PedestrianInputs& in);
    void addPath(const PedestrianFigureData& data, const core::PedestrianInputs& in);
    void addMarks(const PedestrianFigureData& data, const core::PedestrianInputs& in);
    void addDimension(double x0, double x1, int level, const QString& symbol, double length,
                      Qt::PenStyle pen = Qt::SolidLine);
    void addDimensions(const core::PedestrianInputs& in, const core::PedestrianOutputs& out);
    void layoutLegend();
    void fit();
    QTransform transform() const;
    void drawLegend(QPainter* p) const;
    void drawScaleBar(QPainter* p) const;
    void drawMarks(QPainter* p, const QTransform& t) const;
    struct PlacedText {
        QRectF box; ///< figure pixels
        QString text;
        QColor colour; ///< invalid: the style's foreground
        bool mark = false;
    };
    std::vector<PlacedText> placeTexts(const QTransform& t) const;

    double m_cos = 1.0, m_sin = 0.0;
    std::vector<Stroke> m_strokes;
    std::vector<Mark> m_marks;
    std::vector<Label> m_labels;
    std::vector<Obstacle> m_obstacles;
    struct LineObstacle {
        QLineF world;
        double weight;
    };
    /// The road (first) and the dimension lines: a text should not lie across them.
    std::vector<LineObstacle> m_lines;
    QStringList m_dimensionLabels;
    QString m_message;
    QRectF m_content{0, 0, 10, 2}; ///< world
    bool m_fit = true;
    double m_scale = 40.0; ///< px per m
    QPointF m_centre;      ///< world point at the figure's centre
    QRectF m_legend;
    int m_legendColumns = 1;
    double m_legendColumnWidth = 0.0;
};

} // namespace trajecta::render
