// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The `pedestrian` section of a case as typed values: the inputs with their units and
// uncertainties, the measured evidence and the fit, solve, impact-point and skid requests.
// Read and written by casefile/; analysed by pedestrian/analysis.h.

#include "pedestrian/model.h"
#include "units/quantity.h"
#include "units/units.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// Output names `measured` and `fit.weights` accept (docs/case-file-and-cli.md).
const std::vector<std::string>& measuredOutputNames();

/// `pedestrian.fit`: free inputs with bounds, ties, weights and output limits.
struct PedestrianFitSpec {
    std::map<std::string, std::pair<Quantity, Quantity>> free;   ///< input -> [lo, hi]
    std::map<std::string, std::string> tie;                      ///< "a2" -> "a0"
    std::map<std::string, double> weights;                       ///< output -> w
    std::map<std::string, std::pair<Quantity, Quantity>> limits; ///< output -> [lo, hi]
};

/// `pedestrian.solve`: one unknown input that makes one output equal its target.
struct PedestrianSolveSpec {
    std::string unknown = "vc0";
    std::string target;                                   ///< output name ("sp", "d", ...)
    Quantity targetValue;                                 ///< the target, in the output's dimension
    std::optional<std::pair<Quantity, Quantity>> bracket; ///< search range of the unknown
};

/// `pedestrian.impact_point` (README addition): the point of impact from an EDR speed.
struct PedestrianImpactPointSpec {
    Quantity restPosition; ///< the pedestrian's rest position along the road from a reference
    std::optional<Quantity> recordedDv; ///< the vehicle delta-V an EDR recorded
};

/// `pedestrian.skid` (README addition): a skid of length L at drag factor f ending at impact.
struct PedestrianSkidSpec {
    Quantity length;
    double f = 0.0;
};

/// `pedestrian`: one pedestrian-throw analysis.
struct PedestrianCase {
    ImpactType impact = ImpactType::Wrap;
    /// Inputs by model symbol (`vc0 a0 ... g`); an absent input is not in the map.
    std::map<std::string, UncertainQuantity> inputs;
    /// Measured evidence by output name (`sp sc tp tc R s d`).
    std::map<std::string, UncertainQuantity> measured;
    std::optional<PedestrianFitSpec> fit;
    std::optional<PedestrianSolveSpec> solve;
    std::optional<PedestrianImpactPointSpec> impactPoint;
    std::optional<PedestrianSkidSpec> skid;

    /// Best-estimate model inputs (SI); `g` defaults to standard gravity, a2 to a0 when
    /// absent. Throws ModelError naming a missing required input.
    PedestrianInputs modelInputs() const;
    /// Writes SI values back into `inputs`, keeping each input's unit and uncertainty.
    /// An input absent from the map is added in the display unit of `units`, except when
    /// modelInputs() would fill the same value anyway (a2 = a0, standard g) or the impact
    /// type fixes or ignores it (rider vault). A `range` is widened to hold a value moved
    /// outside it, so that the file stays valid.
    void setModelInputs(const PedestrianInputs& in, UnitSystem units = UnitSystem::Imperial);
};

} // namespace trajecta::core
