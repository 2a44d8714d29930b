// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Inverse problems of the Han-Brach model (docs/pedestrian-throw.md, "Inverse problems users
// solve"): one unknown input that makes one output equal a target, the point of impact
// from an EDR speed, and the skid-to-impact speed of a vaulted rider's motorcycle.
//
// The solve is a bracketed, robust root search: the bracket is restricted to where the
// model is defined (the vehicle must not stop before separation), scanned on a grid to
// find every sign change, and each change refined with Brent's method. No root, or more
// than one, is reported as such, never guessed.

#include "diagnostics/diagnostic.h"
#include "pedestrian/model.h"

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// One unknown input from one target output.
struct PedestrianSolveProblem {
    ImpactType type = ImpactType::Wrap;
    PedestrianInputs inputs;     ///< SI; the unknown's value is ignored
    std::string unknown = "vc0"; ///< input name ("vc0", "fp", "s0", ...)
    std::string target;          ///< output name ("sp", "d", "R", "s", "tp", ...)
    double targetSI = 0.0;
    /// Search range of the unknown (SI); absent: defaultSolveBracket(unknown).
    std::optional<std::pair<double, double>> bracket;
    /// `input = source` ties applied after setting the unknown (a2 = a0 when a0 is solved).
    std::vector<std::pair<std::string, std::string>> ties;
    int gridPoints = 400; ///< scan points over the bracket
    /// Units of the numbers written into the deprecated `message` and `notes` (the results
    /// and the diagnostics stay SI).
    UnitSystem units = UnitSystem::SI;
};

struct PedestrianSolveResult {
    enum class Status {
        Ok,
        NoRoot,        ///< the target is not reached inside the (feasible) bracket
        MultipleRoots, ///< several inputs give the target; all are listed in `roots`
        Infeasible,    ///< the model is undefined over the whole bracket
    };
    Status status = Status::Ok;
    /// For every status but Ok: what happened, with the numbers as quantity arguments
    /// (Warning "pedestrian.solve.no_root", ".multiple_roots", ".infeasible", ...).
    std::optional<Diagnostic> statusDiagnostic;
    std::string message; ///< deprecated: the English text of `statusDiagnostic` in `units`
    double value = std::numeric_limits<double>::quiet_NaN(); ///< the unknown, SI (Ok only)
    std::vector<double> roots;                               ///< every root found (one when Ok)
    PedestrianInputs inputs;                                 ///< at the solution (Ok only)
    PedestrianOutputs outputs;                               ///< at the solution (Ok only)
    std::pair<double, double> bracketUsed{0.0, 0.0};         ///< the feasible part searched, SI
    /// Range of the target output over the feasible bracket (to say how far off it is).
    double targetMin = std::numeric_limits<double>::quiet_NaN();
    double targetMax = std::numeric_limits<double>::quiet_NaN();
    /// How the bracket was restricted (Note "pedestrian.solve.clipped", ".feasible_part", ...).
    Diagnostics diagnostics;
    std::vector<std::string> notes; ///< deprecated: the English text of `diagnostics` in `units`
};

/// Default search range of an unknown, SI, from the rule table (vc0: 0.5-100 m/s; fp, mu:
/// 0.05-2; a0, a2: 0.01-1.5; s0, s1, xL: 0-30 m; h: 0-3 m; theta: -30..60 deg; alpha:
/// 0.5-2; m, mp). Throws ReconstructionError for an input without a sensible default.
std::pair<double, double> defaultSolveBracket(const std::string& unknown);

/// Problems that make solvePedestrian refuse a solve (unknown names, an unknown the impact
/// type fixes, no default bracket, lo >= hi, a target the impact type does not compute, a
/// tie onto itself): Error diagnostics located in the case file ("/pedestrian/solve/unknown").
Diagnostics checkSolveProblem(const PedestrianSolveProblem& problem);

/// Runs the solve. Throws ReconstructionError for a badly posed problem (the first of
/// checkSolveProblem()) and ModelError for an impossible input other than the unknown.
PedestrianSolveResult solvePedestrian(const PedestrianSolveProblem& problem);

/// Fast monotone solve for Monte Carlo: finds `x` in [lo, hi] with out.*output(x) = target
/// by Brent's method, assuming one sign change (true for s_p(vc0) and most pairs). No
/// allocation. Returns false when the target is not bracketed or the model fails at an
/// end. `in` is modified (the unknown is left at the root); `a2FollowsA0` re-applies the
/// tie a2 = a0 when the unknown is a0.
bool solveMonotone(PedestrianInputs& in, ImpactType type, double PedestrianInputs::*unknown,
                   double PedestrianOutputs::*output, double target, double lo, double hi,
                   double& root, PedestrianOutputs& out, bool a2FollowsA0 = false) noexcept;

/// An input that follows another in every evaluation of a solve: input = factor * source.
struct SolveTie {
    double PedestrianInputs::*input = nullptr;
    double PedestrianInputs::*source = nullptr;
    double factor = 1.0;
};

/// solveMonotone with `ties` re-applied in order, then the impact type's fixed values,
/// whenever the unknown changes: a tied Monte Carlo sample (mu = fp while fp is solved for)
/// then solves the same problem as solvePedestrian.
bool solveMonotone(PedestrianInputs& in, ImpactType type, double PedestrianInputs::*unknown,
                   double PedestrianOutputs::*output, double target, double lo, double hi,
                   double& root, PedestrianOutputs& out, std::span<const SolveTie> ties) noexcept;

/// Smallest vc0 for which the vehicle reaches separation: sqrt(2 a0 g s0) (SI).
double minimumSeparationSpeed(const PedestrianInputs& in) noexcept;

/// Point of impact from an EDR speed: with vc0 known the model's s_p and s_c place the
/// impact and the vehicle's rest along the road from the pedestrian's rest position.
struct PointOfImpactResult {
    double sp = 0.0;          ///< throw distance at the EDR speed, m
    double sc = 0.0;          ///< vehicle travel to rest, m
    double impact = 0.0;      ///< impact position = pedestrian rest - s_p, m
    double vehicleRest = 0.0; ///< vehicle rest = impact + s_c, m
    double pedestrianRest = 0.0;
    PedestrianOutputs outputs;
};

/// Throws ModelError for invalid inputs (as evaluatePedestrianChecked).
PointOfImpactResult pointOfImpact(const PedestrianInputs& in, ImpactType type,
                                  double pedestrianRest);

/// Vehicle delta-V implied by momentum conservation in the collision:
/// v * mp / (m + mp) (m: vehicle and occupants, mp: pedestrian), SI.
double momentumDeltaV(double v, double m, double mp) noexcept;

/// Comparison of the momentum delta-V with a recorded (EDR) one.
struct DeltaVCheck {
    double implied = 0.0;    ///< v mp / (m + mp), m/s
    double recorded = 0.0;   ///< m/s
    double difference = 0.0; ///< implied - recorded, m/s
    double relative = 0.0;   ///< difference / recorded
};
DeltaVCheck checkDeltaV(double v, double m, double mp, double recorded) noexcept;

/// Skid-to-impact: speed at the start of a skid of length L at drag factor f that ends at
/// vImpact: v = sqrt(vImpact^2 + 2 f g L) (SI). Throws ReconstructionError for f < 0,
/// L < 0 or vImpact < 0.
double skidToImpactSpeed(double vImpact, double f, double L, double g = kStandardGravity);

} // namespace trajecta::core
