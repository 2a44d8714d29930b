// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/corridor.h"

#include <algorithm>
#include <cmath>

namespace trajecta::core {

double EdrCorridor::lower(double reading) const
{
    if (reading == 0.0)
        return -m_p.threshold;
    return m_p.lowerFactor * reading;
}

double EdrCorridor::upper(double reading) const
{
    if (reading == 0.0)
        return m_p.threshold;
    const double u = upperMagnitude(std::abs(reading));
    return reading < 0.0 ? -u : u;
}

double EdrCorridor::upperInverse(double reading) const
{
    const double m = std::abs(reading);
    double t;
    if (m <= m_p.threshold)
        t = std::max(0.0, lowerBreakpoint());
    else if (m <= m_p.upperFactor * upperBreakpoint())
        t = m - m_p.offset;
    else
        t = m / m_p.upperFactor;
    // With edited parameters the middle band can be empty; never return more than m.
    t = std::min(t, m);
    return reading < 0.0 ? -t : t;
}

} // namespace trajecta::core
