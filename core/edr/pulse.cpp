// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/pulse.h"

#include "edr/rules.h"

#include "units/regularfile.h"
#include "units/units.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace trajecta::core {

namespace {

std::string trimmed(std::string s)
{
    const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
    s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
    s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
    return s;
}

std::vector<std::string> splitCommas(const std::string& line)
{
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
        out.push_back(trimmed(cell));
    if (!line.empty() && line.back() == ',')
        out.emplace_back();
    return out;
}

// "time_ms" -> unit "ms" of a column that must be called `name`.
std::string columnUnit(const std::string& header, const std::string& name, Dimension dimension,
                       const std::string& where)
{
    const std::string prefix = name + "_";
    if (header.rfind(prefix, 0) != 0)
        throw EdrPulseError(where + ": column '" + header + "' should be '" + name +
                            "_<unit>' (for example " + name +
                            (dimension == Dimension::Time ? "_ms" : "_mph") + ")");
    const std::string unit = header.substr(prefix.size());
    try {
        if (unitInfo(unit).dimension != dimension)
            throw EdrPulseError(where + ": the unit '" + unit + "' of column '" + header +
                                "' is not " + dimensionName(dimension));
    } catch (const UnitError& e) {
        throw EdrPulseError(where + ": column '" + header + "': " + e.what());
    }
    return unit;
}

double cellNumber(const std::string& cell, const std::string& where)
{
    double v = 0.0;
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (first != last && *first == '+')
        ++first;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last || first == last || !std::isfinite(v))
        throw EdrPulseError(where + ": '" + cell + "' is not a number");
    return v;
}

double component(const EdrPulseSample& s, bool lateral)
{
    return lateral ? s.lateral : s.longitudinal;
}

} // namespace

EdrPulse::EdrPulse(std::vector<EdrPulseSample> samples) : m_samples(std::move(samples))
{
    if (m_samples.empty())
        throw EdrPulseError("the pulse table has no samples");
    // Every reading against the rule table's delta-V limits, so that a value no recorder can
    // print (1.8e308 mph) is refused with its sample, not overflowed in the correction.
    const EdrInputRule& rule = edrInputRule(EdrInput::DeltaV);
    for (size_t i = 0; i < m_samples.size(); ++i) {
        const EdrPulseSample& s = m_samples[i];
        if (!edrInputRule(EdrInput::PulseTime).physical.contains(s.time))
            throw EdrPulseError("sample " + std::to_string(i + 1) + ": the time " +
                                formatQuantityExact(s.time, "ms") + " is out of range; " +
                                edrInputRule(EdrInput::PulseTime).outside);
        for (const auto& [value, axis] :
             {std::pair{s.longitudinal, "longitudinal"}, std::pair{s.lateral, "lateral"}})
            if (!rule.physical.contains(value))
                throw EdrPulseError("sample " + std::to_string(i + 1) + ": the " + axis +
                                    " delta-V " + formatQuantityExact(value, "mph") +
                                    " is out of range; " + rule.outside);
    }
    for (size_t i = 1; i < m_samples.size(); ++i)
        if (!(m_samples[i].time > m_samples[i - 1].time))
            throw EdrPulseError("pulse times must increase (sample " + std::to_string(i + 1) +
                                " is not after sample " + std::to_string(i) + ")");
}

EdrPulse EdrPulse::readCsv(const std::filesystem::path& path)
{
    // Only a regular file under the size limit: a case names this path, and /dev/zero or a
    // FIFO there must not hang the reader (units/regularfile.h).
    std::string text;
    try {
        text = readRegularFile(path, kMaxPulseFileBytes, "pulse table");
    } catch (const FileReadError& e) {
        throw EdrPulseError(path.string() + ": cannot be read: " + e.what() +
                            "; expected a CSV pulse table in a regular file");
    }
    return parseCsv(text, path.string());
}

EdrPulse EdrPulse::parseCsv(const std::string& text, const std::string& source)
{
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool haveHeader = false;
    std::string timeUnit, longUnit, latUnit;
    std::vector<EdrPulseSample> samples;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string t = trimmed(line);
        if (t.empty() || t.front() == '#')
            continue;
        const std::string where = source + ":" + std::to_string(lineNo);
        const auto cells = splitCommas(t);
        if (cells.size() != 3)
            throw EdrPulseError(where + ": found " + std::to_string(cells.size()) +
                                " columns; expected 3 (time, longitudinal, lateral)");
        if (!haveHeader) {
            timeUnit = columnUnit(cells[0], "time", Dimension::Time, where);
            longUnit = columnUnit(cells[1], "longitudinal", Dimension::Speed, where);
            latUnit = columnUnit(cells[2], "lateral", Dimension::Speed, where);
            haveHeader = true;
            continue;
        }
        samples.push_back({toSI(cellNumber(cells[0], where), timeUnit),
                           toSI(cellNumber(cells[1], where), longUnit),
                           toSI(cellNumber(cells[2], where), latUnit)});
    }
    if (!haveHeader)
        throw EdrPulseError(source + ": no header line; expected time_<unit>,longitudinal_<unit>,"
                                     "lateral_<unit>");
    if (samples.empty())
        throw EdrPulseError(source + ": the table has a header but no rows");
    try {
        return EdrPulse(std::move(samples));
    } catch (const EdrPulseError& e) {
        throw EdrPulseError(source + ": " + e.what());
    }
}

size_t EdrPulse::automaticEndIndex() const
{
    // The component whose largest magnitude over the record is larger decides; its first
    // sample at that magnitude is the end of the crash pulse.
    double maxLong = 0.0, maxLat = 0.0;
    for (const auto& s : m_samples) {
        maxLong = std::max(maxLong, std::abs(s.longitudinal));
        maxLat = std::max(maxLat, std::abs(s.lateral));
    }
    const bool lateral = maxLat > maxLong;
    const double peak = lateral ? maxLat : maxLong;
    for (size_t i = 0; i < m_samples.size(); ++i)
        if (std::abs(component(m_samples[i], lateral)) >= peak)
            return i;
    return m_samples.size() - 1;
}

size_t EdrPulse::indexAt(double time) const
{
    size_t best = 0;
    for (size_t i = 1; i < m_samples.size(); ++i)
        if (std::abs(m_samples[i].time - time) < std::abs(m_samples[best].time - time))
            best = i;
    const double step = m_samples.size() > 1 ? (m_samples.back().time - m_samples.front().time) /
                                                   static_cast<double>(m_samples.size() - 1)
                                             : 0.0;
    if (std::abs(m_samples[best].time - time) > 0.5 * step + 1e-12)
        throw EdrPulseError("the end time " + formatQuantity(time, "ms", 1) +
                            " is not a time of the record (" +
                            formatQuantity(m_samples.front().time, "ms", 1) + " to " +
                            formatQuantity(m_samples.back().time, "ms", 1) + ")");
    return best;
}

namespace {

// The checks of the pulse ending at `end`, on its major component (the larger at the end).
struct PulseChecks {
    const std::vector<EdrPulseSample>& samples;
    std::size_t end;
    bool lateral;
    const std::string& location;
    Diagnostics& out;

    double major(std::size_t i) const { return component(samples[i], lateral); }
    double minor(std::size_t i) const { return component(samples[i], !lateral); }
    DiagnosticArg name(const char* key, bool ofMajor = true) const
    {
        return DiagnosticArg::textArg(key, (ofMajor == lateral) ? "lateral" : "longitudinal");
    }
    static DiagnosticArg speed(const char* key, double si)
    {
        return DiagnosticArg::quantity(key, si, Dimension::Speed, SpeedStyle::Road).fixed(2);
    }
    DiagnosticArg time(const char* key, std::size_t i) const
    {
        return DiagnosticArg::quantity(key, samples[i].time, Dimension::Time).fixed(0, "ms");
    }
    void add(const char* code, std::vector<DiagnosticArg> args) const
    {
        out.push_back({code, Severity::Warning, location, std::move(args)});
    }

    // 1. Algorithm-enable threshold: a record that starts well above zero lost its start.
    void enableThreshold() const
    {
        if (std::abs(major(0)) > 0.1 * std::abs(major(end)) && end > 0)
            add("edr.pulse.enable_threshold",
                {name("component"), speed("first", major(0)), time("time", 0)});
    }
    // 2. Recording window too short.
    void stillRising() const
    {
        const std::size_t last = samples.size() - 1;
        if (end == last && last > 0 && std::abs(major(last)) > std::abs(major(last - 1)))
            add("edr.pulse.still_rising", {name("component"), time("time", last)});
    }
    // 3. Recording window too long: a maximum, a dip, then an upward drift. Before the end
    // it means the rule may have picked a post-impact rise.
    void dipBeforeEnd() const
    {
        for (std::size_t i = 1; i + 1 <= end; ++i) {
            const double peak = std::abs(major(i));
            if (peak < std::abs(major(i - 1)))
                continue;
            double dip = peak;
            std::size_t dipAt = i;
            for (std::size_t j = i + 1; j <= end; ++j) {
                const double v = std::abs(major(j));
                if (v > peak)
                    break;
                if (v < dip) {
                    dip = v;
                    dipAt = j;
                }
            }
            if (peak > 0.0 && peak - dip > 0.05 * peak) {
                add("edr.pulse.dip_before_end",
                    {name("component"), speed("peak", major(i)), time("peakTime", i),
                     speed("dip", major(dipAt)), time("dipTime", dipAt), time("endTime", end)});
                return;
            }
        }
    }
    // After the end: post-impact forces.
    void driftAfterEnd() const
    {
        const std::size_t last = samples.size() - 1;
        double dip = std::abs(major(end));
        std::size_t dipAt = end;
        for (std::size_t j = end + 1; j <= last; ++j)
            if (std::abs(major(j)) < dip) {
                dip = std::abs(major(j));
                dipAt = j;
            }
        double after = 0.0;
        for (std::size_t j = dipAt + 1; j <= last; ++j)
            after = std::max(after, std::abs(major(j)) - dip);
        if (dipAt != end && after > 0.05 * std::abs(major(end)))
            add("edr.pulse.drift_after_end", {name("component"), speed("dip", major(dipAt))});
    }
    void minorChanges() const
    {
        const std::size_t last = samples.size() - 1;
        if (std::abs(minor(last) - minor(end)) > 0.1 * std::abs(major(end)) && end < last)
            add("edr.pulse.minor_changes",
                {name("component", false), speed("atEnd", minor(end)), time("endTime", end),
                 speed("atLast", minor(last)), time("lastTime", last)});
    }
    // 4. Clipping: the major component's largest rate held, with one sign, over three or
    // more intervals. Below an average of 10 g no airbag-module accelerometer clips, and
    // equal small steps there are the table's resolution, not a flattened peak.
    void clipping() const
    {
        std::vector<double> acc;
        for (std::size_t i = 1; i <= end; ++i)
            acc.push_back((major(i) - major(i - 1)) / (samples[i].time - samples[i - 1].time));
        const double sign = major(end) < 0.0 ? -1.0 : 1.0;
        double peak = 0.0;
        for (double a : acc)
            peak = std::max(peak, sign * a);
        int run = 0, longest = 0;
        for (double a : acc) {
            run = (peak > 0.0 && sign * a >= 0.98 * peak) ? run + 1 : 0;
            longest = std::max(longest, run);
        }
        if (longest >= 3 && peak >= 10.0 * kStandardGravity)
            add("edr.pulse.clipping",
                {name("component"), DiagnosticArg::count("intervals", std::size_t(longest)),
                 DiagnosticArg::quantity("rate", peak, Dimension::Acceleration).fixed(1, "g")});
    }
};

} // namespace

Diagnostics EdrPulse::diagnostics(size_t endIndex, const std::string& location) const
{
    Diagnostics out;
    if (m_samples.empty() || endIndex >= m_samples.size())
        return out;
    const EdrPulseSample& end = m_samples[endIndex];
    const bool lateral = std::abs(end.lateral) > std::abs(end.longitudinal);
    const PulseChecks checks{m_samples, endIndex, lateral, location, out};
    checks.enableThreshold();
    checks.stillRising();
    checks.dipBeforeEnd();
    checks.driftAfterEnd();
    checks.minorChanges();
    checks.clipping();
    return out;
}

} // namespace trajecta::core
