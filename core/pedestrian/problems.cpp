// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/problems.h"

#include "pedestrian/detail.h"
#include "pedestrian/error.h"
#include "pedestrian/rules.h"

namespace trajecta::core {

namespace {

/// A copy of the case with the given inputs present (the fit's free inputs and the solve's
/// unknown need no value in the file), so that modelInputs() does not refuse it.
PedestrianCase withInputs(const PedestrianCase& pc,
                          const std::vector<std::pair<std::string, double>>& values)
{
    PedestrianCase c = pc;
    for (const auto& [name, si] : values)
        if (!c.inputs.count(name)) {
            const PedestrianInputRule* rule = findPedestrianInputRule(name);
            const Dimension d = rule ? rule->dimension : Dimension::None;
            UncertainQuantity q;
            q.value = Quantity::fromSI(si, d, displayUnit(d, UnitSystem::SI));
            c.inputs[name] = q;
        }
    return c;
}

} // namespace

std::vector<std::pair<std::string, std::string>> caseTies(const PedestrianCase& pc)
{
    std::vector<std::pair<std::string, std::string>> given;
    if (pc.fit)
        for (const auto& [input, source] : pc.fit->tie)
            given.emplace_back(input, source);
    // An input with a value of its own, a free input and the solve's unknown keep their
    // value: only inputs that are really absent follow their default tie.
    std::vector<std::string> present;
    for (const auto& [name, q] : pc.inputs)
        present.push_back(name);
    if (pc.fit)
        for (const auto& [name, bounds] : pc.fit->free)
            present.push_back(name);
    if (pc.solve)
        present.push_back(pc.solve->unknown);
    return defaultInputTies(pc.impact, present, given);
}

PedestrianFitProblem fitProblemFromCase(const PedestrianCase& pc)
{
    if (!pc.fit)
        throw ReconstructionError("fit", "the case has no fit");
    const PedestrianFitSpec& spec = *pc.fit;
    PedestrianFitProblem p;
    p.type = pc.impact;
    std::vector<std::pair<std::string, double>> missing;
    for (const auto& [name, b] : spec.free) {
        if (!findPedestrianInputRule(name))
            throw detail::reconstructionError(detail::unknownInput(name, "/pedestrian/fit/free"));
        p.free.push_back({name, b.first.si, b.second.si});
        missing.push_back({name, 0.5 * (b.first.si + b.second.si)});
    }
    p.inputs = withInputs(pc, missing).modelInputs();
    for (const auto& [input, source] : caseTies(pc))
        p.ties.push_back({input, source, 1.0});
    for (const auto& [name, q] : pc.measured) {
        auto w = spec.weights.find(name);
        p.measured.push_back(
            {name, q.si(), w != spec.weights.end() ? w->second : defaultFitWeight(name)});
    }
    for (const auto& [name, b] : spec.limits)
        p.limits.push_back({name, b.first.si, b.second.si});
    return p;
}

PedestrianSolveProblem solveProblemFromCase(const PedestrianCase& pc)
{
    if (!pc.solve)
        throw ReconstructionError("solve", "the case has no solve");
    const PedestrianSolveSpec& spec = *pc.solve;
    PedestrianSolveProblem p;
    p.type = pc.impact;
    p.unknown = spec.unknown;
    p.target = spec.target;
    p.targetSI = spec.targetValue.si;
    if (!findPedestrianInputRule(spec.unknown))
        throw detail::reconstructionError(
            detail::unknownInput(spec.unknown, "/pedestrian/solve/unknown"));
    if (spec.bracket)
        p.bracket = std::make_pair(spec.bracket->first.si, spec.bracket->second.si);
    const auto bracket = p.bracket ? *p.bracket : defaultSolveBracket(spec.unknown);
    p.inputs =
        withInputs(pc, {{spec.unknown, 0.5 * (bracket.first + bracket.second)}}).modelInputs();
    p.ties = caseTies(pc);
    return p;
}

bool caseHasUncertainty(const PedestrianCase& pc)
{
    for (const auto& [name, q] : pc.inputs)
        if (q.uncertain())
            return true;
    if (pc.solve)
        if (auto it = pc.measured.find(pc.solve->target); it != pc.measured.end())
            return it->second.uncertain();
    return false;
}

PedestrianUncertaintyProblem uncertaintyProblemFromCase(const PedestrianCase& pc)
{
    PedestrianUncertaintyProblem up;
    up.type = pc.impact;
    up.uncertain = pc.inputs;
    up.ties = caseTies(pc);
    if (!pc.solve) {
        up.inputs = pc.modelInputs();
        up.quantity.output = "sp";
        return up;
    }
    const PedestrianSolveProblem sp = solveProblemFromCase(pc);
    up.inputs = sp.inputs;
    up.quantity.solve = true;
    up.quantity.unknown = sp.unknown;
    up.quantity.target = sp.target;
    // The measured target's uncertainty enters the Monte Carlo; else the target is exact.
    if (auto it = pc.measured.find(pc.solve->target);
        it != pc.measured.end() && it->second.uncertain())
        up.quantity.targetValue = it->second;
    else
        up.quantity.targetValue.value = pc.solve->targetValue;
    up.quantity.bracket = sp.bracket;
    return up;
}

} // namespace trajecta::core
