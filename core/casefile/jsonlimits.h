// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Parsing untrusted case-file JSON with limits (docs/case-file.md, "Limits"): a case file
// comes from anyone (a colleague, the other side's expert), so no text may make the reader
// hang, exhaust memory or crash. Parsing costs time and memory linear in the size of the
// text whatever its depth or width; deeper nesting, larger files and numbers a double cannot
// hold are refused with their line, column and, where known, JSON location.

#include "casefile/jsonreader.h"
#include "units/regularfile.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace trajecta::core {

/// Deepest nesting of objects and arrays accepted: 64. The format itself needs 6
/// (/edr/recorders/0/pulse/time/0); every reader below is then safe from deep recursion.
inline constexpr std::size_t kMaxJsonDepth = 64;
/// Most values (objects, arrays, strings, numbers, literals) in one document: 1,000,000.
/// An inline pulse table of 10,000 samples is 30,000; the limit bounds the parsed document
/// to about 100 MB however the text is written (`{}` takes 3 bytes of text, ~100 in memory).
inline constexpr std::size_t kMaxJsonValues = 1'000'000;

/// A document parsed under the limits, with the keys written twice in one object (JSON
/// parsers keep the later value silently, which would hide an edit as a typo would).
struct LimitedJson {
    nlohmann::json document;
    std::vector<CaseProblem> duplicateKeys; ///< at the later key; a long list is summarised
};

/// Parses `text` as one JSON document. Throws CaseFileError naming `fileName` when the text
/// is larger than kMaxCaseFileBytes, is not JSON (line, column and the parser's reason),
/// nests objects and arrays deeper than kMaxJsonDepth, holds more than kMaxJsonValues values
/// or a number beyond the range of a double such as 1e400 (line, column and JSON location).
/// Depth is checked in a linear scan before any per-level work.
LimitedJson parseLimitedJson(const std::string& text, const std::string& fileName);

} // namespace trajecta::core
