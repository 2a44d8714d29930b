// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The position map of a case (docs/edr-offaxis.md, "Maps"), as `trajecta-cli map` and the
// report draw it: a scenario from a recorder's correction or a preset, over the outline of
// its vehicle, with that recorder's corridor. Typed; output/edrmapcsv.h writes the CSV.

#include "edr/case.h"
#include "edr/map.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace trajecta::core {

/// A map request of `trajecta-cli map`.
struct EdrMapRequest {
    std::optional<std::string> recorder; ///< scenario from this recorder's correction
    std::optional<std::string> preset;   ///< or a preset scenario (edrMapPreset)
    int nx = 400, ny = 160;
    std::optional<EdrMapModification> modification; ///< default: threshold-offset
    bool corrections = false;
};

/// A map request that cannot be served (unknown recorder or preset, no width, a recorder
/// on the R0 line); `impossible()` tells exit status 3 from 2.
class EdrMapError : public std::runtime_error {
public:
    EdrMapError(const std::string& what, bool impossible)
        : std::runtime_error(what), m_impossible(impossible)
    {
    }
    bool impossible() const { return m_impossible; }

private:
    bool m_impossible;
};

/// Computes the map of a case over the outline of the scenario's vehicle. Without a preset,
/// the scenario is the named (or first) recorder's corrected CG delta-V at its vehicle's
/// impulse centroid, with that recorder's corridor. Throws EdrMapError.
EdrMap edrCaseMap(const EdrCase& c, const EdrMapRequest& request);

} // namespace trajecta::core
