// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "stats/sampling.h"

namespace trajecta::core {

SampledValue SampledValue::constant(double v)
{
    SampledValue s;
    s.best = s.lo = s.hi = v;
    return s;
}

SampledValue SampledValue::uniform(double best, double lo, double hi)
{
    SampledValue s;
    s.kind = Kind::Uniform;
    s.best = best;
    s.lo = lo;
    s.hi = hi;
    return s;
}

SampledValue SampledValue::normal(double mean, double sd)
{
    SampledValue s;
    s.kind = Kind::Normal;
    s.best = s.lo = s.hi = mean;
    s.sd = sd;
    return s;
}

SampledValue SampledValue::from(const UncertainQuantity& q, SampleLimits limits)
{
    SampledValue s;
    switch (q.distribution) {
    case Distribution::None:
        s = constant(q.si());
        break;
    case Distribution::Normal:
        s = normal(q.si(), q.sd.si);
        break;
    case Distribution::PlusMinus:
    case Distribution::Range:
    case Distribution::Relative:
        s = uniform(q.si(), q.lowerSI(), q.upperSI());
        break;
    }
    s.limits = limits;
    return s;
}

bool SampledValue::varies() const
{
    switch (kind) {
    case Kind::Constant:
        return false;
    case Kind::Uniform:
        return hi != lo;
    case Kind::Normal:
        return sd != 0.0;
    }
    return false;
}

Sampler::Sampler(const SampledValue& v, int maxRedraws)
    : m_normal(v.kind == SampledValue::Kind::Normal),
      m_base(m_normal                                ? v.best
             : v.kind == SampledValue::Kind::Uniform ? v.lo
                                                     : v.best),
      m_width(v.hi - v.lo), m_sd(v.sd), m_best(v.best), m_limits(v.limits),
      m_maxRedraws(maxRedraws < 0 ? 0 : maxRedraws)
{
    if (!v.varies())
        m_mode = Mode::Constant;
    else if (m_normal)
        m_mode = Mode::Truncated;
    else if (m_limits.contains(v.lo) && m_limits.contains(v.hi))
        m_mode = Mode::Uniform; // [lo, hi) inside the limits: nothing to check
    else
        m_mode = Mode::Truncated;
}

double Sampler::truncated(RandomStream& rng, std::size_t& redraws, bool& rejected) const
{
    for (int i = 0; i <= m_maxRedraws; ++i) {
        const double x = m_normal ? m_base + m_sd * rng.normal() : m_base + m_width * rng.uniform();
        if (m_limits.contains(x))
            return x;
        if (i < m_maxRedraws)
            ++redraws;
    }
    rejected = true;
    return m_best;
}

} // namespace trajecta::core
