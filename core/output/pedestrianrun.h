// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Deprecated: use analysePedestrian (pedestrian/analysis.h) and pedestrianAnalysisToJson
// (output/pedestrianjson.h), of which these are thin wrappers.
// The "pedestrian" object of `trajecta-cli run` (docs/case-file-and-cli.md): the forward Han-Brach
// outputs of the case's best-estimate inputs and the warnings, in the chosen unit system.

#include "casefile/casefile.h"
#include "output/runoptions.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trajecta::core {

/// Result of running the pedestrian analysis of a case.
struct PedestrianRunResult {
    nlohmann::ordered_json json = nlohmann::ordered_json::object(); ///< the "pedestrian" object
    /// Physically impossible inputs, "<JSON pointer>: <reason>" each (exit status 3).
    std::vector<std::string> errors;
};

/// JSON pointer of a pedestrian input in the case file ("/pedestrian/inputs/vc0").
/// Deprecated: use pedestrianInputLocation (pedestrian/rules.h).
std::string pedestrianInputPointer(const std::string& name);

/// Deprecated: use analysePedestrian with AnalysisStages::Forward.
/// Why the best-estimate inputs are physically impossible ("<JSON pointer>: <reason>"),
/// empty when they are fine. Fast: evaluates the forward model only, and only checks that
/// the other inputs are given when the case leaves an input to its fit or solve.
std::vector<std::string> pedestrianModelErrors(const PedestrianCase& pc);

/// Deprecated: use analysePedestrian and pedestrianAnalysisToJson.
/// Runs the pedestrian analysis. Keys: "impact", "inputs" (the model inputs used, after
/// defaults and the impact type's fixed values; an input the case leaves to its solve or
/// fit takes the value found, with a note), "outputs" ({name: {value, unit}}, absent
/// when the best estimate is impossible), "notes" (method notes), "warnings" (inputs
/// outside the validation ranges, impossible inputs). Never throws ModelError: an
/// impossible case is reported in `errors` and in "warnings".
PedestrianRunResult runPedestrian(const PedestrianCase& pc, UnitSystem units,
                                  const RunOptions& options);

} // namespace trajecta::core
