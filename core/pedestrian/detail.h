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

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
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

/// The inputs an impact type fixes (the rule table's Fixed inputs), resolved from the table
/// once: each fixed input's member with its constant or its source input, in the table's
/// order. apply() sets them in place without walking the table; applyImpactType uses it,
/// and so do the loops that evaluate the model many times (solves, fits, Monte Carlo)
/// with the table resolved before the loop.
class FixedInputs {
public:
    explicit FixedInputs(ImpactType type)
    {
        const std::size_t t = static_cast<std::size_t>(type);
        for (const PedestrianInputRule& r : pedestrianInputRules()) {
            if (inputRole(r, type) != InputRole::Fixed)
                continue;
            const InputValueRule& v = r.value[t];
            m_fixes[m_count++] = {
                r.member, v.source ? findPedestrianInputRule(v.source)->member : nullptr, v.value};
        }
    }
    void apply(PedestrianInputs& in) const noexcept
    {
        for (std::size_t i = 0; i < m_count; ++i) {
            const Fix& f = m_fixes[i];
            in.*f.member = f.source ? in.*f.source : f.value;
        }
    }

private:
    struct Fix {
        double PedestrianInputs::*member = nullptr;
        double PedestrianInputs::*source = nullptr; ///< null: the constant `value`
        double value = 0.0;
    };
    std::array<Fix, kPedestrianInputCount> m_fixes{};
    std::size_t m_count = 0;
};

/// The fixed inputs of `type`, resolved once per program.
inline const FixedInputs& fixedInputs(ImpactType type)
{
    static const std::array<FixedInputs, 3> table{FixedInputs(ImpactType::Wrap),
                                                  FixedInputs(ImpactType::ForwardProjection),
                                                  FixedInputs(ImpactType::RiderVault)};
    return table[static_cast<std::size_t>(type)];
}

/// cos(phi), sin(phi), cos(theta), sin(theta) as evaluatePedestrian takes them (model.cpp).
void computeModelAngles(double phi, double theta, double& cphi, double& sphi, double& cth,
                        double& sth) noexcept;

/// The cosines and sines of the grade phi and the launch angle theta that evaluatePedestrian
/// computes, kept between the evaluations of a solve: update() recomputes them only when phi
/// or theta differ (to the bit) from the values they were computed for, so a root search
/// over vc0 takes them once per solve instead of once per evaluation.
struct ModelAngles {
    double phi = 0.0, theta = 0.0; ///< the values cphi..sth belong to (when `set`)
    double cphi = 0.0, sphi = 0.0, cth = 0.0, sth = 0.0;
    bool set = false;
    void update(const PedestrianInputs& in) noexcept
    {
        if (set && std::bit_cast<std::uint64_t>(in.phi) == std::bit_cast<std::uint64_t>(phi) &&
            std::bit_cast<std::uint64_t>(in.theta) == std::bit_cast<std::uint64_t>(theta))
            return;
        phi = in.phi;
        theta = in.theta;
        computeModelAngles(phi, theta, cphi, sphi, cth, sth);
        set = true;
    }
};

/// evaluatePedestrian with the angles' cosines and sines given (`angles` updated for `in`).
ModelStatus evaluatePedestrian(const PedestrianInputs& in, ImpactType type,
                               const ModelAngles& angles, PedestrianOutputs& out) noexcept;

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
