// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR Monte Carlo's binning of a block's outputs (internal to montecarlo.cpp): the
// provisional bins that locate the percentiles, and the block's extremes, in vectorised
// loops (SSE2, and AVX2 chosen at run time).
// Every sample's bin is the one edrBinOf() gives, bit for bit: the same subtraction,
// multiplication, clamp and truncation, so the vectorised summary, the scalar one and the
// re-drawn passes above the in-memory limit count alike (docs/edr-offaxis.md, "Monte Carlo
// summary").

#include "edr/montecarlobatch.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trajecta::core {

/// The bin of v among the bins [lo + b / scale, lo + (b + 1) / scale), b = 0 .. last:
/// (v - lo) scale clamped to [0, last], truncated. NaN gives bin 0. Branch-free
/// (maxsd/minsd); `last` is at most 2^31 - 1.
[[gnu::always_inline]] inline std::size_t edrBinOf(double v, double lo, double scale, double last)
{
    const double f = (v - lo) * scale;
    const double clamped = f > 0.0 ? (f < last ? f : last) : 0.0;
    return static_cast<std::size_t>(static_cast<std::int64_t>(clamped));
}

/// The fine histogram of x[0, n): idx[i] = edrBinOf(x[i], lo, scale, last) (last < 65536)
/// and ++counts[idx[i]] (counts has last + 1 entries, zero-filled by the caller).
void edrFineBins(EdrBlockIsa isa, const double* x, std::size_t n, double lo, double scale,
                 double last, std::uint16_t* idx, std::uint32_t* counts);

/// The running sums of counts[0, n) in place: counts[b] becomes the sum of counts[0 .. b]
/// (the sums below 2^32).
void edrRunningSums(EdrBlockIsa isa, std::uint32_t* counts, std::size_t n);

/// Which fine bins the summary must read the samples of (flags[b] != 0), with a test a
/// vectorised scan can apply to a bin without loading its flag. Most flagged bins straddle
/// an edge of a reported bin, and those edges lie at fine-bin positions origin + k spacing:
/// a bin b is a candidate when its phase (b - origin) / spacing, modulo 1, lies within a
/// window around 0. In 16-bit fixed point (1 = 2^16): the phase less the window's start is
/// (b mulHigh + ((b mulLow) >> 16) + offset) mod 2^16, with mulHigh 2^16 + mulLow =
/// 2^32 / spacing, and b is a candidate when it is below `window`; or when b is one of
/// `extra` (the percentiles' bins). The candidates' flags are then loaded. `arithmetic`
/// says the test covers every flagged bin (the summary checks it by scanning the flagged
/// bins themselves); without it the scan loads every sample's flag.
struct EdrScanPlan {
    const std::uint8_t* flags = nullptr;
    std::uint16_t mulHigh = 0, mulLow = 0, offset = 0, window = 0;
    std::uint16_t extra[3] = {0, 0, 0};
    bool arithmetic = false;
};

/// The plan's test for bin b (its extra bins aside), as the vectorised scan computes it.
[[gnu::always_inline]] inline bool edrScanCandidate(const EdrScanPlan& p, std::uint16_t b)
{
    const std::uint32_t x = b;
    const auto phase = static_cast<std::uint16_t>(x * p.mulHigh + ((x * p.mulLow) >> 16) + p.offset);
    return phase < p.window;
}

/// The plan's fixed-point test for edges every `spacing` bins from bin `origin`, with
/// `margin` bins on each side of an edge (spacing > 1 + 2 margin); `extra` and `flags` are
/// left to the caller, and `arithmetic` false.
EdrScanPlan edrScanPlan(double origin, double spacing, double margin);

/// The samples i in [begin, end) whose bin idx[i] is flagged (plan.flags[idx[i]] != 0),
/// appended to `hits` in order: with AVX2 through the plan's test where it is arithmetic,
/// else by each sample's flag. The hits are the same with either.
void edrFlaggedSamples(EdrBlockIsa isa, const std::uint16_t* idx, std::size_t begin,
                       std::size_t end, const EdrScanPlan& plan,
                       std::vector<std::uint32_t>& hits);

/// The extremes of x[0, kEdrBlock) folded into lo[0..4] and hi[0..4] for the five output
/// columns v[j], as lo = min(lo, x) sample by sample would: the same values, and so the
/// same bits unless an extreme is zero (-0 and +0 compare equal, and which one a sequence
/// keeps depends on its order): a caller redoes a block whose extreme is zero in sample
/// order. NaN is never taken, as by the sequential min.
void edrBlockExtremes(EdrBlockIsa isa, const double (&v)[5][kEdrBlock], double* lo, double* hi);

} // namespace trajecta::core
