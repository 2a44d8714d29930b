// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/analysis.h"

#include "diagnostics/text.h"
#include "pedestrian/error.h"

#include <algorithm>
#include <cmath>

namespace trajecta::core {

const char* inputSourceName(InputSource s)
{
    switch (s) {
    case InputSource::Case:
        return "case";
    case InputSource::Default:
        return "default";
    case InputSource::Fixed:
        return "fixed";
    case InputSource::Ignored:
        return "ignored";
    case InputSource::Fit:
        return "fit";
    case InputSource::Solve:
        return "solve";
    case InputSource::Tie:
        return "tie";
    }
    return "case";
}

const char* typeOneSourceName(PedestrianTypeOneStage::Source s)
{
    switch (s) {
    case PedestrianTypeOneStage::Source::Measured:
        return "measured";
    case PedestrianTypeOneStage::Source::SolveTarget:
        return "solve target";
    case PedestrianTypeOneStage::Source::Model:
        return "model at the best estimates";
    }
    return "measured";
}

const char* impactSpeedSourceName(ImpactSpeedSource s)
{
    switch (s) {
    case ImpactSpeedSource::Inputs:
        return "inputs";
    case ImpactSpeedSource::Fit:
        return "fit";
    case ImpactSpeedSource::Solve:
        return "solve";
    }
    return "inputs";
}

InputSource PedestrianAnalysis::inputSource(std::string_view name) const
{
    const std::size_t i = pedestrianInputIndex(name);
    return i < inputSources.size() ? inputSources[i] : InputSource::Case;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Diagnostic note(const char* code, std::string location, std::vector<DiagnosticArg> args = {})
{
    return {code, Severity::Note, std::move(location), std::move(args)};
}

/// JSON pointer of a ReconstructionError thrown without a diagnostic location: "measured/sc"
/// and "inputs/h" are pedestrian keys, "free/fp", "tie/a2", "weights/tp", "limits/R" belong
/// to `fit`, "unknown", "target" and "bracket" to `solve`, anything else to `section`.
std::string fieldPointer(const std::string& section, const std::string& field)
{
    const std::string head = field.substr(0, field.find('/'));
    if (head == "measured" || head == "inputs")
        return "/pedestrian/" + field;
    if (head == "free" || head == "tie" || head == "weights" || head == "limits")
        return "/pedestrian/fit/" + field;
    if (head == "unknown" || head == "target" || head == "bracket")
        return "/pedestrian/solve/" + field;
    return "/pedestrian/" + section + (field.empty() ? "" : "/" + field);
}

/// Runs `body`; a ReconstructionError or ModelError becomes `error` (an Error diagnostic
/// located in the case file). True when the body ran through.
template <class Body>
bool guarded(const char* section, std::optional<Diagnostic>& error, Body&& body)
{
    try {
        body();
        return true;
    } catch (const ModelError& e) {
        error = e.diagnostic();
    } catch (const ReconstructionError& e) {
        Diagnostic d = e.diagnostic();
        if (d.location.empty())
            d.location = fieldPointer(section, e.field());
        error = d;
    }
    error->severity = Severity::Error;
    return false;
}

/// Inputs absent from the case that its solve (its unknown, first) or fit (its free
/// inputs) is to find; not those the impact type fixes, whose value is never the case's.
std::vector<std::string> leftOutInputs(const PedestrianCase& pc)
{
    std::vector<std::string> names;
    auto leave = [&](const std::string& name) {
        const PedestrianInputRule* r = findPedestrianInputRule(name);
        if (r && inputRole(*r, pc.impact) != InputRole::Fixed && !pc.inputs.count(name) &&
            std::find(names.begin(), names.end(), name) == names.end())
            names.push_back(name);
    };
    if (pc.solve)
        leave(pc.solve->unknown);
    if (pc.fit)
        for (const auto& [name, bounds] : pc.fit->free)
            leave(name);
    return names;
}

/// The middle of where the fit or the solve searches an input left out of the case.
double searchMiddle(const PedestrianCase& pc, const std::string& name)
{
    if (pc.solve && pc.solve->unknown == name) {
        if (pc.solve->bracket)
            return 0.5 * (pc.solve->bracket->first.si + pc.solve->bracket->second.si);
        const PedestrianInputRule* r = findPedestrianInputRule(name);
        if (r && r->solveBracket)
            return 0.5 * (r->solveBracket->first + r->solveBracket->second);
    }
    if (pc.fit)
        if (auto it = pc.fit->free.find(name); it != pc.fit->free.end())
            return 0.5 * (it->second.first.si + it->second.second.si);
    return 0.0;
}

/// Before the fit and the solve ran: the inputs the case gives must be there and possible;
/// those it leaves out take the middle of their search range and are not judged.
Diagnostics placeholderErrors(const PedestrianCase& pc, const std::vector<std::string>& leftOut)
{
    PedestrianCase c = pc;
    for (const std::string& name : leftOut) {
        UncertainQuantity q;
        q.value.si = searchMiddle(pc, name);
        c.inputs[name] = q;
    }
    PedestrianInputs in;
    try {
        in = c.modelInputs();
    } catch (const ModelError& e) {
        return {e.diagnostic()};
    }
    Diagnostics out;
    for (const Diagnostic& d : pedestrianInputErrors(in, pc.impact)) {
        const DiagnosticArg* input = d.arg("input");
        const bool between = d.code.rfind("pedestrian.model.", 0) == 0;
        const bool aboutLeftOut =
            input && std::find(leftOut.begin(), leftOut.end(), input->text) != leftOut.end();
        if (!aboutLeftOut && !between)
            out.push_back(d);
    }
    return out;
}

/// Assumptions the result or the evidence breaks (docs/pedestrian-throw.md,
/// "Assumptions"): a ground impact that stops the pedestrian, evidence the model misses by
/// more than 10 % and the evidence's own uncertainty.
void assumptionChecks(const PedestrianCase& pc, const PedestrianInputs& in,
                      const PedestrianOutputs& out, Diagnostics& d)
{
    if (out.vRx1 <= 0.0)
        d.push_back(
            {"pedestrian.ground_impact.stops",
             Severity::Warning,
             pedestrianInputLocation("mu"),
             {DiagnosticArg::quantity("value", out.vRx + in.mu * out.vRy, Dimension::Speed)}});
    for (const auto& [name, q] : pc.measured) {
        const PedestrianOutputRule* o = findPedestrianOutputRule(name);
        if (!o || (o->vehicle && !out.vehicleOutputs))
            continue;
        const double model = out.*(o->member);
        const double data = q.si();
        const double tol = std::max(0.1 * std::abs(data), q.upperSI() - q.lowerSI());
        if (std::abs(model - data) > tol && std::abs(data) > 0.0)
            d.push_back({"pedestrian.measured.differs",
                         Severity::Warning,
                         "/pedestrian/measured/" + name,
                         {DiagnosticArg::textArg("output", name),
                          DiagnosticArg::textArg("symbol", o->symbol),
                          DiagnosticArg::quantity("measured", data, o->dimension),
                          DiagnosticArg::quantity("model", model, o->dimension)}});
    }
}

/// Distances and times of the evidence cannot be negative (d, a separation, can).
void measuredChecks(const PedestrianCase& pc, Diagnostics& d)
{
    for (const auto& [name, q] : pc.measured) {
        const PedestrianOutputRule* o = findPedestrianOutputRule(name);
        if (!o || name == "d" || !(q.si() < 0.0))
            continue;
        d.push_back(
            {"pedestrian.measured.negative",
             Severity::Error,
             "/pedestrian/measured/" + name,
             {DiagnosticArg::textArg("output", name), DiagnosticArg::textArg("label", o->label),
              DiagnosticArg::quantity("value", q.si(), o->dimension)}});
    }
}

/// Evaluates the forward model at `c`'s inputs into `a` (inputs, outputs, range warnings,
/// assumption checks), or records why it is impossible.
void evaluateForward(const PedestrianCase& pc, const PedestrianCase& c, PedestrianAnalysis& a)
{
    PedestrianInputs in;
    try {
        in = c.modelInputs();
    } catch (const ModelError& e) {
        a.forward.push_back(e.diagnostic());
        return;
    }
    a.inputs = in;
    Diagnostics errors = pedestrianInputErrors(in, pc.impact);
    PedestrianOutputs out;
    if (errors.empty()) {
        const ModelStatus status = evaluatePedestrian(in, pc.impact, out);
        if (status != ModelStatus::Ok)
            errors.push_back(modelStatusDiagnostic(status));
    }
    if (!errors.empty()) {
        a.forward.push_back(errors.front());
        return;
    }
    a.outputs = out;
    for (const Diagnostic& d : pedestrianRangeDiagnostics(in, pc.impact))
        a.forward.push_back(d);
    assumptionChecks(pc, in, out, a.forward);
}

/// Where each input of `c` comes from (`found`: names the fit or the solve supplied).
void fillSources(const PedestrianCase& pc,
                 const std::vector<std::pair<std::string, InputSource>>& found,
                 PedestrianAnalysis& a)
{
    const auto& rules = pedestrianInputRules();
    auto foundSource = [&](const char* name) -> std::optional<InputSource> {
        for (const auto& [n, s] : found)
            if (n == name)
                return s;
        return std::nullopt;
    };
    for (std::size_t i = 0; i < rules.size(); ++i) {
        const PedestrianInputRule& r = rules[i];
        const InputRole role = inputRole(r, pc.impact);
        InputSource s = InputSource::Case;
        if (role == InputRole::Fixed)
            s = InputSource::Fixed;
        else if (pc.inputs.count(r.name))
            s = InputSource::Case;
        else if (auto f = foundSource(r.name))
            s = *f;
        else if (role == InputRole::Ignored)
            s = InputSource::Ignored;
        else if (const char* src = r.value[std::size_t(pc.impact)].source; src && foundSource(src))
            s = InputSource::Tie;
        else
            s = InputSource::Default;
        a.inputSources[i] = s;
    }
}

/// The full analysis' forward stage: inputs left to the solve or the fit take the values
/// they found ("vc0 is not in inputs: the forward outputs use the solve's value").
void forwardWithFoundValues(const PedestrianCase& pc, const std::vector<std::string>& leftOut,
                            PedestrianAnalysis& a)
{
    const PedestrianInputs* solved =
        a.solve && a.solve->result && a.solve->result->status == PedestrianSolveResult::Status::Ok
            ? &a.solve->result->inputs
            : nullptr;
    const PedestrianInputs* fitted =
        a.fit && a.fit->result && a.fit->result->status == PedestrianFitResult::Status::Ok
            ? &a.fit->result->inputs
            : nullptr;
    PedestrianCase c = pc;
    std::vector<std::pair<std::string, InputSource>> found;
    Diagnostics notes;
    for (const std::string& name : leftOut) {
        const bool bySolve = pc.solve && pc.solve->unknown == name;
        const PedestrianInputs* from = bySolve ? solved : fitted;
        const auto input = DiagnosticArg::textArg("input", name);
        if (!from) {
            for (const Diagnostic& d : placeholderErrors(pc, leftOut))
                a.forward.push_back(d);
            a.forward.push_back(
                {bySolve ? "pedestrian.forward.no_solve_value" : "pedestrian.forward.no_fit_value",
                 Severity::Error,
                 bySolve ? "/pedestrian/solve" : "/pedestrian/fit",
                 {input}});
            fillSources(pc, found, a);
            return;
        }
        const PedestrianInputRule& r = *findPedestrianInputRule(name);
        UncertainQuantity q;
        q.value = Quantity::fromSI(from->*r.member, r.dimension,
                                   displayUnit(r.dimension, UnitSystem::SI));
        c.inputs[name] = q;
        found.emplace_back(name, bySolve ? InputSource::Solve : InputSource::Fit);
        notes.push_back(
            note(bySolve ? "pedestrian.forward.from_solve" : "pedestrian.forward.from_fit",
                 pedestrianInputLocation(name), {input}));
    }
    fillSources(pc, found, a);
    evaluateForward(pc, c, a);
    a.forward.insert(a.forward.end(), notes.begin(), notes.end());
}

/// Method notes of the forward outputs.
void forwardNotes(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    if (a.outputs && a.outputs->vehicleOutputs)
        a.forward.push_back(note("pedestrian.forward.tc", "/pedestrian/inputs"));
    if (pc.impact == ImpactType::RiderVault)
        a.forward.push_back(note("pedestrian.rider_vault.no_validation", "/pedestrian/impact"));
}

void forwardStage(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    const std::vector<std::string> leftOut = leftOutInputs(pc);
    if (a.stages == AnalysisStages::Full && !leftOut.empty()) {
        forwardWithFoundValues(pc, leftOut, a);
    } else if (leftOut.empty()) {
        fillSources(pc, {}, a);
        evaluateForward(pc, pc, a);
    } else {
        fillSources(pc, {}, a);
        a.forward = placeholderErrors(pc, leftOut);
    }
    forwardNotes(pc, a);
    measuredChecks(pc, a.forward);
}

/// Poses the fit and the solve (their problems and what is wrong with them).
void poseRequests(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    if (pc.fit) {
        PedestrianFitStage& f = a.fit.emplace();
        guarded("fit", f.error, [&] {
            f.problem = fitProblemFromCase(pc);
            if (const Diagnostics d = checkFitProblem(*f.problem); !d.empty())
                f.error = d.front();
        });
    }
    if (pc.solve) {
        PedestrianSolveStage& s = a.solve.emplace();
        guarded("solve", s.error, [&] {
            s.problem = solveProblemFromCase(pc);
            if (const Diagnostics d = checkSolveProblem(*s.problem); !d.empty())
                s.error = d.front();
        });
    }
}

/// Forwards progress in [lo, hi] of the whole analysis; false once cancelled.
std::function<bool(double)> progressPart(const AnalysisOptions& o, double lo, double hi)
{
    if (!o.progress)
        return {};
    return [&o, lo, hi](double f) { return o.progress(lo + (hi - lo) * f); };
}

void runFit(const AnalysisOptions& options, PedestrianAnalysis& a)
{
    PedestrianFitStage& f = *a.fit;
    if (f.error || !f.problem)
        return;
    PedestrianFitOptions fo;
    fo.progress = progressPart(options, 0.0, 0.4);
    fo.cancel = options.cancel;
    guarded("fit", f.error, [&] { f.result = fitPedestrian(*f.problem, fo); });
    if (f.result && f.result->status == PedestrianFitResult::Status::Cancelled)
        a.cancelled = true;
}

void runSolve(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    PedestrianSolveStage& s = *a.solve;
    if (s.error || !s.problem)
        return;
    if (!guarded("solve", s.error, [&] { s.result = solvePedestrian(*s.problem); }))
        return;
    // Restricting the user's own bracket is worth a warning; the default one, a note.
    if (pc.solve->bracket)
        for (Diagnostic& d : s.result->diagnostics)
            d.severity = Severity::Warning;
}

/// The fit's and the solve's findings, in `run` order.
void stageDiagnostics(PedestrianAnalysis& a)
{
    if (a.fit) {
        PedestrianFitStage& f = *a.fit;
        if (f.error)
            f.diagnostics.push_back(*f.error);
        if (f.result) {
            if (f.result->statusDiagnostic)
                f.diagnostics.push_back(*f.result->statusDiagnostic);
            for (const FitParameterResult& p : f.result->parameters)
                if (p.determination)
                    f.diagnostics.push_back(*p.determination);
            f.diagnostics.insert(f.diagnostics.end(), f.result->diagnostics.begin(),
                                 f.result->diagnostics.end());
        }
    }
    if (a.solve) {
        PedestrianSolveStage& s = *a.solve;
        if (s.error)
            s.diagnostics.push_back(*s.error);
        if (s.result) {
            if (s.result->statusDiagnostic)
                s.diagnostics.push_back(*s.result->statusDiagnostic);
            s.diagnostics.insert(s.diagnostics.end(), s.result->diagnostics.begin(),
                                 s.result->diagnostics.end());
        }
    }
}

/// Type I checks: the throw distance from the evidence first, then the solve's target,
/// then the model at the best estimates (only when the case gives vc0).
void typeOneStage(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    std::optional<double> sp;
    PedestrianTypeOneStage t;
    if (auto it = pc.measured.find("sp"); it != pc.measured.end()) {
        sp = it->second.si();
        t.source = PedestrianTypeOneStage::Source::Measured;
    } else if (pc.solve && pc.solve->target == "sp") {
        sp = pc.solve->targetValue.si;
        t.source = PedestrianTypeOneStage::Source::SolveTarget;
    }
    // The parameters (fp, h, g) are the forward inputs', or the case's with the left-out
    // inputs in the middle of their search ranges.
    PedestrianInputs in;
    if (a.inputs) {
        in = *a.inputs;
    } else {
        PedestrianCase c = pc;
        for (const std::string& name : leftOutInputs(pc))
            c.inputs[name].value.si = searchMiddle(pc, name);
        try {
            in = c.modelInputs();
        } catch (const ModelError&) {
            return; // the forward stage reports the missing input
        }
    }
    if (!sp && pc.inputs.count("vc0") && a.outputs) {
        sp = a.outputs->sp;
        t.source = PedestrianTypeOneStage::Source::Model;
    }
    // A negative throw distance has no Type I speed: the measured value's own check
    // (pedestrian/rules.h) has already refused it, so the stage is left out, not NaN.
    if (!sp || !std::isfinite(*sp) || *sp < 0.0)
        return;
    const PedestrianSolveResult* solved =
        a.solve && a.solve->result &&
                a.solve->result->status == PedestrianSolveResult::Status::Ok &&
                pc.solve->unknown == "vc0"
            ? &*a.solve->result
            : nullptr;
    if (solved)
        t.hanBrachVc0 = solved->value;
    else if (pc.inputs.count("vc0"))
        t.hanBrachVc0 = in.vc0;
    t.sp = *sp;
    t.parameters.mu = in.fp;
    t.parameters.H = -in.h;
    t.parameters.g = in.g;
    t.checks = typeOneChecks(t.sp, t.parameters);
    t.notes = {note("pedestrian.typeone.scatter", "/pedestrian"),
               note("pedestrian.typeone.searle_mu", "/pedestrian/inputs/fp")};
    // A formula outside its domain (Searle 1993 below s_p = mu h) is left out with a note,
    // never written as NaN (docs/pedestrian-throw.md, Type I checks).
    for (auto it = t.checks.begin(); it != t.checks.end();) {
        if (std::isfinite(it->speed)) {
            ++it;
            continue;
        }
        t.notes.push_back(
            note("pedestrian.typeone.undefined", "/pedestrian/typeI/checks/" + it->key,
                 {DiagnosticArg::textArg("formula", it->label),
                  DiagnosticArg::quantity("sp", t.sp, Dimension::Length),
                  DiagnosticArg::quantity("reach", -in.fp * t.parameters.H, Dimension::Length)}));
        it = t.checks.erase(it);
    }
    a.typeOne = std::move(t);
}

void uncertaintyStage(const PedestrianCase& pc, const AnalysisOptions& options,
                      PedestrianAnalysis& a)
{
    if (!caseHasUncertainty(pc))
        return;
    PedestrianUncertaintyStage& u = a.uncertainty.emplace();
    guarded("uncertainty", u.error, [&] {
        u.problem = uncertaintyProblemFromCase(pc);
        u.tornado = pedestrianTornado(*u.problem);
        MonteCarloOptions mo;
        mo.samples = options.samples.value_or(AnalysisOptions::kDefaultSamples);
        mo.seed = options.seed.value_or(AnalysisOptions::kDefaultSeed);
        mo.threads = options.threads;
        mo.progress = progressPart(options, 0.5, 1.0);
        mo.cancel = options.cancel;
        u.montecarlo = pedestrianMonteCarlo(*u.problem, mo);
    });
    if (u.error) {
        u.diagnostics.push_back(*u.error);
        return;
    }
    const MonteCarloResult& m = *u.montecarlo;
    if (m.status == MonteCarloResult::Status::Cancelled)
        a.cancelled = true;
    if (!m.message.empty())
        u.diagnostics.push_back({"pedestrian.uncertainty.status",
                                 Severity::Warning,
                                 "/pedestrian/inputs",
                                 {DiagnosticArg::textArg("text", m.message)}});
    if (m.outsideDomain)
        u.diagnostics.push_back({"pedestrian.uncertainty.outside_domain",
                                 Severity::Warning,
                                 "/pedestrian/inputs",
                                 {DiagnosticArg::count("outside", m.outsideDomain),
                                  DiagnosticArg::count("samples", m.requested)}});
}

/// The impact speed for the impact-point and skid analyses, with the inputs it goes with:
/// the fit's when the fit frees vc0, the solve's when it solves vc0, else the forward
/// inputs. Throws ReconstructionError when the one it needs was not found.
std::pair<PedestrianInputs, ImpactSpeedSource>
impactSpeed(const PedestrianCase& pc, const PedestrianAnalysis& a, const char* section)
{
    auto missing = [](const char* code, std::string location) {
        Diagnostic d{code, Severity::Error, std::move(location), {}};
        return ReconstructionError("", d, diagnosticEnglish(d, UnitSystem::SI));
    };
    if (pc.fit && pc.fit->free.count("vc0")) {
        if (!(a.fit && a.fit->result && a.fit->result->status == PedestrianFitResult::Status::Ok))
            throw missing("pedestrian.impact_speed.no_fit_value", "/pedestrian/fit/free/vc0");
        return {a.fit->result->inputs, ImpactSpeedSource::Fit};
    }
    if (pc.solve && pc.solve->unknown == "vc0") {
        if (!(a.solve && a.solve->result &&
              a.solve->result->status == PedestrianSolveResult::Status::Ok))
            throw missing("pedestrian.impact_speed.no_solve_value", "/pedestrian/solve/unknown");
        return {a.solve->result->inputs, ImpactSpeedSource::Solve};
    }
    if (!a.inputs)
        throw missing("pedestrian.impact_speed.no_inputs", std::string("/pedestrian/") + section);
    return {*a.inputs, ImpactSpeedSource::Inputs};
}

void impactPointStage(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    if (!pc.impactPoint)
        return;
    PedestrianImpactPointStage& s = a.impactPoint.emplace();
    guarded("impact_point", s.error, [&] {
        const auto [in, source] = impactSpeed(pc, a, "impact_point");
        s.inputs = in;
        s.source = source;
        s.result = pointOfImpact(in, pc.impact, pc.impactPoint->restPosition.si);
    });
    if (s.error)
        return;
    s.notes.push_back(note("pedestrian.impact_point.positions", "/pedestrian/impact_point"));
    if (s.result->outputs.vehicleOutputs) {
        const PedestrianInputs& in = *s.inputs;
        s.momentumDeltaV = momentumDeltaV(in.vc0, in.m, in.mp);
        if (pc.impactPoint->recordedDv)
            s.deltaV = checkDeltaV(in.vc0, in.m, in.mp, pc.impactPoint->recordedDv->si);
        s.notes.push_back(note("pedestrian.impact_point.momentum", "/pedestrian/impact_point"));
    } else {
        s.notes.push_back(note("pedestrian.impact_point.no_vehicle", "/pedestrian/impact",
                               {DiagnosticArg::textArg("impact", impactTypeName(pc.impact))}));
    }
}

void skidStage(const PedestrianCase& pc, PedestrianAnalysis& a)
{
    if (!pc.skid)
        return;
    PedestrianSkidStage& s = a.skid.emplace();
    s.length = pc.skid->length.si;
    s.f = pc.skid->f;
    guarded("skid", s.error, [&] {
        const auto [in, source] = impactSpeed(pc, a, "skid");
        s.impactSpeed = in.vc0;
        s.source = source;
        s.speed = skidToImpactSpeed(in.vc0, pc.skid->f, pc.skid->length.si, in.g);
    });
    if (s.error)
        return;
    s.lowerBound = pc.impact == ImpactType::RiderVault;
    s.notes.push_back(note("pedestrian.skid.formula", "/pedestrian/skid",
                           {DiagnosticArg::textArg("source", impactSpeedSourceName(s.source))}));
    if (s.lowerBound)
        s.notes.push_back(note("pedestrian.skid.lower_bound", "/pedestrian/skid"));
}

/// Every finding in `run` order.
void collectDiagnostics(PedestrianAnalysis& a)
{
    Diagnostics& d = a.diagnostics;
    auto add = [&d](const Diagnostics& more) { d.insert(d.end(), more.begin(), more.end()); };
    add(a.forward);
    if (a.fit)
        add(a.fit->diagnostics);
    if (a.solve)
        add(a.solve->diagnostics);
    if (a.typeOne)
        add(a.typeOne->notes);
    if (a.uncertainty)
        add(a.uncertainty->diagnostics);
    if (a.impactPoint) {
        if (a.impactPoint->error)
            d.push_back(*a.impactPoint->error);
        add(a.impactPoint->notes);
    }
    if (a.skid) {
        if (a.skid->error)
            d.push_back(*a.skid->error);
        add(a.skid->notes);
    }
}

} // namespace

PedestrianAnalysis analysePedestrian(const PedestrianCase& pc, const AnalysisOptions& options)
{
    PedestrianAnalysis a;
    a.impact = pc.impact;
    a.stages = options.stages;
    poseRequests(pc, a);
    if (options.stages == AnalysisStages::Full) {
        if (a.fit)
            runFit(options, a);
        if (a.solve)
            runSolve(pc, a);
        if (options.progress && !options.progress(0.5))
            a.cancelled = true;
    }
    forwardStage(pc, a);
    stageDiagnostics(a);
    if (options.stages == AnalysisStages::Full && !a.cancelled) {
        typeOneStage(pc, a);
        uncertaintyStage(pc, options, a);
        impactPointStage(pc, a);
        skidStage(pc, a);
    }
    collectDiagnostics(a);
    return a;
}

} // namespace trajecta::core
