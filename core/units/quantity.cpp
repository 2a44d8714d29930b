// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "units/quantity.h"

#include <nlohmann/json.hpp>

namespace trajecta::core {

Quantity Quantity::fromText(std::string_view text, Dimension expected)
{
    const ParsedQuantity p = parseQuantity(text, expected);
    Quantity q;
    q.si = p.si;
    q.dimension = expected;
    q.unit = p.unit;
    q.text = std::string(text);
    q.textSi = p.si;
    return q;
}

Quantity Quantity::fromSI(double si, Dimension dimension, std::string unit)
{
    Quantity q;
    q.si = si;
    q.dimension = dimension;
    q.unit = std::move(unit);
    return q;
}

std::string Quantity::toText() const
{
    if (!text.empty() && si == textSi)
        return text;
    // A mass written as a weight ("2832 lb") goes back as a weight.
    const UnitInfo& u = unitInfo(unit);
    double value = si;
    if (dimension == Dimension::Mass && u.dimension == Dimension::Force)
        value *= kStandardGravity;
    return formatQuantityExact(value, unit);
}

double UncertainQuantity::lowerSI() const
{
    switch (distribution) {
    case Distribution::None:
        return value.si;
    case Distribution::PlusMinus:
        return value.si - pm.si;
    case Distribution::Range:
        return lo.si;
    case Distribution::Relative:
        return value.si - std::abs(value.si) * rel;
    case Distribution::Normal:
        return value.si - 2.0 * sd.si;
    }
    return value.si;
}

double UncertainQuantity::upperSI() const
{
    switch (distribution) {
    case Distribution::None:
        return value.si;
    case Distribution::PlusMinus:
        return value.si + pm.si;
    case Distribution::Range:
        return hi.si;
    case Distribution::Relative:
        return value.si + std::abs(value.si) * rel;
    case Distribution::Normal:
        return value.si + 2.0 * sd.si;
    }
    return value.si;
}

nlohmann::json toJson(const Quantity& q)
{
    if (q.unit.empty() && (q.jsonNumber || q.text.empty()))
        return q.si;
    return q.toText();
}

nlohmann::json toJson(const UncertainQuantity& q)
{
    using nlohmann::json;
    switch (q.distribution) {
    case Distribution::None:
        return toJson(q.value);
    case Distribution::PlusMinus:
        return json{{"value", toJson(q.value)}, {"pm", toJson(q.pm)}};
    case Distribution::Range:
        return json{{"value", toJson(q.value)},
                    {"range", json::array({toJson(q.lo), toJson(q.hi)})}};
    case Distribution::Relative:
        return json{{"value", toJson(q.value)}, {"rel", q.rel}};
    case Distribution::Normal:
        return json{{"value", toJson(q.value)}, {"sd", toJson(q.sd)}};
    }
    return toJson(q.value);
}

nlohmann::ordered_json toOrderedJson(const Quantity& q)
{
    return nlohmann::ordered_json(toJson(q));
}

nlohmann::ordered_json toOrderedJson(const UncertainQuantity& q)
{
    return toOrderedJson(q, [](const Quantity& x) { return toOrderedJson(x); });
}

nlohmann::ordered_json
toOrderedJson(const UncertainQuantity& q,
              const std::function<nlohmann::ordered_json(const Quantity&)>& each)
{
    using nlohmann::ordered_json;
    if (q.distribution == Distribution::None)
        return each(q.value);
    ordered_json o = ordered_json::object();
    o["value"] = each(q.value);
    switch (q.distribution) {
    case Distribution::None:
        break;
    case Distribution::PlusMinus:
        o["pm"] = each(q.pm);
        break;
    case Distribution::Range:
        o["range"] = ordered_json::array({each(q.lo), each(q.hi)});
        break;
    case Distribution::Relative:
        o["rel"] = q.rel;
        break;
    case Distribution::Normal:
        o["sd"] = each(q.sd);
        break;
    }
    return o;
}

} // namespace trajecta::core
