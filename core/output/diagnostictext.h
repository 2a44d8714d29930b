// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The English text of the core's diagnostics in the `run` document and on the command
// line's stderr, in the run's unit system (numbers as the output has always formatted them:
// quantities with at most three decimals in the display unit, plain numbers exact).

#include "diagnostics/diagnostic.h"
#include "units/units.h"

#include <string>
#include <vector>

namespace trajecta::core {

/// The sentence of `d` in `units` ("no vc0 in [0.5 m/s, 100 m/s] gives ...").
std::string diagnosticText(const Diagnostic& d, UnitSystem units);

/// "<location>: <sentence>", as errors are printed on stderr and in `warnings`
/// ("/pedestrian/inputs/h: h (pedestrian CG height at launch) must not be negative").
std::string diagnosticLine(const Diagnostic& d, UnitSystem units);

/// The error lines of `d` (its Error diagnostics), in order.
std::vector<std::string> errorLines(const Diagnostics& d, UnitSystem units);

} // namespace trajecta::core
