// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A vehicle of an EDR delta-V analysis (docs/edr-offaxis.md): mass, yaw inertia (given, or
// MacInnis et al., SAE 970951), outline for maps and diagrams, impulse centroid and, for
// vehicle 2, its heading relative to vehicle 1. SI throughout (m, kg, kg*m^2, rad).

#include "edr/rules.h"
#include "edr/vec2.h"
#include "units/quantity.h"

#include <optional>
#include <string>

namespace trajecta::core {

/// Outline of a vehicle in its own frame, distances from the CG (m), SAE axes.
struct EdrOutline {
    double front = 0.0;     ///< CG to front bumper (> 0)
    double rear = 0.0;      ///< CG to rear bumper (> 0)
    double halfWidth = 0.0; ///< half the overall width, 0 when the width is unknown
    double frontAxle = 0.0; ///< x of the front axle (> 0)
    double rearAxle = 0.0;  ///< x of the rear axle (< 0)
};

/// One vehicle. Uncertain inputs keep their distribution for the Monte Carlo; the best
/// estimate is `.si()`.
struct EdrVehicle {
    /// MacInnis et al. (SAE 970951): I = 0.1478 m L WB, and the scatter of that fit (the
    /// rule table's constants, edr/rules.h).
    static constexpr double kMacInnisCoefficient = core::kMacInnisCoefficient;
    static constexpr double kMacInnisScatter = core::kMacInnisScatter;

    std::string name;
    UncertainQuantity mass;                      ///< kg
    bool massWrittenAsWeight = false;            ///< the file said "weight" (kept for writing)
    UncertainQuantity length;                    ///< overall length L, m
    UncertainQuantity wheelbase;                 ///< WB, m
    std::optional<UncertainQuantity> width;      ///< overall width, m (maps and diagrams)
    std::optional<UncertainQuantity> yawInertia; ///< measured I, kg*m^2; else MacInnis
    std::optional<Quantity> frontAxleWeight;     ///< axle loads (as masses), for the CG position
    std::optional<Quantity> rearAxleWeight;
    std::optional<Quantity> frontToCg;        ///< front bumper to CG, m, when measured
    UncertainQuantity impulseX, impulseY;     ///< impulse centroid r from the CG, m
    std::optional<UncertainQuantity> heading; ///< vehicle 2 only: heading relative to 1, rad

    /// True when the yaw inertia comes from the MacInnis fit (no measured value).
    bool usesMacInnis() const { return !yawInertia.has_value(); }
    /// Yaw inertia I (kg*m^2), best estimate.
    double yawInertiaSI() const;
    /// Squared yaw radius of gyration k^2 = I / m (m^2), best estimate. With MacInnis this is
    /// 0.1478 L WB, independent of the mass.
    double radiusOfGyrationSquared() const;
    /// Yaw inertia with its uncertainty: the measured value as written, or MacInnis with its
    /// +-4.8 % scatter as a uniform relative uncertainty.
    UncertainQuantity yawInertiaUncertain() const;
    /// Impulse centroid, best estimate.
    Vec2 impulseCentroid() const { return {impulseX.si(), impulseY.si()}; }
    /// Heading relative to vehicle 1 (rad), 0 when not given.
    double headingSI() const { return heading ? heading->si() : 0.0; }
    /// Outline from the CG. Front bumper to CG: measured, else from the axle weights with
    /// equal front and rear overhangs (L - WB)/2, else the CG at mid-length.
    EdrOutline outline() const;
};

} // namespace trajecta::core
