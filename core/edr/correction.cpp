// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/correction.h"

#include <algorithm>
#include <limits>

namespace trajecta::core {

std::string edrStatusMessage(EdrStatus s)
{
    switch (s) {
    case EdrStatus::Ok:
        return "ok";
    case EdrStatus::OnR0Line:
        return "the recorder is on the R0 line (|R| = 0): its reading cannot be corrected to the "
               "CG; move it off the line or use another recorder";
    case EdrStatus::ZeroDeltaV:
        return "the corrected CG delta-V is zero: no PDOF, lever arm or closing speed";
    case EdrStatus::Sideswipe:
        return "the PDOF is perpendicular to the relative velocity (cos phi = 0): no closing "
               "speed";
    }
    return "unknown status";
}

EdrR0Line r0Line(Vec2 r, double k2)
{
    EdrR0Line line;
    const double rr = dot(r, r);
    if (rr == 0.0)
        return line;
    line.exists = true;
    line.foot = (-k2 / rr) * r;
    const double n = std::sqrt(rr);
    line.direction = {-r.y / n, r.x / n};
    return line;
}

std::array<Vec2, 2> clipR0Line(const EdrR0Line& line, double xMin, double xMax, double yMin,
                               double yMax)
{
    // Liang-Barsky on the infinite line foot + t direction.
    double t0 = -std::numeric_limits<double>::infinity();
    double t1 = std::numeric_limits<double>::infinity();
    const auto clip = [&](double p, double q) {
        if (p == 0.0)
            return q >= 0.0;
        const double t = q / p;
        if (p < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        return true;
    };
    const Vec2 f = line.foot, d = line.direction;
    const bool inside = clip(-d.x, f.x - xMin) && clip(d.x, xMax - f.x) && clip(-d.y, f.y - yMin) &&
                        clip(d.y, yMax - f.y);
    if (!inside || t0 > t1 || !std::isfinite(t0) || !std::isfinite(t1)) {
        const double half = 0.5 * std::hypot(xMax - xMin, yMax - yMin);
        return {f - half * d, f + half * d};
    }
    return {f + t0 * d, f + t1 * d};
}

std::optional<Vec2> r0Point(Vec2 dvCg, double dw)
{
    if (dw == 0.0)
        return std::nullopt;
    return Vec2{-dvCg.y / dw, dvCg.x / dw};
}

std::optional<EdrZeroCorridors> zeroCorridors(Vec2 dvCg, double dw, double threshold)
{
    if (dw == 0.0)
        return std::nullopt;
    EdrZeroCorridors z;
    z.rxLo = (-dvCg.y - threshold) / dw;
    z.rxHi = (-dvCg.y + threshold) / dw;
    z.ryLo = (dvCg.x - threshold) / dw;
    z.ryHi = (dvCg.x + threshold) / dw;
    if (z.rxLo > z.rxHi)
        std::swap(z.rxLo, z.rxHi);
    if (z.ryLo > z.ryHi)
        std::swap(z.ryLo, z.ryHi);
    return z;
}

} // namespace trajecta::core
