// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/montecarlosummary.h"

#include <algorithm>
#include <cmath>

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

void runningSumsScalar(std::uint32_t* c, std::size_t begin, std::size_t n, std::uint32_t run)
{
    for (std::size_t b = begin; b < n; ++b)
        c[b] = run += c[b];
}

#if defined(TRAJECTA_EDR_X86)
// Eight sums a step: within each 128-bit half by two shifts, then the low half's total
// added to the high half, then the running total of the steps before (the loop's one
// dependency, two operations long, where the scalar loop's was a load, an addition and a
// store a bin).
[[gnu::target("avx2")]] void runningSumsAvx2(std::uint32_t* c, std::size_t n)
{
    __m256i run = _mm256_setzero_si256(); // the total so far, in every lane
    const __m256i top = _mm256_set1_epi32(7);
    const __m256i lane3 = _mm256_set1_epi32(3);
    std::size_t b = 0;
    for (; b + 8 <= n; b += 8) {
        __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c + b));
        x = _mm256_add_epi32(x, _mm256_slli_si256(x, 4));
        x = _mm256_add_epi32(x, _mm256_slli_si256(x, 8));
        // Lane 3's sum added to lanes 4 .. 7.
        const __m256i carry = _mm256_permutevar8x32_epi32(x, lane3);
        x = _mm256_add_epi32(x, _mm256_blend_epi32(_mm256_setzero_si256(), carry, 0xf0));
        x = _mm256_add_epi32(x, run);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(c + b), x);
        run = _mm256_permutevar8x32_epi32(x, top);
    }
    runningSumsScalar(c, b, n, b ? c[b - 1] : 0);
}
#endif

// The flagged samples eight at a time, eight flags tested with one branch: a few in a
// thousand samples are flagged, and a branch per sample cost three times as much.
void flaggedScalar(const std::uint16_t* idx, std::size_t begin, std::size_t end,
                   const std::uint8_t* flags, std::vector<std::uint32_t>& hits)
{
    std::size_t i = begin;
    for (; i + 8 <= end; i += 8) {
        const unsigned any = flags[idx[i]] | flags[idx[i + 1]] | flags[idx[i + 2]] |
                             flags[idx[i + 3]] | flags[idx[i + 4]] | flags[idx[i + 5]] |
                             flags[idx[i + 6]] | flags[idx[i + 7]];
        if (any)
            for (std::size_t k = i; k < i + 8; ++k)
                if (flags[idx[k]])
                    hits.push_back(static_cast<std::uint32_t>(k));
    }
    for (; i < end; ++i)
        if (flags[idx[i]])
            hits.push_back(static_cast<std::uint32_t>(i));
}

#if defined(TRAJECTA_EDR_X86)
// Sixteen samples a step, their bins tested by the plan's fixed-point phase (three
// operations on sixteen 16-bit lanes) and the extra bins, one branch for the sixteen (a
// percent or so are candidates); only the candidates' flags are loaded. The scalar loop's
// two loads a sample were a tenth of a run.
[[gnu::target("avx2")]] void flaggedAvx2(const std::uint16_t* idx, std::size_t begin,
                                         std::size_t end, const EdrScanPlan& p,
                                         std::vector<std::uint32_t>& hits)
{
    const __m256i mulHigh = _mm256_set1_epi16(static_cast<short>(p.mulHigh));
    const __m256i mulLow = _mm256_set1_epi16(static_cast<short>(p.mulLow));
    const __m256i offset = _mm256_set1_epi16(static_cast<short>(p.offset));
    const __m256i last = _mm256_set1_epi16(static_cast<short>(p.window - 1));
    const __m256i e0 = _mm256_set1_epi16(static_cast<short>(p.extra[0]));
    const __m256i e1 = _mm256_set1_epi16(static_cast<short>(p.extra[1]));
    const __m256i e2 = _mm256_set1_epi16(static_cast<short>(p.extra[2]));
    std::size_t i = begin;
    for (; i + 16 <= end; i += 16) {
        // 2 kB ahead: the bins come from memory (streamed there while sampling), and the
        // prefetch made the scan a tenth faster.
        _mm_prefetch(reinterpret_cast<const char*>(idx + i) + 2048, _MM_HINT_T0);
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i));
        const __m256i phase = _mm256_add_epi16(
            _mm256_add_epi16(_mm256_mullo_epi16(b, mulHigh), _mm256_mulhi_epu16(b, mulLow)),
            offset);
        const __m256i near = _mm256_cmpeq_epi16(_mm256_min_epu16(phase, last), phase);
        const __m256i extra = _mm256_or_si256(
            _mm256_or_si256(_mm256_cmpeq_epi16(b, e0), _mm256_cmpeq_epi16(b, e1)),
            _mm256_cmpeq_epi16(b, e2));
        unsigned m = static_cast<unsigned>(_mm256_movemask_epi8(_mm256_or_si256(near, extra)));
        while (m) { // two bits a lane
            const std::size_t k = i + static_cast<unsigned>(__builtin_ctz(m)) / 2;
            if (p.flags[idx[k]])
                hits.push_back(static_cast<std::uint32_t>(k));
            m &= m - 1;
            m &= m - 1;
        }
    }
    flaggedScalar(idx, i, end, p.flags, hits);
}
#endif

} // namespace

void edrFlaggedSamples(EdrBlockIsa isa, const std::uint16_t* idx, std::size_t begin,
                       std::size_t end, const EdrScanPlan& plan,
                       std::vector<std::uint32_t>& hits)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa != EdrBlockIsa::Baseline && plan.arithmetic) {
        flaggedAvx2(idx, begin, end, plan, hits);
        return;
    }
#endif
    (void)isa;
    flaggedScalar(idx, begin, end, plan.flags, hits);
}

void edrRunningSums(EdrBlockIsa isa, std::uint32_t* counts, std::size_t n)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa != EdrBlockIsa::Baseline) {
        runningSumsAvx2(counts, n);
        return;
    }
#endif
    (void)isa;
    runningSumsScalar(counts, 0, n, 0);
}

EdrScanPlan edrScanPlan(double origin, double spacing, double margin)
{
    EdrScanPlan p;
    constexpr double k32 = 4294967296.0, k16 = 65536.0;
    const double inverse = 1.0 / spacing; // < 1
    const auto m = static_cast<std::uint32_t>(std::min(k32 - 1.0, std::round(inverse * k32)));
    p.mulHigh = static_cast<std::uint16_t>(m >> 16);
    p.mulLow = static_cast<std::uint16_t>(m & 0xffffu);
    // The phase of bin 0 less the window's start, 1 - (1 + margin) / spacing.
    double shift = -origin * inverse - (1.0 - (1.0 + margin) * inverse);
    shift -= std::floor(shift);
    const auto d = static_cast<std::uint32_t>(std::min(k32 - 1.0, shift * k32));
    p.offset = static_cast<std::uint16_t>(d >> 16);
    // The window, wider by three units of 2^-16 for the roundings: the product's rounding
    // (half a unit at most over 65535 bins), its low half's carry and the truncations.
    p.window = static_cast<std::uint16_t>(
        std::min(k16 - 1.0, std::ceil((1.0 + 2.0 * margin) * inverse * k16) + 3.0));
    return p;
}

void edrFineBins(EdrBlockIsa isa, const double* x, std::size_t n, double lo, double scale,
                 double last, std::uint16_t* idx, std::uint32_t* counts)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa != EdrBlockIsa::Baseline)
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
    if (isa != EdrBlockIsa::Baseline) {
        blockExtremesAvx2(v, lo, hi);
        return;
    }
#endif
    (void)isa;
    blockExtremesBaseline(v, lo, hi);
}

} // namespace trajecta::core
