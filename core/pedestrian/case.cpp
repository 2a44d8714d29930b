// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/case.h"

#include "pedestrian/rules.h"

#include <string_view>

namespace trajecta::core {

const std::vector<std::string>& measuredOutputNames()
{
    static const std::vector<std::string> names = measurableOutputNames();
    return names;
}

namespace {

/// The value an absent Optional input takes under `type`: its default constant or the value
/// of the input it follows (a2 = a0), from the rule table.
double absentValue(const PedestrianInputRule& r, ImpactType type, const PedestrianInputs& in)
{
    const InputValueRule& v = r.value[static_cast<std::size_t>(type)];
    return v.source ? in.*findPedestrianInputRule(v.source)->member : v.value;
}

} // namespace

PedestrianInputs PedestrianCase::modelInputs() const
{
    PedestrianInputs in;
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        auto it = inputs.find(r.name);
        if (it != inputs.end()) {
            in.*r.member = it->second.si();
            continue;
        }
        if (!inputMayBeAbsent(r, impact)) {
            Diagnostic d{
                "pedestrian.input.missing", Severity::Error, pedestrianInputLocation(r.name), {}};
            d.args.push_back(DiagnosticArg::textArg("input", r.name));
            d.args.push_back(DiagnosticArg::textArg("label", r.label));
            d.args.push_back(DiagnosticArg::textArg("impact", impactTypeName(impact)));
            throw ModelError(d);
        }
        in.*r.member = 0.0; // Ignored inputs are zero
    }
    // Defaults after every given value, so that a tie reads its source (a2 = a0).
    for (const PedestrianInputRule& r : pedestrianInputRules())
        if (!inputs.count(r.name) && inputRole(r, impact) == InputRole::Optional)
            in.*r.member = absentValue(r, impact, in);
    return applyImpactType(in, impact);
}

void PedestrianCase::setModelInputs(const PedestrianInputs& in, UnitSystem units)
{
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        const double v = in.*r.member;
        auto it = inputs.find(r.name);
        if (it != inputs.end()) {
            UncertainQuantity& q = it->second;
            q.value.setSI(v);
            // A range must hold its best estimate (the reader refuses it otherwise), so a
            // value moved outside, by a fit for example, widens the range to it.
            if (q.distribution == Distribution::Range) {
                if (v < q.lo.si)
                    q.lo.setSI(v);
                if (v > q.hi.si)
                    q.hi.setSI(v);
            }
            continue;
        }
        // An absent input stays absent where the model would fill the same value anyway
        // (its default) or the impact type fixes or ignores it.
        const InputRole role = inputRole(r, impact);
        if (role == InputRole::Fixed || role == InputRole::Ignored)
            continue;
        if (role == InputRole::Optional && v == absentValue(r, impact, in))
            continue;
        UncertainQuantity q;
        q.value = Quantity::fromSI(v, r.dimension, displayUnit(r.dimension, units));
        inputs[r.name] = q;
    }
}

} // namespace trajecta::core
