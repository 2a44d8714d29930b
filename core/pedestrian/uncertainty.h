// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Uncertainty of a pedestrian reconstruction: a one-at-a-time high/low table (tornado) and
// a Monte Carlo over every input that carries an uncertainty, through the forward model or
// through a solve (e.g. the impact speed from a throw distance, per sample).
//
// Monte Carlo is seeded and reproducible whatever the number of threads and the standard
// library: the samples are split into fixed chunks, chunk k draws from the shared
// generator's stream (seed, k) (stats/random.h) with the shared distributions
// (stats/sampling.h), and results are stored by sample index before the statistics are
// taken. Percentiles follow the shared rule (stats/percentile.h). Ties (mu = fp, a2 = a0)
// are applied to every sample and, in a solve, at every step of its root search; a tied
// input's own uncertainty does not enter.

#include "pedestrian/model.h"
#include "stats/sampling.h"
#include "units/quantity.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// The quantity whose uncertainty is wanted: a forward output, or the unknown of a solve.
struct UncertaintyTarget {
    /// Forward: output name ("sp", "d", ...). Solve: leave empty and fill `solve*`.
    std::string output;
    bool solve = false;
    std::string unknown = "vc0";   ///< solve: the input solved for
    std::string target;            ///< solve: the output that must equal targetValue ("sp")
    UncertainQuantity targetValue; ///< solve: the measured target (may be uncertain), SI
    /// Solve: search range of the unknown, SI (absent: defaultSolveBracket).
    std::optional<std::pair<double, double>> bracket;
};

/// Inputs with their uncertainties (as in the case file). Inputs absent from `uncertain`
/// are taken from `inputs` unchanged.
struct PedestrianUncertaintyProblem {
    ImpactType type = ImpactType::Wrap;
    PedestrianInputs inputs;                            ///< best estimates, SI
    std::map<std::string, UncertainQuantity> uncertain; ///< input name -> distribution
    /// `input = source` ties re-applied to every sample and every step of its solve (a2 =
    /// a0, mu = fp).
    std::vector<std::pair<std::string, std::string>> ties;
    UncertaintyTarget quantity;
};

/// One row of the tornado: the quantity with one input at its low and at its high end
/// (UncertainQuantity::lowerSI/upperSI), all others at their best estimates.
struct TornadoRow {
    std::string input;
    Dimension inputDimension = Dimension::None;
    double inputLow = 0.0, inputHigh = 0.0;                   ///< SI
    double atLow = std::numeric_limits<double>::quiet_NaN();  ///< SI; NaN when undefined
    double atHigh = std::numeric_limits<double>::quiet_NaN(); ///< SI; NaN when undefined
    double swing = 0.0; ///< |atHigh - atLow| (where both are defined)
    std::string note;   ///< why an end is undefined
};

struct TornadoResult {
    std::string quantity; ///< output or unknown name
    Dimension dimension = Dimension::None;
    double best = std::numeric_limits<double>::quiet_NaN(); ///< at the best estimates, SI
    std::vector<TornadoRow> rows;                           ///< largest swing first
    std::vector<std::string> notes;
};

/// Throws ReconstructionError for a badly posed problem, ModelError when the best
/// estimates themselves are impossible.
TornadoResult pedestrianTornado(const PedestrianUncertaintyProblem& problem);

struct MonteCarloOptions {
    std::size_t samples = 10000;
    std::uint64_t seed = 1;
    unsigned threads = 0;         ///< 0: std::thread::hardware_concurrency()
    std::size_t chunkSize = 2048; ///< fixed, so results do not depend on the thread count
    int bins = 30;                ///< histogram bins between min and max
    bool keepSamples = false;     ///< return every valid value, sorted (for plots)
    int maxRedraws = kMaxRedraws; ///< per sample, redraws of a value outside physical limits
    std::function<bool(double fraction)> progress; ///< called from the calling thread
    const std::atomic<bool>* cancel = nullptr;
};

/// A percentile with its sampling error: a distribution-free 95 % confidence interval
/// from the binomial distribution of order statistics.
struct Percentile {
    double p = 0.0; ///< 0.05, 0.5, 0.95
    double value = std::numeric_limits<double>::quiet_NaN();
    double ciLow = std::numeric_limits<double>::quiet_NaN();
    double ciHigh = std::numeric_limits<double>::quiet_NaN();
};

struct MonteCarloResult {
    enum class Status { Ok, Cancelled, NoValidSample };
    Status status = Status::Ok;
    std::string message;
    std::string quantity;
    Dimension dimension = Dimension::None;
    std::size_t requested = 0;
    std::size_t valid = 0;         ///< samples with a value
    std::size_t outsideDomain = 0; ///< samples where the model or the solve failed
    std::map<std::string, std::size_t> outsideReasons; ///< reason -> count
    std::size_t redraws = 0; ///< draws outside physical limits, redrawn (truncation)
    std::map<std::string, std::size_t> redrawsByInput;
    double best = std::numeric_limits<double>::quiet_NaN(); ///< at the best estimates, SI
    double mean = std::numeric_limits<double>::quiet_NaN();
    double sd = std::numeric_limits<double>::quiet_NaN();
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    Percentile p05, p50, p95;
    std::vector<double> binEdges;       ///< bins + 1 edges, SI
    std::vector<std::size_t> binCounts; ///< bins
    std::vector<double> samples;        ///< sorted valid values (SI) when keepSamples
    std::uint64_t seed = 0;
    unsigned threadsUsed = 0;
    std::vector<std::string> notes;
};

/// Runs the Monte Carlo. Throws ReconstructionError / ModelError like pedestrianTornado,
/// and ReconstructionError("samples") for fewer than 1 or more than 10 million samples.
MonteCarloResult pedestrianMonteCarlo(const PedestrianUncertaintyProblem& problem,
                                      const MonteCarloOptions& options = {});

/// Physical limits of an input, SI (e.g. h >= 0, fp > 0, theta in (-90, 90) deg): samples
/// outside are redrawn. `open` ends exclude the limit itself. The shared type of
/// stats/sampling.h.
using PhysicalLimits = SampleLimits;
PhysicalLimits physicalLimits(const std::string& input);

} // namespace trajecta::core
