// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// An event data recorder (airbag control module) of an EDR analysis: where it sits in its
// vehicle, how it is mounted, and what it recorded (a delta-V pair, or a CDR pulse table).
// Its own axes are turned into vehicle axes before any correction (docs/edr-offaxis.md).

#include "edr/corridor.h"
#include "edr/pulse.h"
#include "edr/vec2.h"
#include "units/quantity.h"

#include <optional>
#include <string>
#include <vector>

namespace trajecta::core {

/// How a module is mounted: the yaw of its longitudinal axis from the vehicle's x axis
/// (rad, positive towards +y), mirrored when it is upside down (its lateral axis reversed).
struct EdrMounting {
    std::optional<UncertainQuantity> yaw; ///< absent: aligned with the vehicle
    bool mirrored = false;

    double yawSI() const { return yaw ? yaw->si() : 0.0; }
    /// Recorder axes (longitudinal, lateral) -> vehicle axes.
    static Vec2 toVehicle(Vec2 recorder, double yaw, bool mirrored)
    {
        return outOfFrame({recorder.x, mirrored ? -recorder.y : recorder.y}, yaw);
    }
    /// Vehicle axes -> recorder axes.
    static Vec2 toRecorder(Vec2 vehicle, double yaw, bool mirrored)
    {
        const Vec2 r = intoFrame(vehicle, yaw);
        return {r.x, mirrored ? -r.y : r.y};
    }
    Vec2 toVehicle(Vec2 recorder) const { return toVehicle(recorder, yawSI(), mirrored); }
    Vec2 toRecorder(Vec2 vehicle) const { return toRecorder(vehicle, yawSI(), mirrored); }
};

/// A recorder and its data. SI: m, m/s, rad, s.
struct EdrRecorder {
    std::string name;
    int vehicle = 1;                        ///< 1 or 2
    UncertainQuantity positionX, positionY; ///< r^A from the vehicle's CG, m
    bool hasMounting = false;               ///< the file gave a mounting
    EdrMounting mounting;
    /// Delta-V in the recorder's own axes (the vehicle's when no mounting is given).
    std::optional<UncertainQuantity> dvLongitudinal, dvLateral;
    std::optional<EdrPulse> pulse;                 ///< used instead of dv when present
    std::optional<Quantity> pulseEnd;              ///< user override of the end of the pulse
    std::optional<EdrCorridorParameters> corridor; ///< per-recorder accuracy model

    Vec2 position() const { return {positionX.si(), positionY.si()}; }
    /// Index of the end of the pulse: the override, else the spec's automatic rule.
    /// Throws EdrPulseError when the override is not a time of the record.
    size_t pulseEndIndex() const;
    /// Time of the end of the pulse (s); 0 without a pulse.
    double pulseEndTime() const;
    /// The reading to correct, recorder axes (best estimate).
    Vec2 readingRecorderAxes() const;
    /// The same in vehicle axes.
    Vec2 readingVehicleAxes() const { return mounting.toVehicle(readingRecorderAxes()); }
    /// Pulse checks (empty without a pulse) at `location`, the recorder's pulse in the file.
    Diagnostics pulseDiagnostics(const std::string& location) const;
};

} // namespace trajecta::core
