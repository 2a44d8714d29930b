// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/trajectory.h"

#include "stats/percentile.h"
#include "stats/random.h"
#include "stats/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajecta::core {

TrajectoryPoint pedestrianAt(const PedestrianInputs& inputs, const PedestrianOutputs& out,
                             ImpactType type, double t)
{
    const PedestrianInputs in = applyImpactType(inputs, type);
    const double g = in.g;
    const double cphi = std::cos(in.phi);
    const double sphi = std::sin(in.phi);
    TrajectoryPoint p;
    p.t = t;
    if (t <= out.t0) {
        const double f = out.t0 > 0.0 ? std::clamp(t / out.t0, 0.0, 1.0) : 1.0;
        p.x = in.xL * f;
        p.y = in.h;
        p.phase = PedestrianPhase::Contact;
        return p;
    }
    if (t <= out.tpI) {
        const double tf = t - out.t0;
        p.x = in.xL + out.vp0 * std::cos(in.theta) * tf - 0.5 * g * sphi * tf * tf;
        p.y = std::max(0.0, in.h + out.vp0 * std::sin(in.theta) * tf - 0.5 * g * cphi * tf * tf);
        p.phase = PedestrianPhase::Flight;
        return p;
    }
    const double decel = g * (in.fp * cphi + sphi);
    if (t <= out.tp && out.ts > 0.0) {
        const double ts = t - out.tpI;
        p.x = in.xL + out.R + out.vRx1 * ts - 0.5 * decel * ts * ts;
        p.y = 0.0;
        p.phase = PedestrianPhase::Slide;
        return p;
    }
    p.x = out.sp;
    p.y = 0.0;
    p.phase = PedestrianPhase::Rest;
    return p;
}

double vehicleFrontAt(const PedestrianInputs& inputs, const PedestrianOutputs& out, ImpactType type,
                      double t)
{
    if (type == ImpactType::RiderVault || t <= 0.0)
        return 0.0;
    const PedestrianInputs& in = inputs;
    const double g = in.g;
    if (t <= out.t0)
        return in.vc0 * t - 0.5 * in.a0 * g * t * t;
    if (t <= out.tc1)
        return in.s0 + out.vpp * (t - out.t0);
    if (t >= out.tc)
        return out.sc;
    const double tb = t - out.tc1;
    return in.s0 + in.s1 + out.vpp * tb - 0.5 * in.a2 * g * tb * tb;
}

std::vector<TrajectoryPoint> pedestrianPath(const PedestrianInputs& in,
                                            const PedestrianOutputs& out, ImpactType type,
                                            int samples)
{
    std::vector<TrajectoryPoint> path;
    samples = std::max(samples, 8);
    path.reserve(static_cast<size_t>(samples) + 4);
    // Flight gets most samples: it is the only curved part.
    const int contact = 2;
    const int slide = std::max(2, samples / 6);
    const int flight = std::max(4, samples - contact - slide);
    path.push_back(pedestrianAt(in, out, type, 0.0));
    path.push_back(pedestrianAt(in, out, type, out.t0));
    for (int i = 1; i <= flight; ++i)
        path.push_back(pedestrianAt(in, out, type, out.t0 + out.tR * i / flight));
    for (int i = 1; i <= slide; ++i) {
        TrajectoryPoint p = pedestrianAt(in, out, type, out.tpI + out.ts * i / slide);
        if (i == slide)
            p.phase = PedestrianPhase::Rest;
        path.push_back(p);
    }
    // Phase labels of boundary points: the launch point ends contact, landing ends flight.
    path[1].phase = PedestrianPhase::Contact;
    path[static_cast<size_t>(1 + flight)].phase = PedestrianPhase::Flight;
    return path;
}

namespace {

// The band's draws of the uncertain inputs, made once so that every speed uses the same:
// the shared generator's stream (seed, 0) and distributions (stats/random.h, sampling.h).
std::vector<PedestrianInputs> bandDraws(const PedestrianInputs& inputs, ImpactType type,
                                        const std::vector<UncertainInput>& uncertain, int samples,
                                        std::uint64_t seed)
{
    std::vector<PedestrianInputs> draws;
    if (uncertain.empty() || samples <= 0)
        return draws;
    std::vector<Sampler> samplers;
    for (const UncertainInput& u : uncertain)
        samplers.emplace_back(u.sd > 0.0 ? SampledValue::normal(u.mean, u.sd)
                                         : SampledValue::uniform(u.mean, u.lo, u.hi));
    RandomStream rng(seed, 0);
    draws.reserve(static_cast<size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        PedestrianInputs d = inputs;
        bool rejected = false; // no limits: every draw is kept
        for (std::size_t j = 0; j < uncertain.size(); ++j)
            d.*uncertain[j].member = samplers[j](rng, rejected);
        draws.push_back(applyImpactType(d, type));
    }
    return draws;
}

} // namespace

ThrowBand throwDistanceBand(const PedestrianInputs& inputs, ImpactType type, double vMin,
                            double vMax, int points, const std::vector<UncertainInput>& uncertain,
                            int samples, std::uint64_t seed)
{
    ThrowBand c;
    points = std::max(points, 2);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const PedestrianInputs best = applyImpactType(inputs, type);

    const std::vector<PedestrianInputs> draws = bandDraws(inputs, type, uncertain, samples, seed);

    std::vector<double> sps;
    sps.reserve(draws.size());
    PedestrianOutputs out;
    for (int i = 0; i < points; ++i) {
        const double v = vMin + (vMax - vMin) * i / (points - 1);
        PedestrianInputs in = best;
        in.vc0 = v;
        const double sp = evaluatePedestrian(in, type, out) == ModelStatus::Ok ? out.sp : nan;
        c.speed.push_back(v);
        c.sp.push_back(sp);
        if (draws.empty()) {
            c.lo.push_back(sp);
            c.hi.push_back(sp);
            continue;
        }
        sps.clear();
        for (PedestrianInputs d : draws) {
            d.vc0 = v;
            if (evaluatePedestrian(d, type, out) == ModelStatus::Ok && std::isfinite(out.sp))
                sps.push_back(out.sp);
        }
        if (sps.size() < 2) {
            c.lo.push_back(nan);
            c.hi.push_back(nan);
            continue;
        }
        // The shared percentile rule (stats/percentile.h), as every Monte Carlo summary.
        c.lo.push_back(selectPercentile(sps, 0.05));
        c.hi.push_back(selectPercentile(sps, 0.95));
    }
    return c;
}

} // namespace trajecta::core
