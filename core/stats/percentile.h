// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The one percentile rule of every Monte Carlo summary in Trajecta (pedestrian and EDR).
// The p-quantile of n values x_(0) <= ... <= x_(n-1) is the order statistic
//     x_(k),  k = round(p (n - 1))   (0-based; a half rounds away from zero),
// that is the sample nearest the position of Hyndman and Fan's definition 7 (the default of
// R and NumPy), never a value between two samples: a reported percentile is always one of
// the simulated outcomes. It is found exactly, by selection (std::nth_element), or read
// from sorted data; both give the same number.

#include <cstddef>
#include <span>

namespace trajecta::core {

/// The 0-based rank k = round(p (n - 1)) of the p-quantile of n values (n >= 1, p in [0, 1]).
std::size_t percentileRank(double p, std::size_t n);

/// The p-quantile of sorted values; NaN when empty.
double percentileOfSorted(std::span<const double> sorted, double p);

/// The p-quantile of unsorted values by selection: `values` is reordered (std::nth_element)
/// so that the result sits at its rank. NaN when empty.
double selectPercentile(std::span<double> values, double p);

} // namespace trajecta::core
