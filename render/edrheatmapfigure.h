// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The map of the off-axis correction over candidate recorder positions (docs/edr-offaxis.md,
// "Maps of the correction over recorder positions"): |Δv_x^CG| or |Δv_y^CG| as estimated at
// each grid cell, painted in viridis with a colour bar in the display speed unit, to scale
// over the vehicle's outline, with the overlays that explain it: the R0 line, the R0 point,
// the zero corridors and zero box, the impulse centroid and direction, the CG and the case's
// recorders. On raster targets the cells are one image; on vector targets (PDF, pictures)
// they are rectangles, so that the printed map is lossless.

#include "edr/map.h"
#include "edr/vehicle.h"
#include "render/figure.h"

#include <QImage>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::render {

struct EdrHeatMapData {
    enum class Component { Longitudinal, Lateral };
    struct Recorder {
        std::string name;
        core::Vec2 position; ///< m from the CG, vehicle axes
    };
    std::shared_ptr<const core::EdrMap> map;
    Component component = Component::Lateral;
    /// The vehicle's outline; the map's grid box when absent.
    std::optional<core::EdrOutline> outline;
    /// The recorders of the case on this vehicle.
    std::vector<Recorder> recorders;
    /// Top of the colour scale (m/s); values above take the top colour. Default: twice the
    /// true component, at least half the true |Δv^CG|.
    std::optional<double> scaleMax;
};

class EdrHeatMapFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::EdrHeatMapFigure)
public:
    explicit EdrHeatMapFigure(const FigureStyle& style = FigureStyle::print());

    void setData(const EdrHeatMapData& data, core::UnitSystem units);
    const EdrHeatMapData& data() const { return m_data; }

    /// A grid cell and its estimate.
    struct Cell {
        int i = 0, j = 0;
        core::Vec2 position; ///< cell centre, m
        double value = 0.0;  ///< |Δv^CG estimate| component, m/s; NaN on the R0 line
    };
    /// Vehicle position (m from the CG) -> figure pixel, and back.
    QPointF toPixel(core::Vec2 v) const;
    core::Vec2 toVehicle(const QPointF& px) const;
    /// The cell under a figure pixel, if the pixel is on the map.
    std::optional<Cell> cellAt(const QPointF& px) const;
    /// The painted map (cells) and the colour bar in figure pixels.
    QRectF mapRect() const { return m_plot; }
    QRectF colourBarRect() const { return m_bar; }
    /// Top of the colour scale, m/s.
    double scaleMax() const { return m_top; }
    /// The colour the overlays (R0 line, R0 point, zero box) are drawn in, over a white halo.
    static QColor overlayInk() { return QColor(Qt::black); }
    double preferredAspect() const override;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    float valueAt(int i, int j) const;
    void buildImage();
    void drawCells(QPainter* p) const;
    void drawOverlays(QPainter* p) const;
    void drawMarks(QPainter* p) const;
    void drawAxes(QPainter* p) const;
    void drawColourBar(QPainter* p) const;
    core::EdrOutline outline() const;

    EdrHeatMapData m_data;
    QImage m_image; ///< one pixel per cell, row j = 0 (y min, the left side) at the top
    double m_top = 1.0;
    double m_scale = 1.0;                                          ///< pixels per metre
    double m_xMin = 0.0, m_xMax = 1.0, m_yMin = 0.0, m_yMax = 1.0; ///< drawn extent, m
    QRectF m_plot, m_bar;
};

} // namespace trajecta::render
