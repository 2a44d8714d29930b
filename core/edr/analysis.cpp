// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/analysis.h"

#include "edr/rules.h"

#include <cmath>

namespace trajecta::core {

namespace {

std::string recorderPointer(std::size_t index)
{
    return "/edr/recorders/" + std::to_string(index);
}

Diagnostic warning(const char* code, std::string location, std::vector<DiagnosticArg> args = {})
{
    return {code, Severity::Warning, std::move(location), std::move(args)};
}

/// A value of the case in sampling form, truncated to the rule table's limits of `input`.
SampledValue sampled(const UncertainQuantity& q, EdrInput input)
{
    return SampledValue::from(q, edrInputRule(input).physical);
}

SampledValue sampled(const std::optional<UncertainQuantity>& q, EdrInput input)
{
    if (q)
        return sampled(*q, input);
    const EdrInputRule& rule = edrInputRule(input);
    return SampledValue::constant(rule.fallback ? *rule.fallback : 0.0);
}

EdrSampledVehicle sampledVehicle(const EdrVehicle& v)
{
    EdrSampledVehicle s;
    s.mass = sampled(v.mass, EdrInput::Mass);
    s.macInnis = v.usesMacInnis();
    s.length = sampled(v.length, EdrInput::Length);
    s.wheelbase = sampled(v.wheelbase, EdrInput::Wheelbase);
    const EdrInputRule& f = edrInputRule(EdrInput::MacInnisFactor);
    s.inertiaFactor = SampledValue::uniform(*f.fallback, *f.fallback * (1.0 - f.scatter),
                                            *f.fallback * (1.0 + f.scatter));
    if (v.yawInertia)
        s.yawInertia = sampled(*v.yawInertia, EdrInput::YawInertia);
    s.impulseX = sampled(v.impulseX, EdrInput::ImpulseCentroid);
    s.impulseY = sampled(v.impulseY, EdrInput::ImpulseCentroid);
    return s;
}

std::array<Vec2, 2> outlineBox(const EdrVehicle& v)
{
    const EdrOutline o = v.outline();
    const double hw = o.halfWidth > 0.0 ? o.halfWidth : 0.5 * (o.front + o.rear);
    return {Vec2{-o.rear, -hw}, Vec2{o.front, hw}};
}

/// The case-wide diagnostics and each vehicle's R0 line.
void caseFindings(const EdrCase& c, EdrAnalysis& a)
{
    a.diagnostics.push_back(warning("edr.method.instantaneous", "/edr"));
    for (int k = 0; k < 2; ++k) {
        const EdrVehicle& v = c.vehicles[k];
        if (v.usesMacInnis())
            a.diagnostics.push_back(
                warning("edr.vehicle.macinnis", "/edr/vehicles/" + std::to_string(k + 1),
                        {DiagnosticArg::count("vehicle", std::size_t(k + 1)),
                         DiagnosticArg::number("coefficient", kMacInnisCoefficient).fixed(4),
                         DiagnosticArg::number("scatter", 100.0 * kMacInnisScatter).fixed(1)}));
        a.r0Lines[k] = r0Line(v.impulseCentroid(), v.radiusOfGyrationSquared());
        const auto box = outlineBox(v);
        if (a.r0Lines[k].exists)
            a.r0LineEnds[k] = clipR0Line(a.r0Lines[k], box[0].x, box[1].x, box[0].y, box[1].y);
    }
    if (!c.restitution)
        a.diagnostics.push_back(
            warning("edr.restitution.assumed", "/edr/restitution",
                    {DiagnosticArg::number("value", edrDefault(EdrInput::Restitution))}));
}

/// The Error of a status the chain refuses, located at the recorder (its position for the
/// R0 line).
std::optional<Diagnostic> statusError(EdrStatus s, const std::string& name, std::size_t index)
{
    const auto error = [&](const char* code, std::string location) {
        return Diagnostic{
            code, Severity::Error, std::move(location), {DiagnosticArg::textArg("recorder", name)}};
    };
    switch (s) {
    case EdrStatus::Ok:
        return std::nullopt;
    case EdrStatus::OnR0Line:
        return error("edr.recorder.on_r0_line", recorderPointer(index) + "/position");
    case EdrStatus::ZeroDeltaV:
        return error("edr.recorder.zero_dv", recorderPointer(index));
    case EdrStatus::Sideswipe:
        return error("edr.recorder.sideswipe", recorderPointer(index));
    }
    return std::nullopt;
}

/// The checks of a corrected recorder: how near the R0 line, the zero box, where it sits
/// in its vehicle, the yaw during its pulse and the PDOF against the relative velocity.
void recorderChecks(const EdrCase& c, std::size_t index, EdrRecorderAnalysis& r)
{
    const EdrRecorder& rec = c.recorders[index].recorder;
    const std::string ptr = recorderPointer(index);
    const std::string position = ptr + "/position";
    const auto length = [](const char* name, double si) {
        return DiagnosticArg::quantity(name, si, Dimension::Length).fixed(2);
    };
    Diagnostics& out = r.diagnostics;
    const double det = r.chain.R.det;
    if (std::abs(det) < kSmallDeterminant)
        out.push_back(
            warning("edr.recorder.near_r0_line", position,
                    {DiagnosticArg::number("det", det).fixed(3),
                     DiagnosticArg::number("amplification", 1.0 / std::abs(det)).fixed(2)}));
    if (std::abs(r.readingRecorder.x) < r.threshold && std::abs(r.readingRecorder.y) < r.threshold)
        out.push_back(warning(
            "edr.recorder.zero_box", ptr + (rec.pulse ? "/pulse" : "/dv"),
            {DiagnosticArg::quantity("threshold", r.threshold, Dimension::Speed, SpeedStyle::Road)
                 .fixed(1)}));
    const int own = rec.vehicle - 1;
    const Vec2 rA = rec.position();
    const EdrOutline outline = c.vehicles[own].outline();
    if (rA.x > outline.front || rA.x < -outline.rear ||
        (outline.halfWidth > 0.0 && std::abs(rA.y) > outline.halfWidth))
        out.push_back(warning("edr.recorder.outside_outline", position,
                              {length("x", rA.x), length("y", rA.y),
                               DiagnosticArg::count("vehicle", std::size_t(rec.vehicle))}));
    const Vec2 ic = c.vehicles[own].impulseCentroid();
    if (norm(rA - ic) < norm(rA))
        out.push_back(warning("edr.recorder.crush_zone", position,
                              {length("toCentroid", norm(rA - ic)), length("toCg", norm(rA))}));
    if (r.pulseEnd) {
        const double yaw = 0.5 * std::abs(r.chain.dw[own]) * *r.pulseEnd;
        if (yaw > toSI(5.0, "deg"))
            out.push_back(
                warning("edr.recorder.pulse_yaw", ptr + "/pulse",
                        {DiagnosticArg::quantity("yaw", yaw, Dimension::Angle).fixed(1)}));
    }
    if (r.status == EdrStatus::Ok && std::abs(r.chain.cosPhi) < 0.5)
        out.push_back(
            warning("edr.recorder.cos_phi", "/edr/vehicles/2/heading",
                    {DiagnosticArg::number("cosPhi", std::abs(r.chain.cosPhi)).fixed(3)}));
}

/// The recorder's Monte Carlo and what its counts say.
void recorderMonteCarlo(const EdrCase& c, std::size_t index, const EdrMonteCarloSettings& settings,
                        EdrMonteCarlo& mc, EdrRecorderAnalysis& r)
{
    const EdrMonteCarloInput in = edrMonteCarloInput(c, index);
    r.montecarlo = mc.run(in, settings);
    r.corridorSampled = in.sampleCorridor;
    const EdrMonteCarloResult& m = *r.montecarlo;
    if (m.failed > 0)
        r.diagnostics.push_back(warning("edr.montecarlo.failed", recorderPointer(index),
                                        {DiagnosticArg::count("failed", m.failed),
                                         DiagnosticArg::count("samples", m.samples)}));
    if (m.accepted == 0)
        r.diagnostics.push_back(warning("edr.montecarlo.no_sample", "/edr/montecarlo/cuts"));
}

/// One recorder: its reading, the correction at the best estimates, its checks, and the
/// Monte Carlo when `settings` is given.
EdrRecorderAnalysis analyseRecorder(const EdrCase& c, std::size_t index,
                                    const EdrMonteCarloSettings* settings, EdrMonteCarlo& mc)
{
    const EdrRecorder& rec = c.recorders[index].recorder;
    EdrRecorderAnalysis r;
    r.name = rec.name;
    r.vehicle = rec.vehicle;
    r.readingRecorder = rec.readingRecorderAxes();
    r.readingVehicle = rec.readingVehicleAxes();
    if (rec.pulse)
        r.pulseEnd = rec.pulseEndTime();
    r.diagnostics = rec.pulseDiagnostics(recorderPointer(index) + "/pulse");
    r.status = solveEdrChain(bestChainInput(edrMonteCarloInput(c, index)), r.chain);
    r.threshold = c.corridorFor(index).threshold;
    if (auto e = statusError(r.status, rec.name, index))
        r.diagnostics.push_back(*e);
    if (r.status == EdrStatus::OnR0Line)
        return r;
    const int own = rec.vehicle - 1;
    r.r0Point = r0Point(r.chain.dvCg[own], r.chain.dw[own]);
    r.zero = zeroCorridors(r.chain.dvCg[own], r.chain.dw[own], r.threshold);
    recorderChecks(c, index, r);
    if (settings)
        recorderMonteCarlo(c, index, *settings, mc, r);
    return r;
}

/// Closing speed from two delta-Vs: each recorder's own correction, each vehicle's own
/// gamma (from its recorder's lever arm).
void recorderPairs(const EdrCase& c, EdrAnalysis& a)
{
    const double m1 = c.vehicles[0].mass.si(), m2 = c.vehicles[1].mass.si();
    for (std::size_t i = 0; i < a.recorders.size(); ++i)
        for (std::size_t j = 0; j < a.recorders.size(); ++j) {
            const EdrRecorderAnalysis& r1 = a.recorders[i];
            const EdrRecorderAnalysis& r2 = a.recorders[j];
            if (r1.vehicle != 1 || r2.vehicle != 2 || r1.status != EdrStatus::Ok ||
                r2.status != EdrStatus::Ok)
                continue;
            EdrRecorderPair p;
            p.recorder1 = i;
            p.recorder2 = j;
            const double dv1 = norm(r1.chain.dvCg[0]), dv2 = norm(r2.chain.dvCg[1]);
            p.closingPdof = closingPdofFromTwo(dv1, r1.chain.gamma[0], dv2, r2.chain.gamma[1],
                                               c.restitutionSI());
            p.closingSpeed = p.closingPdof / std::abs(r1.chain.cosPhi);
            p.momentumRatio = m1 * dv1 / (m2 * dv2);
            a.pairs.push_back(p);
        }
}

} // namespace

Diagnostics EdrAnalysis::allDiagnostics() const
{
    Diagnostics all = diagnostics;
    for (const EdrRecorderAnalysis& r : recorders)
        all.insert(all.end(), r.diagnostics.begin(), r.diagnostics.end());
    return all;
}

EdrMonteCarloInput edrMonteCarloInput(const EdrCase& c, std::size_t index)
{
    EdrMonteCarloInput in;
    const EdrRecorder& rec = c.recorders.at(index).recorder;
    in.ownVehicle = rec.vehicle;
    if (rec.pulse) {
        const Vec2 r = rec.readingRecorderAxes();
        in.readingLongitudinal = SampledValue::constant(r.x);
        in.readingLateral = SampledValue::constant(r.y);
    } else {
        in.readingLongitudinal = sampled(rec.dvLongitudinal, EdrInput::DeltaV);
        in.readingLateral = sampled(rec.dvLateral, EdrInput::DeltaV);
    }
    in.mountingYaw = sampled(rec.mounting.yaw, EdrInput::MountingYaw);
    in.mirrored = rec.mounting.mirrored;
    in.positionX = sampled(rec.positionX, EdrInput::Position);
    in.positionY = sampled(rec.positionY, EdrInput::Position);
    in.vehicles = {sampledVehicle(c.vehicles[0]), sampledVehicle(c.vehicles[1])};
    in.theta2 = sampled(c.vehicles[1].heading, EdrInput::Heading);
    in.restitution = sampled(c.restitution, EdrInput::Restitution);
    in.corridor = c.corridorFor(index);
    if (c.montecarlo) {
        in.sampleCorridor = c.montecarlo->corridor;
        const auto si = [](const auto& iv) -> std::optional<std::pair<double, double>> {
            if (!iv)
                return std::nullopt;
            return std::make_pair(iv->first.si, iv->second.si);
        };
        in.cuts.dv1Cg = si(c.montecarlo->cutDv1Cg);
        in.cuts.dw1 = si(c.montecarlo->cutDw1);
        in.cuts.dw2 = si(c.montecarlo->cutDw2);
    }
    return in;
}

EdrMonteCarloSettings edrMonteCarloSettings(const EdrCase& c, const EdrAnalysisOptions& options)
{
    // The command line's --samples and --seed win over the case's own settings.
    EdrMonteCarloSettings s;
    const auto& mc = c.montecarlo;
    s.samples = options.samples.value_or(
        mc && mc->samples ? *mc->samples : std::size_t(edrDefault(EdrInput::Samples)));
    s.seed = options.seed.value_or(mc && mc->seed ? *mc->seed
                                                  : std::uint64_t(edrDefault(EdrInput::Seed)));
    s.bins = mc && mc->bins ? *mc->bins : int(edrDefault(EdrInput::Bins));
    s.threads = options.threads;
    s.progress = options.progress;
    return s;
}

EdrAnalysis analyseEdr(const EdrCase& c, const EdrAnalysisOptions& options)
{
    EdrAnalysis a;
    caseFindings(c, a);
    const EdrMonteCarloSettings settings = edrMonteCarloSettings(c, options);
    const bool sample = options.monteCarlo && c.montecarlo;
    if (sample && settings.samples > kEdrMaxSamples)
        a.diagnostics.push_back({"edr.montecarlo.too_many",
                                 Severity::Error,
                                 "/edr/montecarlo/samples",
                                 {DiagnosticArg::count("samples", settings.samples),
                                  DiagnosticArg::count("max", kEdrMaxSamples)}});
    const bool run = sample && settings.samples <= kEdrMaxSamples;
    EdrMonteCarlo mc;
    for (std::size_t i = 0; i < c.recorders.size(); ++i)
        a.recorders.push_back(analyseRecorder(c, i, run ? &settings : nullptr, mc));
    recorderPairs(c, a);
    return a;
}

Diagnostics edrModelDiagnostics(const EdrCase& c)
{
    Diagnostics errors;
    for (std::size_t i = 0; i < c.recorders.size(); ++i) {
        EdrChainResult chain;
        const EdrStatus st = solveEdrChain(bestChainInput(edrMonteCarloInput(c, i)), chain);
        if (auto e = statusError(st, c.recorders[i].recorder.name, i))
            errors.push_back(*e);
    }
    return errors;
}

} // namespace trajecta::core
