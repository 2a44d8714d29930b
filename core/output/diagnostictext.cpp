// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/diagnostictext.h"

#include "diagnostics/text.h"

namespace trajecta::core {

std::string diagnosticText(const Diagnostic& d, UnitSystem units)
{
    return diagnosticEnglish(d, units);
}

std::string diagnosticLine(const Diagnostic& d, UnitSystem units)
{
    const std::string text = diagnosticText(d, units);
    return d.location.empty() ? text : d.location + ": " + text;
}

std::vector<std::string> errorLines(const Diagnostics& d, UnitSystem units)
{
    std::vector<std::string> lines;
    for (const Diagnostic& x : d)
        if (x.severity == Severity::Error)
            lines.push_back(diagnosticLine(x, units));
    return lines;
}

} // namespace trajecta::core
