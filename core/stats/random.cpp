// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "stats/random.h"

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TRAJECTA_RANDOM_X86 1
#endif

namespace trajecta::core {

namespace {

// A generator's next number: the uniform u, or with Integers u 2^53 (an integer below
// 2^53, exact as a double).
template <bool Integers> [[gnu::always_inline]] inline double draw(Xoshiro256Plus& g)
{
    if constexpr (Integers)
        return static_cast<double>(g.nextBits() >> 11);
    else
        return g.next();
}

template <bool Integers> void fillScalar(Xoshiro256Plus (&g)[4], double* out, std::size_t n)
{
    Xoshiro256Plus g0 = g[0], g1 = g[1], g2 = g[2], g3 = g[3];
    for (std::size_t i = 0; i + 4 <= n; i += 4) {
        out[i] = draw<Integers>(g0);
        out[i + 1] = draw<Integers>(g1);
        out[i + 2] = draw<Integers>(g2);
        out[i + 3] = draw<Integers>(g3);
    }
    g[0] = g0;
    g[1] = g1;
    g[2] = g2;
    g[3] = g3;
}

// The columns' arithmetic on the numbers u, or with Integers on k = u 2^53 with the widths
// times 2^-53: the same product exactly, when width 2^-53 is itself exact (k and u, width
// and width 2^-53 differ by powers of two), and the fill has one multiplication fewer.
// True when every width allows it; false for a NaN width (then u).
bool integerWidths(const UniformColumn* c, std::size_t stride)
{
    for (std::size_t s = 0; s < stride; ++s)
        if (!(c[s].width * 0x1.0p-53 * 0x1.0p53 == c[s].width))
            return false;
    return true;
}

// Columns from sample-major numbers u (number i stride + s for sample i, slot s), one by
// one; `scale` 2^-53 for integers (folded into the width), else 1.
void scalarColumns(const double* u, const UniformColumn* c, std::size_t stride, std::size_t samples,
                   double scale)
{
    for (std::size_t s = 0; s < stride; ++s) {
        const double base = c[s].base, width = c[s].width * scale, offset = c[s].offset;
        double* x = c[s].x;
        for (std::size_t i = 0; i < samples; ++i)
            x[i] = (base + width * u[i * stride + s]) - offset;
    }
}

#if defined(TRAJECTA_RANDOM_X86)
// The lanes' states as words: a[w] holds word w of the four lanes, one register's worth.
void toWords(const Xoshiro256Plus (&g)[4], std::uint64_t (&a)[4][4])
{
    for (int l = 0; l < 4; ++l)
        for (int w = 0; w < 4; ++w)
            a[w][l] = g[l].s[w];
}

void fromWords(const std::uint64_t (&a)[4][4], Xoshiro256Plus (&g)[4])
{
    for (int l = 0; l < 4; ++l)
        for (int w = 0; w < 4; ++w)
            g[l].s[w] = a[w][l];
}

// The four lanes' words in four registers (s[w] word w of each lane).
struct LaneWords {
    __m256i s[4];
};

[[gnu::target("avx2")]] LaneWords loadWords(const Xoshiro256Plus (&g)[4])
{
    alignas(32) std::uint64_t a[4][4]; // [word][lane]
    toWords(g, a);
    LaneWords w;
    for (int j = 0; j < 4; ++j)
        w.s[j] = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[j]));
    return w;
}

[[gnu::target("avx2")]] void storeWords(const LaneWords& w, Xoshiro256Plus (&g)[4])
{
    alignas(32) std::uint64_t a[4][4];
    for (int j = 0; j < 4; ++j)
        _mm256_store_si256(reinterpret_cast<__m256i*>(a[j]), w.s[j]);
    fromWords(a, g);
}

// xoshiro256+'s step on each lane: returns the output r = s0 + s3.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i stepAvx2(__m256i& s0, __m256i& s1,
                                                                    __m256i& s2, __m256i& s3)
{
    const __m256i r = _mm256_add_epi64(s0, s3);
    const __m256i t = _mm256_slli_epi64(s1, 17);
    s2 = _mm256_xor_si256(s2, s0);
    s3 = _mm256_xor_si256(s3, s1);
    s1 = _mm256_xor_si256(s1, s2);
    s0 = _mm256_xor_si256(s0, s3);
    s2 = _mm256_xor_si256(s2, t);
    s3 = _mm256_or_si256(_mm256_slli_epi64(s3, 45), _mm256_srli_epi64(s3, 19));
    return r;
}

// The uniform (r >> 11) 2^-53 without a 64-bit integer conversion (AVX2 has none):
// h = r >> 12 < 2^52 becomes a double exactly as the bits of 2^52 + h less 2^52, and bit
// 11 of r adds 2^-53: h 2^-52 + b 2^-53 = (r >> 11) 2^-53, every step exact (53 bits fit a
// double). With Integers 2 h + b = r >> 11.
template <bool Integers>
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d toDoubleAvx2(__m256i r)
{
    const __m256i exponent52 = _mm256_set1_epi64x(0x4330000000000000LL); // the bits of 2^52
    const __m256i bit11 = _mm256_set1_epi64x(std::int64_t(1) << 11);
    const __m256d two52 = _mm256_set1_pd(0x1.0p52);
    const __m256d scale = _mm256_set1_pd(Integers ? 2.0 : 0x1.0p-52);
    const __m256d lsb = _mm256_set1_pd(Integers ? 1.0 : 0x1.0p-53);
    const __m256i h = _mm256_or_si256(_mm256_srli_epi64(r, 12), exponent52);
    const __m256d hd = _mm256_sub_pd(_mm256_castsi256_pd(h), two52);
    const __m256i b = _mm256_cmpeq_epi64(_mm256_and_si256(r, bit11), bit11);
    const __m256d bd = _mm256_and_pd(_mm256_castsi256_pd(b), lsb);
    return _mm256_add_pd(_mm256_mul_pd(hd, scale), bd);
}

// The same step with AVX-512 on 256-bit registers: the rotation is one instruction, and so
// are the three exclusive ors of three words (vpternlogq; s1 ^ s2 ^ s0, s2 ^ s0 ^ t and
// s0 ^ s3 ^ s1 are the step's new words).
[[gnu::target("avx512f,avx512vl,avx512dq"), gnu::always_inline]] inline __m256i
stepAvx512(__m256i& s0, __m256i& s1, __m256i& s2, __m256i& s3)
{
    constexpr int kXor3 = 0x96; // a ^ b ^ c
    const __m256i r = _mm256_add_epi64(s0, s3);
    const __m256i t = _mm256_slli_epi64(s1, 17);
    const __m256i s1n = _mm256_ternarylogic_epi64(s1, s2, s0, kXor3);
    const __m256i s2n = _mm256_ternarylogic_epi64(s2, s0, t, kXor3);
    const __m256i s0n = _mm256_ternarylogic_epi64(s0, s3, s1, kXor3);
    s3 = _mm256_rol_epi64(_mm256_xor_si256(s3, s1), 45);
    s0 = s0n;
    s1 = s1n;
    s2 = s2n;
    return r;
}

// The 53-bit integer r >> 11 converts to double exactly in one instruction (vcvtuqq2pd).
template <bool Integers>
[[gnu::target("avx512f,avx512vl,avx512dq"), gnu::always_inline]] inline __m256d
toDoubleAvx512(__m256i r)
{
    const __m256d k = _mm256_cvtepu64_pd(_mm256_srli_epi64(r, 11));
    return Integers ? k : _mm256_mul_pd(k, _mm256_set1_pd(0x1.0p-53));
}

template <bool Integers>
[[gnu::target("avx2")]] void fillAvx2(Xoshiro256Plus (&g)[4], double* out, std::size_t n)
{
    LaneWords w = loadWords(g);
    __m256i s0 = w.s[0], s1 = w.s[1], s2 = w.s[2], s3 = w.s[3];
    for (std::size_t i = 0; i + 4 <= n; i += 4)
        _mm256_storeu_pd(out + i, toDoubleAvx2<Integers>(stepAvx2(s0, s1, s2, s3)));
    storeWords({{s0, s1, s2, s3}}, g);
}

// 11 operations a step with the store (10 with Integers), against 12 with two-word
// exclusive ors and 19 with AVX2; two steps a turn of the loop. The fill is limited by
// that count (the lanes' chain is two operations a step: s3 ^ s1, rotated).
template <bool Integers>
[[gnu::target("avx512f,avx512vl,avx512dq")]] void fillAvx512(Xoshiro256Plus (&g)[4], double* out,
                                                             std::size_t n)
{
    LaneWords w = loadWords(g);
    __m256i s0 = w.s[0], s1 = w.s[1], s2 = w.s[2], s3 = w.s[3];
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        _mm256_storeu_pd(out + i, toDoubleAvx512<Integers>(stepAvx512(s0, s1, s2, s3)));
        _mm256_storeu_pd(out + i + 4, toDoubleAvx512<Integers>(stepAvx512(s0, s1, s2, s3)));
    }
    if (i + 4 <= n)
        _mm256_storeu_pd(out + i, toDoubleAvx512<Integers>(stepAvx512(s0, s1, s2, s3)));
    storeWords({{s0, s1, s2, s3}}, g);
}

// (base + width u) - offset, rounded at each operation as in the scalar code, or without
// the subtraction (Offsets false: every offset +0, and x - (+0) is x, -0 and NaN included).
// The AVX2 target has no FMA; should this be inlined where FMA is enabled (AVX-512
// implies it), GCC would contract the product and the sum into one fused multiply-add,
// which rounds once and so changes the bits: the empty asm hides the product from it.
template <bool Offsets>
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d drawAvx2(__m256d base, __m256d width,
                                                                    __m256d offset, __m256d u)
{
    __m256d product = _mm256_mul_pd(width, u);
    asm("" : "+v"(product));
    const __m256d x = _mm256_add_pd(base, product);
    return Offsets ? _mm256_sub_pd(x, offset) : x;
}

// True when the offset is +0 (not -0, not NaN), whose subtraction changes nothing.
bool zeroOffset(double offset)
{
    return offset == 0.0 && !std::signbit(offset);
}

// Two rows of a tile in one register: numbers k, k + 1 of the rows at r and r + 2 stride.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d
tileRows(const double* r, std::size_t stride, std::size_t k)
{
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(r + k)),
                                _mm_loadu_pd(r + 2 * stride + k), 1);
}

// The columns of slots 0 .. Columns - 1 of u (sample-major, stride p), from tiles of four
// samples: the 128-bit halves of the rows of samples i and i + 2 (i + 1 and i + 3) of two
// slots in one register, so that one unpack gives a slot's four values. Four unpacks and
// four inserts for 16 values, where strided loads take twelve shuffles. A tile of slots
// s .. s + 3 reads up to u[i p + s + 3].
template <int Columns, bool Offsets>
[[gnu::target("avx2"), gnu::always_inline]] inline void
tilesAvx2(const double* u, std::size_t p, std::size_t samples, const UniformColumn* c, double scale)
{
    static_assert(Columns >= 1 && Columns <= 4);
    __m256d base[Columns], width[Columns], offset[Columns];
    double* x[Columns];
    for (int j = 0; j < Columns; ++j) {
        base[j] = _mm256_set1_pd(c[j].base);
        width[j] = _mm256_set1_pd(c[j].width * scale);
        offset[j] = _mm256_set1_pd(c[j].offset);
        x[j] = c[j].x;
    }
    for (std::size_t i = 0; i < samples; i += 4) {
        const double* r = u + i * p;
        const __m256d a = tileRows(r, p, 0), b = tileRows(r + p, p, 0);
        _mm256_storeu_pd(x[0] + i,
                         drawAvx2<Offsets>(base[0], width[0], offset[0], _mm256_unpacklo_pd(a, b)));
        if constexpr (Columns >= 2)
            _mm256_storeu_pd(x[1] + i, drawAvx2<Offsets>(base[1], width[1], offset[1],
                                                         _mm256_unpackhi_pd(a, b)));
        if constexpr (Columns >= 3) {
            const __m256d e = tileRows(r, p, 2), f = tileRows(r + p, p, 2);
            _mm256_storeu_pd(x[2] + i, drawAvx2<Offsets>(base[2], width[2], offset[2],
                                                         _mm256_unpacklo_pd(e, f)));
            if constexpr (Columns >= 4)
                _mm256_storeu_pd(x[3] + i, drawAvx2<Offsets>(base[3], width[3], offset[3],
                                                             _mm256_unpackhi_pd(e, f)));
        }
    }
}

// One group of slots, with the subtraction only when an offset is not +0 (angles).
template <int Columns>
[[gnu::target("avx2"), gnu::always_inline]] inline void
groupAvx2(const double* u, std::size_t p, std::size_t samples, const UniformColumn* c, double scale)
{
    bool offsets = false;
    for (int j = 0; j < Columns; ++j)
        offsets = offsets || !zeroOffset(c[j].offset);
    if (offsets)
        tilesAvx2<Columns, true>(u, p, samples, c, scale);
    else
        tilesAvx2<Columns, false>(u, p, samples, c, scale);
}

// Every column (samples a multiple of 4): slots in fours, the last three, two or one in a
// group of their own, which reads u[samples p] at most, one past the numbers.
[[gnu::target("avx2")]] void columnsAvx2(const double* u, const UniformColumn* c, std::size_t p,
                                         std::size_t samples, double scale)
{
    std::size_t s = 0;
    for (; p - s >= 4; s += 4)
        groupAvx2<4>(u + s, p, samples, c + s, scale);
    switch (p - s) {
    case 3:
        groupAvx2<3>(u + s, p, samples, c + s, scale);
        break;
    case 2:
        groupAvx2<2>(u + s, p, samples, c + s, scale);
        break;
    case 1:
        groupAvx2<1>(u + s, p, samples, c + s, scale);
        break;
    default:
        break;
    }
}
#endif

template <bool Integers>
void fillLanes(Xoshiro256Plus (&g)[4], double* out, std::size_t n, XoshiroIsa isa)
{
#if defined(TRAJECTA_RANDOM_X86)
    if (isa == XoshiroIsa::Avx512) {
        fillAvx512<Integers>(g, out, n);
        return;
    }
    if (isa == XoshiroIsa::Avx2) {
        fillAvx2<Integers>(g, out, n);
        return;
    }
#endif
    (void)isa;
    fillScalar<Integers>(g, out, n);
}

// Sample-major numbers (integers or uniforms, `scale` 2^-53 or 1) into the columns.
void toColumns(const double* u, const UniformColumn* c, std::size_t stride, std::size_t samples,
               double scale, XoshiroIsa isa)
{
#if defined(TRAJECTA_RANDOM_X86)
    if (isa != XoshiroIsa::Scalar && samples % 4 == 0) {
        columnsAvx2(u, c, stride, samples, scale);
        return;
    }
#endif
    (void)isa;
    scalarColumns(u, c, stride, samples, scale);
}

} // namespace

void xoshiroFillLanes(Xoshiro256Plus (&g)[4], double* out, std::size_t n, XoshiroIsa isa)
{
    fillLanes<false>(g, out, n, isa);
}

void xoshiroFillColumns(Xoshiro256Plus (&g)[4], const UniformColumn* columns, std::size_t stride,
                        std::size_t samples, double* scratch, XoshiroIsa isa)
{
    if (integerWidths(columns, stride)) {
        fillLanes<true>(g, scratch, samples * stride, isa);
        toColumns(scratch, columns, stride, samples, 0x1.0p-53, isa);
    } else {
        fillLanes<false>(g, scratch, samples * stride, isa);
        toColumns(scratch, columns, stride, samples, 1.0, isa);
    }
}

void RandomStream::fillColumns(const UniformColumn* columns, std::size_t stride,
                               std::size_t samples, double* scratch)
{
    if (m_pos == kBuffer && samples * stride % kLanes == 0) {
        xoshiroFillColumns(m_g, columns, stride, samples, scratch, m_isa);
        return;
    }
    fill(scratch, samples * stride);
    toColumns(scratch, columns, stride, samples, 1.0, m_isa);
}

bool xoshiroIsaAvailable(XoshiroIsa isa)
{
#if defined(TRAJECTA_RANDOM_X86)
    static const bool avx2 = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    static const bool avx512 = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512dq");
    }();
    switch (isa) {
    case XoshiroIsa::Scalar:
        return true;
    case XoshiroIsa::Avx2:
        return avx2;
    case XoshiroIsa::Avx512:
        return avx512;
    }
    return false;
#else
    return isa == XoshiroIsa::Scalar;
#endif
}

XoshiroIsa xoshiroBestIsa()
{
    static const XoshiroIsa best = xoshiroIsaAvailable(XoshiroIsa::Avx512) ? XoshiroIsa::Avx512
                                   : xoshiroIsaAvailable(XoshiroIsa::Avx2) ? XoshiroIsa::Avx2
                                                                           : XoshiroIsa::Scalar;
    return best;
}

} // namespace trajecta::core
