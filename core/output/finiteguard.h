// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The last line of defence against NaN or infinity in a written result (issue "no NaN in any
// result"): every model path checks its domain and turns what it cannot compute into a
// diagnostic, so this guard is never reached by a valid analysis. If it is, a bug slipped
// through: the output is refused as an internal error naming the JSON location, instead of a
// `null` or `NaN` that a reader could take for a result.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// A non-finite number about to be written; `location()` is its JSON pointer ("/edr/...").
class NonFiniteOutputError : public std::logic_error {
public:
    explicit NonFiniteOutputError(std::string location);
    const std::string& location() const { return m_location; }

private:
    std::string m_location;
};

/// Takes every NaN or infinity out of `document`, with what holds it: a quantity
/// ({"value", "unit"}) whose value it is, or the array it is in, up to the member of an object
/// that holds them, which is removed. Returns the JSON pointers of the removed members (one
/// internal error each, for the caller to report with exit status 3) and counts each
/// (nonFiniteOutputCount). The rest of the document is still written: the other results
/// are sound.
std::vector<std::string> removeNonFinite(nlohmann::ordered_json& document);

/// Throws NonFiniteOutputError for the first number of `document` that is NaN or infinite,
/// and counts it (nonFiniteOutputCount). outputNumber keeps such a number as it is, so that
/// it reaches this guard instead of becoming a `null` that reads as a result; the only nulls
/// left are the format's undetermined values (json.h, undeterminedOrNumber).
void requireFiniteOutput(const nlohmann::ordered_json& document);

/// Throws NonFiniteOutputError for a "nan" or "inf" field of the CSV text `csv` (a
/// comma-separated table with '#' comment lines), naming it "line L, column C", and counts it.
void requireFiniteCsv(std::string_view csv);

/// How many times the guard has fired in this process: zero after every bundled case (the
/// tests read it), and more than zero only when a model path let a non-finite number through.
std::size_t nonFiniteOutputCount();

} // namespace trajecta::core
