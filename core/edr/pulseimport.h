// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Import of a crash-pulse table as users have it: a CSV file or a table pasted from a CDR
// report (docs/edr-offaxis.md, "Recorded pulses"). Tolerant of what spreadsheets and report
// viewers produce: comma, semicolon or tab separators, a decimal comma, a UTF-8 byte-order
// mark, quoted cells, '#' comment lines, and headers that carry their unit in any of the
// common ways ("time_ms", "Time (msec)", "Longitudinal [MPH]", "lateral, km/h" quoted). When
// the headers do not say which column is which, the caller maps the columns itself (the
// desktop import dialog's mapping step). A bad table is refused naming its row and column.

#include "edr/pulse.h"

#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

/// A table split into cells, before any column is given a meaning.
struct EdrPulseTable {
    std::vector<std::string> headers;           ///< the header row's cells, unquoted
    std::vector<std::vector<std::string>> rows; ///< the data rows' cells, unquoted
    std::vector<int> lines;                     ///< the text line of each data row (1-based)
    char separator = ',';                       ///< ',', ';' or '\t'
    bool decimalComma = false;                  ///< numbers are written "12,5"
};

/// Which column holds what, and in which unit (unit symbols of units/units.h: "ms", "s",
/// "mph", "kph", "m/s", "ft/s").
struct EdrPulseColumns {
    int time = -1, longitudinal = -1, lateral = -1; ///< column indices; -1: not mapped
    std::string timeUnit = "ms", speedUnit = "mph";
    /// The lateral speed unit when it differs from the longitudinal one ("" : the same).
    std::string lateralUnit;
    bool complete() const { return time >= 0 && longitudinal >= 0 && lateral >= 0; }
};

/// Splits `text` into a header and data rows: strips a UTF-8 byte-order mark and CR line
/// ends, skips blank and '#' lines, finds the separator from the header line (tab, else
/// semicolon, else comma) and a decimal comma from the data. Throws EdrPulseError when there
/// is no header, no data row, or a row whose number of cells differs from the header's
/// (naming the row).
EdrPulseTable splitPulseTable(const std::string& text, const std::string& source);

/// The columns and units the headers name ("time_ms", "Time (msec)", "Long. dV (mph)",
/// "Lateral [km/h]"); nullopt when a column cannot be told from its header, so that the
/// caller asks the user.
std::optional<EdrPulseColumns> guessPulseColumns(const EdrPulseTable& table);

/// A unit symbol of units/units.h for a unit as headers write it ("msec" -> "ms", "sec"
/// -> "s", "km/h" -> "kph", "MPH" -> "mph"); "" when unknown.
std::string normalisePulseUnit(const std::string& unit);

/// The pulse from mapped columns. Throws EdrPulseError naming the row (the text line) and the
/// column (its header) of a cell that is not a number, and the rows whose times do not
/// increase.
EdrPulse importPulse(const EdrPulseTable& table, const EdrPulseColumns& columns,
                     const std::string& source);

/// splitPulseTable + guessPulseColumns + importPulse; throws EdrPulseError (also when the
/// headers do not name the columns).
EdrPulse importPulseText(const std::string& text, const std::string& source);

} // namespace trajecta::core
