// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Errors of the pedestrian reconstruction (fit, solve, uncertainty): a problem that was
// set up wrongly (an unknown input name, an empty bracket, a bound with lo > hi). They name
// the field so that the case-file layer can point at the JSON location.

#include "diagnostics/diagnostic.h"

#include <stdexcept>
#include <string>

namespace trajecta::core {

/// A badly posed reconstruction problem. `field()` is the input or output name (or the
/// spec key, such as "bracket") that is wrong; `what()` says what is expected.
class ReconstructionError : public std::invalid_argument {
public:
    ReconstructionError(std::string field, const std::string& message)
        : std::invalid_argument(message), m_field(std::move(field))
    {
        m_diagnostic = {"pedestrian.error", Severity::Error, "", {}};
        m_diagnostic.args.push_back(DiagnosticArg::textArg("text", message));
    }
    /// From a diagnostic of checkFitProblem() and the like: `what()` is its English text.
    ReconstructionError(std::string field, const Diagnostic& d, const std::string& message)
        : std::invalid_argument(message), m_field(std::move(field)), m_diagnostic(d)
    {
    }
    const std::string& field() const { return m_field; }
    /// The problem as a diagnostic; its location is empty when the thrower did not know the
    /// case file's (a problem built by hand).
    const Diagnostic& diagnostic() const { return m_diagnostic; }

private:
    std::string m_field;
    Diagnostic m_diagnostic;
};

} // namespace trajecta::core
