// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The one random-number generator of every Monte Carlo in Trajecta (pedestrian and EDR):
// xoshiro256+ (Blackman and Vigna 2018) seeded by splitmix64 (Steele, Lea and Flood 2014).
// Written here rather than taken from <random>, whose distributions differ between
// standard libraries: the same case and seed give the same numbers, and so the same bytes
// of output, with any compiler, standard library and thread count.
//
// Streams. A Monte Carlo cuts its samples into fixed chunks and draws chunk k from its own
// stream RandomStream(seed, k), so that a chunk's numbers depend only on (seed, k) and not
// on which thread runs it. A stream interleaves four xoshiro256+ generators (lanes); lane
// l of stream (seed, k) starts from the state of four successive splitmix64 outputs of
//     x0 = seed XOR ((4 k + l) * 0xd1342543de82ef95 + 0x2545f4914f6cdd1d)    (mod 2^64).
// The uniforms of a stream are lane 0, 1, 2, 3, 0, 1, ... in turn (four independent
// chains let the processor compute them side by side; the order is fixed). Where the
// processor has AVX2 or AVX-512 (chosen at run time), the four lanes are stepped in one
// register: the same integer operations, and the same conversion to double (exact), so the
// same bits.
//
// Uniform: the top 53 bits of a xoshiro256+ output divided by 2^53, on [0, 1).
// Normal: the Marsaglia polar method (Marsaglia and Bray 1964) on pairs of uniforms, each
// accepted pair giving two standard normals (the second kept for the next call). It needs
// only sqrt (exact in IEEE arithmetic) and log.

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace trajecta::core {

/// One step of splitmix64: advances `state` and returns the next output.
inline std::uint64_t splitmix64(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// xoshiro256+ state and step.
struct Xoshiro256Plus {
    std::uint64_t s[4];

    /// The next 64-bit output.
    [[gnu::always_inline]] std::uint64_t nextBits()
    {
        const std::uint64_t result = s[0] + s[3];
        const std::uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = (s[3] << 45) | (s[3] >> 19);
        return result;
    }
    /// The next uniform on [0, 1) with 53 random bits.
    [[gnu::always_inline]] double next()
    {
        return static_cast<double>(nextBits() >> 11) * 0x1.0p-53;
    }
};

/// Which version of the lanes' loop runs: one lane at a time, the four lanes in one AVX2
/// register, or in one register with AVX-512's rotation and 64-bit conversion (AVX-512 F,
/// VL and DQ on 256-bit registers: fewer operations a step, the same bits).
enum class XoshiroIsa { Scalar, Avx2, Avx512 };
/// The uniforms of four interleaved generators, lane 0, 1, 2, 3, 0, ... (n a multiple of
/// 4): out[4 i + l] = g[l].next(). `isa` must be one this processor runs
/// (xoshiroIsaAvailable); the numbers are the same bits with each.
void xoshiroFillLanes(Xoshiro256Plus (&g)[4], double* out, std::size_t n, XoshiroIsa isa);
/// One column of uniform draws: x[i] = (base + width u) - offset, u the number of sample i
/// in this column's slot (xoshiroFillColumns), the arithmetic in that order. The offset
/// (0 for a plain draw) is for a draw about a reference value, an angle less its best
/// estimate.
struct UniformColumn {
    double base, width, offset;
    double* x;
};
/// The lanes' next `samples` x `stride` numbers (a multiple of 4), taken sample by sample
/// (number i stride + s is sample i's in slot s), as columns: columns[s].x[i] for
/// i < samples, s < stride. The same numbers as xoshiroFillLanes, and the same bits with
/// each version. `scratch` holds samples stride + 1 doubles (the vector version reads one
/// past the numbers).
void xoshiroFillColumns(Xoshiro256Plus (&g)[4], const UniformColumn* columns, std::size_t stride,
                        std::size_t samples, double* scratch, XoshiroIsa isa);
/// True when this processor runs that version.
bool xoshiroIsaAvailable(XoshiroIsa isa);
/// The fastest version this processor runs.
XoshiroIsa xoshiroBestIsa();

/// The random numbers of one chunk of a Monte Carlo (see the seeding rule above).
class RandomStream {
public:
    static constexpr std::uint64_t kLanes = 4;

    RandomStream(std::uint64_t seed, std::uint64_t chunk)
    {
        for (std::uint64_t lane = 0; lane < kLanes; ++lane) {
            std::uint64_t x =
                seed ^ ((chunk * kLanes + lane) * 0xd1342543de82ef95ULL + 0x2545f4914f6cdd1dULL);
            for (auto& w : m_g[lane].s)
                w = splitmix64(x);
        }
    }

    /// Uniform on [0, 1) with 53 random bits.
    [[gnu::always_inline]] double uniform()
    {
        if (m_pos == kBuffer)
            refill();
        return m_buf[m_pos++];
    }
    /// The next n uniforms into `out`: the same numbers as n calls of uniform(). The rest
    /// of the buffer is copied; then, the buffer being used up (lane 0 comes next), whole
    /// groups of four go straight from the lanes into `out`, and the last few through a
    /// new buffer.
    void fill(double* out, std::size_t n)
    {
        const std::size_t rest = n < kBuffer - m_pos ? n : kBuffer - m_pos;
        for (std::size_t i = 0; i < rest; ++i)
            out[i] = m_buf[m_pos + i];
        m_pos += rest;
        out += rest;
        n -= rest;
        if (n == 0)
            return;
        const std::size_t direct = n / kLanes * kLanes;
        xoshiroFillLanes(m_g, out, direct, m_isa);
        out += direct;
        n -= direct;
        if (n == 0)
            return;
        refill();
        for (std::size_t i = 0; i < n; ++i)
            out[i] = m_buf[i];
        m_pos = n;
    }
    /// The next samples x stride uniforms, the numbers of fill(), as columns of draws
    /// (UniformColumn): sample i's number in slot s, i stride + s, gives columns[s].x[i].
    /// Straight from the lanes when the buffer is used up and the count a multiple of four
    /// (xoshiroFillColumns), else through fill(). `scratch`: samples stride + 1 doubles.
    void fillColumns(const UniformColumn* columns, std::size_t stride, std::size_t samples,
                     double* scratch);
    /// Uniform on [lo, hi) (lo + (hi - lo) u).
    [[gnu::always_inline]] double uniform(double lo, double hi)
    {
        return lo + (hi - lo) * uniform();
    }
    /// Standard normal (Marsaglia polar method).
    double normal()
    {
        if (m_haveSpare) {
            m_haveSpare = false;
            return m_spare;
        }
        double u, v, q;
        do {
            u = 2.0 * uniform() - 1.0;
            v = 2.0 * uniform() - 1.0;
            q = u * u + v * v;
        } while (q >= 1.0 || q == 0.0);
        const double f = std::sqrt(-2.0 * std::log(q) / q);
        m_spare = v * f;
        m_haveSpare = true;
        return u * f;
    }

private:
    static constexpr std::size_t kBuffer = 256;

    void refill()
    {
        xoshiroFillLanes(m_g, m_buf, kBuffer, m_isa);
        m_pos = 0;
    }

    Xoshiro256Plus m_g[kLanes];
    double m_buf[kBuffer];
    std::size_t m_pos = kBuffer;
    double m_spare = 0.0;
    bool m_haveSpare = false;
    XoshiroIsa m_isa = xoshiroBestIsa();
};

} // namespace trajecta::core
