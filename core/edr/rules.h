// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The rule table of the EDR analysis's inputs (docs/edr-offaxis.md, docs/case-file-and-cli.md
// "EDR analysis"): for every input of the `edr` section its key, dimension, physical limits,
// published default and how the reader explains a value outside the limits. The case reader
// (casefile/edrsection.cpp) checks values against it, the Monte Carlo truncates its draws
// to the same limits (edr/analysis.cpp), and the published constants (the recorder corridor
// 4.4 kph / 2.9 kph / 0.90 / 1.17, the MacInnis factor 0.1478 with its 4.8 % scatter, the
// default restitution 0) are read from it by every other part of the engine.

#include "stats/sampling.h"
#include "units/units.h"

#include <array>
#include <cstddef>
#include <optional>

namespace trajecta::core {

/// An input of the `edr` section.
enum class EdrInput {
    Mass,                ///< vehicles/N/weight or mass
    Length,              ///< vehicles/N/length
    Wheelbase,           ///< vehicles/N/wheelbase
    Width,               ///< vehicles/N/width
    YawInertia,          ///< vehicles/N/yaw_inertia
    AxleWeight,          ///< vehicles/N/axle_weights/0 and /1
    FrontToCg,           ///< vehicles/N/front_to_cg
    Heading,             ///< vehicles/2/heading
    ImpulseCentroid,     ///< vehicles/N/impulse_centroid/0 and /1
    Restitution,         ///< restitution
    Position,            ///< recorders/N/position/0 and /1
    MountingYaw,         ///< recorders/N/mounting/yaw
    DeltaV,              ///< recorders/N/dv/0 and /1
    CorridorThreshold,   ///< corridor/threshold (and recorders/N/corridor/threshold)
    CorridorOffset,      ///< corridor/offset
    CorridorLowerFactor, ///< corridor/lower_factor
    CorridorUpperFactor, ///< corridor/upper_factor
    MacInnisFactor,      ///< the factor on MacInnis's yaw inertia (not in the file: its scatter)
    Samples,             ///< montecarlo/samples
    Seed,                ///< montecarlo/seed
    Bins,                ///< montecarlo/bins
    PulseTime,           ///< a time of a pulse table (recorders/N/pulse/time or its file)
};
inline constexpr std::size_t kEdrInputCount = 22;

/// One input's rule.
struct EdrInputRule {
    EdrInput input;
    const char* key;   ///< the key in its object ("weight", "threshold")
    const char* label; ///< "the vehicle's weight"
    Dimension dimension;
    /// Physical limits, SI: a value outside is refused by the reader, and Monte Carlo draws
    /// outside are redrawn.
    SampleLimits physical;
    /// The limits hold over the whole uncertainty (pm, range, rel; a normal's mean -+ 2 sd),
    /// not only the best estimate (a normal's tails are then truncated).
    bool wholeUncertainty;
    /// The value taken when the file leaves the input out, SI.
    std::optional<double> fallback;
    /// Relative scatter drawn uniformly around the value in the Monte Carlo (MacInnis).
    double scatter;
    /// The reader's explanation of a value outside the limits ("must be positive ...").
    const char* outside;
};

/// Every rule, in EdrInput order.
const std::array<EdrInputRule, kEdrInputCount>& edrInputRules();
/// The rule of one input.
const EdrInputRule& edrInputRule(EdrInput input);
/// The rule's fallback (the published default); the input must have one.
double edrDefault(EdrInput input);

/// MacInnis et al. (SAE 970951): yaw inertia I = 0.1478 m L WB, scattered +-4.8 % about it.
inline constexpr double kMacInnisCoefficient = 0.1478;
inline constexpr double kMacInnisScatter = 0.048;

/// The most Monte Carlo samples an EDR run keeps (5 outputs of 8 bytes each: 400 MB).
inline constexpr std::size_t kEdrMaxSamples = 10'000'000;

} // namespace trajecta::core
