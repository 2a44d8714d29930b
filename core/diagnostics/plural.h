// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The catalogue templates whose words follow a count ("1 free input", "2 free inputs"). The
// catalogue (catalogue.cpp) holds their plural and marks it TRAJECTA_TRANSLATE_N_NOOP, so
// that the desktop application translates it with the count (Qt's plural forms: as many as
// the language has); the core's own English, the command line's, takes the singular here
// when the count is 1. No Qt.

#include "diagnostics/diagnostic.h"

#include <string_view>
#include <vector>

namespace trajecta::core {

/// The singular of one template with plural forms.
struct DiagnosticPlural {
    const char* code;
    /// The Count argument whose number picks the form ("count").
    const char* countArg;
    /// The English template when that number is 1 (the catalogue's is for any other).
    const char* singular;
};

/// Every template with plural forms (catalogue.cpp).
const std::vector<DiagnosticPlural>& diagnosticPlurals();

/// The plural entry of `code`, or nullptr when its template has no plural forms.
const DiagnosticPlural* findDiagnosticPlural(std::string_view code);

/// The number of the entry's count argument in `d` (rounded), or -1 when `d` lacks it.
long long diagnosticCount(const DiagnosticPlural& plural, const Diagnostic& d);

/// The English template of `d`: the singular when its code has one and the count is 1
/// (English has two forms: 1, and every other number, 0 included), else
/// diagnosticTemplate(d.code).
std::string_view diagnosticTemplate(const Diagnostic& d);

} // namespace trajecta::core

// A catalogue template with plural forms, for Qt's lupdate (run with
// -tr-function-alias QT_TRANSLATE_N_NOOP+=TRAJECTA_TRANSLATE_N_NOOP: a numerus message).
#define TRAJECTA_TRANSLATE_N_NOOP(context, text) text
