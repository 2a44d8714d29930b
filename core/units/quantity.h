// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A value as the user wrote it in a case file, with its optional uncertainty. The SI value
// is what the physics uses; the unit and original text are kept so that reading and then
// writing a file keeps the user's units and wording.

#include "units/units.h"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <string>
#include <string_view>

namespace trajecta::core {

/// A single value: SI number plus the unit the user chose to write it in.
struct Quantity {
    double si = 0.0;
    Dimension dimension = Dimension::None;
    std::string unit;        ///< the unit written ("ft/s"), "" for a plain number
    std::string text;        ///< the text read from the file, "" if made by the program
    double textSi = 0.0;     ///< SI value of `text`, to tell whether the value was changed
    bool jsonNumber = false; ///< a plain number the file wrote as a JSON number

    static Quantity fromText(std::string_view text, Dimension expected); ///< throws UnitError
    static Quantity fromSI(double si, Dimension dimension, std::string unit);

    /// The file text: the original text while the value is unchanged, else the value in
    /// `unit` with the shortest exact number.
    std::string toText() const;
    /// Sets the SI value, keeping the unit.
    void setSI(double value) { si = value; }
};

/// Distribution of an uncertain input (docs/case-file-and-cli.md, "A quantity with uncertainty").
enum class Distribution {
    None,      ///< exact
    PlusMinus, ///< uniform on value +- pm
    Range,     ///< uniform on [lo, hi], value is the best estimate
    Relative,  ///< uniform on value * (1 +- rel)
    Normal,    ///< normal with standard deviation sd, truncated to physical limits
};

struct UncertainQuantity {
    Quantity value;
    Distribution distribution = Distribution::None;
    Quantity pm;      ///< PlusMinus half-width
    Quantity lo;      ///< Range lower bound
    Quantity hi;      ///< Range upper bound
    double rel = 0.0; ///< Relative half-width
    Quantity sd;      ///< Normal standard deviation

    double si() const { return value.si; }
    /// Lower and upper ends of the uniform support (Normal: mean -+ 2 sd; None: value).
    double lowerSI() const;
    double upperSI() const;
    bool uncertain() const { return distribution != Distribution::None; }
};

/// Writes a quantity back as case-file JSON (a string, or an object with its uncertainty).
nlohmann::json toJson(const UncertainQuantity& q);
nlohmann::json toJson(const Quantity& q);
/// The same with "value" first, as users write it (an uncertainty object's keys in the
/// order value, pm / range / rel / sd).
nlohmann::ordered_json toOrderedJson(const UncertainQuantity& q);
nlohmann::ordered_json toOrderedJson(const Quantity& q);
/// The same shape with each quantity written by `each` (the case writer's rounding one).
nlohmann::ordered_json
toOrderedJson(const UncertainQuantity& q,
              const std::function<nlohmann::ordered_json(const Quantity&)>& each);

} // namespace trajecta::core
