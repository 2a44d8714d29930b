// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/rules.h"

#include "diagnostics/diagnostic.h"

#include <numbers>
#include <stdexcept>

namespace trajecta::core {

namespace {

std::array<EdrInputRule, kEdrInputCount> makeRules()
{
    using D = Dimension;
    const SampleLimits positive = SampleLimits::above(0.0);
    // Physical limits: generous bounds that every road vehicle and recorder lies inside
    // (docs/case-file-and-cli.md "Limits"). They refuse a value no crash can have (a
    // 1e308 mph delta-V, a 1e-300 lb car) before it overflows a product in the correction.
    const SampleLimits mass = SampleLimits::closed(10.0, 100'000.0); // 10 kg to 100 t
    const SampleLimits axle = SampleLimits::closed(0.0, 100'000.0);  // 0 to 100 t
    const SampleLimits length = SampleLimits::closed(0.3, 30.0);     // m
    const SampleLimits width = SampleLimits::closed(0.3, 5.0);       // m
    const SampleLimits inertia = SampleLimits::closed(1.0, 2.0e7);   // kg m^2
    const SampleLimits offset = SampleLimits::closed(-50.0, 50.0);   // m from the CG
    const SampleLimits turn = SampleLimits::closed(-2.0 * std::numbers::pi,
                                                   2.0 * std::numbers::pi); // one turn either way
    // 100 m/s (224 mph, 360 kph): beyond any recorder's range (49 CFR 563 asks for
    // +-100 kph) and any road crash's delta-V.
    const SampleLimits dv = SampleLimits::closed(-100.0, 100.0);
    const SampleLimits corridorSpeed{0.0, 100.0, true, false};
    // clang-format off
    return {{
        {EdrInput::Mass, "weight", TRAJECTA_TRANSLATE_NOOP("Quantity", "the vehicle's weight"), D::Mass, mass, true, std::nullopt, 0.0,
         "must lie between 10 kg and 100 t (22 lb to 220,000 lb) over its whole uncertainty; expected a weight such as \"2832 lb\""},
        {EdrInput::Length, "length", TRAJECTA_TRANSLATE_NOOP("Quantity", "the overall length"), D::Length, length, true, std::nullopt, 0.0,
         "must lie between 0.3 m and 30 m (1 ft to 98 ft) over its whole uncertainty; expected the overall length such as \"190 in\""},
        {EdrInput::Wheelbase, "wheelbase", TRAJECTA_TRANSLATE_NOOP("Quantity", "the wheelbase"), D::Length, length, true, std::nullopt, 0.0,
         "must lie between 0.3 m and 30 m (1 ft to 98 ft) over its whole uncertainty; expected the wheelbase such as \"107 in\""},
        {EdrInput::Width, "width", TRAJECTA_TRANSLATE_NOOP("Quantity", "the overall width"), D::Length, width, true, std::nullopt, 0.0,
         "must lie between 0.3 m and 5 m (1 ft to 16 ft) over its whole uncertainty; expected the overall width such as \"69.4 in\""},
        {EdrInput::YawInertia, "yaw_inertia", TRAJECTA_TRANSLATE_NOOP("Quantity", "the yaw moment of inertia"), D::MomentOfInertia, inertia,
         true, std::nullopt, 0.0,
         "must lie between 1 and 2e7 kg m^2 over its whole uncertainty; expected a moment of inertia such as \"2500 kg m^2\""},
        {EdrInput::AxleWeight, "axle_weights", TRAJECTA_TRANSLATE_NOOP("Quantity", "an axle weight"), D::Mass, axle, false, std::nullopt,
         0.0, "axle weights must lie between 0 and 100 t (220,000 lb) with a positive sum"},
        {EdrInput::FrontToCg, "front_to_cg", TRAJECTA_TRANSLATE_NOOP("Quantity", "the front bumper to CG distance"), D::Length, positive, false,
         std::nullopt, 0.0, "expected a distance between 0 and the length"},
        {EdrInput::Heading, "heading", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle 2's heading relative to vehicle 1"), D::Angle, turn, false,
         std::nullopt, 0.0, "expected an angle between -360 deg and 360 deg such as \"-90 deg\""},
        {EdrInput::ImpulseCentroid, "impulse_centroid", TRAJECTA_TRANSLATE_NOOP("Quantity", "the impulse centroid"), D::Length, offset, false,
         std::nullopt, 0.0, "expected a distance from the CG between -50 m and 50 m (164 ft) such as \"-8.2 ft\""},
        {EdrInput::Restitution, "restitution", TRAJECTA_TRANSLATE_NOOP("Quantity", "the restitution"), D::None, SampleLimits::closed(0.0, 1.0),
         false, 0.0, 0.0, "expected a restitution between 0 and 1"},
        {EdrInput::Position, "position", TRAJECTA_TRANSLATE_NOOP("Quantity", "the recorder position"), D::Length, offset, false, std::nullopt,
         0.0, "expected a distance from the CG between -50 m and 50 m (164 ft) such as \"-7.80 ft\""},
        {EdrInput::MountingYaw, "yaw", TRAJECTA_TRANSLATE_NOOP("Quantity", "the recorder's mounting yaw"), D::Angle, turn, false, 0.0, 0.0,
         "expected an angle between -360 deg and 360 deg such as \"-90 deg\""},
        {EdrInput::DeltaV, "dv", TRAJECTA_TRANSLATE_NOOP("Quantity", "the recorded delta-V"), D::Speed, dv, false, std::nullopt, 0.0,
         "expected a delta-V between -100 m/s and 100 m/s (224 mph, 360 kph) such as \"-24.19 mph\""},
        // The recorder-accuracy corridor of GM module tests 2002-2009 (docs/edr-offaxis.md).
        {EdrInput::CorridorThreshold, "threshold", TRAJECTA_TRANSLATE_NOOP("Quantity", "the corridor threshold"), D::Speed, corridorSpeed, false,
         toSI(4.4, "kph"), 0.0, "expected a positive speed up to 100 m/s (224 mph) such as \"4.4 kph\""},
        {EdrInput::CorridorOffset, "offset", TRAJECTA_TRANSLATE_NOOP("Quantity", "the corridor offset"), D::Speed, SampleLimits::closed(0.0, 100.0), false,
         toSI(2.9, "kph"), 0.0, "expected a speed from 0 to 100 m/s (224 mph) such as \"2.9 kph\""},
        {EdrInput::CorridorLowerFactor, "lower_factor", TRAJECTA_TRANSLATE_NOOP("Quantity", "the corridor's lower factor"), D::None,
         SampleLimits::closed(0.0, 1.0), false, 0.90, 0.0, "expected a number between 0 and 1"},
        {EdrInput::CorridorUpperFactor, "upper_factor", TRAJECTA_TRANSLATE_NOOP("Quantity", "the corridor's upper factor"), D::None,
         SampleLimits::closed(1.0, 10.0), false, 1.17, 0.0, "expected a number between 1 and 10"},
        {EdrInput::MacInnisFactor, "", TRAJECTA_TRANSLATE_NOOP("Quantity", "the MacInnis yaw-inertia factor"), D::None, positive, false, 1.0,
         kMacInnisScatter, ""},
        {EdrInput::Samples, "samples", TRAJECTA_TRANSLATE_NOOP("Quantity", "the Monte Carlo samples"), D::None,
         SampleLimits::closed(1.0, double(kEdrMaxSamples)), false, 10000.0, 0.0,
         "expected a whole number of samples between 1 and 10000000"},
        {EdrInput::Seed, "seed", TRAJECTA_TRANSLATE_NOOP("Quantity", "the Monte Carlo seed"), D::None,
         SampleLimits::closed(0.0, 9007199254740992.0), false, 1.0, 0.0,
         "expected a whole number between 0 and 2^53"},
        {EdrInput::Bins, "bins", TRAJECTA_TRANSLATE_NOOP("Quantity", "the histogram bins"), D::None, SampleLimits::closed(1.0, 10000.0), false,
         40.0, 0.0, "expected a whole number between 1 and 10000"},
        // A crash pulse lasts some 100 to 300 ms; a recorder's window is a few seconds at most.
        {EdrInput::PulseTime, "time", TRAJECTA_TRANSLATE_NOOP("Quantity", "a pulse time"), D::Time, SampleLimits::closed(-10.0, 10.0), false,
         std::nullopt, 0.0, "expected a time between -10 s and 10 s from the event such as \"100 ms\""},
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
