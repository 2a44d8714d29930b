// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The recorder-accuracy model (docs/edr-offaxis.md, "The delta-V corridor"): from GM module
// tests 2002-2009, per component, the true delta-V lies between 0.90 |reading| and an upper
// bound that is 4.4 kph for small readings, reading + 2.9 kph in the middle and 1.17 |reading|
// above about 17.06 kph. Written as upper = max(threshold, |dv| + offset, upperFactor |dv|),
// which is the published piecewise rule and stays continuous for any edited parameters.
// The same threshold and offset give the forward model of a recorder: a component below the
// threshold reads 0, one above reads true - offset.

#include "edr/rules.h"
#include "units/units.h"

namespace trajecta::core {

/// Corridor parameters (SI) for one recorder family; the defaults are the published ones
/// (4.4 kph, 2.9 kph, 0.90, 1.17), from the rule table (edr/rules.h).
struct EdrCorridorParameters {
    /// reporting threshold / upper bound at small readings
    double threshold = edrDefault(EdrInput::CorridorThreshold);
    double offset = edrDefault(EdrInput::CorridorOffset);           ///< offset of the middle band
    double lowerFactor = edrDefault(EdrInput::CorridorLowerFactor); ///< lower bound (-10 %)
    double upperFactor = edrDefault(EdrInput::CorridorUpperFactor); ///< at large readings (+17 %)
};

class EdrCorridor {
public:
    EdrCorridor() = default;
    explicit EdrCorridor(const EdrCorridorParameters& p) : m_p(p) {}

    const EdrCorridorParameters& parameters() const { return m_p; }

    /// Reading below which the upper bound is the flat threshold: threshold - offset
    /// (1.5 kph with the published values).
    double lowerBreakpoint() const { return m_p.threshold - m_p.offset; }
    /// Reading above which the upper bound is proportional: offset / (upperFactor - 1)
    /// (about 17.06 kph published).
    double upperBreakpoint() const { return m_p.offset / (m_p.upperFactor - 1.0); }

    /// Lower bound of the true value for a reading (signed like the reading; 0 -> -threshold).
    double lower(double reading) const;
    /// Upper bound of the true value for a reading (signed like the reading; 0 -> +threshold).
    double upper(double reading) const;
    /// Magnitude of the upper bound for a reading magnitude.
    double upperMagnitude(double magnitude) const
    {
        double u = m_p.threshold;
        if (magnitude + m_p.offset > u)
            u = magnitude + m_p.offset;
        if (m_p.upperFactor * magnitude > u)
            u = m_p.upperFactor * magnitude;
        return u;
    }

    /// Threshold/offset forward model of a recorder: 0 below the threshold, true - offset
    /// (towards zero) above it.
    double record(double trueValue) const
    {
        const double m = trueValue < 0.0 ? -trueValue : trueValue;
        if (m < m_p.threshold)
            return 0.0;
        return trueValue < 0.0 ? trueValue + m_p.offset : trueValue - m_p.offset;
    }
    /// The correction back: a non-zero reading plus the offset; a zero reading stays 0
    /// (it only says the true value was below the threshold).
    double unrecord(double reading) const
    {
        if (reading == 0.0)
            return 0.0;
        return reading < 0.0 ? reading - m_p.offset : reading + m_p.offset;
    }
    /// Inverse of the upper bound, for maps that model a recorder reading at the top of its
    /// corridor: on the flat part (|reading| <= threshold) it returns the lower breakpoint,
    /// the largest true value that still reads the threshold.
    double upperInverse(double reading) const;

private:
    EdrCorridorParameters m_p;
};

} // namespace trajecta::core
