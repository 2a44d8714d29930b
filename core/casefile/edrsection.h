// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The `edr` section of a case file (docs/case-file-and-cli.md, "EDR analysis"): two vehicles,
// the restitution, the recorders with their readings or pulse tables, the recorder-accuracy
// corridor and the Monte Carlo settings. Read with JSON-pointer messages for every problem;
// written back with the user's units and text.
//
// Keys beyond the spec's (documented in the README): vehicles/N/width, axle_weights
// [front, rear], front_to_cg; recorders/N/corridor; corridor {threshold, offset,
// lower_factor, upper_factor}; montecarlo {samples, seed, corridor, bins, cuts {dv1_cg, dw1,
// dw2}}.

#include "casefile/jsonreader.h"
#include "edr/case.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// Reads the `edr` object at `pointer` ("/edr"). Problems go to `reader`; the result is
/// only meaningful when none were recorded. Pulse files are relative to `baseDir`.
EdrCase readEdrCase(JsonReader& reader, const nlohmann::json& edr, const std::string& pointer,
                    const std::filesystem::path& baseDir);

/// The section as case-file JSON, written from the typed case: the user's units and text
/// kept where values are unchanged, keys in the format's order (vehicles, restitution,
/// corridor, recorders, montecarlo; a vehicle's name, weight, axle_weights, length, width,
/// wheelbase, yaw_inertia, front_to_cg, impulse_centroid, heading).
nlohmann::ordered_json edrCaseToJson(const EdrCase& c);

} // namespace trajecta::core
