// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/edrmapcsv.h"

namespace trajecta::core {

std::string edrCaseMapCsv(const EdrCase& c, const EdrMapRequest& request, UnitSystem units)
{
    const EdrMap map = edrCaseMap(c, request);
    const std::string lu = displayUnit(Dimension::Length, units);
    std::string head;
    for (const auto& cr : c.recorders) {
        const Vec2 p = cr.recorder.position();
        head += "# recorder " + cr.recorder.name + " (vehicle " +
                std::to_string(cr.recorder.vehicle) + "): " + formatQuantity(p.x, lu, 3) + ", " +
                formatQuantity(p.y, lu, 3) + "\n";
    }
    return head + map.toCsv(units);
}

} // namespace trajecta::core
