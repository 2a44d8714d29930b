// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// English text of a diagnostic: its catalogue template with every argument written in a
// unit system. The one formatter of diagnostic arguments in the core; output/diagnostictext.h
// builds the `run` document's warnings and notes from it, and the exceptions the model
// still throws (ModelError) take their message from it.

#include "diagnostics/diagnostic.h"
#include "units/units.h"

#include <string>

namespace trajecta::core {

/// One argument as text: a quantity in the display unit of its dimension with at most three
/// decimals ("17.996 ft/s", "12.3 ft", "0.548"), a plain number with the shortest exact digits
/// ("1", "0.25"), a count as a whole number, a text as it is. An argument's own `decimals`
/// and `unit` (DiagnosticArg::fixed) win: "2.99 ft", "100 ms".
std::string diagnosticArgText(const DiagnosticArg& a, UnitSystem units);

/// The English sentence of `d` in `units` (its template from the catalogue, filled).
std::string diagnosticEnglish(const Diagnostic& d, UnitSystem units);

} // namespace trajecta::core
