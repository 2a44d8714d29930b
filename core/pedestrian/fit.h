// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Bounded global least-squares fit of Han-Brach inputs to measured outputs (Brach,
// Fortenbaugh, Van Poppel, ARC-CSI 2017 validation; docs/pedestrian-throw.md, "Fitting to
// evidence"). The quality function is
//     Q = sum_i ( w_i * (u_i - u_i^data) )^2
// with distances in ft and times in s whatever units the case is shown in (so a metric and
// an imperial view give the same parameters and the same Q). Output limits (R inside a
// window read from video) are true inequality constraints of the search, never a term of Q.
// The search is global inside the bounds and deterministic: a fixed Halton set of starts,
// the best of them polished with NLopt (BOBYQA without limits, COBYLA with limits).

#include "diagnostics/diagnostic.h"
#include "pedestrian/model.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

/// A free input of the fit with its bounds (SI, as the input's dimension).
struct FitFreeInput {
    std::string name; ///< input name, as in pedestrianInputInfo() ("a0", "theta", ...)
    double lo = 0.0;  ///< lower bound, SI
    double hi = 0.0;  ///< upper bound, SI
};

/// `input = factor * source` at every evaluation (the published a2 = a0).
struct FitTie {
    std::string input;  ///< the tied input ("a2")
    std::string source; ///< the input it follows ("a0"), free or fixed
    double factor = 1.0;
};

/// One measured output. The weight multiplies the difference in ft (distances) or s
/// (times) before squaring; defaultFitWeight() gives the published defaults.
struct FitMeasurement {
    std::string output; ///< output name, as in pedestrianOutputInfo() ("sp", "tc", ...)
    double valueSI = 0.0;
    double weight = 1.0;
};

/// An output kept inside [lo, hi] (SI) as an inequality constraint of the search.
struct FitLimit {
    std::string output;
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
};

/// What to fit: the inputs (best estimates; free inputs start anywhere inside their
/// bounds), which of them are free, ties, the evidence and the output limits.
struct PedestrianFitProblem {
    ImpactType type = ImpactType::Wrap;
    PedestrianInputs inputs; ///< SI; applyImpactType() is applied by the fit
    std::vector<FitFreeInput> free;
    std::vector<FitTie> ties;
    std::vector<FitMeasurement> measured;
    std::vector<FitLimit> limits;
};

/// Search and determination settings. The defaults are what the CLI and GUI use.
struct PedestrianFitOptions {
    int samples = 0; ///< Halton points scanned before polishing; 0: 64 * free inputs
    int polish = 8;  ///< best distinct scan points polished locally
    int maxEvalsPerStart = 4000;
    double xtolRel = 1e-10; ///< relative step tolerance of the local polish
    /// Determination tolerance: a parameter is within its profile range while the best Q
    /// with it held there (the others re-fitted) stays <= Qmin + profileTolerance. With the
    /// default weights (1 per ft, 10 per s) 1.0 corresponds to one standard deviation for
    /// 1 ft / 0.1 s measurement errors.
    double profileTolerance = 1.0;
    int profilePoints = 21; ///< grid points per parameter profile (0: no profiles)
    /// A parameter whose profile range covers more than this fraction of its bounds is
    /// flagged as not determined by the data.
    double undeterminedFraction = 0.5;
    /// Progress in [0, 1]; return false to cancel. Called from the calling thread.
    std::function<bool(double fraction)> progress;
    const std::atomic<bool>* cancel = nullptr; ///< set to true from any thread to cancel
};

/// How well the data fix one free parameter.
struct FitParameterResult {
    std::string name;
    Dimension dimension = Dimension::None;
    double value = 0.0; ///< fitted, SI
    double lo = 0.0;    ///< bounds, SI
    double hi = 0.0;
    bool atBound = false; ///< the optimum sits on a bound (within 1e-6 of the width)
    /// Profile range: the values inside the bounds for which the re-fitted Q stays within
    /// profileTolerance of the minimum (NaN when profiles were not computed).
    double profileLo = std::numeric_limits<double>::quiet_NaN();
    double profileHi = std::numeric_limits<double>::quiet_NaN();
    /// Linearised standard error sqrt((J^T J)^-1)_kk from the weighted residuals (NaN
    /// where J^T J is singular: the data do not fix this direction).
    double stdError = std::numeric_limits<double>::quiet_NaN();
    bool determined = true;
    /// Why it is flagged (Warning "pedestrian.fit.undetermined" and the like, located at
    /// /pedestrian/fit/free/<name>); absent when determined.
    std::optional<Diagnostic> determination;
    std::string note; ///< deprecated: the English text of `determination` (SI)
    /// The profile itself, for plots: parameter values (SI, evenly over the bounds) and
    /// the re-fitted Q at each (inf where not reached: beyond the cut-off or infeasible).
    std::vector<double> profileX;
    std::vector<double> profileQ;
};

/// One measured output at the fitted parameters.
struct FitResidual {
    std::string output;
    Dimension dimension = Dimension::None;
    double measured = 0.0; ///< SI
    double fitted = 0.0;   ///< SI
    double residual = 0.0; ///< fitted - measured, SI
    double weight = 1.0;
    double contribution = 0.0; ///< (w * residual in ft or s)^2, its part of Q
};

struct PedestrianFitResult {
    enum class Status {
        Ok,
        Cancelled,  ///< stopped by the callback; the best point so far is reported
        Infeasible, ///< no point inside the bounds satisfies the limits / the model
    };
    Status status = Status::Ok;
    /// Why the status is not Ok (Warning "pedestrian.fit.cancelled", ".infeasible", ...).
    std::optional<Diagnostic> statusDiagnostic;
    std::string message; ///< deprecated: the English text of `statusDiagnostic`
    double Q = std::numeric_limits<double>::quiet_NaN();
    PedestrianInputs inputs;                    ///< all inputs at the optimum (ties applied), SI
    PedestrianOutputs outputs;                  ///< all outputs at the optimum
    std::vector<FitParameterResult> parameters; ///< in the order of problem.free
    std::vector<FitResidual> residuals;         ///< in the order of problem.measured
    /// Correlation matrix of the free parameters (row-major, size free^2) from the
    /// pseudo-inverse of J^T J; entries of parameters along a null direction of J (not
    /// fixed by the data) are NaN; empty when no parameter has a standard error.
    std::vector<double> correlation;
    /// Condition number of J^T J in the unit-scaled parameters (inf when singular).
    double conditionNumber = std::numeric_limits<double>::infinity();
    bool limitsSatisfied = true;
    int evaluations = 0;
    /// Method notes (Note) and warnings (the rider vault's lower bound), located at
    /// /pedestrian/fit or the input they are about.
    Diagnostics diagnostics;
    std::vector<std::string> notes; ///< deprecated: the English text of `diagnostics` (SI)
};

/// Published default weight for an output (the rule table's): 1 for distances (per ft), 10
/// for times (per s), 1 for speeds (per ft/s). Throws ReconstructionError for an unknown
/// output.
double defaultFitWeight(const std::string& output);

/// Problems that make fitPedestrian refuse a fit (no free input, lo >= hi, an input the
/// impact type fixes, a tie onto itself, no measured output, an output the impact type does
/// not compute, a negative weight, limits with lo > hi): Error diagnostics located in the
/// case file ("/pedestrian/fit/free/fp", "/pedestrian/measured/sc"). Fast: no evaluation.
Diagnostics checkFitProblem(const PedestrianFitProblem& problem);

/// Q at the given inputs (ties and impact type applied by the caller); +inf when the model
/// fails there.
double fitQuality(const PedestrianFitProblem& problem, const PedestrianInputs& in);

/// Runs the fit. Throws ReconstructionError for a badly posed problem (the first of
/// checkFitProblem()).
PedestrianFitResult fitPedestrian(const PedestrianFitProblem& problem,
                                  const PedestrianFitOptions& options = {});

} // namespace trajecta::core
