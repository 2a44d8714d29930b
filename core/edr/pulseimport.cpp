// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/pulseimport.h"

#include "units/units.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace trajecta::core {

namespace {

std::string trimmed(const std::string& s)
{
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
        --e;
    return s.substr(b, e - b);
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

/// Splits one line at `sep`, honouring double quotes ("a;b" is one cell, "" a quote).
std::vector<std::string> splitLine(const std::string& line, char sep)
{
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == sep) {
            cells.push_back(trimmed(cell));
            cell.clear();
        } else {
            cell += c;
        }
    }
    cells.push_back(trimmed(cell));
    return cells;
}

/// The separator of a header line: a tab or semicolon outside quotes wins over a comma (a
/// quoted "lateral, km/h" is not a separator).
char findSeparator(const std::string& header)
{
    bool quoted = false, tab = false, semicolon = false;
    for (char c : header) {
        if (c == '"')
            quoted = !quoted;
        else if (!quoted && c == '\t')
            tab = true;
        else if (!quoted && c == ';')
            semicolon = true;
    }
    return tab ? '\t' : semicolon ? ';' : ',';
}

bool looksDecimalComma(const std::string& cell)
{
    const auto comma = cell.find(',');
    return comma != std::string::npos && cell.find('.') == std::string::npos && comma > 0 &&
           comma + 1 < cell.size() && std::isdigit(static_cast<unsigned char>(cell[comma - 1])) &&
           std::isdigit(static_cast<unsigned char>(cell[comma + 1]));
}

std::optional<double> number(std::string cell, bool decimalComma)
{
    if (decimalComma)
        std::replace(cell.begin(), cell.end(), ',', '.');
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (first != last && *first == '+')
        ++first;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (first == last || ec != std::errc() || ptr != last || !std::isfinite(v))
        return std::nullopt;
    return v;
}

/// What a header names, and the unit it writes: "Time (msec)" -> ("time", "msec").
struct HeaderParts {
    std::string name, unit;
};

HeaderParts headerParts(const std::string& header)
{
    std::string h = lower(trimmed(header));
    HeaderParts p;
    // A unit in brackets: "time (msec)", "longitudinal [mph]".
    for (const auto& [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
        const auto a = h.rfind(open);
        const auto b = h.rfind(close);
        if (a != std::string::npos && b != std::string::npos && b > a) {
            p.unit = trimmed(h.substr(a + 1, b - a - 1));
            p.name = trimmed(h.substr(0, a));
            return p;
        }
    }
    // "time_ms", "lateral, km/h", "time ms": the unit after the last separator.
    const auto sep = h.find_last_of("_, ");
    if (sep != std::string::npos) {
        const std::string unit = trimmed(h.substr(sep + 1));
        if (!normalisePulseUnit(unit).empty()) {
            p.unit = unit;
            p.name = trimmed(h.substr(0, sep));
            return p;
        }
    }
    p.name = h;
    return p;
}

enum class Role { Unknown, Time, Longitudinal, Lateral };

Role roleOf(const std::string& name)
{
    const auto has = [&](const char* word) { return name.find(word) != std::string::npos; };
    if (has("time") || name == "t" || name == "zeit")
        return Role::Time;
    if (has("lat") || name == "y" || has("dvy") || has("dv_y"))
        return Role::Lateral;
    if (has("long") || name == "x" || has("dvx") || has("dv_x"))
        return Role::Longitudinal;
    return Role::Unknown;
}

std::string rowWhere(const std::string& source, int line)
{
    return source + ": row " + std::to_string(line);
}

} // namespace

std::string normalisePulseUnit(const std::string& unit)
{
    const std::string u = lower(trimmed(unit));
    if (u == "msec" || u == "millisecond" || u == "milliseconds")
        return "ms";
    if (u == "sec" || u == "second" || u == "seconds")
        return "s";
    if (u == "km/h" || u == "kmh" || u == "kmph" || u == "km/hr")
        return "kph";
    if (u == "mi/h" || u == "miles/h")
        return "mph";
    if (u == "fps" || u == "ft/sec")
        return "ft/s";
    if (u == "mps" || u == "m/sec")
        return "m/s";
    try {
        const UnitInfo& info = unitInfo(u);
        if (info.dimension == Dimension::Time || info.dimension == Dimension::Speed)
            return u;
    } catch (const UnitError&) {
        // Not a unit of time or speed.
    }
    return {};
}

EdrPulseTable splitPulseTable(const std::string& input, const std::string& source)
{
    std::string text = input;
    if (text.rfind("\xEF\xBB\xBF", 0) == 0)
        text.erase(0, 3);
    EdrPulseTable table;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string t = trimmed(line);
        if (t.empty() || t.front() == '#')
            continue;
        if (!haveHeader) {
            table.separator = findSeparator(t);
            table.headers = splitLine(t, table.separator);
            haveHeader = true;
            continue;
        }
        auto cells = splitLine(t, table.separator);
        if (cells.size() != table.headers.size())
            throw EdrPulseError(rowWhere(source, lineNo) + ": found " +
                                std::to_string(cells.size()) + " cells; the header has " +
                                std::to_string(table.headers.size()));
        table.rows.push_back(std::move(cells));
        table.lines.push_back(lineNo);
    }
    if (!haveHeader)
        throw EdrPulseError(source + ": no header row; expected column names such as "
                                     "\"Time (msec)\", \"Longitudinal (mph)\", \"Lateral (mph)\"");
    if (table.rows.empty())
        throw EdrPulseError(source + ": the table has a header but no rows");
    if (table.separator != ',')
        for (const auto& row : table.rows)
            for (const auto& cell : row)
                if (looksDecimalComma(cell))
                    table.decimalComma = true;
    return table;
}

std::optional<EdrPulseColumns> guessPulseColumns(const EdrPulseTable& table)
{
    EdrPulseColumns c;
    std::string longUnit, latUnit;
    for (int i = 0; i < static_cast<int>(table.headers.size()); ++i) {
        const HeaderParts p = headerParts(table.headers[static_cast<std::size_t>(i)]);
        const std::string unit = normalisePulseUnit(p.unit);
        switch (roleOf(p.name)) {
        case Role::Time:
            if (c.time < 0) {
                c.time = i;
                if (!unit.empty())
                    c.timeUnit = unit;
            }
            break;
        case Role::Longitudinal:
            if (c.longitudinal < 0) {
                c.longitudinal = i;
                longUnit = unit;
            }
            break;
        case Role::Lateral:
            if (c.lateral < 0) {
                c.lateral = i;
                latUnit = unit;
            }
            break;
        case Role::Unknown:
            break;
        }
    }
    if (!c.complete())
        return std::nullopt;
    if (!longUnit.empty())
        c.speedUnit = longUnit;
    else if (!latUnit.empty())
        c.speedUnit = latUnit;
    if (!latUnit.empty() && latUnit != c.speedUnit)
        c.lateralUnit = latUnit;
    return c;
}

EdrPulse importPulse(const EdrPulseTable& table, const EdrPulseColumns& columns,
                     const std::string& source)
{
    const int n = static_cast<int>(table.headers.size());
    for (int col : {columns.time, columns.longitudinal, columns.lateral})
        if (col < 0 || col >= n)
            throw EdrPulseError(source +
                                ": map the time, longitudinal and lateral columns "
                                "(the table has " +
                                std::to_string(n) + " columns)");
    const std::string latUnit =
        columns.lateralUnit.empty() ? columns.speedUnit : columns.lateralUnit;
    const auto checkUnit = [&](const std::string& unit, Dimension d) {
        bool ok = false;
        try {
            ok = unitInfo(unit).dimension == d;
        } catch (const UnitError&) {
        }
        if (!ok)
            throw EdrPulseError(source + ": '" + unit + "' is not a unit of " + dimensionName(d));
    };
    checkUnit(columns.timeUnit, Dimension::Time);
    checkUnit(columns.speedUnit, Dimension::Speed);
    checkUnit(latUnit, Dimension::Speed);
    std::vector<EdrPulseSample> samples;
    samples.reserve(table.rows.size());
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const auto cell = [&](int col, const std::string& unit) {
            const std::string& text = table.rows[r][static_cast<std::size_t>(col)];
            const auto v = number(text, table.decimalComma);
            if (!v)
                throw EdrPulseError(rowWhere(source, table.lines[r]) + ", column '" +
                                    table.headers[static_cast<std::size_t>(col)] + "': '" + text +
                                    "' is not a number");
            return toSI(*v, unit);
        };
        EdrPulseSample s{cell(columns.time, columns.timeUnit),
                         cell(columns.longitudinal, columns.speedUnit),
                         cell(columns.lateral, latUnit)};
        if (!samples.empty() && !(s.time > samples.back().time))
            throw EdrPulseError(rowWhere(source, table.lines[r]) + ", column '" +
                                table.headers[static_cast<std::size_t>(columns.time)] +
                                "': the time does not increase from the row before");
        samples.push_back(s);
    }
    return EdrPulse(std::move(samples));
}

EdrPulse importPulseText(const std::string& text, const std::string& source)
{
    const EdrPulseTable table = splitPulseTable(text, source);
    const auto columns = guessPulseColumns(table);
    if (!columns) {
        std::string names;
        for (const auto& h : table.headers)
            names += (names.empty() ? "'" : ", '") + h + "'";
        throw EdrPulseError(source + ": the headers " + names +
                            " do not say which column is the time, the longitudinal and the "
                            "lateral delta-V; map the columns");
    }
    return importPulse(table, *columns, source);
}

} // namespace trajecta::core
