// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The "edr" object of `trajecta-cli run` (docs/case-file-and-cli.md, "run output"), written
// from the typed EDR analysis (edr/analysis.h) in the run's unit system: lengths in ft or m,
// speeds in mph, km/h or m/s, yaw rates in rad/s, angles in degrees; the warnings are the
// analysis's diagnostics in English in the same units (a metric run has no ft, mph or slug).

#include "edr/analysis.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trajecta::core {

/// The "edr" object of the run output in `units`.
nlohmann::ordered_json edrAnalysisToJson(const EdrAnalysis& a, UnitSystem units);

/// The English sentence of an EDR diagnostic in `units` (the catalogue's template filled).
std::string edrDiagnosticText(const Diagnostic& d, UnitSystem units);

/// A typed EDR case run and written: the "edr" object and the analysis's error lines
/// ("<JSON pointer>: <reason>", exit status 3).
struct EdrRunResult {
    nlohmann::ordered_json json = nlohmann::ordered_json::object(); ///< the "edr" object
    std::vector<std::string> errors;
};
EdrRunResult runEdr(const EdrCase& c, UnitSystem units, const EdrAnalysisOptions& options = {});

} // namespace trajecta::core
