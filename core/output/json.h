// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Numbers and quantities in the JSON that `trajecta-cli run` prints (docs/case-file-and-cli.md):
// one rounding rule and one {"value", "unit"} shape for every analysis.

#include "units/units.h"

#include <nlohmann/json.hpp>

#include <string>

namespace trajecta::core {

/// 12 significant digits: far below the inputs' precision, and a value converted to SI and
/// back reads as written (7 ft, not 6.999999999999999 ft). Locale-independent.
double roundForOutput(double value);

/// A rounded number. A NaN or an infinity is kept as it is, never turned into null: the output
/// guard (output/finiteguard.h) then refuses the whole document, because a non-finite result
/// is a model path that failed to check its domain.
nlohmann::ordered_json outputNumber(double value);

/// `value` rounded, or null when it is not finite: only for the outputs that the format
/// defines as possibly undetermined (a fit parameter's std_error, the correlation of
/// parameters the data do not fix, the condition number of a singular fit), each explained
/// by a note beside it
/// (docs/case-file-and-cli.md). Every other number goes through outputNumber.
nlohmann::ordered_json undeterminedOrNumber(double value);

/// `{"value": x, "unit": u}` with x the SI value `si` expressed in `unit`.
nlohmann::ordered_json quantityJson(double si, const std::string& unit);

/// `{"value": x, "unit": u}` in the display unit of `d` in `units`.
nlohmann::ordered_json quantityJson(double si, Dimension d, UnitSystem units,
                                    SpeedStyle style = SpeedStyle::Kinematic);

} // namespace trajecta::core
