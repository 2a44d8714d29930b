// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Compiled with -fno-math-errno (core/edr/CMakeLists.txt): sqrt then needs no errno check
// and vectorises; it stays the correctly rounded IEEE square root. This file calls no
// other function of libm.

#include "edr/montecarlobatch.h"

#include "edr/correction.h"

#include <cmath>

namespace trajecta::core {

namespace {

// sinCosNear of montecarlo.cpp without its libm branch: the same polynomials in the same
// order. `far` is set when |d| is outside their range (or d is not a number).
[[gnu::always_inline]] inline void sinCosPoly(double d, double s0, double c0, double& s, double& c,
                                              bool& far)
{
    const double u = d * d;
    const double sd =
        d *
        (1.0 + u * (-1.0 / 6 +
                    u * (1.0 / 120 +
                         u * (-1.0 / 5040 + u * (1.0 / 362880 + u * (-1.0 / 39916800 +
                                                                     u * (1.0 / 6227020800.0)))))));
    const double cd =
        1.0 +
        u * (-0.5 +
             u * (1.0 / 24 + u * (-1.0 / 720 +
                                  u * (1.0 / 40320 +
                                       u * (-1.0 / 3628800 +
                                            u * (1.0 / 479001600 + u * (-1.0 / 87178291200.0)))))));
    s = s0 * cd + c0 * sd;
    c = c0 * cd - s0 * sd;
    far = !(std::abs(d) < 0.35);
}

// atan2Near of montecarlo.cpp without its libm branch; `far` when the series does not apply.
[[gnu::always_inline]] inline double atanPoly(double y, double x, bool& far)
{
    const double t = y / x, u = t * t;
    far = !((x > 0.0) & (std::abs(y) < 0.1 * x));
    return t *
           (1.0 + u * (-1.0 / 3 +
                       u * (1.0 / 5 +
                            u * (-1.0 / 7 +
                                 u * (1.0 / 9 +
                                      u * (-1.0 / 11 +
                                           u * (1.0 / 13 + u * (-1.0 / 15 + u * (1.0 / 17)))))))));
}

[[gnu::always_inline]] inline bool within(bool cut, double lo, double hi, double v)
{
    return (!cut) | ((v >= lo) & (v <= hi));
}

// One sample of the block: the reference's draw() from the reading on, then sampleChain()
// and outputs(), every branch replaced by a selection. Written for the vectoriser: no
// early exit, no call.
// What is the same for the whole run (constant angles, the recorder's vehicle) is a
// template parameter: a condition inside the loop would keep the floating-point work in
// branches, which the vectoriser does not convert (the operations could trap).
template <bool YawVaries, bool ThetaVaries, bool Own0>
[[gnu::always_inline]] inline void chainLane(const EdrBlockConstants& k,
                                             const EdrBlockInputs& __restrict in, std::size_t i,
                                             EdrBlockOutputs& __restrict out)
{
    bool farYaw = false, farTheta = false;
    double cy = k.cyBest, sy = k.syBest, ct = k.ctBest, st = k.stBest;
    if constexpr (YawVaries)
        sinCosPoly(in.yawD[i], k.syBest, k.cyBest, sy, cy, farYaw);
    if constexpr (ThetaVaries)
        sinCosPoly(in.thetaD[i], k.stBest, k.ctBest, st, ct, farTheta);
    const double l = in.l[i], t = in.t[i] * k.flip;
    const double dvAx = cy * l - sy * t, dvAy = sy * l + cy * t;
    const double rAx = in.rAx[i], rAy = in.rAy[i];
    const double rx = in.rx[i], ry = in.ry[i];
    const double k2 = in.k2[i];
    const double a = k2 + ry * rAy, b = -rx * rAy;
    const double cc = -ry * rAx, d = k2 + rx * rAx;
    const double det = a * d - b * cc;
    const double q = k2 / det;
    const double dvx = (d * dvAx - b * dvAy) * q, dvy = (-cc * dvAx + a * dvAy) * q;
    const double dv2 = dvx * dvx + dvy * dvy;
    const double torque = rx * dvy - ry * dvx;
    const double m = in.m[i], mO = in.mO[i], k2O = in.k2O[i];
    constexpr bool own0 = Own0;
    const double gx = own0 ? ct * dvx + st * dvy : ct * dvx - st * dvy;
    const double gy = own0 ? -st * dvx + ct * dvy : st * dvx + ct * dvy;
    const double tau = in.rxO[i] * gy - in.ryO[i] * gx;
    const double dvNorm = std::sqrt(dv2);
    const double proj = own0 ? std::abs(ct * dvx + st * dvy) : std::abs(ct * gx + st * gy);
    const bool failed =
        (std::abs(det) < kR0LineTolerance * (k2 * k2)) | (dv2 == 0.0) | (proj < 1e-9 * dvNorm);
    const double num = (mO + m) * dv2 * k2 * k2O + torque * torque * mO * k2O + m * tau * tau * k2;
    const double closing = num / ((1.0 + in.eps[i]) * proj * mO * k2 * k2O);
    const double dv1 = own0 ? dvNorm : m * dvNorm, dv1Scale = own0 ? 1.0 : mO;
    const double w = std::abs(torque), wO = m * std::abs(tau), wOScale = mO * k2O;
    const double dw1 = own0 ? w : wO, dw1Scale = own0 ? k2 : wOScale;
    const double dw2 = own0 ? wO : w, dw2Scale = own0 ? wOScale : k2;
    // Each test named first: `|` on calls' results is a clang warning (it evaluates both
    // sides, as meant here, for the vectoriser).
    const bool inDv1 = within(k.cutDv1, k.dv1Lo * dv1Scale, k.dv1Hi * dv1Scale, dv1);
    const bool inDw1 = within(k.cutDw1, k.dw1Lo * dw1Scale, k.dw1Hi * dw1Scale, dw1);
    const bool inDw2 = within(k.cutDw2, k.dw2Lo * dw2Scale, k.dw2Hi * dw2Scale, dw2);
    const bool cut = !inDv1 | !inDw1 | !inDw2;
    bool farPdof;
    const double pdof = k.pdofOrigin + atanPoly(k.bestUx * dvy - k.bestUy * dvx,
                                                k.bestUx * dvx + k.bestUy * dvy, farPdof);
    out.v[0][i] = dvx;
    out.v[1][i] = dvy;
    out.v[2][i] = dvNorm;
    out.v[3][i] = pdof;
    out.v[4][i] = closing;
    // The first that applies: reference (angles), failed, cut, reference (PDOF), accepted.
    // A double: SSE2 selects between doubles under a comparison's mask, but cannot turn
    // the mask into a narrower (or 64-bit) integer.
    constexpr double accepted = kEdrAccepted, failure = kEdrFailed, outside = kEdrCut;
    constexpr double reference = kEdrReference;
    const double none = farPdof ? reference : accepted;
    const double kept = cut ? outside : none;
    const double chained = failed ? failure : kept;
    out.status[i] = (farYaw | farTheta) ? reference : chained;
}

template <bool YawVaries, bool ThetaVaries, bool Own0>
[[gnu::always_inline]] inline void chainLoop(const EdrBlockConstants& k,
                                             const EdrBlockInputs& __restrict in, std::size_t n,
                                             EdrBlockOutputs& __restrict out)
{
    // Whole blocks, so that the vectoriser needs no scalar remainder (the inputs past n
    // are filled, their outputs ignored); n only marks the samples that count.
    (void)n;
    for (std::size_t i = 0; i < kEdrBlock; ++i)
        chainLane<YawVaries, ThetaVaries, Own0>(k, in, i, out);
}

[[gnu::always_inline]] inline void chainBlock(const EdrBlockConstants& kIn,
                                              const EdrBlockInputs& __restrict in, std::size_t n,
                                              EdrBlockOutputs& __restrict out)
{
    const EdrBlockConstants k = kIn; // a local copy: the stores cannot change it
    const int which = (k.yawVaries ? 4 : 0) + (k.thetaVaries ? 2 : 0) + (k.own == 0 ? 1 : 0);
    switch (which) {
    case 0:
        chainLoop<false, false, false>(k, in, n, out);
        break;
    case 1:
        chainLoop<false, false, true>(k, in, n, out);
        break;
    case 2:
        chainLoop<false, true, false>(k, in, n, out);
        break;
    case 3:
        chainLoop<false, true, true>(k, in, n, out);
        break;
    case 4:
        chainLoop<true, false, false>(k, in, n, out);
        break;
    case 5:
        chainLoop<true, false, true>(k, in, n, out);
        break;
    case 6:
        chainLoop<true, true, false>(k, in, n, out);
        break;
    default:
        chainLoop<true, true, true>(k, in, n, out);
        break;
    }
}

void chainBaseline(const EdrBlockConstants& k, const EdrBlockInputs& __restrict in, std::size_t n,
                   EdrBlockOutputs& __restrict out)
{
    chainBlock(k, in, n, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
// AVX2 without FMA: a fused multiply-add rounds once where the reference rounds twice,
// so it would change the bits.
[[gnu::target("avx2")]] void chainAvx2(const EdrBlockConstants& k,
                                       const EdrBlockInputs& __restrict in, std::size_t n,
                                       EdrBlockOutputs& __restrict out)
{
    chainBlock(k, in, n, out);
}

// The same on 256-bit registers with AVX-512's 32 of them (GCC's preference; clang has no
// such target option and chooses its own width). AVX-512 brings FMA, which this file is
// compiled not to contract into (-ffp-contract=off, CMakeLists.txt).
#if defined(__clang__)
#define TRAJECTA_CHAIN_AVX512 "avx512f,avx512vl,avx512dq"
#else
#define TRAJECTA_CHAIN_AVX512 "avx512f,avx512vl,avx512dq,prefer-vector-width=256"
#endif
[[gnu::target(TRAJECTA_CHAIN_AVX512)]] void
chainAvx512(const EdrBlockConstants& k, const EdrBlockInputs& __restrict in, std::size_t n,
            EdrBlockOutputs& __restrict out)
{
    chainBlock(k, in, n, out);
}
#endif

// |dv_cg| and the PDOF as chainLane computes them, for the block loop's kept columns.
[[gnu::always_inline]] inline bool derivedBlock(double ux, double uy, double origin,
                                                double (&v)[5][kEdrBlock], std::size_t n)
{
    double far[kEdrBlock];
    for (std::size_t i = 0; i < kEdrBlock; ++i) {
        const double dvx = v[0][i], dvy = v[1][i];
        const double dv2 = dvx * dvx + dvy * dvy;
        v[2][i] = std::sqrt(dv2);
        bool f;
        v[3][i] = origin + atanPoly(ux * dvy - uy * dvx, ux * dvx + uy * dvy, f);
        far[i] = f ? 1.0 : 0.0;
    }
    for (std::size_t i = n; i < kEdrBlock; ++i)
        far[i] = 0.0;
    return edrAllZero(far);
}

bool derivedBaseline(double ux, double uy, double origin, double (&v)[5][kEdrBlock], std::size_t n)
{
    return derivedBlock(ux, uy, origin, v, n);
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx2")]] bool derivedAvx2(double ux, double uy, double origin,
                                         double (&v)[5][kEdrBlock], std::size_t n)
{
    return derivedBlock(ux, uy, origin, v, n);
}
#endif

[[gnu::always_inline]] inline void macInnisColumn(double c, const double* __restrict l,
                                                  const double* __restrict wb,
                                                  const double* __restrict f, double* __restrict k2)
{
    for (std::size_t i = 0; i < kEdrBlock; ++i)
        k2[i] = c * l[i] * wb[i] * f[i];
}

[[gnu::always_inline]] inline void scaledColumn(double k, const double* __restrict f,
                                                double* __restrict out)
{
    for (std::size_t i = 0; i < kEdrBlock; ++i)
        out[i] = k * f[i];
}

void macInnisBaseline(double c, const double* l, const double* wb, const double* f, double* k2)
{
    macInnisColumn(c, l, wb, f, k2);
}

void scaledBaseline(double k, const double* f, double* out)
{
    scaledColumn(k, f, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx2")]] void macInnisAvx2(double c, const double* l, const double* wb,
                                          const double* f, double* k2)
{
    macInnisColumn(c, l, wb, f, k2);
}

[[gnu::target("avx2")]] void scaledAvx2(double k, const double* f, double* out)
{
    scaledColumn(k, f, out);
}
#endif

} // namespace

void edrMacInnisColumn(EdrBlockIsa isa, double c, const double* l, const double* wb,
                       const double* f, double* k2)
{
#if defined(__x86_64__) && defined(__GNUC__)
    if (isa != EdrBlockIsa::Baseline) {
        macInnisAvx2(c, l, wb, f, k2);
        return;
    }
#endif
    macInnisBaseline(c, l, wb, f, k2);
}

void edrScaledColumn(EdrBlockIsa isa, double k, const double* f, double* out)
{
#if defined(__x86_64__) && defined(__GNUC__)
    if (isa != EdrBlockIsa::Baseline) {
        scaledAvx2(k, f, out);
        return;
    }
#endif
    scaledBaseline(k, f, out);
}

bool edrBlockAvx512Available()
{
#if defined(__x86_64__) && defined(__GNUC__)
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
#else
    return false;
#endif
}

bool edrBlockAvx2Available()
{
#if defined(__x86_64__) && defined(__GNUC__)
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

bool edrDerivedBlock(EdrBlockIsa isa, double bestUx, double bestUy, double pdofOrigin,
                     double (&v)[5][kEdrBlock], std::size_t n)
{
#if defined(__x86_64__) && defined(__GNUC__)
    if (isa != EdrBlockIsa::Baseline)
        return derivedAvx2(bestUx, bestUy, pdofOrigin, v, n);
#endif
    return derivedBaseline(bestUx, bestUy, pdofOrigin, v, n);
}

void edrChainBlock(EdrBlockIsa isa, const EdrBlockConstants& k, const EdrBlockInputs& __restrict in,
                   std::size_t n, EdrBlockOutputs& __restrict out)
{
#if defined(__x86_64__) && defined(__GNUC__)
    if (isa == EdrBlockIsa::Avx512) {
        chainAvx512(k, in, n, out);
        return;
    }
    if (isa == EdrBlockIsa::Avx2) {
        chainAvx2(k, in, n, out);
        return;
    }
#endif
    chainBaseline(k, in, n, out);
}

} // namespace trajecta::core
