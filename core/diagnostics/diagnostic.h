// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Diagnostics are data: the core says what it found as a code, a severity, the JSON location
// of the field in the case file and arguments (quantities in SI with their dimension, plain
// numbers, names). Words and units are chosen at the edge: the output module writes English
// in the unit system of the run (output/diagnostictext.h), the desktop application
// translates the same templates and shows them in its display units. No control flow may
// depend on the text of a diagnostic; test the code.

#include "units/units.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// How much a diagnostic limits a result.
enum class Severity {
    Note,    ///< method information ("tc is computed from v''_c0")
    Warning, ///< the result stands but is limited (input outside the validated range)
    Error,   ///< the analysis (or one recorder of it) cannot be computed: exit status 3
};

/// "note", "warning", "error".
const char* severityName(Severity s);

/// One argument of a diagnostic, referred to by name in its template ("{value}").
struct DiagnosticArg {
    enum class Kind {
        Quantity, ///< `value` in SI, shown in the display unit of `dimension`
        Number,   ///< a plain number (a drag factor, a ratio)
        Count,    ///< a whole number (samples, roots)
        Text,     ///< a name, a symbol or a sentence from elsewhere (an exception's message)
    };
    std::string name;
    Kind kind = Kind::Text;
    double value = 0.0;
    Dimension dimension = Dimension::None;
    SpeedStyle style = SpeedStyle::Kinematic; ///< road speeds show in mph / km/h
    std::string text;
    /// Digits after the decimal point of a Quantity or Number in text (always that many, as
    /// formatQuantity); -1: the formatter's own choice.
    int decimals = -1;
    /// A Quantity's unit in text whatever the unit system ("ms" for a pulse time, "g" for an
    /// acceleration); "": the unit system's display unit of `dimension`.
    std::string unit;

    static DiagnosticArg quantity(std::string name, double si, Dimension d,
                                  SpeedStyle style = SpeedStyle::Kinematic);
    static DiagnosticArg number(std::string name, double v);
    static DiagnosticArg count(std::string name, std::size_t n);
    static DiagnosticArg textArg(std::string name, std::string text);
    /// This argument written with `digits` decimals (and in `unit` when given).
    DiagnosticArg fixed(int digits, std::string inUnit = {}) const;
};

/// A finding of the core about one case.
struct Diagnostic {
    std::string code; ///< stable identifier from the catalogue ("pedestrian.input.range")
    Severity severity = Severity::Warning;
    std::string location; ///< JSON pointer into the case file ("/pedestrian/inputs/theta")
    std::vector<DiagnosticArg> args;

    /// The argument called `name`, or nullptr.
    const DiagnosticArg* arg(std::string_view name) const;
    bool operator==(const Diagnostic& other) const;
};

bool operator==(const DiagnosticArg& a, const DiagnosticArg& b);

using Diagnostics = std::vector<Diagnostic>;

/// True when any diagnostic is an Error.
bool hasError(const Diagnostics& d);

/// One entry of the catalogue: a code and its English template with {name} placeholders.
struct DiagnosticTemplate {
    const char* code;
    const char* text;
};

/// Every code the core emits, with its English template (diagnostics/catalogue.cpp). The
/// desktop application translates these templates (context "Diagnostic").
const std::vector<DiagnosticTemplate>& diagnosticCatalogue();

/// The English template of `code`; an unknown code is a programming error and gives the
/// code itself, so that nothing is lost.
std::string_view diagnosticTemplate(std::string_view code);

/// Fills a template's {name} placeholders with `format(arg)`; an unknown placeholder stays
/// as written. `{{` and `}}` stand for literal braces.
template <typename Format>
std::string fillDiagnosticTemplate(std::string_view templ, const Diagnostic& d, Format format)
{
    std::string out;
    out.reserve(templ.size() + 32);
    for (std::size_t i = 0; i < templ.size(); ++i) {
        const char c = templ[i];
        if ((c == '{' || c == '}') && i + 1 < templ.size() && templ[i + 1] == c) {
            out += c;
            ++i;
            continue;
        }
        if (c == '{') {
            const std::size_t close = templ.find('}', i);
            if (close != std::string_view::npos) {
                const std::string_view name = templ.substr(i + 1, close - i - 1);
                if (const DiagnosticArg* a = d.arg(name)) {
                    out += format(*a);
                    i = close;
                    continue;
                }
            }
        }
        out += c;
    }
    return out;
}

} // namespace trajecta::core

// Marks a catalogue template for Qt's lupdate (run with
// -tr-function-alias QT_TRANSLATE_NOOP+=TRAJECTA_TRANSLATE_NOOP) without including Qt.
#define TRAJECTA_TRANSLATE_NOOP(context, text) text
