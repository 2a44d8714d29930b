// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// How the report words its numbers: SI values in the display unit of the run, numbers the
// `run` output already holds in a display unit, the inputs' uncertainties, and the papers'
// symbols. Every section formats through here, so that a metric report has no imperial unit
// in its own text.

#include "diagnostics/diagnostic.h"
#include "units/quantity.h"
#include "units/units.h"

#include <QCoreApplication>
#include <QString>

#include <string>

namespace trajecta::ui {

class ReportText {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::ReportText)
public:
    static QString qs(const std::string& s) { return QString::fromStdString(s); }
    /// The papers' symbols in plain Unicode ("tau_c" -> "τ_c", "theta" -> "θ").
    static QString symbol(const QString& symbol);
    /// A unit as printed: "slug*ft^2" -> "slug·ft²", "m/s^2" -> "m/s²".
    static QString printedUnit(const QString& text);
    /// A number already in its display unit, with decimals for its size ("–" when not
    /// finite; never "-0").
    static QString number(double x);
    /// `si` in the display unit of `d` with the GUI's decimals (or `decimals`): "12.30 ft".
    static QString quantity(double si, core::Dimension d, core::UnitSystem units,
                            core::SpeedStyle style = core::SpeedStyle::Kinematic,
                            int decimals = -1);
    /// `si` in the display unit of `d` with number()'s decimals: "74.90 ft", "0.548".
    static QString value(double si, core::Dimension d, core::UnitSystem units,
                         core::SpeedStyle style = core::SpeedStyle::Kinematic);
    /// A diagnostic in words. Every diagnostic the report prints goes through here: English
    /// from the output module today (core/output/diagnostictext.h), the one place to
    /// translate them.
    static QString diagnostic(const core::Diagnostic& d, core::UnitSystem units);
    /// "<location>: <diagnostic>", as the `run` output lists errors.
    static QString located(const core::Diagnostic& d, core::UnitSystem units);
    /// "exact", "uniform ± 0.25 ft", "uniform 10.00 deg to 22.00 deg", "normal, sd 0.03".
    static QString uncertainty(const core::UncertainQuantity& q, core::Dimension d,
                               core::UnitSystem units);
};

} // namespace trajecta::ui
