// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "diagnostics/text.h"

#include "diagnostics/plural.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace trajecta::core {

namespace {

/// Three decimals without trailing zeros: "17.996 ft/s", "12.3 ft", "-90 deg"; a value that
/// would read as zero but is not keeps three significant digits ("1e-308"), so that a
/// message never says "found 0" of a value that is not 0.
std::string trimmedQuantity(double si, const std::string& unit)
{
    std::string text = formatQuantity(si, unit, 3);
    const std::size_t end = text.find(' ');
    std::string number = text.substr(0, end);
    if (number.find('.') != std::string::npos) {
        while (number.back() == '0')
            number.pop_back();
        if (number.back() == '.')
            number.pop_back();
    }
    if (number == "-0")
        number = "0";
    if (number == "0" && si != 0.0) {
        std::array<char, 32> buf{};
        std::snprintf(buf.data(), buf.size(), "%.3g", fromSI(si, unit));
        number = buf.data();
    }
    return end == std::string::npos ? number : number + text.substr(end);
}

} // namespace

std::string diagnosticArgText(const DiagnosticArg& a, UnitSystem units)
{
    switch (a.kind) {
    case DiagnosticArg::Kind::Quantity: {
        if (!std::isfinite(a.value))
            return a.value > 0 ? "infinity" : a.value < 0 ? "-infinity" : "not a number";
        const std::string unit = a.unit.empty() ? displayUnit(a.dimension, units, a.style) : a.unit;
        return a.decimals >= 0 ? formatQuantity(a.value, unit, a.decimals)
                               : trimmedQuantity(a.value, unit);
    }
    case DiagnosticArg::Kind::Number:
        if (!std::isfinite(a.value))
            return "not a number";
        return a.decimals >= 0 ? formatQuantity(a.value, "", a.decimals) : formatNumber(a.value);
    case DiagnosticArg::Kind::Count:
        return std::to_string(static_cast<long long>(std::llround(a.value)));
    case DiagnosticArg::Kind::Text:
        return a.text;
    }
    return a.text;
}

std::string diagnosticEnglish(const Diagnostic& d, UnitSystem units)
{
    return fillDiagnosticTemplate(diagnosticTemplate(d), d, [units](const DiagnosticArg& a) {
        return diagnosticArgText(a, units);
    });
}

} // namespace trajecta::core
