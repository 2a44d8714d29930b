// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "stats/percentile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajecta::core {

std::size_t percentileRank(double p, std::size_t n)
{
    if (n == 0)
        return 0;
    const double clamped = std::clamp(p, 0.0, 1.0);
    const auto k = static_cast<std::size_t>(std::llround(clamped * static_cast<double>(n - 1)));
    return std::min(k, n - 1);
}

double percentileOfSorted(std::span<const double> sorted, double p)
{
    if (sorted.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return sorted[percentileRank(p, sorted.size())];
}

double selectPercentile(std::span<double> values, double p)
{
    if (values.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const auto k = values.begin() + static_cast<std::ptrdiff_t>(percentileRank(p, values.size()));
    std::nth_element(values.begin(), k, values.end());
    return *k;
}

} // namespace trajecta::core
