// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/json.h"

#include <array>
#include <charconv>
#include <cmath>

namespace trajecta::core {

double roundForOutput(double value)
{
    std::array<char, 32> buf{};
    const auto res =
        std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::general, 12);
    double rounded = value;
    if (res.ec == std::errc())
        std::from_chars(buf.data(), res.ptr, rounded);
    return rounded;
}

nlohmann::ordered_json outputNumber(double value)
{
    return std::isfinite(value) ? roundForOutput(value) : value;
}

nlohmann::ordered_json undeterminedOrNumber(double value)
{
    if (!std::isfinite(value))
        return nullptr;
    return roundForOutput(value);
}

nlohmann::ordered_json quantityJson(double si, const std::string& unit)
{
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    o["value"] = outputNumber(std::isfinite(si) ? fromSI(si, unit) : si);
    o["unit"] = unit;
    return o;
}

nlohmann::ordered_json quantityJson(double si, Dimension d, UnitSystem units, SpeedStyle style)
{
    return quantityJson(si, displayUnit(d, units, style));
}

} // namespace trajecta::core
