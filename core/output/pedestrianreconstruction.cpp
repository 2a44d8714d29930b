// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/pedestrianreconstruction.h"

#include "output/caserunner.h"
#include "output/diagnostictext.h"
#include "output/pedestrianjson.h"
#include "pedestrian/analysis.h"

namespace trajecta::core {

PedestrianReconstruction reconstructPedestrian(const PedestrianCase& pc, UnitSystem units,
                                               const RunOptions& options)
{
    const PedestrianAnalysis a = analysePedestrian(pc, analysisOptions(options));
    PedestrianReconstruction rec;
    rec.sections = pedestrianSectionsJson(a, units);
    rec.warnings = pedestrianWarnings(a, units, true);
    auto addError = [&](const std::optional<Diagnostic>& e) {
        if (e)
            rec.errors.push_back(diagnosticLine(*e, units));
    };
    if (a.fit)
        addError(a.fit->error);
    if (a.solve)
        addError(a.solve->error);
    if (a.uncertainty)
        addError(a.uncertainty->error);
    if (a.impactPoint)
        addError(a.impactPoint->error);
    if (a.skid)
        addError(a.skid->error);
    // The forward case: the case with the inputs the fit and the solve found.
    if (a.inputs) {
        PedestrianCase c = pc;
        for (const PedestrianInputRule& r : pedestrianInputRules()) {
            const InputSource s = a.inputSource(r.name);
            if (s != InputSource::Fit && s != InputSource::Solve)
                continue;
            UncertainQuantity q;
            q.value = Quantity::fromSI((*a.inputs).*r.member, r.dimension,
                                       displayUnit(r.dimension, UnitSystem::SI));
            c.inputs[r.name] = q;
        }
        rec.forwardCase = std::move(c);
    }
    for (const Diagnostic& d : a.forward) {
        if (d.severity == Severity::Error && rec.forwardError.empty())
            rec.forwardError = diagnosticLine(d, units);
        if (d.code == "pedestrian.forward.from_fit" || d.code == "pedestrian.forward.from_solve")
            rec.forwardNotes.push_back(diagnosticText(d, units));
    }
    return rec;
}

} // namespace trajecta::core
