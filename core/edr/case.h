// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The `edr` section of a case as typed values: two vehicles, the restitution, the recorders
// with their readings or pulse tables, the recorder-accuracy corridor and the Monte Carlo
// settings. Read once, by the case reader, and written back from these values by
// casefile/edrsection.h; analysed by edr/analysis.h.

#include "edr/corridor.h"
#include "edr/recorder.h"
#include "edr/vehicle.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// A corridor as written (unset members take the published defaults).
struct EdrCorridorSpec {
    std::optional<Quantity> threshold, offset;
    std::optional<double> lowerFactor, upperFactor;
    /// The parameters over `base` (the case's corridor for a recorder, else the published).
    EdrCorridorParameters parameters(const EdrCorridorParameters& base = {}) const;
};

/// A recorder's `pulse` object as written, for writing it back: the CSV file it names, or
/// the table inline with its units. The samples themselves are in EdrRecorder::pulse (SI),
/// the end override in EdrRecorder::pulseEnd.
struct EdrPulseSource {
    std::optional<std::string> file; ///< `file`, as written (relative to the case's folder)
    std::string timeUnit, unit;      ///< inline: `time_unit` and `unit`
    std::vector<double> time, longitudinal, lateral; ///< inline: the numbers as written
};

/// A recorder as written: the engine's recorder plus what is needed to write it back.
struct EdrCaseRecorder {
    EdrRecorder recorder;
    std::optional<EdrPulseSource> pulseSource; ///< set when the recorder has a `pulse`
    std::optional<EdrCorridorSpec> corridor;
};

/// `known`: true values known from elsewhere (a crash test's instruments at vehicle 1's
/// CG), drawn on the Monte Carlo's figures beside the estimates. No result depends on them;
/// the case keeps them so that a comparison with the truth can be shown again.
struct EdrKnownValues {
    std::optional<Quantity> dvCgX, dvCgY; ///< `dv1_cg_x`, `dv1_cg_y`: vehicle 1, its axes
    std::optional<Quantity> closingSpeed; ///< `closing_speed`, >= 0
    std::optional<Quantity> dvCg;         ///< `dv1_cg`: |dv^CG| of vehicle 1 (reference line)
    bool empty() const { return !dvCgX && !dvCgY && !closingSpeed && !dvCg; }
};

/// `montecarlo`.
struct EdrMonteCarloSpec {
    std::optional<std::size_t> samples;
    std::optional<std::uint64_t> seed;
    bool corridor = false; ///< sample the recorder corridor as the recorder's own uncertainty
    std::optional<int> bins;
    std::optional<std::pair<Quantity, Quantity>> cutDv1Cg, cutDw1, cutDw2;
};

struct EdrCase {
    std::array<EdrVehicle, 2> vehicles; ///< index 0: vehicle "1"
    std::optional<UncertainQuantity> restitution;
    std::vector<EdrCaseRecorder> recorders;
    std::optional<EdrCorridorSpec> corridor;
    std::optional<EdrMonteCarloSpec> montecarlo;
    EdrKnownValues known; ///< `known`; empty when the case has none

    /// Restitution best estimate, 0 when not given.
    double restitutionSI() const { return restitution ? restitution->si() : 0.0; }
    /// The corridor parameters of recorder `index` (its own, over the case's, over the
    /// published defaults).
    EdrCorridorParameters corridorFor(std::size_t index) const;
};

} // namespace trajecta::core
