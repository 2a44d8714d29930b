// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/caserunner.h"

#include "output/diagnostictext.h"
#include "output/edrjson.h"
#include "output/finiteguard.h"
#include "output/pedestrianjson.h"

namespace trajecta::core {

AnalysisOptions analysisOptions(const RunOptions& options, AnalysisStages stages)
{
    AnalysisOptions o;
    o.stages = stages;
    o.samples = options.samples;
    o.seed = options.seed;
    o.threads = options.threads;
    return o;
}

nlohmann::ordered_json runDocument(const Case& c, const CaseAnalysis& analysis, UnitSystem units)
{
    nlohmann::ordered_json d = nlohmann::ordered_json::object();
    d["trajecta"] = kCaseFormatVersion;
    d["version"] = TRAJECTA_VERSION;
    if (!c.title.empty())
        d["title"] = c.title;
    d["units"] = unitSystemName(units);
    if (analysis.pedestrian)
        d["pedestrian"] = pedestrianAnalysisToJson(*analysis.pedestrian, units);
    if (analysis.edr)
        d["edr"] = edrAnalysisToJson(*analysis.edr, units);
    return d;
}

RunResult runCase(const Case& c, const RunOptions& options)
{
    const UnitSystem units = options.units.value_or(c.units);
    const CaseAnalysis analysis = analyseCase(c, analysisOptions(options));
    RunResult r;
    r.document = runDocument(c, analysis, units);
    r.errors = errorLines(analysis.diagnostics, units);
    r.exitStatus = analysis.exitStatus();
    // The output guard: a NaN or infinity that a model path let through is taken out and is
    // an internal error, in the document and on stderr, never a number or a null.
    const std::vector<std::string> removed = removeNonFinite(r.document);
    if (!removed.empty()) {
        nlohmann::ordered_json lines = nlohmann::ordered_json::array();
        for (const std::string& at : removed) {
            const std::string line =
                at + ": internal error: the value is not a finite number and is left "
                     "out; please report this case to the Trajecta developers";
            lines.push_back(line);
            r.errors.push_back(line);
        }
        r.document["internal_errors"] = lines;
        r.exitStatus = kExitImpossible;
    }
    return r;
}

std::vector<std::string> caseModelErrors(const Case& c)
{
    const CaseAnalysis a = analyseCase(c, analysisOptions({}, AnalysisStages::Forward));
    return errorLines(a.diagnostics, c.units);
}

std::string formatRunDocument(const nlohmann::ordered_json& document)
{
    requireFiniteOutput(document);
    return document.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

} // namespace trajecta::core
