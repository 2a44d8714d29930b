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
                    double last, unsigned shift, std::uint16_t* idx, std::uint16_t* counts)
{
    for (std::size_t i = begin; i < n; ++i) {
        const std::size_t b = edrBinOf(x[i], lo, scale, last);
        idx[i] = static_cast<std::uint16_t>(b);
        ++counts[b >> shift];
    }
}

#if defined(TRAJECTA_EDR_X86)
// Two samples a step. max(f, 0) then min(., last) is edrBinOf's clamp: maxpd returns its
// second operand (0) when f is NaN or both are zeros, minpd returns its first when it is
// below `last`; cvttpd2dq truncates as the int64 conversion does on [0, 65535].
void fineBinsSse2(const double* x, std::size_t n, double lo, double scale, double last,
                  unsigned shift, std::uint16_t* idx, std::uint16_t* counts)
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
        ++counts[b0 >> shift];
        ++counts[b1 >> shift];
    }
    fineBinsScalar(x, i, n, lo, scale, last, shift, idx, counts);
}

// Eight samples a step, the bins packed to 16 bits and stored, and their groups (shifted
// in the register) into a buffer of a block; then counted from the buffer, a load and an
// increment a sample (a variable shift there took three operations: one core's run 6 %
// faster). The block loop's calls have at most one block.
[[gnu::target("avx2")]] void fineBinsAvx2(const double* x, std::size_t n, double lo, double scale,
                                          double last, unsigned shift, std::uint16_t* idx,
                                          std::uint16_t* counts)
{
    const __m256d vlo = _mm256_set1_pd(lo), vscale = _mm256_set1_pd(scale);
    const __m256d vlast = _mm256_set1_pd(last), zero = _mm256_setzero_pd();
    const __m128i count = _mm_cvtsi32_si128(static_cast<int>(shift));
    alignas(16) std::uint16_t group[kEdrBlock];
    std::size_t i = 0;
    while (i + 8 <= n) {
        const std::size_t from = i;
        for (; i + 8 <= n && i - from < kEdrBlock; i += 8) {
            __m256d f0 = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(x + i), vlo), vscale);
            __m256d f1 = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(x + i + 4), vlo), vscale);
            f0 = _mm256_min_pd(_mm256_max_pd(f0, zero), vlast);
            f1 = _mm256_min_pd(_mm256_max_pd(f1, zero), vlast);
            const __m128i b =
                _mm_packus_epi32(_mm256_cvttpd_epi32(f0), _mm256_cvttpd_epi32(f1)); // 0..65535
            _mm_storeu_si128(reinterpret_cast<__m128i*>(idx + i), b);
            _mm_store_si128(reinterpret_cast<__m128i*>(group + (i - from)), _mm_srl_epi16(b, count));
        }
        for (std::size_t k = 0; k < i - from; ++k)
            ++counts[group[k]];
    }
    fineBinsScalar(x, i, n, lo, scale, last, shift, idx, counts);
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

void addCountsScalar(std::uint16_t* near, std::uint32_t* counts, std::size_t begin, std::size_t n)
{
    for (std::size_t g = begin; g < n; ++g) {
        counts[g] += near[g];
        near[g] = 0;
    }
}

#if defined(TRAJECTA_EDR_X86)
void addCountsSse2(std::uint16_t* near, std::uint32_t* counts, std::size_t n)
{
    const __m128i zero = _mm_setzero_si128();
    std::size_t g = 0;
    for (; g + 8 <= n; g += 8) {
        const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(near + g));
        auto* lo = reinterpret_cast<__m128i*>(counts + g);
        auto* hi = reinterpret_cast<__m128i*>(counts + g + 4);
        _mm_storeu_si128(lo, _mm_add_epi32(_mm_loadu_si128(lo), _mm_unpacklo_epi16(c, zero)));
        _mm_storeu_si128(hi, _mm_add_epi32(_mm_loadu_si128(hi), _mm_unpackhi_epi16(c, zero)));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(near + g), zero);
    }
    addCountsScalar(near, counts, g, n);
}

[[gnu::target("avx2")]] void addCountsAvx2(std::uint16_t* near, std::uint32_t* counts, std::size_t n)
{
    std::size_t g = 0;
    for (; g + 16 <= n; g += 16) {
        const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(near + g));
        auto* lo = reinterpret_cast<__m256i*>(counts + g);
        auto* hi = reinterpret_cast<__m256i*>(counts + g + 8);
        _mm256_storeu_si256(lo, _mm256_add_epi32(_mm256_loadu_si256(lo),
                                                 _mm256_cvtepu16_epi32(_mm256_castsi256_si128(c))));
        _mm256_storeu_si256(hi, _mm256_add_epi32(_mm256_loadu_si256(hi),
                                                 _mm256_cvtepu16_epi32(_mm256_extracti128_si256(c, 1))));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(near + g), _mm256_setzero_si256());
    }
    addCountsScalar(near, counts, g, n);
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

// The candidates one sample at a time (edrScanCandidate): the vectorised loops' remainder,
// and the whole scan without AVX2.
std::size_t candidatesScalar(const std::uint16_t* idx, std::size_t begin, std::size_t from,
                             std::size_t end, const EdrScanPlan& p, std::uint16_t* out)
{
    std::size_t m = 0;
    for (std::size_t i = from; i < end; ++i) {
        out[m] = static_cast<std::uint16_t>(i - begin);
        m += edrScanCandidate(p, idx[i]) ? 1 : 0;
    }
    return m;
}

std::size_t everySample(std::size_t begin, std::size_t end, std::uint16_t* out)
{
    for (std::size_t i = begin; i < end; ++i)
        out[i - begin] = static_cast<std::uint16_t>(i - begin);
    return end - begin;
}

#if defined(TRAJECTA_EDR_X86)
// The plan's test on sixteen 16-bit bins: their groups' fixed-point phase (three
// operations) and the extra groups, a lane of ones for each candidate.
struct CandidateTest {
    __m128i shift;
    __m256i mulHigh, mulLow, offset, last, e[5];
    [[gnu::target("avx2")]] explicit CandidateTest(const EdrScanPlan& p)
        : shift(_mm_cvtsi32_si128(static_cast<int>(p.shift))),
          mulHigh(_mm256_set1_epi16(static_cast<short>(p.mulHigh))),
          mulLow(_mm256_set1_epi16(static_cast<short>(p.mulLow))),
          offset(_mm256_set1_epi16(static_cast<short>(p.offset))),
          last(_mm256_set1_epi16(static_cast<short>(p.window - 1)))
    {
        for (int q = 0; q < 5; ++q)
            e[q] = _mm256_set1_epi16(static_cast<short>(p.extra[q]));
    }
    [[gnu::target("avx2")]] [[gnu::always_inline]] inline __m256i operator()(__m256i b) const
    {
        const __m256i g = _mm256_srl_epi16(b, shift);
        const __m256i phase = _mm256_add_epi16(
            _mm256_add_epi16(_mm256_mullo_epi16(g, mulHigh), _mm256_mulhi_epu16(g, mulLow)),
            offset);
        const __m256i near = _mm256_cmpeq_epi16(_mm256_min_epu16(phase, last), phase);
        const __m256i extra = _mm256_or_si256(
            _mm256_or_si256(_mm256_or_si256(_mm256_cmpeq_epi16(g, e[0]), _mm256_cmpeq_epi16(g, e[1])),
                            _mm256_or_si256(_mm256_cmpeq_epi16(g, e[2]), _mm256_cmpeq_epi16(g, e[3]))),
            _mm256_cmpeq_epi16(g, e[4]));
        return _mm256_or_si256(near, extra);
    }
};

// Sixteen samples a step, one branch for the sixteen. The bins come from memory (streamed
// there while sampling): a prefetch 2 kB ahead made the scan a tenth faster.
[[gnu::target("avx2")]] std::size_t candidatesAvx2(const std::uint16_t* idx, std::size_t begin,
                                                   std::size_t end, const EdrScanPlan& p,
                                                   std::uint16_t* out)
{
    const CandidateTest test(p);
    std::size_t i = begin, m = 0;
    for (; i + 16 <= end; i += 16) {
        _mm_prefetch(reinterpret_cast<const char*>(idx + i) + 2048, _MM_HINT_T0);
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i));
        unsigned bits = static_cast<unsigned>(_mm256_movemask_epi8(test(b)));
        while (bits) { // two bits a lane
            out[m++] = static_cast<std::uint16_t>(i - begin + static_cast<unsigned>(__builtin_ctz(bits)) / 2);
            bits &= bits - 1;
            bits &= bits - 1;
        }
    }
    return m + candidatesScalar(idx, begin, i, end, p, out + m);
}

// The same without a branch: each sixteen samples' numbers compressed to their candidates
// (vpcompressw on a 256-bit register; 512-bit ones slowed every run here) and stored whole,
// the output advanced by their count. A few percent of the samples are candidates, in
// most steps of sixteen: the AVX2 loop's branch was mispredicted there.
[[gnu::target("avx512f,avx512vl,avx512bw,avx512vbmi2")]] std::size_t
candidatesAvx512(const std::uint16_t* idx, std::size_t begin, std::size_t end,
                 const EdrScanPlan& p, std::uint16_t* out)
{
    const CandidateTest test(p);
    const __m256i step = _mm256_set1_epi16(16);
    std::size_t i = begin, m = 0;
    __m256i at = _mm256_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (; i + 16 <= end; i += 16) {
        _mm_prefetch(reinterpret_cast<const char*>(idx + i) + 2048, _MM_HINT_T0);
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx + i));
        const __mmask16 k = _mm256_movepi16_mask(test(b));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + m), _mm256_maskz_compress_epi16(k, at));
        m += static_cast<unsigned>(__builtin_popcount(k));
        at = _mm256_add_epi16(at, step);
    }
    return m + candidatesScalar(idx, begin, i, end, p, out + m);
}
#endif

} // namespace

std::size_t edrCandidates(EdrBlockIsa isa, const std::uint16_t* idx, std::size_t begin,
                          std::size_t end, const EdrScanPlan& plan, std::uint16_t* out)
{
    if (!plan.arithmetic)
        return everySample(begin, end, out);
#if defined(TRAJECTA_EDR_X86)
    // The compression needs AVX-512 BW and VBMI2, which the chain's Avx512 does not.
    static const bool compress =
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vbmi2");
    if (isa == EdrBlockIsa::Avx512 && compress)
        return candidatesAvx512(idx, begin, end, plan, out);
    if (isa == EdrBlockIsa::Avx512)
        return candidatesAvx2(idx, begin, end, plan, out);
    if (isa == EdrBlockIsa::Avx2)
        return candidatesAvx2(idx, begin, end, plan, out);
#endif
    (void)isa;
    return candidatesScalar(idx, begin, begin, end, plan, out);
}

void edrAddCounts(EdrBlockIsa isa, std::uint16_t* near, std::uint32_t* counts, std::size_t n)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa != EdrBlockIsa::Baseline)
        addCountsAvx2(near, counts, n);
    else
        addCountsSse2(near, counts, n);
#else
    (void)isa;
    addCountsScalar(near, counts, 0, n);
#endif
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

EdrScanPlan edrScanPlan(double origin, double spacing, double margin, unsigned shift)
{
    EdrScanPlan p;
    p.shift = shift;
    constexpr double k32 = 4294967296.0, k16 = 65536.0;
    const double inverse = 1.0 / spacing; // < 1
    const auto m = static_cast<std::uint32_t>(std::min(k32 - 1.0, std::round(inverse * k32)));
    p.mulHigh = static_cast<std::uint16_t>(m >> 16);
    p.mulLow = static_cast<std::uint16_t>(m & 0xffffu);
    // The phase of group 0 less the window's start, 1 - (1 + margin) / spacing.
    double start = -origin * inverse - (1.0 - (1.0 + margin) * inverse);
    start -= std::floor(start);
    const auto d = static_cast<std::uint32_t>(std::min(k32 - 1.0, start * k32));
    p.offset = static_cast<std::uint16_t>(d >> 16);
    // The window, wider by three units of 2^-16 for the roundings: the product's rounding
    // (half a unit at most over 65535 groups), its low half's carry and the truncations.
    p.window = static_cast<std::uint16_t>(
        std::min(k16 - 1.0, std::ceil((1.0 + 2.0 * margin) * inverse * k16) + 3.0));
    return p;
}

void edrFineBins(EdrBlockIsa isa, const double* x, std::size_t n, double lo, double scale,
                 double last, unsigned shift, std::uint16_t* idx, std::uint16_t* counts)
{
#if defined(TRAJECTA_EDR_X86)
    if (isa != EdrBlockIsa::Baseline)
        fineBinsAvx2(x, n, lo, scale, last, shift, idx, counts);
    else
        fineBinsSse2(x, n, lo, scale, last, shift, idx, counts);
#else
    (void)isa;
    fineBinsScalar(x, 0, n, lo, scale, last, shift, idx, counts);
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
