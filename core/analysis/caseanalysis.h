// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The analysis of a whole case: the pedestrian analysis and the EDR analysis it holds, and
// every finding as a Diagnostic. This is the one computation behind `trajecta-cli run` and
// `check`, the GUI and the report: they differ only in what they show and in which stages
// they ask for (AnalysisOptions::stages).

#include "casefile/casefile.h"
#include "diagnostics/diagnostic.h"
#include "edr/analysis.h"
#include "pedestrian/analysis.h"

#include <optional>

namespace trajecta::core {

/// Exit statuses of `trajecta-cli` (docs/case-file-and-cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;   ///< unreadable file, bad value, bad arguments
inline constexpr int kExitImpossible = 3; ///< physically impossible inputs in an analysis

/// Everything the analyses of one case found.
struct CaseAnalysis {
    std::optional<PedestrianAnalysis> pedestrian; ///< when the case has a pedestrian section
    std::optional<EdrAnalysis> edr;               ///< when the case has an EDR section
    /// Every diagnostic of both analyses, pedestrian first.
    Diagnostics diagnostics;

    /// kExitImpossible when a diagnostic is an Error, else kExitOk.
    int exitStatus() const;
};

/// Analyses every section of `c`. Never throws for case content.
CaseAnalysis analyseCase(const Case& c, const AnalysisOptions& options = {});

} // namespace trajecta::core
