// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The pedestrian reconstruction of one case, as the `run` output JSON (docs/case-file-and-cli.md):
// the `fit`, `solve`, `typeI` and `uncertainty` sections and their warnings, in the chosen
// unit system. Fits, solves and samples are computed in SI; units appear only here.

#include "casefile/casefile.h"
#include "output/json.h"
#include "output/runoptions.h"
#include "pedestrian/fit.h"
#include "pedestrian/problems.h"
#include "pedestrian/solve.h"
#include "pedestrian/typeone.h"
#include "pedestrian/uncertainty.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

// fitProblemFromCase and solveProblemFromCase: pedestrian/problems.h.

/// The sections this module adds to `run`'s "pedestrian" object, with their warnings.
struct PedestrianReconstruction {
    /// Keys present:
    ///   "fit"         when the case has `fit`: {"status", "parameters": {name: {value, unit,
    ///                 lo, hi, profile: [lo, hi], std_error, determined, note}}, "Q",
    ///                 "outputs", "residuals": {name: {measured, fitted, residual, weight,
    ///                 contribution, unit}}, "determination": {...}, "notes"}
    ///   "solve"       when the case has `solve`: {"status", unknown: {value, unit},
    ///                 "outputs", "roots", "bracket", "message", "notes"}
    ///   "typeI"       when a throw distance is known (measured sp, solve target sp, or the
    ///                 forward s_p): {"sp", "checks": {key: {value, unit, label, source}}}
    ///   "uncertainty" when an input is uncertain: {"quantity", "tornado": [...],
    ///                 "montecarlo": {best, min, max, p05, p50, p95, ..., unit}}
    ///   "impact_point" when the case has `impact_point`: {"vc0", "vc0_from", "sp", "sc",
    ///                 "pedestrian_rest", "impact", "vehicle_rest", "dv_momentum",
    ///                 "dv_recorded", "dv_difference", "dv_relative", "notes"}
    ///   "skid"        when the case has `skid`: {"length", "f", "impact_speed",
    ///                 "impact_speed_from", "speed", "lower_bound", "notes"}
    nlohmann::ordered_json sections = nlohmann::ordered_json::object();
    std::vector<std::string> warnings; ///< to append to the "warnings" array
    /// Analyses that could not be computed, "<JSON pointer>: <reason>" each (exit 3).
    std::vector<std::string> errors;
    /// The case for the forward outputs: inputs it leaves out because the fit frees them or
    /// the solve finds them are set to the values found (SI). Absent when such an input has
    /// no value (the fit or solve failed); `forwardError` then says why.
    std::optional<PedestrianCase> forwardCase;
    std::string forwardError;
    /// "vc0 is not in inputs: the forward outputs use the solve's value" and the like.
    std::vector<std::string> forwardNotes;
};

/// Deprecated: use analysePedestrian and pedestrianSectionsJson.
/// Runs the fit, solve, Type I checks and uncertainty analysis a case asks for. An
/// impossible or badly posed analysis is reported in its section ("status": "error",
/// "message"), in `errors` and in `warnings`; the other analyses still run. Never throws
/// for case content.
PedestrianReconstruction reconstructPedestrian(const PedestrianCase& pc, UnitSystem units,
                                               const RunOptions& options);

} // namespace trajecta::core
