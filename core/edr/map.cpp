// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/map.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace trajecta::core {

std::string edrMapModificationName(EdrMapModification m)
{
    switch (m) {
    case EdrMapModification::None:
        return "none";
    case EdrMapModification::ThresholdOffset:
        return "threshold-offset";
    case EdrMapModification::CorridorUpper:
        return "corridor-upper";
    case EdrMapModification::LongitudinalOnly:
        return "longitudinal-only";
    }
    return "none";
}

std::optional<EdrMapModification> parseEdrMapModification(std::string_view name)
{
    for (auto m : {EdrMapModification::None, EdrMapModification::ThresholdOffset,
                   EdrMapModification::CorridorUpper, EdrMapModification::LongitudinalOnly})
        if (edrMapModificationName(m) == name)
            return m;
    return std::nullopt;
}

std::vector<std::string> edrMapPresetNames()
{
    return {"iptm-test3", "pdof-90", "pdof-135", "pdof-45"};
}

std::optional<EdrMapScenario> edrMapPreset(std::string_view name, Vec2 impulseCentroid)
{
    EdrMapScenario s;
    s.modification = EdrMapModification::ThresholdOffset;
    if (name == "iptm-test3") {
        s.dvCg = {toSI(1.04, "mph"), toSI(-6.30, "mph")};
        s.impulseCentroid = {toSI(-8.2, "ft"), toSI(1.46, "ft")};
        return s;
    }
    double pdofDeg = 0.0;
    if (name == "pdof-90")
        pdofDeg = -90.0;
    else if (name == "pdof-135")
        pdofDeg = -135.0;
    else if (name == "pdof-45")
        pdofDeg = -45.0;
    else
        return std::nullopt;
    const double pdof = toSI(pdofDeg, "deg"), dv = toSI(5.0, "mph");
    s.dvCg = {dv * std::cos(pdof), dv * std::sin(pdof)};
    s.impulseCentroid = impulseCentroid;
    return s;
}

void EdrMap::compute(const EdrMapGrid& grid, double k2, const EdrMapScenario& scenario)
{
    m_grid = grid;
    m_scenario = scenario;
    const size_t cells = static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny);
    m_dvx.resize(cells);
    m_dvy.resize(cells);

    const Vec2 r = scenario.impulseCentroid;
    const Vec2 dv = scenario.dvCg;
    const double dw = cross(r, dv) / k2;
    const EdrCorridor corridor(scenario.corridor);
    const EdrMapModification mod = scenario.modification;
    const bool corrections = scenario.corrections;
    constexpr float nan = std::numeric_limits<float>::quiet_NaN();

    // Per point: R depends on rA linearly, so Delta v^A = Delta v^CG + dw x rA directly.
    for (int j = 0; j < grid.ny; ++j) {
        const double ry = grid.y(j);
        float* outX = m_dvx.data() + static_cast<size_t>(j) * grid.nx;
        float* outY = m_dvy.data() + static_cast<size_t>(j) * grid.nx;
        for (int i = 0; i < grid.nx; ++i) {
            const Vec2 rA{grid.x(i), ry};
            const OffAxisMatrix R = offAxisMatrix(r, rA, k2);
            Vec2 a = R.apply(dv);
            switch (mod) {
            case EdrMapModification::None:
                break;
            case EdrMapModification::ThresholdOffset:
                a = {corridor.record(a.x), corridor.record(a.y)};
                if (corrections)
                    a = {corridor.unrecord(a.x), corridor.unrecord(a.y)};
                break;
            case EdrMapModification::CorridorUpper:
                a = {corridor.upper(a.x), corridor.upper(a.y)};
                if (corrections)
                    a = {corridor.upperInverse(a.x), corridor.upperInverse(a.y)};
                break;
            case EdrMapModification::LongitudinalOnly:
                a.y = 0.0;
                break;
            }
            if (std::abs(R.det) < kR0LineTolerance) {
                outX[i] = outY[i] = nan;
                continue;
            }
            const Vec2 e = R.solve(a);
            outX[i] = static_cast<float>(std::abs(e.x));
            outY[i] = static_cast<float>(std::abs(e.y));
        }
    }

    EdrMapOverlays& o = m_overlays;
    o.r0Line = r0Line(r, k2);
    o.r0LineEnds = clipR0Line(o.r0Line, grid.xMin, grid.xMax, grid.yMin, grid.yMax);
    o.r0Point = r0Point(dv, dw);
    o.zero = zeroCorridors(dv, dw, scenario.corridor.threshold);
    o.impulseCentroid = r;
    const double n = norm(dv);
    o.impulseDirection = n > 0.0 ? (1.0 / n) * dv : Vec2{};
    o.dw = dw;
}

std::string EdrMap::toCsv(UnitSystem units) const
{
    const std::string lu = displayUnit(Dimension::Length, units);
    const std::string vu = displayUnit(Dimension::Speed, units, SpeedStyle::Road);
    const auto L = [&](double si) { return formatNumber(std::round(fromSI(si, lu) * 1e4) / 1e4); };
    const auto V = [&](double si) { return formatNumber(std::round(fromSI(si, vu) * 1e4) / 1e4); };
    std::ostringstream out;
    const EdrMapScenario& s = m_scenario;
    const EdrMapOverlays& o = m_overlays;
    out << "# Trajecta EDR correction map (Scurlock, Rich, Poe 2019): |dv_cg estimate| per "
           "candidate recorder position, vehicle frame from the CG (x forward, y right)\n";
    out << "# true dv_cg: " << V(s.dvCg.x) << ", " << V(s.dvCg.y) << " " << vu
        << "; impulse centroid: " << L(o.impulseCentroid.x) << ", " << L(o.impulseCentroid.y) << " "
        << lu << "; dw: " << formatNumber(std::round(o.dw * 1e4) / 1e4) << " rad/s\n";
    out << "# modification: " << edrMapModificationName(s.modification)
        << "; corrections: " << (s.corrections ? "on" : "off")
        << "; threshold: " << V(s.corridor.threshold) << " " << vu
        << "; offset: " << V(s.corridor.offset) << " " << vu << "\n";
    if (o.r0Line.exists)
        out << "# R0 line: (" << L(o.r0LineEnds[0].x) << ", " << L(o.r0LineEnds[0].y) << ") to ("
            << L(o.r0LineEnds[1].x) << ", " << L(o.r0LineEnds[1].y) << ") " << lu << "\n";
    if (o.r0Point)
        out << "# R0 point: " << L(o.r0Point->x) << ", " << L(o.r0Point->y) << " " << lu << "\n";
    if (o.zero)
        out << "# zero box: x " << L(o.zero->rxLo) << " to " << L(o.zero->rxHi) << ", y "
            << L(o.zero->ryLo) << " to " << L(o.zero->ryHi) << " " << lu << "\n";
    out << "x_" << lu << ",y_" << lu << ",dvx_cg_" << vu << ",dvy_cg_" << vu << "\n";
    for (int j = 0; j < m_grid.ny; ++j)
        for (int i = 0; i < m_grid.nx; ++i) {
            out << L(m_grid.x(i)) << "," << L(m_grid.y(j)) << ",";
            const float ex = dvxAt(i, j), ey = dvyAt(i, j);
            if (!std::isnan(ex))
                out << V(ex);
            out << ",";
            if (!std::isnan(ey))
                out << V(ey);
            out << "\n";
        }
    return out.str();
}

} // namespace trajecta::core
