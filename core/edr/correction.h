// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The off-axis correction of Scurlock, Rich and Poe (2019), docs/edr-offaxis.md: from a delta-V
// measured at a recorder away from the CG to the CG delta-V, the PDOF, the yaw-rate change,
// the effective-mass factors and the closing speed; and where it breaks (the R0 line, the
// R0 point, the zero corridors and zero box). Planar, instantaneous-collision limit, SI,
// each vehicle in its own SAE frame from its CG. The chain is inline and allocation-free:
// the Monte Carlo and the position maps run it millions of times.

#include "edr/vec2.h"

#include <array>
#include <cmath>
#include <optional>
#include <string>

namespace trajecta::core {

/// The forward map R (Delta v^A = R Delta v^CG) of a recorder at rA for an impulse at r.
struct OffAxisMatrix {
    double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
    double det = 1.0; ///< |R| = ad - bc = 1 + (r . rA) / k^2

    Vec2 apply(Vec2 v) const { return {a * v.x + b * v.y, c * v.x + d * v.y}; }
    /// R^-1 v; only meaningful while det != 0 (see EdrStatus::OnR0Line).
    Vec2 solve(Vec2 v) const { return {(d * v.x - b * v.y) / det, (-c * v.x + a * v.y) / det}; }
};

/// r: impulse centroid, rA: recorder, k2: squared yaw radius of gyration (all from the CG).
inline OffAxisMatrix offAxisMatrix(Vec2 r, Vec2 rA, double k2)
{
    OffAxisMatrix R;
    const double inv = 1.0 / k2;
    R.a = 1.0 + r.y * rA.y * inv;
    R.b = -r.x * rA.y * inv;
    R.c = -r.y * rA.x * inv;
    R.d = 1.0 + r.x * rA.x * inv;
    R.det = R.a * R.d - R.b * R.c;
    return R;
}

/// |R| below this is "on the R0 line": the correction is refused, not divided by ~0.
inline constexpr double kR0LineTolerance = 1e-9;
/// |R| below this gets a warning: errors in Delta v^A are amplified by 1/|R| > 2.
inline constexpr double kSmallDeterminant = 0.5;

/// Outcome of the chain for one set of inputs.
enum class EdrStatus {
    Ok,
    OnR0Line,   ///< |R| = 0: the recorder is on the R0 line, no correction exists
    ZeroDeltaV, ///< the CG delta-V is zero: no PDOF, no lever arm, no closing speed
    Sideswipe,  ///< the PDOF is perpendicular to the relative velocity: cos phi = 0
};

/// One-sentence explanation of a status, for reports and CLI errors.
std::string edrStatusMessage(EdrStatus s);

/// Inputs of the whole chain (SI). "Own" is the recorder's vehicle, "other" the partner.
struct EdrChainInput {
    Vec2 dvA;        ///< recorded delta-V, own vehicle axes
    Vec2 rA;         ///< recorder position
    Vec2 r;          ///< own impulse centroid
    double k2 = 1.0; ///< own k^2 = I / m
    double m = 1.0;  ///< own mass
    Vec2 rOther;     ///< partner's impulse centroid, in its frame
    double k2Other = 1.0;
    double mOther = 1.0;
    double theta2 = 0.0;      ///< heading of vehicle 2 relative to vehicle 1
    double restitution = 0.0; ///< epsilon along the PDOF
    int ownVehicle = 1;       ///< 1: the recorder is in vehicle 1; 2: in vehicle 2
};

/// Everything the chain produces. Arrays are indexed by vehicle (0: vehicle 1, 1: vehicle 2),
/// each vehicle's values in its own frame.
struct EdrChainResult {
    EdrStatus status = EdrStatus::Ok;
    OffAxisMatrix R;
    std::array<Vec2, 2> dvCg{};    ///< CG delta-V of each vehicle, its own frame
    Vec2 dvOtherInOwnAxes;         ///< partner's CG delta-V in the recorder vehicle's frame
    std::array<double, 2> dw{};    ///< yaw-rate change, rad/s
    std::array<double, 2> h{};     ///< signed lever arm of the impulse about the CG, m
    std::array<double, 2> gamma{}; ///< effective-mass factor k^2 / (k^2 + h^2)
    double pdof = 0.0;             ///< direction of the own CG delta-V in the own frame, rad
    double closingPdof = 0.0;      ///< closing speed component along the PDOF, m/s
    double cosPhi = 0.0;           ///< PDOF . (pre-impact relative velocity direction)
    double closingSpeed = 0.0;     ///< m/s
};

/// Closing speed along the PDOF from both CG delta-V magnitudes (docs/edr-offaxis.md).
inline double closingPdofFromTwo(double dv1, double gamma1, double dv2, double gamma2,
                                 double restitution)
{
    return (dv1 / gamma1 + dv2 / gamma2) / (1.0 + restitution);
}

/// Closing speed along the PDOF from one delta-V and momentum (Newton's third law).
inline double closingPdofFromOne(double dv1, double m1, double gamma1, double m2, double gamma2,
                                 double restitution)
{
    return m1 * dv1 * (1.0 / (gamma1 * m1) + 1.0 / (gamma2 * m2)) / (1.0 + restitution);
}

/// The whole chain: R, its inverse, CG delta-V, yaw-rate changes, the partner's delta-V by
/// momentum, lever arms, gammas, the PDOF closing component and the closing speed (dividing
/// by |cos phi| with the relative velocity along vehicle 2's heading, vehicle 1 stationary).
/// Fills `out` as far as the status allows and returns the status.
[[gnu::always_inline]] inline EdrStatus solveEdrChain(const EdrChainInput& in, EdrChainResult& out)
{
    out.R = offAxisMatrix(in.r, in.rA, in.k2);
    if (std::abs(out.R.det) < kR0LineTolerance)
        return out.status = EdrStatus::OnR0Line;
    const OffAxisMatrix& R = out.R;
    const double invDet = 1.0 / R.det;
    const Vec2 dv{(R.d * in.dvA.x - R.b * in.dvA.y) * invDet,
                  (-R.c * in.dvA.x + R.a * in.dvA.y) * invDet};
    const double dvNorm = std::sqrt(dv.x * dv.x + dv.y * dv.y);
    const double torque = cross(in.r, dv);
    const int own = in.ownVehicle == 2 ? 1 : 0;
    const int other = 1 - own;
    out.dvCg[own] = dv;
    out.dw[own] = torque / in.k2;
    // Newton's third law: m_own dv_own = -m_other dv_other, then into the partner's frame.
    const double ratio = -in.m / in.mOther;
    const Vec2 dvo{ratio * dv.x, ratio * dv.y};
    out.dvOtherInOwnAxes = dvo;
    const double c = std::cos(in.theta2), s = std::sin(in.theta2);
    const Vec2 dvoFrame = own == 0 ? Vec2{c * dvo.x + s * dvo.y, -s * dvo.x + c * dvo.y}
                                   : Vec2{c * dvo.x - s * dvo.y, s * dvo.x + c * dvo.y};
    out.dvCg[other] = dvoFrame;
    const double torqueOther = cross(in.rOther, dvoFrame);
    out.dw[other] = torqueOther / in.k2Other;
    out.pdof = std::atan2(dv.y, dv.x);
    if (dvNorm == 0.0) {
        out.h = {0.0, 0.0};
        out.gamma = {1.0, 1.0};
        out.closingPdof = out.cosPhi = out.closingSpeed = 0.0;
        return out.status = EdrStatus::ZeroDeltaV;
    }
    const double dvoNorm = -ratio * dvNorm;
    out.h[own] = torque / dvNorm;
    out.h[other] = torqueOther / dvoNorm;
    out.gamma[own] = in.k2 / (in.k2 + out.h[own] * out.h[own]);
    out.gamma[other] = in.k2Other / (in.k2Other + out.h[other] * out.h[other]);
    out.closingPdof = closingPdofFromOne(dvNorm, in.m, out.gamma[own], in.mOther, out.gamma[other],
                                         in.restitution);
    // The PDOF in vehicle 1's frame against the direction opposite vehicle 2's velocity.
    const Vec2 dv1 = own == 0 ? dv : Vec2{dvoFrame.x, dvoFrame.y};
    const double dv1Norm = own == 0 ? dvNorm : dvoNorm;
    out.cosPhi = (-c * dv1.x - s * dv1.y) / dv1Norm;
    if (std::abs(out.cosPhi) < 1e-9) {
        out.closingSpeed = 0.0;
        return out.status = EdrStatus::Sideswipe;
    }
    out.closingSpeed = out.closingPdof / std::abs(out.cosPhi);
    return out.status = EdrStatus::Ok;
}

/// The R0 line of a vehicle for an impulse at r: points rA with r . rA = -k^2, a line
/// perpendicular to r at distance k^2/|r| from the CG, away from the impulse.
struct EdrR0Line {
    bool exists = false; ///< false when r = 0 (|R| = 1 everywhere)
    Vec2 foot;           ///< the point of the line nearest the CG
    Vec2 direction;      ///< unit vector along the line
};
EdrR0Line r0Line(Vec2 r, double k2);
/// The two ends of the R0 line inside a box [xMin, xMax] x [yMin, yMax] (the outline); when
/// the line misses the box, the foot -+ half the box diagonal.
std::array<Vec2, 2> clipR0Line(const EdrR0Line& line, double xMin, double xMax, double yMin,
                               double yMax);

/// The R0 point (post-impact instantaneous centre of rotation): (-dv_y/dw, dv_x/dw); none
/// when dw = 0 (pure translation).
std::optional<Vec2> r0Point(Vec2 dvCg, double dw);

/// The zero corridors at a threshold: the band of r_x^A where Delta v_y^A is below the
/// threshold (the y zero corridor) and of r_y^A where Delta v_x^A is (the x zero corridor);
/// the zero box is their product.
struct EdrZeroCorridors {
    double rxLo = 0.0, rxHi = 0.0; ///< y zero corridor: range of r_x^A
    double ryLo = 0.0, ryHi = 0.0; ///< x zero corridor: range of r_y^A
    bool contains(Vec2 rA) const
    {
        return rA.x >= rxLo && rA.x <= rxHi && rA.y >= ryLo && rA.y <= ryHi;
    }
};
/// None when dw = 0 (the corridors are then the whole plane or empty).
std::optional<EdrZeroCorridors> zeroCorridors(Vec2 dvCg, double dw, double threshold);

} // namespace trajecta::core
