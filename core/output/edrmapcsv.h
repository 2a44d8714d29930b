// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The position map of a case as the CSV of `trajecta-cli map` (docs/case-file-and-cli.md):
// the case's recorders in the '#' header, then the map's grid in the run's unit system.

#include "edr/casemap.h"
#include "units/units.h"

#include <string>

namespace trajecta::core {

/// edrCaseMap as CSV in `units`. Throws EdrMapError.
std::string edrCaseMapCsv(const EdrCase& c, const EdrMapRequest& request, UnitSystem units);

} // namespace trajecta::core
