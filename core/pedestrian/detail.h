// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Internal helpers shared by the fit, the solve and the uncertainty analysis: name lookups
// that throw ReconstructionError, ties, and formatting of SI values in messages. Not part
// of the public API.

#include "diagnostics/text.h"
#include "pedestrian/error.h"
#include "pedestrian/model.h"
#include "pedestrian/rules.h"
#include "units/units.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core::detail {

/// "vc0, a0, ..." or "R, s, ...": the names of the rule table.
inline std::string inputNameList()
{
    std::string known;
    for (const auto& r : pedestrianInputRules())
        known += (known.empty() ? "" : ", ") + std::string(r.name);
    return known;
}
inline std::string outputNameList()
{
    std::string known;
    for (const auto& r : pedestrianOutputRules())
        known += (known.empty() ? "" : ", ") + std::string(r.name);
    return known;
}

/// An unknown input name at `location` of the case file.
inline Diagnostic unknownInput(const std::string& name, const std::string& location)
{
    return {
        "pedestrian.problem.unknown_input",
        Severity::Error,
        location,
        {DiagnosticArg::textArg("name", name), DiagnosticArg::textArg("known", inputNameList())}};
}

/// Why output `name` cannot be used under `type` (unknown, or the vehicle's under the rider
/// vault), or nothing.
inline std::optional<Diagnostic> outputProblem(const std::string& name, ImpactType type,
                                               const std::string& location)
{
    const PedestrianOutputRule* o = findPedestrianOutputRule(name);
    if (!o)
        return Diagnostic{"pedestrian.problem.unknown_output",
                          Severity::Error,
                          location,
                          {DiagnosticArg::textArg("name", name),
                           DiagnosticArg::textArg("known", outputNameList())}};
    if (o->vehicle && type == ImpactType::RiderVault)
        return Diagnostic{"pedestrian.problem.vehicle_output",
                          Severity::Error,
                          location,
                          {DiagnosticArg::textArg("name", name),
                           DiagnosticArg::textArg("impact", impactTypeName(type))}};
    return std::nullopt;
}

/// The exception for a problem diagnostic: its field is the location relative to the
/// section ("free/fp", "measured/sc", "unknown"), its text the diagnostic's English in SI.
inline ReconstructionError reconstructionError(const Diagnostic& d)
{
    std::string field = d.location;
    for (const char* prefix : {"/pedestrian/fit/", "/pedestrian/solve/", "/pedestrian/"})
        if (field.rfind(prefix, 0) == 0) {
            field = field.substr(std::string(prefix).size());
            break;
        }
    return ReconstructionError(field, d, diagnosticEnglish(d, UnitSystem::SI));
}

inline const PedestrianInputInfo& inputByName(const std::string& name, const std::string& field)
{
    if (const PedestrianInputInfo* i = findPedestrianInput(name))
        return *i;
    std::string known;
    for (const auto& i : pedestrianInputInfo())
        known += (known.empty() ? "" : ", ") + std::string(i.name);
    throw ReconstructionError(field,
                              "unknown input '" + name + "' (expected one of " + known + ")");
}

inline const PedestrianOutputInfo& outputByName(const std::string& name, ImpactType type,
                                                const std::string& field)
{
    const PedestrianOutputInfo* o = findPedestrianOutput(name);
    if (!o) {
        std::string known;
        for (const auto& i : pedestrianOutputInfo())
            known += (known.empty() ? "" : ", ") + std::string(i.name);
        throw ReconstructionError(field,
                                  "unknown output '" + name + "' (expected one of " + known + ")");
    }
    if (o->vehicle && type == ImpactType::RiderVault)
        throw ReconstructionError(field, "output '" + name +
                                             "' describes the vehicle, which the rider-vault "
                                             "model ignores");
    return *o;
}

/// A tie resolved to member pointers.
struct ResolvedTie {
    double PedestrianInputs::*input;
    double PedestrianInputs::*source;
    double factor;
};

inline void applyTies(PedestrianInputs& in, const std::vector<ResolvedTie>& ties) noexcept
{
    for (const ResolvedTie& t : ties)
        in.*t.input = t.factor * (in.*t.source);
}

inline std::vector<ResolvedTie>
resolveTies(const std::vector<std::pair<std::string, std::string>>& ties, const std::string& field)
{
    std::vector<ResolvedTie> r;
    for (const auto& [input, source] : ties) {
        if (input == source)
            throw ReconstructionError(field, "input '" + input + "' is tied to itself");
        r.push_back({inputByName(input, field).member, inputByName(source, field).member, 1.0});
    }
    return r;
}

/// "12.3 ft" in the unit system's display unit for the dimension.
inline std::string formatIn(double si, Dimension d, UnitSystem units, int decimals = 3)
{
    const std::string unit = displayUnit(d, units);
    return formatQuantity(si, unit, decimals);
}

} // namespace trajecta::core::detail
