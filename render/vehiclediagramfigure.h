// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A vehicle of an EDR analysis drawn to scale in its SAE axes (x forward to the right of the
// figure, y to the right of the vehicle, down the figure), as docs/edr-offaxis.md describes
// the geometry: the outline with its axles, the CG, the impulse centroid and the PDOF arrow
// (the direction of the estimated CG delta-V), each recorder with its longitudinal axis (the
// mounting) and its zero box, the R0 line and the R0 point. The figure also answers which
// handle (a recorder or the impulse centroid) is under a pixel, for the diagram view's drags.

#include "edr/analysis.h"
#include "edr/case.h"
#include "edr/correction.h"
#include "edr/vehicle.h"
#include "render/figure.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::render {

struct VehicleDiagramData {
    struct Recorder {
        std::string name;
        core::Vec2 position;    ///< m from the CG, vehicle axes
        double yaw = 0.0;       ///< mounting: its longitudinal axis from the vehicle's x, rad
        bool mirrored = false;  ///< mounted upside down (its lateral axis reversed)
        bool inZeroBox = false; ///< inside its own zero box
        bool onR0Line = false;  ///< no correction exists there
        std::optional<core::EdrZeroCorridors> zero;
        int caseIndex = -1; ///< the recorder's index in the case (and its analysis)
    };
    std::string vehicleName;
    core::EdrOutline outline;
    core::Vec2 impulseCentroid;
    /// Unit vector of the estimated CG delta-V (the PDOF), when there is one.
    std::optional<core::Vec2> pdof;
    core::EdrR0Line r0Line;
    std::optional<core::Vec2> r0Point;
    std::vector<Recorder> recorders;
    int selected = -1; ///< the recorder drawn highlighted

    /// Vehicle `vehicle` (0 or 1) of `edr` with the geometry `analysis` (the analysis of
    /// `edr`) found for it: the one builder of the desktop's diagram and the report's. The
    /// PDOF arrow is the CG delta-V of recorder `selected` (a case index; -1: none) when it
    /// has one, else of the first recorder that has one; the R0 point is that recorder's
    /// when it sits in this vehicle.
    static VehicleDiagramData fromAnalysis(const core::EdrCase& edr,
                                           const core::EdrAnalysis& analysis, int vehicle,
                                           int selected = -1);
};

class VehicleDiagramFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::VehicleDiagramFigure)
public:
    explicit VehicleDiagramFigure(const FigureStyle& style = FigureStyle::print());

    void setData(const VehicleDiagramData& data, core::UnitSystem units);
    const VehicleDiagramData& data() const { return m_data; }

    /// What a drag can move.
    struct Handle {
        enum Kind { Recorder, ImpulseCentroid } kind = Recorder;
        int index = -1; ///< the recorder, for Kind::Recorder
    };
    /// The handle within a few points of a figure pixel (recorders first), if any.
    std::optional<Handle> handleAt(const QPointF& px) const;
    /// Vehicle position (m from the CG) -> figure pixel, and back.
    QPointF toPixel(core::Vec2 v) const;
    core::Vec2 toVehicle(const QPointF& px) const;
    /// The drawn extent (m) and its rectangle in figure pixels.
    QRectF plotRect() const { return m_plot; }
    double preferredAspect() const override;
    /// Where each recorder's name is drawn (figure pixels, in recorder order): beside its mark
    /// where it covers the least of the marks, axes and names placed before it.
    std::vector<QRectF> recorderNameRects() const;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    void drawVehicle(QPainter* p) const;
    void drawOverlays(QPainter* p) const;
    void drawImpulse(QPainter* p) const;
    void drawRecorders(QPainter* p) const;
    void drawScale(QPainter* p) const;

    VehicleDiagramData m_data;
    double m_scale = 1.0;
    double m_xMin = -1.0, m_xMax = 1.0, m_yMin = -1.0, m_yMax = 1.0;
    QRectF m_plot;
};

} // namespace trajecta::render
