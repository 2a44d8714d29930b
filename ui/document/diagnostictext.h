// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The GUI's words for a core::Diagnostic: the catalogue's English template
// (core/diagnostics/catalogue.cpp) translated in the context "Diagnostic", its placeholders
// filled with the arguments in the display unit system and the user's locale. The core says
// what it found; only this file decides how the desktop application says it. Nothing may
// branch on the text: use the diagnostic's code, severity and location.

#include "diagnostics/diagnostic.h"
#include "pedestrian/fit.h"
#include "units/units.h"

#include <QString>

namespace trajecta::ui {

/// One argument as the GUI shows it: a quantity in the display unit of its dimension with
/// at most three decimals ("17.996 ft/s", "12.3 ft"), a plain number with the shortest digits
/// that read back to it, a count as a whole number, a text as it is. Numbers follow the
/// default QLocale without group separators (numberLocale(): in the C or an English locale
/// the same digits as `trajecta-cli run`).
QString diagnosticArgument(const core::DiagnosticArg& arg, core::UnitSystem units);

/// The sentence of `d`: its template translated with QCoreApplication::translate
/// ("Diagnostic", template) and filled. An unknown code shows the code itself.
QString diagnosticMessage(const core::Diagnostic& d, core::UnitSystem units);

/// The severity as a short translated word ("Note", "Warning", "Error").
QString severityText(core::Severity s);

/// The entry of `/pedestrian/<section>` a diagnostic is located at ("vc0" for
/// "/pedestrian/inputs/vc0" and section "inputs"), or "" when it is about something else.
QString diagnosticEntry(const core::Diagnostic& d, const char* section);
/// The pedestrian input a diagnostic is located at, or "".
inline QString diagnosticInput(const core::Diagnostic& d)
{
    return diagnosticEntry(d, "inputs");
}

/// Whether the evidence fixes a fitted input: the core's flag, and a finite standard error
/// (a singular direction is not fixed, whatever else holds).
bool fitParameterDetermined(const core::FitParameterResult& p);
/// The same in the words the fit panel and the report share: "yes" or "no", then ", at a
/// bound" when the optimum sits on one of its bounds.
QString fitDeterminedText(const core::FitParameterResult& p);

} // namespace trajecta::ui
