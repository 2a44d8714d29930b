// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/case.h"

namespace trajecta::core {

EdrCorridorParameters EdrCorridorSpec::parameters(const EdrCorridorParameters& base) const
{
    EdrCorridorParameters p = base;
    if (threshold)
        p.threshold = threshold->si;
    if (offset)
        p.offset = offset->si;
    if (lowerFactor)
        p.lowerFactor = *lowerFactor;
    if (upperFactor)
        p.upperFactor = *upperFactor;
    return p;
}

EdrCorridorParameters EdrCase::corridorFor(std::size_t index) const
{
    const EdrCorridorParameters base = corridor ? corridor->parameters() : EdrCorridorParameters{};
    if (index < recorders.size() && recorders[index].corridor)
        return recorders[index].corridor->parameters(base);
    return base;
}

} // namespace trajecta::core
