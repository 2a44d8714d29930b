// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/pedestrianfiguredata.h"

#include <exception>

namespace trajecta::render {

std::optional<double> PedestrianFigureData::measuredSI(const std::string& name) const
{
    const auto it = measured.find(name);
    if (it == measured.end())
        return std::nullopt;
    return it->second.si();
}

core::PedestrianInputs PedestrianFigureData::appliedInputs() const
{
    return core::applyImpactType(inputs, type);
}

PedestrianFigureData PedestrianFigureData::fromCase(const core::PedestrianCase& pc)
{
    PedestrianFigureData d;
    d.type = pc.impact;
    d.inputUncertainty = pc.inputs;
    d.measured = pc.measured;
    try {
        d.inputs = pc.modelInputs();
        d.outputs = core::evaluatePedestrianChecked(d.appliedInputs(), d.type);
        d.valid = true;
    } catch (const std::exception& e) {
        d.error = e.what();
    }
    return d;
}

} // namespace trajecta::render
