// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR Monte Carlo's chain over a block of samples (internal to montecarlo.cpp): the
// inputs of the block, drawn beforehand into one array per input, go through the chain in
// loops without branches that the compiler vectorises, with an AVX2 version chosen at run
// time. Every operation is the one of the sample-by-sample reference (montecarlo.cpp,
// sampleChain, sinCosNear, atan2Near) in the same order, with no fused multiply-add, so
// both give the same bits. A sample the polynomials do not cover (an angle far from its
// best estimate, a PDOF far from the best one) is marked for the reference to redo.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace trajecta::core {

/// Samples per block: 15 input arrays, 5 output arrays and the uniforms (34 kB) stay in
/// the first-level cache.
inline constexpr std::size_t kEdrBlock = 128;

/// The inputs of a block, one array per input (SI). Angles are drawn as offsets from
/// their best estimate.
struct EdrBlockInputs {
    alignas(64) double l[kEdrBlock], t[kEdrBlock]; ///< reading after the corridor, unflipped
    alignas(64) double yawD[kEdrBlock];            ///< mounting yaw - its best estimate
    alignas(64) double rAx[kEdrBlock], rAy[kEdrBlock];
    alignas(64) double m[kEdrBlock], k2[kEdrBlock], rx[kEdrBlock], ry[kEdrBlock];
    alignas(64) double mO[kEdrBlock], k2O[kEdrBlock], rxO[kEdrBlock], ryO[kEdrBlock];
    alignas(64) double thetaD[kEdrBlock]; ///< theta2 - its best estimate
    alignas(64) double eps[kEdrBlock];
};

/// What the block's samples share.
struct EdrBlockConstants {
    int own = 0; ///< 0: the recorder is in vehicle 1
    double flip = 1.0;
    bool yawVaries = false, thetaVaries = false;
    double cyBest = 1.0, syBest = 0.0, ctBest = 1.0, stBest = 0.0;
    double bestUx = 1.0, bestUy = 0.0, pdofOrigin = 0.0;
    bool cutDv1 = false, cutDw1 = false, cutDw2 = false;
    double dv1Lo = 0.0, dv1Hi = 0.0, dw1Lo = 0.0, dw1Hi = 0.0, dw2Lo = 0.0, dw2Hi = 0.0;
};

/// A sample's fate in the block.
enum EdrBlockStatus : std::uint8_t {
    kEdrAccepted = 0,
    kEdrFailed = 1,    ///< the chain refused it
    kEdrCut = 2,       ///< outside a selection cut
    kEdrReference = 3, ///< to be redone by the reference (outside the polynomials' range)
};

/// The outputs of a block (dv_cg_x, dv_cg_y, dv_cg, pdof, closing speed) and each sample's
/// status; outputs of samples not accepted are unspecified.
struct EdrBlockOutputs {
    alignas(64) double v[5][kEdrBlock];
    alignas(64) double status[kEdrBlock]; ///< an EdrBlockStatus, as a double for the vectoriser
};

/// True when every x[i] of a block is +0.0 (its bits all zero). One OR of the bits over the
/// block, which vectorises; a sum of the doubles, in order, had waited on each addition.
[[gnu::always_inline]] inline bool edrAllZero(const double* x)
{
    std::uint64_t any = 0;
    for (std::size_t i = 0; i < kEdrBlock; ++i) {
        std::uint64_t bits;
        std::memcpy(&bits, x + i, sizeof bits);
        any |= bits;
    }
    return any == 0;
}

/// Which version of the block loop runs: SSE2, AVX2, or AVX2 with the chain compiled for
/// AVX-512 (F, VL, DQ) on 256-bit registers, which has 32 of them where AVX2 has 16 (the
/// chain's spills to the stack went down; its time by a sixth on the project's machine),
/// and the summary's scan compressing its candidates where the processor also has
/// AVX-512 BW and VBMI2 (montecarlosummary.h). Every other loop of Avx512 is Avx2's. The
/// same bits with each.
enum class EdrBlockIsa { Baseline, Avx2, Avx512 };

/// True when this processor runs the AVX2 version.
bool edrBlockAvx2Available();
/// True when this processor runs the Avx512 version.
bool edrBlockAvx512Available();

/// A block's MacInnis k^2 = c l wb f, multiplied in that order.
void edrMacInnisColumn(EdrBlockIsa isa, double c, const double* l, const double* wb,
                       const double* f, double* k2);
/// A block's out = k f: a MacInnis k^2 whose length and wheelbase are constant, with
/// k = (c l) wb, the product of edrMacInnisColumn in its order.
void edrScaledColumn(EdrBlockIsa isa, double k, const double* f, double* out);

/// A block's |dv_cg| and PDOF from its dv_cg, by the chain's own operations (the same bits):
/// v[2] and v[3] from v[0] and v[1], over the whole block. Returns false when the PDOF's
/// series does not apply to some sample i < n; v[3][i] is then not its PDOF, and the caller
/// computes the block's PDOFs the reference's way.
bool edrDerivedBlock(EdrBlockIsa isa, double bestUx, double bestUy, double pdofOrigin,
                     double (&v)[5][kEdrBlock], std::size_t n);

/// The chain over samples [0, n) of a block (n <= kEdrBlock).
void edrChainBlock(EdrBlockIsa isa, const EdrBlockConstants& k, const EdrBlockInputs& in,
                   std::size_t n, EdrBlockOutputs& out);

} // namespace trajecta::core
