// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A recorded crash pulse as a CDR report prints it: cumulative longitudinal and lateral
// delta-V in the recorder's own axes every few milliseconds. The value to correct is the
// one at the end of the crash pulse (docs/edr-offaxis.md): the time at which the component of
// larger magnitude first reaches its largest magnitude. The checks of the error-source list
// that a table can show are reported as warning diagnostics.

#include "diagnostics/diagnostic.h"
#include "edr/vec2.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trajecta::core {

/// A table that cannot be read or used; the message names the file, line and problem.
class EdrPulseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One sample of a pulse table (SI: s, m/s), recorder axes.
struct EdrPulseSample {
    double time = 0.0;
    double longitudinal = 0.0;
    double lateral = 0.0;
};

class EdrPulse {
public:
    EdrPulse() = default;
    /// Samples in time order; throws EdrPulseError when empty or times do not increase.
    explicit EdrPulse(std::vector<EdrPulseSample> samples);

    /// Reads a CDR-style CSV: '#' comment lines, a header `time_<unit>,longitudinal_<unit>,
    /// lateral_<unit>` (units such as ms, s, mph, kph, m/s), then one row per sample.
    static EdrPulse readCsv(const std::filesystem::path& path);
    /// The same from text; `source` names it in messages.
    static EdrPulse parseCsv(const std::string& text, const std::string& source);

    const std::vector<EdrPulseSample>& samples() const { return m_samples; }
    bool empty() const { return m_samples.empty(); }

    /// Index of the end of the crash pulse by the spec's rule.
    size_t automaticEndIndex() const;
    /// Index of the sample at `time` (the nearest; throws EdrPulseError when `time` is
    /// outside the record by more than half a step).
    size_t indexAt(double time) const;
    /// Reading (longitudinal, lateral) in recorder axes at a sample.
    Vec2 readingAt(size_t index) const
    {
        return {m_samples[index].longitudinal, m_samples[index].lateral};
    }

    /// The error-source checks (docs/edr-offaxis.md checklist) for the pulse ending at
    /// `endIndex`, as Warning diagnostics at `location` (the recorder's "/edr/recorders/N/
    /// pulse"): codes "edr.pulse.enable_threshold", ".still_rising", ".dip_before_end",
    /// ".drift_after_end", ".minor_changes", ".clipping".
    Diagnostics diagnostics(size_t endIndex, const std::string& location) const;

private:
    std::vector<EdrPulseSample> m_samples;
};

} // namespace trajecta::core
