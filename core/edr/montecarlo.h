// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Monte Carlo of the whole EDR chain (docs/edr-offaxis.md, "Uncertainty: Monte Carlo"): every
// uncertain input is drawn from its distribution (uniform for pm / range / rel, normal for
// sd), optionally the recorder's own accuracy corridor too, the chain is run per sample,
// selection cuts reject samples that other evidence rules out, and the outputs are
// summarised as best / min / max / p05 / p50 / p95 and histograms.
//
// Reproducible: the samples are cut into fixed chunks, chunk k drawing from the shared
// generator's stream (seed, k) (stats/random.h), so the result is the same for any number
// of threads and any standard library. Percentiles follow the shared rule of
// stats/percentile.h (the order statistic at round(p (n - 1))).

#include "edr/correction.h"
#include "edr/corridor.h"
#include "edr/rules.h"
#include "stats/sampling.h"
#include "units/quantity.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// A scalar input in sampling form (SI): the shared sampled value of stats/sampling.h
/// (constant, uniform or normal, truncated to its physical limits by redraw).
using EdrSampledValue = SampledValue;

/// A vehicle's sampled inputs. With MacInnis, k^2 = 0.1478 L WB f with f uniform on
/// 1 -+ scatter; with a measured inertia, k^2 = I / m.
struct EdrSampledVehicle {
    EdrSampledValue mass;
    bool macInnis = true;
    EdrSampledValue length, wheelbase, inertiaFactor; ///< MacInnis
    EdrSampledValue yawInertia;                       ///< measured
    EdrSampledValue impulseX, impulseY;
};

/// Bounds from other evidence (post-impact motion): a sample outside is rejected.
struct EdrSelectionCuts {
    std::optional<std::pair<double, double>> dv1Cg; ///< |Delta v_1^CG|, m/s
    std::optional<std::pair<double, double>> dw1;   ///< |Delta omega_1|, rad/s
    std::optional<std::pair<double, double>> dw2;   ///< |Delta omega_2|, rad/s
};

/// Inputs of one recorder's Monte Carlo.
struct EdrMonteCarloInput {
    int ownVehicle = 1;
    EdrSampledValue readingLongitudinal, readingLateral; ///< recorder axes, m/s
    EdrSampledValue mountingYaw;                         ///< rad
    bool mirrored = false;
    EdrSampledValue positionX, positionY;      ///< r^A, m
    std::array<EdrSampledVehicle, 2> vehicles; ///< index 0: vehicle 1
    EdrSampledValue theta2;                    ///< rad
    EdrSampledValue restitution;
    bool sampleCorridor = false; ///< draw the true reading uniformly inside the corridor
    EdrCorridorParameters corridor;
    EdrSelectionCuts cuts;
};

// kEdrMaxSamples, the most samples a run draws, is in the rule table (edr/rules.h).

/// Up to this many samples a run keeps the accepted samples in memory: dv_cg_x, dv_cg_y,
/// the closing speed and each output's provisional bin (34 bytes a sample: 36 MB here;
/// montecarlo.cpp, "Kept in memory"). Above it, memory stays bounded: nothing per sample
/// is kept, and the same summary (histograms, and the percentiles as the same exact order
/// statistics) is taken from the samples drawn again, chunk by chunk, in two or more passes
/// (montecarlo.cpp, "Above the in-memory limit").
inline constexpr std::size_t kEdrKeepLimit = std::size_t(1) << 20;
/// Above the in-memory limit, a percentile's samples are gathered once the histogram bin
/// that holds its rank has at most this many (2 MB); a fuller bin is divided again.
inline constexpr std::size_t kEdrGatherLimit = std::size_t(1) << 18;

struct EdrMonteCarloSettings {
    std::size_t samples = 100000;
    std::uint64_t seed = 1;
    unsigned threads = 0; ///< 0: all hardware threads
    int bins = 40;        ///< histogram bins
    /// Samples up to which the outputs are kept in memory (the default kEdrKeepLimit; a
    /// test lowers it to compare both ways of summarising).
    std::size_t keepLimit = kEdrKeepLimit;
    /// Above keepLimit: the most samples of a bin gathered for a percentile (the default
    /// kEdrGatherLimit; a test lowers it to make the bins divide again).
    std::size_t gatherLimit = kEdrGatherLimit;
    /// Which loop draws the samples. Auto: in blocks through the vectorised chain (its AVX2
    /// version where the processor has AVX2). When every input is a constant or a uniform
    /// inside its limits, a block's inputs are drawn as columns from its uniforms at once;
    /// a normal or a truncated input takes a varying count of random numbers, so its run
    /// draws the block's inputs sample by sample (in the reference's order) and then runs
    /// the blocked chain. Reference forces sample by sample throughout, Baseline the blocks
    /// without AVX2, Avx2 the blocks with AVX2 (Baseline without it), Avx512 the blocks with
    /// the chain on AVX-512's 32 registers (Avx2 without it; Auto's choice where it runs).
    /// Every loop gives the same bits: a test holds them to each other sample by sample.
    enum class Loop { Auto, Reference, Baseline, Avx2, Avx512 };
    Loop loop = Loop::Auto;
    /// Called from worker threads with the fraction done; return false to cancel.
    /// Must be thread-safe.
    std::function<bool(double)> progress;
};

/// A histogram over [lo, hi] with equal bins.
struct EdrHistogram {
    double lo = 0.0, hi = 0.0;
    std::vector<std::uint64_t> counts;
};

/// Summary of one output (SI).
struct EdrDistribution {
    double best = 0.0;
    double min = 0.0, max = 0.0;
    double p05 = 0.0, p50 = 0.0, p95 = 0.0;
    EdrHistogram histogram;
};

/// The outputs summarised, in this order.
enum class EdrOutput { DvCgX, DvCgY, DvCg, Pdof, ClosingSpeed };
inline constexpr int kEdrOutputCount = 5;
/// Output key in the run JSON ("dv_cg_x", ...).
const char* edrOutputKey(EdrOutput o);

struct EdrMonteCarloResult {
    std::size_t samples = 0;  ///< drawn
    std::size_t accepted = 0; ///< passed the chain and the cuts
    /// the chain refused (R0 line, zero delta-V, cos phi = 0), or a value had no draw
    /// inside its physical limits
    std::size_t failed = 0;
    std::size_t cut = 0; ///< rejected by the selection cuts
    bool cancelled = false;
    /// How many times the samples were drawn: 1 when kept in memory, 2 or more above
    /// keepLimit (the same numbers each time).
    std::size_t passes = 1;
    /// True when the samples were drawn in blocks through the vectorised chain
    /// (EdrMonteCarloSettings::loop); the numbers are the same either way.
    bool blocked = false;
    EdrChainResult bestChain; ///< the chain at the best-estimate inputs
    EdrStatus bestStatus = EdrStatus::Ok;
    std::array<EdrDistribution, kEdrOutputCount> outputs;
    const EdrDistribution& operator[](EdrOutput o) const { return outputs[int(o)]; }
};

/// Runs the Monte Carlo. Keeps its sample buffers between runs and recorders, so repeated
/// runs (a GUI slider, a benchmark, a case's recorders) do not allocate. Throws
/// std::invalid_argument for more than kEdrMaxSamples samples.
class EdrMonteCarlo {
public:
    EdrMonteCarloResult run(const EdrMonteCarloInput& input, const EdrMonteCarloSettings& s);

    /// Samples per chunk: fixed, so that results do not depend on the thread count.
    static constexpr std::size_t kChunk = 16384;

    /// The accepted samples' values of one output, in sample order, from the last run when
    /// it kept them in memory (at most keepLimit samples); empty otherwise.
    std::vector<double> keptSamples(EdrOutput o) const;

    /// The columns and counts kept between runs (montecarlo.cpp).
    struct Scratch;

private:
    struct FreeColumn {
        void operator()(void* p) const noexcept;
    };
    struct FreeScratch {
        void operator()(Scratch* p) const noexcept;
    };
    std::unique_ptr<Scratch, FreeScratch> m_scratch;
};

/// The chain input at the best estimates of a Monte Carlo input.
EdrChainInput bestChainInput(const EdrMonteCarloInput& input);

} // namespace trajecta::core
