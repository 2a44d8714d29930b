// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "analysis/caseanalysis.h"

#include <atomic>

namespace trajecta::core {

namespace {

/// The EDR section, typed by the case reader: the best estimates and their diagnostics, and
/// the Monte Carlo unless only the forward stage is asked for.
void analyseEdrSection(const Case& c, const AnalysisOptions& options, CaseAnalysis& ca)
{
    EdrAnalysisOptions o;
    o.samples = options.samples;
    o.seed = options.seed;
    o.threads = options.threads;
    o.monteCarlo = options.stages != AnalysisStages::Forward;
    if (const std::atomic<bool>* cancel = options.cancel)
        o.progress = [cancel](double) { return !cancel->load(std::memory_order_relaxed); };
    ca.edr = analyseEdr(*c.edr, o);
    const Diagnostics d = ca.edr->allDiagnostics();
    ca.diagnostics.insert(ca.diagnostics.end(), d.begin(), d.end());
}

} // namespace

int CaseAnalysis::exitStatus() const
{
    return hasError(diagnostics) ? kExitImpossible : kExitOk;
}

CaseAnalysis analyseCase(const Case& c, const AnalysisOptions& options)
{
    CaseAnalysis ca;
    if (c.pedestrian) {
        ca.pedestrian = analysePedestrian(*c.pedestrian, options);
        ca.diagnostics = ca.pedestrian->diagnostics;
    }
    if (c.edr)
        analyseEdrSection(c, options, ca);
    return ca;
}

} // namespace trajecta::core
