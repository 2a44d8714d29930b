// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "units/units.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace trajecta::core {

namespace {

// Exact definitions (NIST SP 811): 1 ft = 0.3048 m, 1 lb = 0.45359237 kg, 1 in = 0.0254 m.
constexpr double kFoot = 0.3048;
constexpr double kInch = 0.0254;
constexpr double kMile = 1609.344;
constexpr double kPound = 0.45359237;
constexpr double kPoundForce = kPound * kStandardGravity;
constexpr double kSlug = kPoundForce / kFoot; // lbf*s^2/ft
constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kHour = 3600.0;

std::vector<UnitInfo> buildUnits()
{
    using D = Dimension;
    return {
        {"", D::None, 1.0},
        {"m", D::Length, 1.0},
        {"cm", D::Length, 0.01},
        {"mm", D::Length, 0.001},
        {"km", D::Length, 1000.0},
        {"ft", D::Length, kFoot},
        {"in", D::Length, kInch},
        {"mi", D::Length, kMile},
        {"s", D::Time, 1.0},
        {"ms", D::Time, 0.001},
        {"m/s", D::Speed, 1.0},
        {"km/h", D::Speed, 1000.0 / kHour},
        {"kph", D::Speed, 1000.0 / kHour},
        {"ft/s", D::Speed, kFoot},
        {"fps", D::Speed, kFoot},
        {"mph", D::Speed, kMile / kHour},
        {"m/s^2", D::Acceleration, 1.0},
        {"ft/s^2", D::Acceleration, kFoot},
        {"g", D::Acceleration, kStandardGravity},
        {"kg", D::Mass, 1.0},
        {"slug", D::Mass, kSlug},
        {"lbm", D::Mass, kPound},
        {"N", D::Force, 1.0},
        {"kN", D::Force, 1000.0},
        {"lbf", D::Force, kPoundForce},
        // "lb" in a case file is a weight (the spec: mass = weight / g).
        {"lb", D::Force, kPoundForce},
        {"kgf", D::Force, kStandardGravity},
        {"rad", D::Angle, 1.0},
        {"deg", D::Angle, kDegree},
        {"rad/s", D::AngularRate, 1.0},
        {"deg/s", D::AngularRate, kDegree},
        {"kg*m^2", D::MomentOfInertia, 1.0},
        {"slug*ft^2", D::MomentOfInertia, kSlug * kFoot * kFoot},
        {"lb*ft^2", D::MomentOfInertia, kPound * kFoot * kFoot},
    };
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

} // namespace

std::string dimensionName(Dimension d)
{
    switch (d) {
    case Dimension::None:
        return "a plain number";
    case Dimension::Length:
        return "a length";
    case Dimension::Time:
        return "a time";
    case Dimension::Speed:
        return "a speed";
    case Dimension::Acceleration:
        return "an acceleration";
    case Dimension::Mass:
        return "a mass or weight";
    case Dimension::Force:
        return "a force";
    case Dimension::Angle:
        return "an angle";
    case Dimension::AngularRate:
        return "an angular rate";
    case Dimension::MomentOfInertia:
        return "a moment of inertia";
    }
    return "a quantity";
}

UnitSystem parseUnitSystem(std::string_view name)
{
    if (name == "imperial")
        return UnitSystem::Imperial;
    if (name == "metric")
        return UnitSystem::Metric;
    if (name == "si")
        return UnitSystem::SI;
    throw UnitError("unknown unit system '" + std::string(name) +
                    "' (expected imperial, metric or si)");
}

std::string unitSystemName(UnitSystem s)
{
    switch (s) {
    case UnitSystem::Imperial:
        return "imperial";
    case UnitSystem::Metric:
        return "metric";
    case UnitSystem::SI:
        return "si";
    }
    return "si";
}

const std::vector<UnitInfo>& knownUnits()
{
    static const std::vector<UnitInfo> units = buildUnits();
    return units;
}

const UnitInfo& unitInfo(std::string_view symbol)
{
    for (const auto& u : knownUnits())
        if (u.symbol == symbol)
            return u;
    throw UnitError("unknown unit '" + std::string(symbol) + "'");
}

ParsedQuantity parseQuantity(std::string_view text)
{
    const std::string_view t = trim(text);
    if (t.empty())
        throw UnitError("empty text where a quantity was expected");
    double number = 0.0;
    const char* first = t.data();
    const char* last = t.data() + t.size();
    if (*first == '+')
        ++first;
    auto [ptr, ec] = std::from_chars(first, last, number);
    if (ec == std::errc::result_out_of_range)
        throw UnitError("'" + std::string(t) + "' is out of range (a number beyond about " +
                        "1.8e308 or too small to tell from zero); expected a finite quantity");
    if (ec != std::errc() || ptr == first)
        throw UnitError("'" + std::string(t) + "' does not start with a number");
    if (!std::isfinite(number))
        throw UnitError("'" + std::string(t) + "' is not a finite number");
    const std::string_view unit = trim(std::string_view(ptr, static_cast<size_t>(last - ptr)));
    const UnitInfo& info = unitInfo(unit);
    // "1e308 slug" is a finite number but an infinite mass: refused here, not downstream.
    if (!std::isfinite(number * info.toSI))
        throw UnitError("'" + std::string(t) + "' is out of range (beyond about 1.8e308 " +
                        "in SI units); expected a finite quantity");
    return ParsedQuantity{number * info.toSI, info.dimension, info.symbol, number};
}

ParsedQuantity parseQuantity(std::string_view text, Dimension expected)
{
    ParsedQuantity q = parseQuantity(text);
    if (q.dimension == expected)
        return q;
    if (expected == Dimension::Mass && q.dimension == Dimension::Force) {
        q.si /= kStandardGravity;
        q.dimension = Dimension::Mass;
        return q;
    }
    if (q.dimension == Dimension::None)
        throw UnitError("'" + std::string(trim(text)) + "' has no unit; expected " +
                        dimensionName(expected) + " such as '" + formatNumber(q.number) + " " +
                        displayUnit(expected, UnitSystem::Metric) + "'");
    if (expected == Dimension::None)
        throw UnitError("'" + std::string(trim(text)) + "' has a unit; expected a plain number");
    throw UnitError("'" + std::string(trim(text)) + "' is " + dimensionName(q.dimension) +
                    "; expected " + dimensionName(expected));
}

double fromSI(double si, std::string_view unit)
{
    return si / unitInfo(unit).toSI;
}

double toSI(double value, std::string_view unit)
{
    return value * unitInfo(unit).toSI;
}

std::string displayUnit(Dimension d, UnitSystem system, SpeedStyle style)
{
    const bool imperial = system == UnitSystem::Imperial;
    const bool metric = system == UnitSystem::Metric;
    switch (d) {
    case Dimension::None:
        return "";
    case Dimension::Length:
        return imperial ? "ft" : "m";
    case Dimension::Time:
        return "s";
    case Dimension::Speed:
        if (imperial)
            return style == SpeedStyle::Road ? "mph" : "ft/s";
        if (metric)
            return style == SpeedStyle::Road ? "km/h" : "m/s";
        return "m/s";
    case Dimension::Acceleration:
        return imperial ? "ft/s^2" : "m/s^2";
    case Dimension::Mass:
        return imperial ? "slug" : "kg";
    case Dimension::Force:
        return imperial ? "lbf" : "N";
    case Dimension::Angle:
        return "deg";
    case Dimension::AngularRate:
        return "rad/s";
    case Dimension::MomentOfInertia:
        return imperial ? "slug*ft^2" : "kg*m^2";
    }
    return "";
}

std::string formatNumber(double value)
{
    if (value == 0.0)
        return "0"; // also folds -0
    std::array<char, 64> buf{};
    auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
    if (ec != std::errc())
        return "nan";
    return std::string(buf.data(), ptr);
}

std::string formatQuantity(double si, std::string_view unit, int decimals)
{
    std::array<char, 64> buf{};
    double v = fromSI(si, unit);
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals))
        v = 0.0; // no "-0.00"
    std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
    std::string out(buf.data());
    if (!unit.empty())
        out += " " + std::string(unit);
    return out;
}

std::string formatQuantityExact(double si, std::string_view unit)
{
    std::string out = formatNumber(fromSI(si, unit));
    if (!unit.empty())
        out += " " + std::string(unit);
    return out;
}

} // namespace trajecta::core
