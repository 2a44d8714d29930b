// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Options of `trajecta-cli run` (docs/case-file-and-cli.md), as plain values so that the GUI and
// the command line ask the core for the same computation.

#include "units/units.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace trajecta::core {

/// How to run a case.
struct RunOptions {
    /// Unit system of the output; the case's own `units` when not set.
    std::optional<UnitSystem> units;
    /// Monte Carlo samples (`--samples`); when not set, the case's own setting (the EDR
    /// section's `montecarlo.samples`) or kDefaultSamples. Given, it wins over the case.
    std::optional<std::size_t> samples;
    /// Monte Carlo seed (`--seed`), likewise; same seed, same output.
    std::optional<std::uint64_t> seed;
    /// Monte Carlo threads (`--threads`); 0, the default: one per processor. The output is
    /// the same whatever the count (the samples are drawn per chunk, not per thread).
    unsigned threads = 0;

    static constexpr std::size_t kDefaultSamples = 10000;
    static constexpr std::uint64_t kDefaultSeed = 1;
    std::size_t samplesOr(std::size_t fallback = kDefaultSamples) const
    {
        return samples.value_or(fallback);
    }
    std::uint64_t seedOr(std::uint64_t fallback = kDefaultSeed) const
    {
        return seed.value_or(fallback);
    }
};

} // namespace trajecta::core
