// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The distributions of every Monte Carlo in Trajecta, drawn from the one generator
// (stats/random.h): a case-file uncertainty becomes a SampledValue (pm, range and rel are
// uniform on their support, sd is normal around the value), and a Sampler draws it.
// Physical limits truncate a distribution by redraw: a draw outside the limits is thrown
// away and drawn again, up to kMaxRedraws times; when every draw falls outside, the draw
// is rejected and the caller leaves the sample out (and counts it).

#include "stats/random.h"
#include "units/quantity.h"

#include <cstddef>
#include <limits>

namespace trajecta::core {

/// Physical limits of a sampled value, SI. An open end excludes the limit itself.
struct SampleLimits {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    /// Limits v > lo.
    static SampleLimits above(double lo)
    {
        return {lo, std::numeric_limits<double>::infinity(), true, false};
    }
    /// Limits lo <= v <= hi.
    static SampleLimits closed(double lo, double hi) { return {lo, hi, false, false}; }
};

/// How many times a draw outside the physical limits is redrawn before it is rejected.
inline constexpr int kMaxRedraws = 1000;

/// A scalar input in sampling form (SI): a constant, a uniform on [lo, hi] or a normal
/// (mean `best`, standard deviation `sd`), each truncated to `limits`.
struct SampledValue {
    enum class Kind { Constant, Uniform, Normal };
    Kind kind = Kind::Constant;
    double best = 0.0;
    double lo = 0.0, hi = 0.0; ///< uniform support
    double sd = 0.0;           ///< normal standard deviation
    SampleLimits limits;

    static SampledValue constant(double v);
    static SampledValue uniform(double best, double lo, double hi);
    static SampledValue normal(double mean, double sd);
    /// From a case-file quantity: None is a constant, pm / range / rel a uniform on
    /// [lowerSI, upperSI], sd a normal around the value.
    static SampledValue from(const UncertainQuantity& q, SampleLimits limits = {});
    /// True when a draw can differ from the best estimate.
    bool varies() const;
};

/// A SampledValue prepared for drawing: constants cost no random number, and a uniform
/// whose support lies inside its limits needs no check.
class Sampler {
public:
    Sampler() = default;
    explicit Sampler(const SampledValue& v, int maxRedraws = kMaxRedraws);

    bool constant() const { return m_mode == Mode::Constant; }
    double best() const { return m_best; }
    /// True when a draw takes a fixed number of uniforms (none for a constant, one for a
    /// uniform inside its limits) and is never rejected: the draw is then
    /// base() + width() * u, which lets a Monte Carlo draw a block of samples at once.
    bool fixedDraw() const { return m_mode != Mode::Truncated; }
    /// The constant, or the uniform's lower end.
    double base() const { return m_base; }
    /// The uniform's width (hi - lo).
    double width() const { return m_width; }

    /// One draw. Draws outside the limits are redrawn (`redraws` counts them); when
    /// maxRedraws + 1 draws all fall outside, `rejected` is set and the best estimate is
    /// returned.
    [[gnu::always_inline]] double operator()(RandomStream& rng, std::size_t& redraws,
                                             bool& rejected) const
    {
        if (m_mode == Mode::Constant)
            return m_base;
        if (m_mode == Mode::Uniform)
            return m_base + m_width * rng.uniform();
        return truncated(rng, redraws, rejected);
    }
    /// The same without counting redraws.
    [[gnu::always_inline]] double operator()(RandomStream& rng, bool& rejected) const
    {
        std::size_t redraws = 0;
        return (*this)(rng, redraws, rejected);
    }

private:
    enum class Mode { Constant, Uniform, Truncated };
    [[gnu::noinline]] double truncated(RandomStream& rng, std::size_t& redraws,
                                       bool& rejected) const;

    Mode m_mode = Mode::Constant;
    bool m_normal = false;
    double m_base = 0.0;  ///< the constant, the uniform's lower end or the normal's mean
    double m_width = 0.0; ///< uniform: hi - lo
    double m_sd = 0.0;
    double m_best = 0.0;
    SampleLimits m_limits;
    int m_maxRedraws = kMaxRedraws;
};

} // namespace trajecta::core
