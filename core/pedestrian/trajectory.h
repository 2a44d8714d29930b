// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Where the pedestrian's centre of gravity and the vehicle's front are at each moment of a
// Han-Brach case (contact, parabolic flight, ground impact, slide, rest), and throw
// distance against impact speed for the plots. Plain SI, no Qt: the GUI's scene diagram and
// plots, the report and the tests draw from the same numbers.

#include "pedestrian/model.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace trajecta::core {

/// Phase of the pedestrian's motion.
enum class PedestrianPhase { Contact, Flight, Slide, Rest };

/// Position in road axes: x along the road from the point of first contact (m), y normal
/// to the road surface (m).
struct TrajectoryPoint {
    double t = 0.0; ///< time from first contact, s
    double x = 0.0;
    double y = 0.0;
    PedestrianPhase phase = PedestrianPhase::Contact;
};

/// Pedestrian CG at time t. The model does not describe the CG path during contact: it is
/// drawn at launch height h, moving x_L uniformly over tau0. Flight is the model's parabola,
/// the slide its uniform deceleration; before t = 0 and after tau_p the CG is at rest.
TrajectoryPoint pedestrianAt(const PedestrianInputs& in, const PedestrianOutputs& out,
                             ImpactType type, double t);

/// Vehicle front position along the road at time t (m from first contact): deceleration
/// a0 over s0, constant v''_c0 over s1, then braking at a2 to rest. Zero for the rider
/// vault, whose vehicle the model ignores.
double vehicleFrontAt(const PedestrianInputs& in, const PedestrianOutputs& out, ImpactType type,
                      double t);

/// The pedestrian CG path sampled through every phase (at least `samples` points, the
/// phase boundaries always included), for diagrams and time plots.
std::vector<TrajectoryPoint> pedestrianPath(const PedestrianInputs& in,
                                            const PedestrianOutputs& out, ImpactType type,
                                            int samples = 120);

/// One uncertain input for a band: which input and its uniform/normal description.
struct UncertainInput {
    double PedestrianInputs::*member = nullptr;
    double lo = 0.0;   ///< lower end of the uniform support (SI)
    double hi = 0.0;   ///< upper end (SI)
    double sd = 0.0;   ///< > 0: normal with this standard deviation around `mean`
    double mean = 0.0; ///< best estimate (SI)
};

/// Throw distance against impact speed with its uncertainty band.
struct ThrowBand {
    std::vector<double> speed; ///< vc0, m/s
    std::vector<double> sp;    ///< s_p at the best-estimate inputs, m (NaN where invalid)
    std::vector<double> lo;    ///< 5th percentile of s_p over the uncertain inputs, m
    std::vector<double> hi;    ///< 95th percentile, m
};

/// s_p(vc0) on `points` speeds from vMin to vMax (m/s) at the inputs `in`; with uncertain
/// inputs, the 5-95 % band of s_p from `samples` Monte Carlo draws (the same draws at every
/// speed, fixed `seed`, so the band is smooth and reproducible). Without uncertain inputs
/// lo = hi = sp.
ThrowBand throwDistanceBand(const PedestrianInputs& in, ImpactType type, double vMin, double vMax,
                            int points, const std::vector<UncertainInput>& uncertain = {},
                            int samples = 200, std::uint64_t seed = 20170);

} // namespace trajecta::core
