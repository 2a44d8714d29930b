// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The pedestrian analysis of a case as typed results (docs/pedestrian-throw.md): the inputs
// used and where each came from, the forward outputs, the fit, the solve, the Type I checks,
// the impact point, the skid, the uncertainty, and every finding as a Diagnostic. Nothing
// here is text for a reader: output/pedestrianjson.h writes the `run` JSON from it, the GUI
// and the report show it in their own words and units.
//
// The analysis has two stages. The forward stage (inputs, forward outputs, their checks, and
// the validation of the fit, solve and impact-point requests) is fast and is what the GUI
// evaluates on every edit and what `trajecta-cli check` runs. The full analysis is the
// forward stage followed by the fit, the solve, Type I, impact point, skid and uncertainty,
// and the forward outputs then use the values the fit and the solve found for inputs the
// case leaves to them.

#include "diagnostics/diagnostic.h"
#include "pedestrian/case.h"
#include "pedestrian/fit.h"
#include "pedestrian/problems.h"
#include "pedestrian/rules.h"
#include "pedestrian/solve.h"
#include "pedestrian/typeone.h"
#include "pedestrian/uncertainty.h"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

/// Which stages of an analysis run.
enum class AnalysisStages {
    Forward, ///< inputs, forward outputs and every check of the case: fast (GUI live edits, check)
    Full,    ///< everything: fit, solve, Type I, impact point, skid, uncertainty (run, report)
};

/// How to analyse a case (pedestrian and EDR alike).
struct AnalysisOptions {
    AnalysisStages stages = AnalysisStages::Full;
    /// Monte Carlo samples; absent: the case's own setting (EDR `montecarlo.samples`) or
    /// kDefaultSamples. Given, it wins over the case.
    std::optional<std::size_t> samples;
    /// Monte Carlo seed, likewise (kDefaultSeed).
    std::optional<std::uint64_t> seed;
    unsigned threads = 0; ///< Monte Carlo threads; 0: the hardware's
    /// Overall progress in [0, 1]; return false to cancel. Called from the calling thread.
    std::function<bool(double fraction)> progress;
    const std::atomic<bool>* cancel = nullptr; ///< set from any thread to cancel

    static constexpr std::size_t kDefaultSamples = 10000;
    static constexpr std::uint64_t kDefaultSeed = 1;
};

/// Where an input value the analysis used came from.
enum class InputSource {
    Case,    ///< the case's `inputs`
    Default, ///< absent and optional: the rule table's default (g) or default tie (a2 = a0)
    Fixed,   ///< set by the impact type (rider vault: x_L = 0, alpha = 1, mu = f_p, s0 = s1 = 0)
    Ignored, ///< not used by the impact type (rider vault: a0, a2, m, mp); its value is 0
    Fit,     ///< absent from `inputs`; the fit's value (the fit frees it)
    Solve,   ///< absent from `inputs`; the solve's value (it is the solve's unknown)
    Tie,     ///< absent; follows a fitted or solved input through a tie
};

/// "case", "default", "fixed", "ignored", "fit", "solve", "tie".
const char* inputSourceName(InputSource s);

/// The fit a case asks for. `error` is set when the fit could not be posed or run (a bad
/// spec, impossible inputs); `result` is then absent.
struct PedestrianFitStage {
    std::optional<PedestrianFitProblem> problem;
    std::optional<PedestrianFitResult> result; ///< full analysis only
    std::optional<Diagnostic> error;
    /// Its findings in `run` order: the error, or the status, the parameters'
    /// determinations and the result's notes (all also in PedestrianAnalysis::diagnostics).
    Diagnostics diagnostics;
};

/// The solve a case asks for.
struct PedestrianSolveStage {
    std::optional<PedestrianSolveProblem> problem;
    std::optional<PedestrianSolveResult> result; ///< full analysis only
    std::optional<Diagnostic> error;
    /// The error, or the status and the bracket notes (Warning when the bracket is the
    /// user's: restricting it is worth a warning, restricting the default one a note).
    Diagnostics diagnostics;
};

/// Type I checks at one throw distance.
struct PedestrianTypeOneStage {
    enum class Source { Measured, SolveTarget, Model };
    double sp = 0.0; ///< the throw distance used, m
    Source source = Source::Measured;
    TypeOneParameters parameters; ///< mu = f_p, H = -h, g
    std::vector<TypeOneResult> checks;
    /// The Han-Brach impact speed to compare with: the solve's vc0, else the case's vc0.
    std::optional<double> hanBrachVc0;
    Diagnostics notes; ///< method notes (Note)
};

/// "measured", "solve target", "model at the best estimates".
const char* typeOneSourceName(PedestrianTypeOneStage::Source s);

/// Where the impact speed of the impact-point and skid analyses came from.
enum class ImpactSpeedSource { Inputs, Fit, Solve };
const char* impactSpeedSourceName(ImpactSpeedSource s); ///< "inputs", "fit", "solve"

/// The point of impact from an EDR speed (`impact_point`).
struct PedestrianImpactPointStage {
    std::optional<PedestrianInputs> inputs; ///< the inputs it used (vc0 from `source`)
    ImpactSpeedSource source = ImpactSpeedSource::Inputs;
    std::optional<PointOfImpactResult> result;
    std::optional<double> momentumDeltaV; ///< vc0 mp / (m + mp), m/s (vehicle models only)
    std::optional<DeltaVCheck> deltaV;    ///< against `recorded_dv`, when given
    std::optional<Diagnostic> error;
    Diagnostics notes; ///< method notes (Note)
};

/// The skid that ends at the impact (`skid`).
struct PedestrianSkidStage {
    double length = 0.0;      ///< the skid's length L, m
    double f = 0.0;           ///< its drag factor
    double impactSpeed = 0.0; ///< m/s
    ImpactSpeedSource source = ImpactSpeedSource::Inputs;
    std::optional<double> speed; ///< at the start of the skid, m/s
    bool lowerBound = false;     ///< rider vault: the impact speed is a lower bound
    std::optional<Diagnostic> error;
    Diagnostics notes; ///< method notes (Note)
};

/// The uncertainty analysis (when an input or the solve's target is uncertain).
struct PedestrianUncertaintyStage {
    std::optional<PedestrianUncertaintyProblem> problem;
    std::optional<TornadoResult> tornado;
    std::optional<MonteCarloResult> montecarlo;
    std::optional<Diagnostic> error;
    /// The error, or the Monte Carlo's status and samples outside the domain (Warning).
    Diagnostics diagnostics;
};

/// Everything the pedestrian analysis of a case found.
struct PedestrianAnalysis {
    ImpactType impact = ImpactType::Wrap;
    AnalysisStages stages = AnalysisStages::Full;
    /// The inputs the forward outputs use (SI), after defaults, fixed values and the values
    /// the fit and solve found; absent when an input the case leaves to the fit or the
    /// solve has no value, or a required input is missing.
    std::optional<PedestrianInputs> inputs;
    /// Where each input came from, by pedestrianInputRules() index.
    std::array<InputSource, kPedestrianInputCount> inputSources{};
    /// The forward outputs; absent when the inputs are impossible or absent.
    std::optional<PedestrianOutputs> outputs;
    std::optional<PedestrianFitStage> fit;
    std::optional<PedestrianSolveStage> solve;
    std::optional<PedestrianTypeOneStage> typeOne;
    std::optional<PedestrianImpactPointStage> impactPoint;
    std::optional<PedestrianSkidStage> skid;
    std::optional<PedestrianUncertaintyStage> uncertainty;
    /// The forward stage's findings: missing or impossible inputs (Error), inputs outside
    /// the validation ranges, a ground impact that stops the pedestrian, evidence the model
    /// misses by more than 10 % (Warning), where absent inputs came from and method notes
    /// (Note), negative measured distances (Error).
    Diagnostics forward;
    /// Every finding, in the order of the `run` output: the forward stage's, then the
    /// fit's, the solve's, the uncertainty's, the impact point's and the skid's.
    Diagnostics diagnostics;
    bool cancelled = false; ///< the progress callback or the cancel flag stopped it

    /// The source of input `name` (Case for an unknown name).
    InputSource inputSource(std::string_view name) const;
    /// True when a diagnostic is an Error (exit status 3).
    bool hasErrors() const { return hasError(diagnostics); }
};

/// Analyses the pedestrian section of a case. Never throws for case content: impossible
/// inputs and badly posed requests become Error diagnostics located in the case file.
PedestrianAnalysis analysePedestrian(const PedestrianCase& pc, const AnalysisOptions& options = {});

} // namespace trajecta::core
