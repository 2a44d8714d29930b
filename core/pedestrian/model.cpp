// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/model.h"

#include "diagnostics/text.h"
#include "pedestrian/detail.h"
#include "pedestrian/rules.h"

#include <cmath>

namespace trajecta::core {

std::string impactTypeName(ImpactType t)
{
    switch (t) {
    case ImpactType::Wrap:
        return "wrap";
    case ImpactType::ForwardProjection:
        return "forward-projection";
    case ImpactType::RiderVault:
        return "rider-vault";
    }
    return "wrap";
}

std::optional<ImpactType> parseImpactType(std::string_view name)
{
    if (name == "wrap")
        return ImpactType::Wrap;
    if (name == "forward-projection")
        return ImpactType::ForwardProjection;
    if (name == "rider-vault")
        return ImpactType::RiderVault;
    return std::nullopt;
}

ModelError::ModelError(const Diagnostic& d)
    : std::domain_error(diagnosticEnglish(d, UnitSystem::SI)), m_diagnostic(d)
{
    if (const DiagnosticArg* a = d.arg("input"))
        m_field = a->text;
}

PedestrianInputs applyImpactType(PedestrianInputs in, ImpactType type)
{
    detail::fixedInputs(type).apply(in);
    return in;
}

namespace {

/// The model, with cos and sin of phi and theta given (computed by computeModelAngles).
inline ModelStatus evaluateModel(const PedestrianInputs& in, ImpactType type, double cphi,
                                 double sphi, double cth, double sth,
                                 PedestrianOutputs& out) noexcept
{
    const double g = in.g;
    if (!(g > 0.0) || !(in.h >= 0.0))
        return ModelStatus::BadInput;
    const bool vehicle = type != ImpactType::RiderVault;
    out.vehicleOutputs = vehicle;

    // Contact phase: uniform deceleration a0 over s0.
    if (vehicle) {
        const double v1sq = in.vc0 * in.vc0 - 2.0 * in.a0 * g * in.s0;
        if (v1sq < 0.0 || in.vc0 <= 0.0)
            return ModelStatus::StopsBeforeSeparation;
        out.v1 = std::sqrt(v1sq);
        out.t0 = in.a0 > 0.0 ? (in.vc0 - out.v1) / (in.a0 * g) : in.s0 / in.vc0;
        // Momentum exchange with the pedestrian.
        out.vpp = in.m / (in.m + in.mp) * out.v1;
        out.vp0 = in.alpha * out.vpp;
    } else {
        // Rider vault: the rider leaves at the given speed; the car is ignored.
        out.v1 = in.vc0;
        out.t0 = 0.0;
        out.vpp = in.vc0;
        out.vp0 = in.vc0;
    }

    // Flight: parabola on a grade, no drag.
    const double vs = out.vp0 * sth;
    out.tR = (vs + std::sqrt(vs * vs + 2.0 * g * in.h * cphi)) / (g * cphi);
    out.R = out.vp0 * cth * out.tR - 0.5 * g * sphi * out.tR * out.tR;
    out.vRx = out.vp0 * cth - g * out.tR * sphi;
    out.vRy = vs - g * out.tR * cphi;

    // Ground impact (e = 0, impulse ratio mu) and slide to rest.
    const double decel = in.fp * cphi + sphi; // in g
    if (!(decel > 0.0))
        return ModelStatus::NeverStops;
    out.vRx1 = out.vRx + in.mu * out.vRy;
    if (out.vRx1 <= 0.0) {
        out.vRx1 = 0.0;
        out.s = 0.0;
        out.ts = 0.0;
    } else {
        out.s = out.vRx1 * out.vRx1 / (2.0 * g * decel);
        out.ts = out.vRx1 / (g * decel);
    }
    out.sp = in.xL + out.R + out.s;
    out.tpI = out.t0 + out.tR;
    out.tp = out.tpI + out.ts;

    // Vehicle after separation: s1 at constant speed, then braking at a2.
    if (vehicle) {
        if (!(in.a2 > 0.0))
            return ModelStatus::NoVehicleStop;
        out.tc1 = out.t0 + (out.vpp > 0.0 ? in.s1 / out.vpp : 0.0);
        out.s2 = out.vpp * out.vpp / (2.0 * in.a2 * g);
        out.tc = out.tc1 + out.vpp / (in.a2 * g);
        out.sc = in.s0 + in.s1 + out.s2;
        out.d = out.sc - out.sp;
    } else {
        out.tc1 = out.s2 = out.tc = out.sc = out.d = 0.0;
    }
    return ModelStatus::Ok;
}

} // namespace

void detail::computeModelAngles(double phi, double theta, double& cphi, double& sphi, double& cth,
                                double& sth) noexcept
{
    cphi = std::cos(phi);
    sphi = std::sin(phi);
    cth = std::cos(theta);
    sth = std::sin(theta);
}

ModelStatus evaluatePedestrian(const PedestrianInputs& in, ImpactType type,
                               PedestrianOutputs& out) noexcept
{
    double cphi, sphi, cth, sth;
    detail::computeModelAngles(in.phi, in.theta, cphi, sphi, cth, sth);
    return evaluateModel(in, type, cphi, sphi, cth, sth, out);
}

ModelStatus detail::evaluatePedestrian(const PedestrianInputs& in, ImpactType type,
                                       const ModelAngles& angles, PedestrianOutputs& out) noexcept
{
    return evaluateModel(in, type, angles.cphi, angles.sphi, angles.cth, angles.sth, out);
}

void validatePedestrianInputs(const PedestrianInputs& in, ImpactType type)
{
    const Diagnostics errors = pedestrianInputErrors(in, type);
    if (!errors.empty())
        throw ModelError(errors.front());
}

PedestrianOutputs evaluatePedestrianChecked(const PedestrianInputs& inputs, ImpactType type)
{
    const PedestrianInputs in = applyImpactType(inputs, type);
    validatePedestrianInputs(in, type);
    PedestrianOutputs out;
    const ModelStatus status = evaluatePedestrian(in, type, out);
    if (status != ModelStatus::Ok)
        throw ModelError(modelStatusDiagnostic(status));
    return out;
}

Diagnostic modelStatusDiagnostic(ModelStatus status)
{
    // The physical limits and pedestrianInputErrors() exclude all of these; this names the
    // input a status points at should a caller evaluate unchecked inputs.
    const char* input = "h";
    const char* reason = "the inputs are outside the model's domain";
    switch (status) {
    case ModelStatus::Ok:
        break;
    case ModelStatus::StopsBeforeSeparation:
        input = "vc0";
        reason = "the vehicle stops before separation";
        break;
    case ModelStatus::NeverStops:
        input = "phi";
        reason = "the pedestrian never stops";
        break;
    case ModelStatus::NoVehicleStop:
        input = "a2";
        reason = "the vehicle never stops";
        break;
    case ModelStatus::BadInput:
        break;
    }
    Diagnostic d{"pedestrian.model.undefined", Severity::Error, pedestrianInputLocation(input), {}};
    d.args.push_back(DiagnosticArg::textArg("input", input));
    d.args.push_back(DiagnosticArg::textArg("reason", reason));
    return d;
}

std::vector<std::string> pedestrianRangeWarnings(const PedestrianInputs& in, ImpactType type)
{
    std::vector<std::string> w;
    for (const Diagnostic& d : pedestrianRangeDiagnostics(in, type))
        w.push_back(diagnosticEnglish(d, UnitSystem::SI));
    return w;
}

const std::array<PedestrianInputInfo, 15>& pedestrianInputInfo()
{
    static const auto table = [] {
        std::array<PedestrianInputInfo, 15> t{};
        const auto& rules = pedestrianInputRules();
        for (std::size_t i = 0; i < t.size(); ++i)
            t[i] = {rules[i].name, rules[i].symbol, rules[i].label, rules[i].dimension,
                    rules[i].member};
        return t;
    }();
    return table;
}

const std::array<PedestrianOutputInfo, 13>& pedestrianOutputInfo()
{
    static const auto table = [] {
        std::array<PedestrianOutputInfo, 13> t{};
        const auto& rules = pedestrianOutputRules();
        for (std::size_t i = 0; i < t.size(); ++i)
            t[i] = {rules[i].name,      rules[i].symbol, rules[i].label,
                    rules[i].dimension, rules[i].member, rules[i].vehicle};
        return t;
    }();
    return table;
}

const PedestrianInputInfo* findPedestrianInput(std::string_view name)
{
    const std::size_t i = pedestrianInputIndex(name);
    return i < pedestrianInputInfo().size() ? &pedestrianInputInfo()[i] : nullptr;
}

const PedestrianOutputInfo* findPedestrianOutput(std::string_view name)
{
    for (const auto& o : pedestrianOutputInfo())
        if (name == o.name)
            return &o;
    return nullptr;
}

} // namespace trajecta::core
