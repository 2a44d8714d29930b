// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The "pedestrian" object of `trajecta-cli run` (case-file-and-cli.md), written from the
// typed analysis (pedestrian/analysis.h) in the run's unit system: "impact", "inputs",
// "outputs", "notes", the "fit", "solve", "typeI", "uncertainty", "impact_point" and
// "skid" sections, and "warnings". Nothing is computed here.

#include "pedestrian/analysis.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trajecta::core {

/// The whole "pedestrian" object.
nlohmann::ordered_json pedestrianAnalysisToJson(const PedestrianAnalysis& a, UnitSystem units);

/// The analysis sections only ("fit", "solve", "typeI", "uncertainty", "impact_point",
/// "skid", those present), as pedestrianAnalysisToJson writes them.
nlohmann::ordered_json pedestrianSectionsJson(const PedestrianAnalysis& a, UnitSystem units);

/// The "warnings" array: every Warning and Error of the analysis in order, errors as
/// "<location>: <text>", a section's warnings prefixed with it ("fit: ", "solve: ",
/// "uncertainty: "). `sectionsOnly` leaves out the forward stage's.
std::vector<std::string> pedestrianWarnings(const PedestrianAnalysis& a, UnitSystem units,
                                            bool sectionsOnly = false);

} // namespace trajecta::core
