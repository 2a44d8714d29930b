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

/// The provisional bins of x[0, n) and their counts by group: idx[i] = edrBinOf(x[i], lo,
/// scale, last) (last < 65536) and ++counts[idx[i] >> shift] (counts has (last >> shift) + 1
/// entries; the caller keeps them below 2^16, zero-filled to begin with).
void edrFineBins(EdrBlockIsa isa, const double* x, std::size_t n, double lo, double scale,
                 double last, unsigned shift, std::uint16_t* idx, std::uint16_t* counts);

/// counts[0, n) += near[0, n), and near zeroed: a chunk's 16-bit counts added to a
/// thread's 32-bit ones (vectorised; the plain loop was not).
void edrAddCounts(EdrBlockIsa isa, std::uint16_t* near, std::uint32_t* counts, std::size_t n);

/// The running sums of counts[0, n) in place: counts[b] becomes the sum of counts[0 .. b]
/// (the sums below 2^32).
void edrRunningSums(EdrBlockIsa isa, std::uint32_t* counts, std::size_t n);

/// Which samples the summary must look at one by one: those whose provisional bin lies in a
/// group (bin >> shift) that the group counts cannot place in one reported bin, or that
/// holds a percentile's rank. Most such groups hold an edge of a reported bin, and those
/// edges lie at group positions origin + k spacing: a group g is a candidate when its phase
/// (g - origin) / spacing, modulo 1, lies within a window around 0. In 16-bit fixed point
/// (1 = 2^16): the phase less the window's start is (g mulHigh + ((g mulLow) >> 16) +
/// offset) mod 2^16, with mulHigh 2^16 + mulLow = 2^32 / spacing, and g is a candidate when
/// it is below `window`; or when g is one of `extra` (the percentiles' groups and the end
/// groups). `arithmetic` says the test covers every group to look at (the summary checks it
/// on those groups themselves); without it every sample is a candidate.
struct EdrScanPlan {
    unsigned shift = 0;
    std::uint16_t mulHigh = 0, mulLow = 0, offset = 0, window = 0;
    std::uint16_t extra[5] = {0, 0, 0, 0, 0};
    bool arithmetic = false;
};

/// The plan's test for provisional bin b, as the vectorised scan computes it (the
/// `arithmetic` flag aside).
[[gnu::always_inline]] inline bool edrScanCandidate(const EdrScanPlan& p, std::uint16_t b)
{
    const std::uint32_t g = static_cast<std::uint32_t>(b) >> p.shift;
    const auto phase = static_cast<std::uint16_t>(g * p.mulHigh + ((g * p.mulLow) >> 16) + p.offset);
    bool extra = false;
    for (std::uint16_t e : p.extra)
        extra |= g == e;
    return phase < p.window || extra;
}

/// The plan's fixed-point test for edges every `spacing` groups from group `origin`, with
/// `margin` groups on each side of an edge (spacing > 1 + 2 margin); `shift` is set, `extra`
/// left to the caller, and `arithmetic` false.
EdrScanPlan edrScanPlan(double origin, double spacing, double margin, unsigned shift);

/// The samples i in [begin, end) that pass the plan's test (every one without
/// `arithmetic`), written to out in order as i - begin; returns how many. end - begin is at
/// most 65536, and `out` has room for end - begin + 16 numbers. AVX-512 compresses each
/// sixteen samples' candidates without a branch; the candidates are the same with every
/// version.
std::size_t edrCandidates(EdrBlockIsa isa, const std::uint16_t* idx, std::size_t begin,
                          std::size_t end, const EdrScanPlan& plan, std::uint16_t* out);

/// The extremes of x[0, kEdrBlock) folded into lo[0..4] and hi[0..4] for the five output
/// columns v[j], as lo = min(lo, x) sample by sample would: the same values, and so the
/// same bits unless an extreme is zero (-0 and +0 compare equal, and which one a sequence
/// keeps depends on its order): a caller redoes a block whose extreme is zero in sample
/// order. NaN is never taken, as by the sequential min.
void edrBlockExtremes(EdrBlockIsa isa, const double (&v)[5][kEdrBlock], double* lo, double* hi);

} // namespace trajecta::core
