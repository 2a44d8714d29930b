// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Han-Brach Type II vehicle-pedestrian impact mechanics model (I. Han, R. M. Brach,
// SAE 2001-01-0898; validated in Brach, Fortenbaugh, Van Poppel, ARC-CSI 2017 tests).
// All values SI: m, s, kg, rad, m/s; decelerations and drag factors in g (plain numbers).

#include "diagnostics/diagnostic.h"
#include "units/units.h"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// How the pedestrian is struck. Rider-vault: a motorcycle rider vaulted over a car, with
/// x_L = 0, alpha = 1, mu = f_p and the vehicle's motion ignored.
enum class ImpactType { Wrap, ForwardProjection, RiderVault };

std::string impactTypeName(ImpactType t); ///< "wrap", "forward-projection", "rider-vault"
std::optional<ImpactType> parseImpactType(std::string_view name);

/// Inputs of the model, in SI. Field names are the papers' symbols.
struct PedestrianInputs {
    double vc0 = 0.0;            ///< vehicle speed at first contact, m/s
    double a0 = 0.0;             ///< vehicle deceleration during contact (over s0), g
    double a2 = 0.0;             ///< vehicle deceleration after separation (over s2), g
    double s0 = 0.0;             ///< vehicle travel during contact, m
    double s1 = 0.0;             ///< vehicle travel at constant speed after separation, m
    double xL = 0.0;             ///< pedestrian CG travel from first contact to launch, m
    double h = 0.0;              ///< pedestrian CG height at launch, m
    double theta = 0.0;          ///< launch angle above the road, rad
    double alpha = 1.0;          ///< pedestrian launch speed / vehicle speed after exchange
    double mu = 0.0;             ///< impulse ratio of the pedestrian-ground impact
    double fp = 0.0;             ///< pedestrian-road drag factor over s, g
    double phi = 0.0;            ///< road grade, rad, positive uphill
    double m = 0.0;              ///< vehicle mass, kg
    double mp = 0.0;             ///< pedestrian mass, kg
    double g = kStandardGravity; ///< gravity, m/s^2
};

/// Outputs of the model, in SI.
struct PedestrianOutputs {
    double v1 = 0.0;   ///< vehicle speed at the end of s0, before the exchange, m/s
    double vpp = 0.0;  ///< v''_c0, vehicle speed after the momentum exchange, m/s
    double vp0 = 0.0;  ///< pedestrian launch speed, m/s
    double t0 = 0.0;   ///< tau0, contact duration, s
    double tR = 0.0;   ///< tau_R, flight time, s
    double R = 0.0;    ///< flight range parallel to the road, m
    double vRx = 0.0;  ///< landing velocity along the road, m/s
    double vRy = 0.0;  ///< landing velocity normal to the road (negative), m/s
    double vRx1 = 0.0; ///< v'_Rx, speed along the road after the ground impact, m/s
    double tpI = 0.0;  ///< tau_pI, first ground contact, s
    double ts = 0.0;   ///< tau_s, slide duration, s
    double s = 0.0;    ///< slide/tumble distance to rest, m
    double sp = 0.0;   ///< throw distance, first contact to rest, m
    double tp = 0.0;   ///< tau_p, pedestrian at rest, s
    double tc1 = 0.0;  ///< tau_c1, end of constant-speed travel, s
    double s2 = 0.0;   ///< vehicle braking distance after separation, m
    double sc = 0.0;   ///< vehicle travel, first contact to rest, m
    double tc = 0.0;   ///< tau_c, vehicle at rest (from v''_c0, consistent with s2), s
    double d = 0.0;    ///< rest separation s_c - s_p, m (negative: pedestrian beyond the car)
    bool vehicleOutputs = true; ///< false for the rider vault, where the vehicle is ignored
};

/// Thrown for physically impossible inputs; names the input and what is wrong. Analyses do
/// not let it escape: they report `diagnostic()` (pedestrian/analysis.h).
class ModelError : public std::domain_error {
public:
    ModelError(std::string field, const std::string& message)
        : std::domain_error(message), m_field(std::move(field))
    {
        m_diagnostic.code = "pedestrian.error";
        m_diagnostic.severity = Severity::Error;
        m_diagnostic.location = "/pedestrian/inputs/" + m_field;
        m_diagnostic.args.push_back(DiagnosticArg::textArg("text", message));
    }
    /// From a diagnostic of pedestrianInputErrors(): its English text in SI is what().
    explicit ModelError(const Diagnostic& d);
    const std::string& field() const { return m_field; }
    const Diagnostic& diagnostic() const { return m_diagnostic; }

private:
    std::string m_field;
    Diagnostic m_diagnostic;
};

/// Why a fast evaluation failed (no allocation on the hot path).
enum class ModelStatus {
    Ok,
    StopsBeforeSeparation, ///< vc0^2 < 2 a0 g s0
    NeverStops,            ///< fp cos(phi) + sin(phi) <= 0
    NoVehicleStop,         ///< a2 <= 0 with a moving vehicle
    BadInput,              ///< negative height, non-positive mass, angle out of range...
};

/// Fast evaluation for fits, solves and Monte Carlo: no checks beyond what the equations
/// need, no allocation. The rider vault's fixed values (x_L, alpha, mu) must already be set
/// by the caller (see applyImpactType).
ModelStatus evaluatePedestrian(const PedestrianInputs& in, ImpactType type,
                               PedestrianOutputs& out) noexcept;

/// The Error diagnostic of a failed fast evaluation ("pedestrian.model.undefined", located at
/// the input the status points at).
Diagnostic modelStatusDiagnostic(ModelStatus status);

/// Checked evaluation: validates every input (throws ModelError naming the field), applies
/// the impact type's fixed values and evaluates.
PedestrianOutputs evaluatePedestrianChecked(const PedestrianInputs& in, ImpactType type);

/// Sets the values an impact type fixes (the rule table's Fixed inputs: rider vault x_L = 0,
/// alpha = 1, mu = f_p, s0 = s1 = 0; forward projection keeps what the user gave).
PedestrianInputs applyImpactType(PedestrianInputs in, ImpactType type);

/// Throws ModelError for physically impossible inputs: the first of
/// pedestrianInputErrors() (pedestrian/rules.h), the rule table's physical limits.
void validatePedestrianInputs(const PedestrianInputs& in, ImpactType type);

/// Inputs outside the ranges of the published validation tests: warnings, not errors.
/// Deprecated: use pedestrianRangeDiagnostics (pedestrian/rules.h); this is their English
/// text in SI units.
std::vector<std::string> pedestrianRangeWarnings(const PedestrianInputs& in, ImpactType type);

/// Names of the inputs and outputs, as in the case file (docs/case-file-and-cli.md): a view of the
/// rule table (pedestrian/rules.h), which has everything else about them.
struct PedestrianInputInfo {
    const char* name;   ///< "vc0"
    const char* symbol; ///< "v_c0"
    const char* label;  ///< "vehicle speed at first contact"
    Dimension dimension;
    double PedestrianInputs::*member;
};
struct PedestrianOutputInfo {
    const char* name;
    const char* symbol;
    const char* label;
    Dimension dimension;
    double PedestrianOutputs::*member;
    bool vehicle; ///< depends on the vehicle's motion (absent for the rider vault)
};

const std::array<PedestrianInputInfo, 15>& pedestrianInputInfo();
const std::array<PedestrianOutputInfo, 13>& pedestrianOutputInfo();
const PedestrianInputInfo* findPedestrianInput(std::string_view name);
const PedestrianOutputInfo* findPedestrianOutput(std::string_view name);

} // namespace trajecta::core
