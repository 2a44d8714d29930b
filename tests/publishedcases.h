// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The published ARC-CSI 2017 staged pedestrian tests S8, M6 and S2a as Han-Brach inputs
// (docs/pedestrian-throw.md, "Validation data"), written once in the paper's imperial units and
// converted through units.h. Shared by the tests and the benchmarks, so that every program
// that cites "S8" means the same numbers.
#pragma once

#include "pedestrian/model.h"
#include "units/quantity.h"
#include "units/units.h"

namespace trajecta::testing {

/// Han-Brach inputs in the paper's units: vc0 in ft/s, a0 (= a2) and fp in g, h, s1, xL and
/// s0 in ft, theta in deg, m and mp in slug. The road is level (phi = 0).
inline core::PedestrianInputs imperialInputs(double vc0, double a0, double fp, double h, double s1,
                                             double xL, double alpha, double thetaDeg, double mu,
                                             double m, double mp, double s0)
{
    core::PedestrianInputs in;
    in.vc0 = core::toSI(vc0, "ft/s");
    in.a0 = in.a2 = a0;
    in.fp = fp;
    in.h = core::toSI(h, "ft");
    in.s1 = core::toSI(s1, "ft");
    in.xL = core::toSI(xL, "ft");
    in.alpha = alpha;
    in.theta = core::toSI(thetaDeg, "deg");
    in.phi = 0.0;
    in.mu = mu;
    in.m = core::toSI(m, "slug");
    in.mp = core::toSI(mp, "slug");
    in.s0 = core::toSI(s0, "ft");
    return in;
}

/// Test S8 (wrap): s_p = 74.9 ft, s_c = 52.2 ft, tau_p = 2.867 s, tau_c = 2.067 s measured.
inline core::PedestrianInputs arcCsiS8()
{
    return imperialInputs(49.867, 0.719, 0.548, 3.5, 0, 5.0, 1.0, 15.996, 0.684, 86.871, 1.834,
                          7.0);
}

/// Test M6 (wrap): s_p = 57.1 ft, s_c = 51.7 ft, tau_p = 2.3 s, tau_c = 2.133 s measured.
inline core::PedestrianInputs arcCsiM6()
{
    return imperialInputs(46.2, 0.638, 0.664, 2.0, 0, 5.0, 1.0, 4.998, 0.592, 82.054, 0.684, 5.0);
}

/// Test S2a (forward projection, theta = 0): s_p = 69.1 ft, s_c = 37.1 ft, tau_p = 2.9 s,
/// tau_c = 1.778 s measured.
inline core::PedestrianInputs arcCsiS2a()
{
    return imperialInputs(41.844, 0.706, 0.486, 3.0, 0, 9.0, 1.281, 0.0, 0.786, 154.068, 4.6, 8.0);
}

/// An input known to +- pm, both in SI.
inline core::UncertainQuantity plusMinus(double value, double pm)
{
    core::UncertainQuantity q;
    q.value.si = value;
    q.distribution = core::Distribution::PlusMinus;
    q.pm.si = pm;
    return q;
}

/// An input with a normal distribution of standard deviation sd, both in SI.
inline core::UncertainQuantity normal(double value, double sd)
{
    core::UncertainQuantity q;
    q.value.si = value;
    q.distribution = core::Distribution::Normal;
    q.sd.si = sd;
    return q;
}

} // namespace trajecta::testing
