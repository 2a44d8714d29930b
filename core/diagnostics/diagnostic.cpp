// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "diagnostics/diagnostic.h"

#include <algorithm>

namespace trajecta::core {

const char* severityName(Severity s)
{
    switch (s) {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "warning";
}

DiagnosticArg DiagnosticArg::quantity(std::string name, double si, Dimension d, SpeedStyle style)
{
    DiagnosticArg a;
    a.name = std::move(name);
    a.kind = Kind::Quantity;
    a.value = si;
    a.dimension = d;
    a.style = style;
    return a;
}

DiagnosticArg DiagnosticArg::number(std::string name, double v)
{
    DiagnosticArg a;
    a.name = std::move(name);
    a.kind = Kind::Number;
    a.value = v;
    return a;
}

DiagnosticArg DiagnosticArg::count(std::string name, std::size_t n)
{
    DiagnosticArg a;
    a.name = std::move(name);
    a.kind = Kind::Count;
    a.value = static_cast<double>(n);
    return a;
}

DiagnosticArg DiagnosticArg::textArg(std::string name, std::string text)
{
    DiagnosticArg a;
    a.name = std::move(name);
    a.kind = Kind::Text;
    a.text = std::move(text);
    return a;
}

DiagnosticArg DiagnosticArg::fixed(int digits, std::string inUnit) const
{
    DiagnosticArg a = *this;
    a.decimals = digits;
    a.unit = std::move(inUnit);
    return a;
}

bool operator==(const DiagnosticArg& a, const DiagnosticArg& b)
{
    return a.name == b.name && a.kind == b.kind && a.value == b.value &&
           a.dimension == b.dimension && a.style == b.style && a.text == b.text &&
           a.decimals == b.decimals && a.unit == b.unit;
}

const DiagnosticArg* Diagnostic::arg(std::string_view name) const
{
    auto it = std::find_if(args.begin(), args.end(),
                           [&](const DiagnosticArg& a) { return a.name == name; });
    return it == args.end() ? nullptr : &*it;
}

bool Diagnostic::operator==(const Diagnostic& other) const
{
    return code == other.code && severity == other.severity && location == other.location &&
           args == other.args;
}

bool hasError(const Diagnostics& d)
{
    return std::any_of(d.begin(), d.end(),
                       [](const Diagnostic& x) { return x.severity == Severity::Error; });
}

std::string_view diagnosticTemplate(std::string_view code)
{
    for (const DiagnosticTemplate& t : diagnosticCatalogue())
        if (code == t.code)
            return t.text;
    return code;
}

} // namespace trajecta::core
