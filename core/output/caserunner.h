// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// `trajecta-cli run` without the command line: every analysis a case holds, as one JSON
// document (docs/case-file-and-cli.md, "run output"). Deterministic: the same case and options
// give the same document, byte for byte.

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "output/runoptions.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trajecta::core {

/// The run output and its exit status.
struct RunResult {
    nlohmann::ordered_json document = nlohmann::ordered_json::object();
    int exitStatus = kExitOk; ///< kExitOk or kExitImpossible
    /// Why an analysis could not be computed, "<JSON pointer>: <reason>" each.
    std::vector<std::string> errors;
};

/// The analysis options of a run (its Monte Carlo samples and seed), for `stages`.
AnalysisOptions analysisOptions(const RunOptions& options,
                                AnalysisStages stages = AnalysisStages::Full);

/// The run document of an analysis of `c` (analyseCase): "trajecta" (format version),
/// "version" (program), "title", "units", then "pedestrian" and "edr" when the case has
/// them, in `units`.
nlohmann::ordered_json runDocument(const Case& c, const CaseAnalysis& analysis, UnitSystem units);

/// Runs every analysis of `c` (analyseCase, all stages) and writes its document (runDocument)
/// in the options' units, else the case's. An impossible analysis is reported in its own
/// warnings and in `errors`, with exit status kExitImpossible; the other analyses are still
/// computed.
/// The output guard runs last (output/finiteguard.h, removeNonFinite): a value that is not
/// finite is left out, listed in the document's "internal_errors" and in `errors`, and the
/// exit status is kExitImpossible.
RunResult runCase(const Case& c, const RunOptions& options);

/// What `trajecta-cli check` reports beyond the file's own problems: the Error diagnostics
/// of the forward stage of analyseCase (missing or impossible inputs, badly posed fits and
/// solves, impossible evidence, impossible EDR best estimates), "<JSON pointer>: <reason>"
/// each, in the case's units; empty when every analysis can be computed. The same checks
/// `run` makes, without the fit, the solve or the Monte Carlo.
std::vector<std::string> caseModelErrors(const Case& c);

/// Pretty-printed document with a final newline, as `run` prints it. Throws
/// NonFiniteOutputError (output/finiteguard.h) instead of writing a NaN or an infinity.
std::string formatRunDocument(const nlohmann::ordered_json& document);

} // namespace trajecta::core
