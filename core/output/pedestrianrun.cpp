// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/pedestrianrun.h"

#include "output/caserunner.h"
#include "output/diagnostictext.h"
#include "output/pedestrianjson.h"
#include "pedestrian/analysis.h"

namespace trajecta::core {

std::string pedestrianInputPointer(const std::string& name)
{
    return pedestrianInputLocation(name);
}

std::vector<std::string> pedestrianModelErrors(const PedestrianCase& pc)
{
    AnalysisOptions o;
    o.stages = AnalysisStages::Forward;
    // The case's units are not known here; the errors name no quantity that needs them.
    return errorLines(analysePedestrian(pc, o).diagnostics, UnitSystem::SI);
}

PedestrianRunResult runPedestrian(const PedestrianCase& pc, UnitSystem units,
                                  const RunOptions& options)
{
    const PedestrianAnalysis a = analysePedestrian(pc, analysisOptions(options));
    PedestrianRunResult r;
    r.json = pedestrianAnalysisToJson(a, units);
    r.errors = errorLines(a.diagnostics, units);
    return r;
}

} // namespace trajecta::core
