// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Reading case-file JSON with the error messages users need: every problem names the file,
// the JSON location ("/pedestrian/inputs/h"), what is wrong and what is expected. Problems
// are collected, so `trajecta-cli check` can list them all; unknown keys are problems with
// the nearest known name suggested, so a typo never silently leaves a default in place.

#include "units/quantity.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// One problem found in a file.
struct CaseProblem {
    std::string pointer; ///< JSON pointer, "" for the whole document
    std::string message; ///< what is wrong and what is expected
};

/// Thrown when a file cannot be used; holds every problem found.
class CaseFileError : public std::runtime_error {
public:
    CaseFileError(std::string file, std::vector<CaseProblem> problems);
    const std::string& file() const { return m_file; }
    const std::vector<CaseProblem>& problems() const { return m_problems; }

private:
    std::string m_file;
    std::vector<CaseProblem> m_problems;
};

/// "<file>: <pointer>: <message>" lines, one per problem.
std::string formatProblems(const std::string& file, const std::vector<CaseProblem>& problems);

/// Damerau-free Levenshtein distance, for "did you mean" suggestions.
size_t editDistance(std::string_view a, std::string_view b);
/// The nearest of `candidates` to `name`, or "" when none is reasonably close.
std::string nearestName(std::string_view name, const std::vector<std::string>& candidates);

/// JSON pointer of a child ("/pedestrian" + "inputs" -> "/pedestrian/inputs").
std::string childPointer(const std::string& parent, std::string_view key);
std::string childPointer(const std::string& parent, size_t index);

/// Problems a JsonReader lists; one more entry says that further ones were left out.
inline constexpr std::size_t kMaxListedProblems = 1000;

class JsonReader {
public:
    explicit JsonReader(std::string file) : m_file(std::move(file)) {}

    const std::string& file() const { return m_file; }

    /// Records a problem at `pointer`.
    void problem(const std::string& pointer, std::string message);
    const std::vector<CaseProblem>& problems() const { return m_problems; }
    bool ok() const { return m_problems.empty(); }
    /// Throws CaseFileError when any problem was recorded.
    void throwIfProblems() const;

    /// True if `value` is an object; else records "expected an object".
    bool expectObject(const nlohmann::json& value, const std::string& pointer);
    /// Records every key of `object` that is not in `known`, with the nearest known name.
    void checkKeys(const nlohmann::json& object, const std::string& pointer,
                   const std::vector<std::string>& known);

    /// A quantity of `dimension` at object[key] (string "<number> <unit>", a JSON number for
    /// plain numbers, or an uncertainty object). Missing and not required: nullopt, silently.
    std::optional<UncertainQuantity> uncertain(const nlohmann::json& object,
                                               const std::string& pointer, std::string_view key,
                                               Dimension dimension, bool required = false);
    /// Same, at an explicit JSON value (array elements).
    std::optional<UncertainQuantity>
    uncertainValue(const nlohmann::json& value, const std::string& pointer, Dimension dimension);
    /// A plain quantity without uncertainty.
    std::optional<Quantity> quantity(const nlohmann::json& object, const std::string& pointer,
                                     std::string_view key, Dimension dimension,
                                     bool required = false);
    std::optional<Quantity> quantityValue(const nlohmann::json& value, const std::string& pointer,
                                          Dimension dimension);

    /// Free text; a non-string is a problem.
    std::optional<std::string> string(const nlohmann::json& object, const std::string& pointer,
                                      std::string_view key, bool required = false);
    std::optional<bool> boolean(const nlohmann::json& object, const std::string& pointer,
                                std::string_view key);
    /// A JSON number (not a string); `min`/`max` checked when given.
    std::optional<double> number(const nlohmann::json& object, const std::string& pointer,
                                 std::string_view key, bool required = false,
                                 std::optional<double> min = std::nullopt,
                                 std::optional<double> max = std::nullopt);
    /// A pair [lo, hi] of quantities, lo <= hi.
    std::optional<std::pair<Quantity, Quantity>>
    interval(const nlohmann::json& value, const std::string& pointer, Dimension dimension);

private:
    /// `object[key]`, or null when it is absent (a problem "missing; expected <expected>"
    /// at `ptr` when it is `required`).
    const nlohmann::json* memberOf(const nlohmann::json& object, const std::string& ptr,
                                   std::string_view key, bool required,
                                   const std::string& expected);

    std::string m_file;
    std::vector<CaseProblem> m_problems;
};

} // namespace trajecta::core
