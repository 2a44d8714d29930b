// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The one place in Trajecta that knows conversion factors. Every value inside the core is
// SI (m, s, kg, rad, m/s, N); units exist only at the edges (case files, UI, reports), where
// text such as "34.2 mph" is parsed into SI or SI is formatted back into a chosen unit.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// Physical dimension of a quantity. `None` is a plain number (g multiples, ratios).
enum class Dimension {
    None,
    Length,
    Time,
    Speed,
    Acceleration,
    Mass,
    Force,
    Angle,
    AngularRate,
    MomentOfInertia,
};

/// Human-readable name of a dimension, used in error messages ("a length").
std::string dimensionName(Dimension d);

/// Output unit system of the GUI, reports and `trajecta-cli run --units`.
enum class UnitSystem { Imperial, Metric, SI };

/// Parses "imperial", "metric" or "si"; throws UnitError otherwise.
UnitSystem parseUnitSystem(std::string_view name);
std::string unitSystemName(UnitSystem s);

/// How a speed is usually shown: pedestrian-throw work in ft/s or m/s, vehicle and
/// delta-V speeds in mph or km/h.
enum class SpeedStyle { Kinematic, Road };

/// Thrown for text that is not a quantity, an unknown unit, or a wrong dimension.
class UnitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Standard gravity, m/s^2 (exact by definition).
inline constexpr double kStandardGravity = 9.80665;

/// A unit known to the parser: its symbol, its dimension and its size in SI.
struct UnitInfo {
    std::string symbol;
    Dimension dimension;
    double toSI; ///< SI value of one of this unit
};

/// All units the parser accepts (symbols and aliases), for help texts and validation.
const std::vector<UnitInfo>& knownUnits();

/// Looks a unit symbol up ("ft/s", "mph", "slug*ft^2", "" for a plain number).
/// Throws UnitError naming the symbol when it is unknown.
const UnitInfo& unitInfo(std::string_view symbol);

/// Result of parsing quantity text.
struct ParsedQuantity {
    double si = 0.0;       ///< value in SI
    Dimension dimension{}; ///< dimension of the unit written
    std::string unit;      ///< the unit symbol as written (canonical spelling), "" if none
    double number = 0.0;   ///< the number as written, in `unit`
};

/// Parses "<number> <unit>" (or a bare number). Throws UnitError with a message that says
/// what is wrong ("unknown unit 'fts'", "not a number").
ParsedQuantity parseQuantity(std::string_view text);

/// Parses text that must have dimension `expected`. A weight (Force) is accepted where a
/// Mass is expected and converted with standard gravity, as the case format says
/// ("2832 lbf" is the mass of a 2832 lbf weight). A bare number is refused where a unit is
/// needed, and a unit is refused where a plain number is expected.
ParsedQuantity parseQuantity(std::string_view text, Dimension expected);

/// Converts an SI value into `unit` (which must exist) and back.
double fromSI(double si, std::string_view unit);
double toSI(double value, std::string_view unit);

/// The unit a dimension is shown in, in a unit system. Mass in imperial is slug (the
/// model's unit in the published tables), speeds follow `style`.
std::string displayUnit(Dimension d, UnitSystem system, SpeedStyle style = SpeedStyle::Kinematic);

/// Shortest decimal text that reads back to exactly `value` ("49.867", "0.1", "-3e-07").
std::string formatNumber(double value);

/// Formats an SI value in `unit` with `decimals` digits after the point ("49.87 ft/s").
std::string formatQuantity(double si, std::string_view unit, int decimals);

/// Formats an SI value in `unit` with the shortest round-trip number ("49.867 ft/s").
std::string formatQuantityExact(double si, std::string_view unit);

} // namespace trajecta::core
