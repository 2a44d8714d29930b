// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// What the pedestrian figures (scene, throw plot, time plot) are drawn from: the model's
// inputs and outputs at the current values, the impact type, the inputs' uncertainties and
// the measured evidence. Plain core types, filled by a view from its document or by the
// report from a case (fromCase).

#include "pedestrian/case.h"
#include "pedestrian/model.h"
#include "units/quantity.h"

#include <map>
#include <optional>
#include <string>

namespace trajecta::render {

struct PedestrianFigureData {
    core::ImpactType type = core::ImpactType::Wrap;
    /// Best estimates as the case gives them (the impact type's fixed values not applied).
    core::PedestrianInputs inputs;
    /// The model at `inputs`; meaningful only when `valid`.
    core::PedestrianOutputs outputs;
    bool valid = false;
    /// Why the model cannot be evaluated, naming the input ("" when valid).
    std::string error;
    /// The case's inputs as written; those with an uncertainty widen the throw plot's band.
    std::map<std::string, core::UncertainQuantity> inputUncertainty;
    /// Measured evidence by output name (`sp sc tp tc R s d`).
    std::map<std::string, core::UncertainQuantity> measured;

    /// The measured value of `name` (SI), if the case has one.
    std::optional<double> measuredSI(const std::string& name) const;
    /// `inputs` with the impact type's fixed values applied: what the model evaluated.
    core::PedestrianInputs appliedInputs() const;
    /// The data of a case's pedestrian section, the model evaluated (checked) at its best
    /// estimates; an impossible case gives valid = false and the reason.
    static PedestrianFigureData fromCase(const core::PedestrianCase& pc);
};

} // namespace trajecta::render
