// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/rules.h"

#include <limits>
#include <stdexcept>

namespace trajecta::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<EdrInputRule, kEdrInputCount> makeRules()
{
    using D = Dimension;
    const SampleLimits none{};
    const SampleLimits positive = SampleLimits::above(0.0);
    const SampleLimits nonNegative = SampleLimits::closed(0.0, kInf);
    // clang-format off
    return {{
        {EdrInput::Mass, "weight", "the vehicle's weight", D::Mass, positive, true, std::nullopt, 0.0,
         "must be positive (over its whole uncertainty); expected a weight such as \"2832 lb\""},
        {EdrInput::Length, "length", "the overall length", D::Length, positive, true, std::nullopt, 0.0,
         "must be positive (over its whole uncertainty); expected the overall length such as \"190 in\""},
        {EdrInput::Wheelbase, "wheelbase", "the wheelbase", D::Length, positive, true, std::nullopt, 0.0,
         "must be positive (over its whole uncertainty); expected the wheelbase such as \"107 in\""},
        {EdrInput::Width, "width", "the overall width", D::Length, positive, true, std::nullopt, 0.0,
         "must be positive (over its whole uncertainty); expected the overall width such as \"69.4 in\""},
        {EdrInput::YawInertia, "yaw_inertia", "the yaw moment of inertia", D::MomentOfInertia, positive,
         true, std::nullopt, 0.0,
         "must be positive (over its whole uncertainty); expected a moment of inertia"},
        {EdrInput::AxleWeight, "axle_weights", "an axle weight", D::Mass, nonNegative, false, std::nullopt,
         0.0, "axle weights must be >= 0 with a positive sum"},
        {EdrInput::FrontToCg, "front_to_cg", "the front bumper to CG distance", D::Length, positive, false,
         std::nullopt, 0.0, "expected a distance between 0 and the length"},
        {EdrInput::Heading, "heading", "vehicle 2's heading relative to vehicle 1", D::Angle, none, false,
         std::nullopt, 0.0, ""},
        {EdrInput::ImpulseCentroid, "impulse_centroid", "the impulse centroid", D::Length, none, false,
         std::nullopt, 0.0, ""},
        {EdrInput::Restitution, "restitution", "the restitution", D::None, SampleLimits::closed(0.0, 1.0),
         false, 0.0, 0.0, "expected a restitution between 0 and 1"},
        {EdrInput::Position, "position", "the recorder position", D::Length, none, false, std::nullopt,
         0.0, ""},
        {EdrInput::MountingYaw, "yaw", "the recorder's mounting yaw", D::Angle, none, false, 0.0, 0.0,
         ""},
        {EdrInput::DeltaV, "dv", "the recorded delta-V", D::Speed, none, false, std::nullopt, 0.0, ""},
        // The recorder-accuracy corridor of GM module tests 2002-2009 (docs/edr-offaxis.md).
        {EdrInput::CorridorThreshold, "threshold", "the corridor threshold", D::Speed, positive, false,
         toSI(4.4, "kph"), 0.0, "expected a positive speed such as \"4.4 kph\""},
        {EdrInput::CorridorOffset, "offset", "the corridor offset", D::Speed, nonNegative, false,
         toSI(2.9, "kph"), 0.0, "expected a speed >= 0 such as \"2.9 kph\""},
        {EdrInput::CorridorLowerFactor, "lower_factor", "the corridor's lower factor", D::None,
         SampleLimits::closed(0.0, 1.0), false, 0.90, 0.0, "expected a number between 0 and 1"},
        {EdrInput::CorridorUpperFactor, "upper_factor", "the corridor's upper factor", D::None,
         SampleLimits::closed(1.0, 10.0), false, 1.17, 0.0, "expected a number between 1 and 10"},
        {EdrInput::MacInnisFactor, "", "the MacInnis yaw-inertia factor", D::None, positive, false, 1.0,
         kMacInnisScatter, ""},
        {EdrInput::Samples, "samples", "the Monte Carlo samples", D::None,
         SampleLimits::closed(1.0, double(kEdrMaxSamples)), false, 10000.0, 0.0,
         "expected a whole number of samples between 1 and 10000000"},
        {EdrInput::Seed, "seed", "the Monte Carlo seed", D::None,
         SampleLimits::closed(0.0, 9007199254740992.0), false, 1.0, 0.0,
         "expected a whole number between 0 and 2^53"},
        {EdrInput::Bins, "bins", "the histogram bins", D::None, SampleLimits::closed(1.0, 10000.0), false,
         40.0, 0.0, "expected a whole number between 1 and 10000"},
    }};
    // clang-format on
}

} // namespace

const std::array<EdrInputRule, kEdrInputCount>& edrInputRules()
{
    static const std::array<EdrInputRule, kEdrInputCount> rules = makeRules();
    return rules;
}

const EdrInputRule& edrInputRule(EdrInput input)
{
    return edrInputRules()[static_cast<std::size_t>(input)];
}

double edrDefault(EdrInput input)
{
    const EdrInputRule& r = edrInputRule(input);
    if (!r.fallback)
        throw std::logic_error(std::string("the EDR input '") + r.key + "' has no default");
    return *r.fallback;
}

} // namespace trajecta::core
