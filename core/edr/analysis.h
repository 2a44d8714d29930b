// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR analysis of a case, end to end, as typed results (docs/edr-offaxis.md): per
// recorder its reading (recorder and vehicle axes), the off-axis correction, the closing
// speed, where the correction breaks (R0 line, R0 point, zero corridors) and the Monte
// Carlo; the closing speed of each pair of recorders in the two vehicles; and every finding
// as a Diagnostic with its JSON location and SI arguments. No text: the output module
// writes the run JSON (output/edrjson.h), the GUI and the report word the diagnostics.

#include "diagnostics/diagnostic.h"
#include "edr/case.h"
#include "edr/correction.h"
#include "edr/montecarlo.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

/// How to run an EDR analysis.
struct EdrAnalysisOptions {
    /// Monte Carlo samples; absent: the case's `montecarlo.samples`, else the rule table's
    /// default. Given, it wins over the case (`--samples`).
    std::optional<std::size_t> samples;
    /// Monte Carlo seed, likewise (`--seed`).
    std::optional<std::uint64_t> seed;
    unsigned threads = 0; ///< Monte Carlo threads; 0: the hardware's
    /// Run the Monte Carlo of a case that asks for one; false: the best estimates and their
    /// diagnostics only (`check`, live edits).
    bool monteCarlo = true;
    /// Fraction done of the recorder being sampled, from worker threads; false cancels.
    std::function<bool(double)> progress;
};

/// One recorder's analysis (SI).
struct EdrRecorderAnalysis {
    std::string name;
    int vehicle = 1;
    Vec2 readingRecorder;           ///< recorder axes
    Vec2 readingVehicle;            ///< vehicle axes
    std::optional<double> pulseEnd; ///< s, when read from a pulse
    EdrStatus status = EdrStatus::Ok;
    EdrChainResult chain;
    std::optional<Vec2> r0Point;
    std::optional<EdrZeroCorridors> zero;
    double threshold = 0.0; ///< the recorder's corridor threshold
    std::optional<EdrMonteCarloResult> montecarlo;
    bool corridorSampled = false;
    /// This recorder's findings, located under /edr/recorders/N (pulse checks first).
    Diagnostics diagnostics;
};

/// A recorder in each vehicle: the closing speed from both measured delta-Vs, and how far
/// the two readings are from Newton's third law.
struct EdrRecorderPair {
    std::size_t recorder1 = 0, recorder2 = 0; ///< indices into EdrAnalysis::recorders
    double closingPdof = 0.0;                 ///< (|dv1|/g1 + |dv2|/g2) / (1 + e), m/s
    double closingSpeed = 0.0;                ///< divided by |cos phi| of vehicle 1's PDOF
    double momentumRatio = 0.0;               ///< m1 |dv1| / (m2 |dv2|), 1 when consistent
};

struct EdrAnalysis {
    std::vector<EdrRecorderAnalysis> recorders;
    std::vector<EdrRecorderPair> pairs;
    std::array<EdrR0Line, 2> r0Lines;
    std::array<std::array<Vec2, 2>, 2> r0LineEnds{}; ///< clipped to each vehicle's outline
    /// The case-wide findings (the method's limits, MacInnis inertia, the restitution, the
    /// Monte Carlo's size), before the recorders'.
    Diagnostics diagnostics;

    /// Every finding: the case-wide ones, then each recorder's in order.
    Diagnostics allDiagnostics() const;
    /// True when a recorder could not be corrected (exit status 3).
    bool hasError() const { return core::hasError(allDiagnostics()); }
};

/// The Monte Carlo input of recorder `index` of a case (its readings, the vehicles'
/// uncertain inputs truncated to the rule table's physical limits, the corridor, the cuts).
EdrMonteCarloInput edrMonteCarloInput(const EdrCase& c, std::size_t index);

/// Settings of the Monte Carlo of a case: `options` over the case's `montecarlo` values
/// over the rule table's defaults.
EdrMonteCarloSettings edrMonteCarloSettings(const EdrCase& c, const EdrAnalysisOptions& options);

/// Runs the analysis; never throws for physically impossible inputs (they are Error
/// diagnostics).
EdrAnalysis analyseEdr(const EdrCase& c, const EdrAnalysisOptions& options = {});

/// The Error diagnostics of physically impossible best estimates (a recorder on the R0
/// line, a zero CG delta-V, a PDOF perpendicular to the relative velocity), without the
/// Monte Carlo: what `trajecta-cli check` reports.
Diagnostics edrModelDiagnostics(const EdrCase& c);

} // namespace trajecta::core
