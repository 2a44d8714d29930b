// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Maps of the off-axis correction over candidate recorder positions (docs/edr-offaxis.md, "Maps
// of the correction over recorder positions"): for a known true CG delta-V and impulse
// centroid, the true reading at every grid point (forward map), optionally passed through a
// recorder model, optionally corrected back, then inverted at that point. The map holds
// |Delta v_x^CG estimate| and |Delta v_y^CG estimate| and the overlays that explain it.
// Fast enough (a 400 x 160 grid in well under 5 ms) to redraw while a recorder is dragged.

#include "edr/correction.h"
#include "edr/corridor.h"
#include "edr/vec2.h"
#include "units/units.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// What happens to the true reading before it is inverted.
enum class EdrMapModification {
    None,            ///< the reading is exact: the map is flat off the R0 line
    ThresholdOffset, ///< 0 below the threshold, true - offset above (EdrCorridor::record)
    CorridorUpper,   ///< the reading at the upper end of its corridor
    LongitudinalOnly ///< only the longitudinal component is recorded
};
/// "none", "threshold-offset", "corridor-upper", "longitudinal-only".
std::string edrMapModificationName(EdrMapModification m);
std::optional<EdrMapModification> parseEdrMapModification(std::string_view name);

/// A scenario: the truth and the recorder model. SI, vehicle frame.
struct EdrMapScenario {
    Vec2 dvCg;            ///< true CG delta-V
    Vec2 impulseCentroid; ///< r
    EdrMapModification modification = EdrMapModification::None;
    bool corrections = false; ///< undo the modelled offset / corridor before inverting
    EdrCorridorParameters corridor;
};

/// The paper's scenarios: "iptm-test3" (Delta v^CG = (1.04, -6.30) mph at the test's impulse
/// centroid (-8.2, 1.46) ft), and "pdof-90", "pdof-135", "pdof-45" (|Delta v^CG| = 5 mph at
/// that PDOF, at `impulseCentroid`). The modification is ThresholdOffset, corrections off.
std::optional<EdrMapScenario> edrMapPreset(std::string_view name, Vec2 impulseCentroid);
/// The preset names, for help texts.
std::vector<std::string> edrMapPresetNames();

/// The grid: cell centres over [xMin, xMax] x [yMin, yMax] (m, from the CG).
struct EdrMapGrid {
    double xMin = -2.5, xMax = 2.5, yMin = -1.0, yMax = 1.0;
    int nx = 200, ny = 80;
    double x(int i) const { return xMin + (i + 0.5) * (xMax - xMin) / nx; }
    double y(int j) const { return yMin + (j + 0.5) * (yMax - yMin) / ny; }
};

/// What is drawn over the map.
struct EdrMapOverlays {
    EdrR0Line r0Line;
    std::array<Vec2, 2> r0LineEnds{}; ///< clipped to the grid
    std::optional<Vec2> r0Point;
    std::optional<EdrZeroCorridors> zero;
    Vec2 impulseCentroid;
    Vec2 impulseDirection; ///< unit vector of the true Delta v^CG (the PDOF)
    double dw = 0.0;       ///< the scenario's yaw-rate change, rad/s
};

class EdrMap {
public:
    /// Computes the map for a vehicle of squared radius of gyration k2. Reuses its buffers.
    void compute(const EdrMapGrid& grid, double k2, const EdrMapScenario& scenario);

    const EdrMapGrid& grid() const { return m_grid; }
    const EdrMapScenario& scenario() const { return m_scenario; }
    const EdrMapOverlays& overlays() const { return m_overlays; }
    /// |Delta v_x^CG estimate| and |... y ...| (m/s), row-major (index j * nx + i); NaN where
    /// the point is on the R0 line.
    const std::vector<float>& dvxAbs() const { return m_dvx; }
    const std::vector<float>& dvyAbs() const { return m_dvy; }
    float dvxAt(int i, int j) const { return m_dvx[static_cast<size_t>(j) * m_grid.nx + i]; }
    float dvyAt(int i, int j) const { return m_dvy[static_cast<size_t>(j) * m_grid.nx + i]; }

    /// The map as CSV: '#' lines describing the scenario and overlays, a header
    /// `x_<u>,y_<u>,dvx_cg_<v>,dvy_cg_<v>` and one row per cell (empty cells on the R0
    /// line), in the unit system's length and road-speed units.
    std::string toCsv(UnitSystem units) const;

private:
    EdrMapGrid m_grid;
    EdrMapScenario m_scenario;
    EdrMapOverlays m_overlays;
    std::vector<float> m_dvx, m_dvy;
};

} // namespace trajecta::core
