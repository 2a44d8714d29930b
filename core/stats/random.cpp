// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "stats/random.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TRAJECTA_RANDOM_X86 1
#endif

namespace trajecta::core {

namespace {

void fillScalar(Xoshiro256Plus (&g)[4], double* out, std::size_t n)
{
    Xoshiro256Plus g0 = g[0], g1 = g[1], g2 = g[2], g3 = g[3];
    for (std::size_t i = 0; i + 4 <= n; i += 4) {
        out[i] = g0.next();
        out[i + 1] = g1.next();
        out[i + 2] = g2.next();
        out[i + 3] = g3.next();
    }
    g[0] = g0;
    g[1] = g1;
    g[2] = g2;
    g[3] = g3;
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

// The four lanes in one register: xoshiro256+'s step on each 64-bit element. The uniform
// (r >> 11) 2^-53 without a 64-bit integer conversion (AVX2 has none): h = r >> 12 < 2^52
// becomes a double exactly as the bits of 2^52 + h less 2^52, and bit 11 of r adds 2^-53:
// h 2^-52 + b 2^-53 = (r >> 11) 2^-53, every step exact (53 bits fit a double).
[[gnu::target("avx2")]] void fillAvx2(Xoshiro256Plus (&g)[4], double* out, std::size_t n)
{
    alignas(32) std::uint64_t a[4][4]; // [word][lane]
    toWords(g, a);
    __m256i s0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[0]));
    __m256i s1 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[1]));
    __m256i s2 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[2]));
    __m256i s3 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[3]));
    const __m256i exponent52 = _mm256_set1_epi64x(0x4330000000000000LL); // the bits of 2^52
    const __m256i bit11 = _mm256_set1_epi64x(std::int64_t(1) << 11);
    const __m256d two52 = _mm256_set1_pd(0x1.0p52), scale = _mm256_set1_pd(0x1.0p-52);
    const __m256d lsb = _mm256_set1_pd(0x1.0p-53);
    for (std::size_t i = 0; i + 4 <= n; i += 4) {
        const __m256i r = _mm256_add_epi64(s0, s3);
        const __m256i t = _mm256_slli_epi64(s1, 17);
        s2 = _mm256_xor_si256(s2, s0);
        s3 = _mm256_xor_si256(s3, s1);
        s1 = _mm256_xor_si256(s1, s2);
        s0 = _mm256_xor_si256(s0, s3);
        s2 = _mm256_xor_si256(s2, t);
        s3 = _mm256_or_si256(_mm256_slli_epi64(s3, 45), _mm256_srli_epi64(s3, 19));
        const __m256i h = _mm256_or_si256(_mm256_srli_epi64(r, 12), exponent52);
        const __m256d hd = _mm256_sub_pd(_mm256_castsi256_pd(h), two52);
        const __m256i b = _mm256_cmpeq_epi64(_mm256_and_si256(r, bit11), bit11);
        const __m256d bd = _mm256_and_pd(_mm256_castsi256_pd(b), lsb);
        _mm256_storeu_pd(out + i, _mm256_add_pd(_mm256_mul_pd(hd, scale), bd));
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[0]), s0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[1]), s1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[2]), s2);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[3]), s3);
    fromWords(a, g);
}

// The same step with AVX-512 on 256-bit registers: the rotation is one instruction, and the
// 53-bit integer r >> 11 converts to double exactly in one (vcvtuqq2pd): 12 operations a
// step instead of 19. The fill (14 % of an EDR Monte Carlo with AVX2) is limited by that
// count.
[[gnu::target("avx512f,avx512vl,avx512dq")]] void fillAvx512(Xoshiro256Plus (&g)[4], double* out,
                                                              std::size_t n)
{
    alignas(32) std::uint64_t a[4][4]; // [word][lane]
    toWords(g, a);
    __m256i s0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[0]));
    __m256i s1 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[1]));
    __m256i s2 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[2]));
    __m256i s3 = _mm256_load_si256(reinterpret_cast<const __m256i*>(a[3]));
    const __m256d scale = _mm256_set1_pd(0x1.0p-53);
    for (std::size_t i = 0; i + 4 <= n; i += 4) {
        const __m256i r = _mm256_add_epi64(s0, s3);
        const __m256i t = _mm256_slli_epi64(s1, 17);
        s2 = _mm256_xor_si256(s2, s0);
        s3 = _mm256_xor_si256(s3, s1);
        s1 = _mm256_xor_si256(s1, s2);
        s0 = _mm256_xor_si256(s0, s3);
        s2 = _mm256_xor_si256(s2, t);
        s3 = _mm256_rol_epi64(s3, 45);
        _mm256_storeu_pd(out + i,
                         _mm256_mul_pd(_mm256_cvtepu64_pd(_mm256_srli_epi64(r, 11)), scale));
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[0]), s0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[1]), s1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[2]), s2);
    _mm256_store_si256(reinterpret_cast<__m256i*>(a[3]), s3);
    fromWords(a, g);
}
#endif

} // namespace

void xoshiroFillLanes(Xoshiro256Plus (&g)[4], double* out, std::size_t n, XoshiroIsa isa)
{
#if defined(TRAJECTA_RANDOM_X86)
    if (isa == XoshiroIsa::Avx512) {
        fillAvx512(g, out, n);
        return;
    }
    if (isa == XoshiroIsa::Avx2) {
        fillAvx2(g, out, n);
        return;
    }
#endif
    (void)isa;
    fillScalar(g, out, n);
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
