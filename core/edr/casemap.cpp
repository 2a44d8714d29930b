// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/casemap.h"

#include "edr/analysis.h"

namespace trajecta::core {

namespace {

/// Index of the requested recorder (the first when none is named).
std::size_t recorderIndex(const EdrCase& c, const EdrMapRequest& request)
{
    if (c.recorders.empty())
        throw EdrMapError("the case has no recorder", false);
    if (!request.recorder)
        return 0;
    std::string names;
    for (std::size_t i = 0; i < c.recorders.size(); ++i) {
        if (c.recorders[i].recorder.name == *request.recorder)
            return i;
        names += (names.empty() ? "'" : ", '") + c.recorders[i].recorder.name + "'";
    }
    throw EdrMapError("no recorder named '" + *request.recorder + "'; expected one of: " + names,
                      false);
}

/// The scenario: a preset at the vehicle's impulse centroid, or the recorder's correction.
EdrMapScenario scenario(const EdrCase& c, const EdrMapRequest& request, std::size_t index, int own)
{
    const EdrVehicle& v = c.vehicles[own];
    EdrMapScenario s;
    if (request.preset) {
        auto p = edrMapPreset(*request.preset, v.impulseCentroid());
        if (!p) {
            std::string msg = "unknown preset '" + *request.preset + "'; expected one of:";
            for (const auto& n : edrMapPresetNames())
                msg += " " + n;
            throw EdrMapError(msg, false);
        }
        s = *p;
    } else {
        EdrChainResult chain;
        const EdrStatus st = solveEdrChain(bestChainInput(edrMonteCarloInput(c, index)), chain);
        if (st == EdrStatus::OnR0Line)
            throw EdrMapError(c.recorders[index].recorder.name + ": " + edrStatusMessage(st), true);
        s.dvCg = chain.dvCg[own];
        s.impulseCentroid = v.impulseCentroid();
        s.modification = EdrMapModification::ThresholdOffset;
    }
    s.corridor = c.corridorFor(index);
    if (request.modification)
        s.modification = *request.modification;
    s.corrections = request.corrections;
    return s;
}

} // namespace

EdrMap edrCaseMap(const EdrCase& c, const EdrMapRequest& request)
{
    if (request.nx < 2 || request.ny < 2 || request.nx > 4000 || request.ny > 4000)
        throw EdrMapError("the grid must have 2 to 4000 points each way (got " +
                              std::to_string(request.nx) + " x " + std::to_string(request.ny) + ")",
                          false);
    const std::size_t index = recorderIndex(c, request);
    const EdrRecorder& rec = c.recorders[index].recorder;
    // A preset without a recorder maps vehicle 1; otherwise the recorder's vehicle.
    const int own = request.preset && !request.recorder ? 0 : rec.vehicle - 1;
    const EdrVehicle& v = c.vehicles[own];
    if (!v.width)
        throw EdrMapError("vehicle " + std::to_string(own + 1) + " has no width (/edr/vehicles/" +
                              std::to_string(own + 1) + "/width); a map covers the outline",
                          false);
    const EdrMapScenario s = scenario(c, request, index, own);
    const EdrOutline o = v.outline();
    EdrMapGrid g;
    g.xMin = -o.rear;
    g.xMax = o.front;
    g.yMin = -o.halfWidth;
    g.yMax = o.halfWidth;
    g.nx = request.nx;
    g.ny = request.ny;
    EdrMap map;
    map.compute(g, v.radiusOfGyrationSquared(), s);
    return map;
}

} // namespace trajecta::core
