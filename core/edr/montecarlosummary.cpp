// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/montecarlosummary.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TRAJECTA_EDR_X86 1
#endif

namespace trajecta::core {

namespace {

// The bin loop one sample at a time: the vectorised loops' remainder, and the whole loop
// where there is no SSE2.
void fineBinsScalar(const double* x, std::size_t begin, std::size_t n, double lo, double scale,
                    double last, std::uint16_t* idx, std::uint32_t* counts)
{
    for (std::size_t i = begin; i < n; ++i) {
        const std::size_t b = edrBinOf(x[i], lo, scale, last);
        idx[i] = static_cast<std::uint16_t>(b);
        ++counts[b];
    }
}

#if defined(TRAJECTA_EDR_X86)
// Two samples a step. max(f, 0) then min(., last) is edrBinOf's clamp: maxpd returns its
// second operand (0) when f is NaN or both are zeros, minpd returns its first when it is
// below `last`; cvttpd2dq truncates as the int64 conversion does on [0, 65535].
void fineBinsSse2(const double* x, std::size_t n, double lo, double scale, double last,
                  std::uint16_t* idx, std::uint32_t* counts)
{
    const __m128d vlo = _mm_set1_pd(lo), vscale = _mm_set1_pd(scale), vlast = _mm_set1_pd(last);
    const __m128d zero = _mm_setzero_pd();
    std::size_t i = 0;
    for (; i + 2 <= n; i += 2) {
        __m128d f = _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(x + i), vlo), vscale);
        f = _mm_min_pd(_mm_max_pd(f, zero), vlast);
        const __m128i b = _mm_cvttpd_epi32(f);
        const auto b0 = static_cast<std::uint32_t>(_mm_cvtsi128_si32(b));
        const auto b1 = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_srli_si128(b, 4)));
        idx[i] = static_cast<std::uint16_t>(b0);
        idx[i + 1] = static_cast<std::uint16_t>(b1);
        ++counts[b0];
        ++counts[b1];
    }
    fineBinsScalar(x, i, n, lo, scale, last, idx, counts);
}

// Eight samples a step, the bins packed to 16 bits and stored; then counted from the
// stored bins (a load each, where extracting them from the register took two operations).
[[gnu::target("avx2")]] void fineBinsAvx2(const double* x, std::size_t n, double lo, double scale,
                                          double last, std::uint16_t* idx, std::uint32_t* counts)
{
    const __m256d vlo = _mm256_set1_pd(lo), vscale = _mm256_set1_pd(scale);
    const __m256d vlast = _mm256_set1_pd(last), zero = _mm256_setzero_pd();
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256d f0 = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(x + i), vlo), vscale);
        __m256d f1 = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(x + i + 4), vlo), vscale);
        f0 = _mm256_min_pd(_mm256_max_pd(f0, zero), vlast);
        f1 = _mm256_min_pd(_mm256_max_pd(f1, zero), vlast);
        const __m128i b =
            _mm_packus_epi32(_mm256_cvttpd_epi32(f0), _mm256_cvttpd_epi32(f1)); // 0..65535
        _mm_storeu_si128(reinterpret_cast<__m128i*>(idx + i), b);
    }
    for (std::size_t k = 0; k < i; ++k)
        ++counts[idx[k]];
    fineBinsScalar(x, i, n, lo, scale, last, idx, counts);
}

#endif

// lo = min(lo, x) as `x < lo ? x : lo` lane by lane (minpd(x, lo) is exactly that), the
// lanes then folded the same way: the values of the sequential loop. Compiled as whole
// blocks so that the vectoriser needs no remainder.
[[gnu::always_inline]] inline void blockExtremes(const double (&v)[5][kEdrBlock], double* lo,
                                                 double* hi)
{
    constexpr std::size_t kLanes = 8;
    for (int j = 0; j < 5; ++j) {
        double l[kLanes], h[kLanes];
        for (std::size_t k = 0; k < kLanes; ++k) {
            l[k] = lo[j];
            h[k] = hi[j];
        }
        for (std::size_t i = 0; i < kEdrBlock; i += kLanes)
            for (std::size_t k = 0; k < kLanes; ++k) {
                const double x = v[j][i + k];
                l[k] = x < l[k] ? x : l[k];
                h[k] = x > h[k] ? x : h[k];
            }
        for (std::size_t k = 0; k < kLanes; ++k) {
            lo[j] = l[k] < lo[j] ? l[k] : lo[j];
            hi[j] = h[k] > hi[j] ? h[k] : hi[j];
        }
    }
}

void blockExtremesBaseline(const double (&v)[5][kEdrBlock], double* lo, double* hi)
{
    blockExtremes(v, lo, hi);
}

#if defined(TRAJECTA_EDR_X86)
// The same with four accumulators of four lanes each for the minimum and the maximum (with
// one, the loop waited on each minpd's latency), folded pairwise: the accumulators never
// hold NaN (minpd(x, l) keeps l when x is NaN), so any order of folding gives the same
// value, and the sign of a zero extreme is left to the caller (see the header).
[[gnu::target("avx2")]] inline double foldMin(__m256d a)
{
    __m128d m = _mm_min_pd(_mm256_castpd256_pd128(a), _mm256_extractf128_pd(a, 1));
    m = _mm_min_sd(m, _mm_unpackhi_pd(m, m));
    return _mm_cvtsd_f64(m);
}

[[gnu::target("avx2")]] inline double foldMax(__m256d a)
{
    __m128d m = _mm_max_pd(_mm256_castpd256_pd128(a), _mm256_extractf128_pd(a, 1));
    m = _mm_max_sd(m, _mm_unpackhi_pd(m, m));
    return _mm_cvtsd_f64(m);
}

[[gnu::target("avx2")]] void blockExtremesAvx2(const double (&v)[5][kEdrBlock], double* lo,
                                               double* hi)
{
    for (int j = 0; j < 5; ++j) {
        const double* x = v[j];
        __m256d l0 = _mm256_set1_pd(lo[j]), l1 = l0, l2 = l0, l3 = l0;
        __m256d h0 = _mm256_set1_pd(hi[j]), h1 = h0, h2 = h0, h3 = h0;
        for (std::size_t i = 0; i < kEdrBlock; i += 16) {
            const __m256d x0 = _mm256_loadu_pd(x + i), x1 = _mm256_loadu_pd(x + i + 4);
            const __m256d x2 = _mm256_loadu_pd(x + i + 8), x3 = _mm256_loadu_pd(x + i + 12);
            l0 = _mm256_min_pd(x0, l0); // x < l ? x : l
            l1 = _mm256_min_pd(x1, l1);
            l2 = _mm256_min_pd(x2, l2);
            l3 = _mm256_min_pd(x3, l3);
            h0 = _mm256_max_pd(x0, h0); // x > h ? x : h
            h1 = _mm256_max_pd(x1, h1);
            h2 = _mm256_max_pd(x2, h2);
            h3 = _mm256_max_pd(x3, h3);
        }
        lo[j] = foldMin(_mm256_min_pd(_mm256_min_pd(l0, l1), _mm256_min_pd(l2, l3)));
        hi[j] = foldMax(_mm256_max_pd(_mm256_max_pd(h0, h1), _mm256_max_pd(h2, h3)));
    }
}
#endif

} // namespace

void edrFineBins(EdrBlockIsa isa, const double* x, std::size_t n, double lo, double scale,
                 double last, std::uint16_t* idx, std::uint32_t* counts)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa == EdrBlockIsa::Avx2)
        fineBinsAvx2(x, n, lo, scale, last, idx, counts);
    else
        fineBinsSse2(x, n, lo, scale, last, idx, counts);
#else
    (void)isa;
    fineBinsScalar(x, 0, n, lo, scale, last, idx, counts);
#endif
}

void edrBlockExtremes(EdrBlockIsa isa, const double (&v)[5][kEdrBlock], double* lo, double* hi)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa == EdrBlockIsa::Avx2) {
        blockExtremesAvx2(v, lo, hi);
        return;
    }
#endif
    (void)isa;
    blockExtremesBaseline(v, lo, hi);
}

} // namespace trajecta::core
