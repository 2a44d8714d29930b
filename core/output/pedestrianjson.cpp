// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/pedestrianjson.h"

#include "output/diagnostictext.h"
#include "output/json.h"

#include <cmath>

namespace trajecta::core {

using nlohmann::ordered_json;

namespace {

ordered_json number(double value)
{
    return outputNumber(value);
}

ordered_json plain(double si, Dimension d, UnitSystem units)
{
    return number(std::isfinite(si) ? fromSI(si, displayUnit(d, units)) : si);
}

ordered_json outputsJson(const PedestrianOutputs& out, UnitSystem units)
{
    ordered_json o = ordered_json::object();
    for (const PedestrianOutputRule& r : pedestrianOutputRules())
        if (out.vehicleOutputs || !r.vehicle)
            o[r.name] = quantityJson(out.*r.member, r.dimension, units);
    return o;
}

ordered_json textArray(const Diagnostics& d, UnitSystem units)
{
    ordered_json a = ordered_json::array();
    for (const Diagnostic& x : d)
        a.push_back(diagnosticText(x, units));
    return a;
}

ordered_json stringArray(const std::vector<std::string>& v)
{
    ordered_json a = ordered_json::array();
    for (const auto& s : v)
        a.push_back(s);
    return a;
}

/// A section that could not be computed.
ordered_json errorJson(const Diagnostic& error, UnitSystem units)
{
    return ordered_json::object({{"status", "error"}, {"message", diagnosticLine(error, units)}});
}

const char* fitStatusName(PedestrianFitResult::Status s)
{
    switch (s) {
    case PedestrianFitResult::Status::Ok:
        return "ok";
    case PedestrianFitResult::Status::Cancelled:
        return "cancelled";
    case PedestrianFitResult::Status::Infeasible:
        return "infeasible";
    }
    return "error";
}

const char* solveStatusName(PedestrianSolveResult::Status s)
{
    switch (s) {
    case PedestrianSolveResult::Status::Ok:
        return "ok";
    case PedestrianSolveResult::Status::NoRoot:
        return "no-root";
    case PedestrianSolveResult::Status::MultipleRoots:
        return "multiple-roots";
    case PedestrianSolveResult::Status::Infeasible:
        return "infeasible";
    }
    return "error";
}

ordered_json parameterJson(const FitParameterResult& p, UnitSystem units)
{
    ordered_json o = quantityJson(p.value, p.dimension, units);
    if (p.dimension == Dimension::Speed)
        o["road"] = quantityJson(p.value, p.dimension, units, SpeedStyle::Road);
    o["lo"] = plain(p.lo, p.dimension, units);
    o["hi"] = plain(p.hi, p.dimension, units);
    // A parameter the data do not determine (its note says why) may have no profile range.
    auto profileEnd = [&](double si) {
        return p.determined || std::isfinite(si) ? plain(si, p.dimension, units)
                                                 : undeterminedOrNumber(si);
    };
    o["profile"] = ordered_json::array({profileEnd(p.profileLo), profileEnd(p.profileHi)});
    // Undetermined (null) when the data fix only a combination of parameters: the
    // determination note says so.
    o["std_error"] = std::isfinite(p.stdError) ? plain(p.stdError, p.dimension, units)
                                               : undeterminedOrNumber(p.stdError);
    o["determined"] = p.determined;
    o["at_bound"] = p.atBound;
    if (p.determination)
        o["note"] = diagnosticText(*p.determination, units);
    return o;
}

ordered_json residualsJson(const PedestrianFitResult& r, UnitSystem units)
{
    ordered_json res = ordered_json::object();
    for (const FitResidual& q : r.residuals) {
        ordered_json o = ordered_json::object();
        o["measured"] = plain(q.measured, q.dimension, units);
        o["fitted"] = plain(q.fitted, q.dimension, units);
        o["residual"] = plain(q.residual, q.dimension, units);
        o["unit"] = displayUnit(q.dimension, units);
        o["weight"] = number(q.weight);
        o["contribution"] = number(q.contribution);
        res[q.output] = o;
    }
    return res;
}

ordered_json determinationJson(const PedestrianFitResult& r)
{
    ordered_json det = ordered_json::object();
    det["method"] = "profile: each parameter held on a grid over its bounds with the others "
                    "re-fitted; its range is where Q <= Qmin + tolerance. std_error: linearised "
                    "from the Jacobian of the weighted residuals (pseudo-inverse of J^T J)";
    det["tolerance"] = number(PedestrianFitOptions{}.profileTolerance);
    ordered_json names = ordered_json::array();
    for (const auto& p : r.parameters)
        names.push_back(p.name);
    det["names"] = names;
    ordered_json corr = ordered_json::array();
    const std::size_t n = r.parameters.size();
    if (r.correlation.size() == n * n)
        for (std::size_t i = 0; i < n; ++i) {
            ordered_json row = ordered_json::array();
            for (std::size_t k = 0; k < n; ++k)
                row.push_back(undeterminedOrNumber(r.correlation[i * n + k]));
            corr.push_back(row);
        }
    det["correlation"] = corr;
    // Infinite when J^T J is singular (a rank-deficient fit, which a note explains).
    det["condition_number"] = undeterminedOrNumber(r.conditionNumber);
    return det;
}

ordered_json fitJson(const PedestrianFitStage& f, ImpactType impact, UnitSystem units)
{
    if (f.error || !f.result)
        return errorJson(*f.error, units);
    const PedestrianFitResult& r = *f.result;
    ordered_json j = ordered_json::object();
    j["status"] = fitStatusName(r.status);
    if (r.statusDiagnostic)
        j["message"] = diagnosticText(*r.statusDiagnostic, units);
    ordered_json params = ordered_json::object();
    for (const FitParameterResult& p : r.parameters)
        params[p.name] = parameterJson(p, units);
    j["parameters"] = params;
    j["Q"] = number(r.Q);
    j["outputs"] = outputsJson(r.outputs, units);
    j["residuals"] = residualsJson(r, units);
    j["determination"] = determinationJson(r);
    j["limits_satisfied"] = r.limitsSatisfied;
    if (impact == ImpactType::RiderVault)
        j["lower_bound"] = true;
    j["notes"] = textArray(r.diagnostics, units);
    return j;
}

ordered_json solveJson(const PedestrianSolveStage& s, UnitSystem units)
{
    if (s.error || !s.result)
        return errorJson(*s.error, units);
    const PedestrianSolveProblem& problem = *s.problem;
    const PedestrianSolveResult& r = *s.result;
    const PedestrianInputRule& unk = *findPedestrianInputRule(problem.unknown);
    const PedestrianOutputRule& tgt = *findPedestrianOutputRule(problem.target);
    ordered_json j = ordered_json::object();
    j["status"] = solveStatusName(r.status);
    if (r.status == PedestrianSolveResult::Status::Ok) {
        j[problem.unknown] = quantityJson(r.value, unk.dimension, units);
        if (unk.dimension == Dimension::Speed)
            j[problem.unknown + "_road"] =
                quantityJson(r.value, unk.dimension, units, SpeedStyle::Road);
        j["outputs"] = outputsJson(r.outputs, units);
    } else if (r.statusDiagnostic) {
        j["message"] = diagnosticText(*r.statusDiagnostic, units);
    }
    j["target"] = ordered_json::object(
        {{problem.target, quantityJson(problem.targetSI, tgt.dimension, units)}});
    ordered_json roots = ordered_json::array();
    for (double x : r.roots)
        roots.push_back(plain(x, unk.dimension, units));
    j["roots"] = roots;
    j["unit"] = displayUnit(unk.dimension, units);
    j["bracket"] = ordered_json::array({plain(r.bracketUsed.first, unk.dimension, units),
                                        plain(r.bracketUsed.second, unk.dimension, units)});
    j["notes"] = textArray(r.diagnostics, units);
    return j;
}

ordered_json typeOneJson(const PedestrianTypeOneStage& t, UnitSystem units)
{
    ordered_json j = ordered_json::object();
    j["sp"] = quantityJson(t.sp, Dimension::Length, units);
    j["sp_from"] = typeOneSourceName(t.source);
    j["mu"] = number(t.parameters.mu);
    j["H"] = quantityJson(t.parameters.H, Dimension::Length, units);
    ordered_json checks = ordered_json::object();
    for (const TypeOneResult& c : t.checks) {
        ordered_json o = quantityJson(c.speed, Dimension::Speed, units, SpeedStyle::Road);
        o["label"] = c.label;
        o["source"] = c.source;
        checks[c.key] = o;
    }
    j["checks"] = checks;
    if (t.hanBrachVc0 && std::isfinite(*t.hanBrachVc0))
        j["han_brach_vc0"] =
            quantityJson(*t.hanBrachVc0, Dimension::Speed, units, SpeedStyle::Road);
    j["notes"] = textArray(t.notes, units);
    return j;
}

ordered_json tornadoRowsJson(const TornadoResult& t, UnitSystem units)
{
    const Dimension d = t.dimension;
    ordered_json rows = ordered_json::array();
    for (const TornadoRow& r : t.rows) {
        ordered_json o = ordered_json::object();
        o["input"] = r.input;
        o["input_low"] = quantityJson(r.inputLow, r.inputDimension, units);
        o["input_high"] = quantityJson(r.inputHigh, r.inputDimension, units);
        o["at_low"] = plain(r.atLow, d, units);
        o["at_high"] = plain(r.atHigh, d, units);
        o["swing"] = plain(r.swing, d, units);
        if (!r.note.empty())
            o["note"] = r.note;
        rows.push_back(o);
    }
    return rows;
}

ordered_json monteCarloJson(const MonteCarloResult& m, UnitSystem units)
{
    const Dimension d = m.dimension;
    ordered_json mc = ordered_json::object();
    mc["status"] = m.status == MonteCarloResult::Status::Ok ? "ok" : "error";
    if (!m.message.empty())
        mc["message"] = m.message;
    mc["best"] = plain(m.best, d, units);
    mc["min"] = plain(m.min, d, units);
    mc["max"] = plain(m.max, d, units);
    mc["p05"] = plain(m.p05.value, d, units);
    mc["p50"] = plain(m.p50.value, d, units);
    mc["p95"] = plain(m.p95.value, d, units);
    mc["mean"] = plain(m.mean, d, units);
    mc["sd"] = plain(m.sd, d, units);
    mc["unit"] = displayUnit(d, units);
    auto ci = [&](const Percentile& p) {
        return ordered_json::array({plain(p.ciLow, d, units), plain(p.ciHigh, d, units)});
    };
    mc["p05_ci95"] = ci(m.p05);
    mc["p50_ci95"] = ci(m.p50);
    mc["p95_ci95"] = ci(m.p95);
    ordered_json edges = ordered_json::array(), counts = ordered_json::array();
    for (double e : m.binEdges)
        edges.push_back(plain(e, d, units));
    for (std::size_t c : m.binCounts)
        counts.push_back(c);
    mc["histogram"] = ordered_json::object({{"edges", edges}, {"counts", counts}});
    mc["samples"] = m.requested;
    mc["valid"] = m.valid;
    mc["outside_domain"] = m.outsideDomain;
    ordered_json reasons = ordered_json::object();
    for (const auto& [why, count] : m.outsideReasons)
        reasons[why] = count;
    mc["outside_reasons"] = reasons;
    mc["redraws"] = m.redraws;
    mc["seed"] = m.seed;
    mc["notes"] = stringArray(m.notes);
    return mc;
}

ordered_json uncertaintyJson(const PedestrianUncertaintyStage& u, UnitSystem units)
{
    if (u.error || !u.tornado || !u.montecarlo)
        return errorJson(*u.error, units);
    const TornadoResult& t = *u.tornado;
    ordered_json j = ordered_json::object();
    j["quantity"] = t.quantity;
    j["unit"] = displayUnit(t.dimension, units);
    j["best"] = plain(t.best, t.dimension, units);
    j["tornado"] = tornadoRowsJson(t, units);
    j["montecarlo"] = monteCarloJson(*u.montecarlo, units);
    std::vector<std::string> notes = t.notes;
    notes.insert(notes.end(), u.montecarlo->notes.begin(), u.montecarlo->notes.end());
    j["notes"] = stringArray(notes);
    return j;
}

ordered_json impactPointJson(const PedestrianImpactPointStage& s, UnitSystem units)
{
    if (s.error || !s.result || !s.inputs)
        return errorJson(*s.error, units);
    const PointOfImpactResult& p = *s.result;
    const double vc0 = s.inputs->vc0;
    ordered_json j = ordered_json::object();
    j["vc0"] = quantityJson(vc0, Dimension::Speed, units, SpeedStyle::Road);
    j["vc0_from"] = impactSpeedSourceName(s.source);
    j["sp"] = quantityJson(p.sp, Dimension::Length, units);
    j["pedestrian_rest"] = quantityJson(p.pedestrianRest, Dimension::Length, units);
    j["impact"] = quantityJson(p.impact, Dimension::Length, units);
    if (p.outputs.vehicleOutputs) {
        j["sc"] = quantityJson(p.sc, Dimension::Length, units);
        j["vehicle_rest"] = quantityJson(p.vehicleRest, Dimension::Length, units);
        if (s.momentumDeltaV)
            j["dv_momentum"] =
                quantityJson(*s.momentumDeltaV, Dimension::Speed, units, SpeedStyle::Road);
        if (s.deltaV) {
            const DeltaVCheck& c = *s.deltaV;
            j["dv_recorded"] = quantityJson(c.recorded, Dimension::Speed, units, SpeedStyle::Road);
            j["dv_difference"] =
                quantityJson(c.difference, Dimension::Speed, units, SpeedStyle::Road);
            j["dv_relative"] = number(c.relative);
        }
    }
    j["notes"] = textArray(s.notes, units);
    return j;
}

ordered_json skidJson(const PedestrianSkidStage& s, UnitSystem units)
{
    if (s.error || !s.speed)
        return errorJson(*s.error, units);
    ordered_json j = ordered_json::object();
    j["length"] = quantityJson(s.length, Dimension::Length, units);
    j["f"] = number(s.f);
    ordered_json vi = quantityJson(s.impactSpeed, Dimension::Speed, units);
    vi["road"] = quantityJson(s.impactSpeed, Dimension::Speed, units, SpeedStyle::Road);
    j["impact_speed"] = vi;
    j["impact_speed_from"] = impactSpeedSourceName(s.source);
    ordered_json vs = quantityJson(*s.speed, Dimension::Speed, units);
    vs["road"] = quantityJson(*s.speed, Dimension::Speed, units, SpeedStyle::Road);
    j["speed"] = vs;
    j["lower_bound"] = s.lowerBound;
    j["notes"] = textArray(s.notes, units);
    return j;
}

/// The inputs the forward outputs use; the rider vault's ignored inputs would only show
/// meaningless zeros.
ordered_json inputsJson(const PedestrianAnalysis& a, UnitSystem units)
{
    ordered_json inputs = ordered_json::object();
    for (const PedestrianInputRule& r : pedestrianInputRules())
        if (inputRole(r, a.impact) != InputRole::Ignored)
            inputs[r.name] = quantityJson((*a.inputs).*r.member, r.dimension, units);
    return inputs;
}

/// Appends the warning lines of `d`: errors as "<location>: <text>", the others with the
/// section's prefix.
void addWarnings(const Diagnostics& d, const std::string& prefix, UnitSystem units,
                 std::vector<std::string>& out)
{
    for (const Diagnostic& x : d) {
        if (x.severity == Severity::Error)
            out.push_back(diagnosticLine(x, units));
        else if (x.severity == Severity::Warning)
            out.push_back(prefix + diagnosticText(x, units));
    }
}

void addFitWarnings(const PedestrianFitStage& f, UnitSystem units, std::vector<std::string>& out)
{
    if (f.error)
        out.push_back(diagnosticLine(*f.error, units));
    if (!f.result)
        return;
    const PedestrianFitResult& r = *f.result;
    if (r.statusDiagnostic)
        out.push_back("fit: " + diagnosticText(*r.statusDiagnostic, units));
    // A parameter's note names it in the warnings, where it is out of its table row.
    for (const FitParameterResult& p : r.parameters)
        if (p.determination)
            out.push_back("fit: " + p.name + " " + diagnosticText(*p.determination, units));
    addWarnings(r.diagnostics, "fit: ", units, out);
}

} // namespace

ordered_json pedestrianSectionsJson(const PedestrianAnalysis& a, UnitSystem units)
{
    ordered_json j = ordered_json::object();
    if (a.fit && (a.fit->error || a.fit->result))
        j["fit"] = fitJson(*a.fit, a.impact, units);
    if (a.solve && (a.solve->error || a.solve->result))
        j["solve"] = solveJson(*a.solve, units);
    if (a.typeOne)
        j["typeI"] = typeOneJson(*a.typeOne, units);
    if (a.uncertainty)
        j["uncertainty"] = uncertaintyJson(*a.uncertainty, units);
    if (a.impactPoint)
        j["impact_point"] = impactPointJson(*a.impactPoint, units);
    if (a.skid)
        j["skid"] = skidJson(*a.skid, units);
    return j;
}

std::vector<std::string> pedestrianWarnings(const PedestrianAnalysis& a, UnitSystem units,
                                            bool sectionsOnly)
{
    std::vector<std::string> w;
    if (!sectionsOnly)
        addWarnings(a.forward, "", units, w);
    if (a.fit)
        addFitWarnings(*a.fit, units, w);
    if (a.solve)
        addWarnings(a.solve->diagnostics, "solve: ", units, w);
    if (a.uncertainty)
        addWarnings(a.uncertainty->diagnostics, "uncertainty: ", units, w);
    if (a.impactPoint && a.impactPoint->error)
        w.push_back(diagnosticLine(*a.impactPoint->error, units));
    if (a.skid && a.skid->error)
        w.push_back(diagnosticLine(*a.skid->error, units));
    return w;
}

ordered_json pedestrianAnalysisToJson(const PedestrianAnalysis& a, UnitSystem units)
{
    ordered_json j = ordered_json::object();
    j["impact"] = impactTypeName(a.impact);
    if (a.inputs)
        j["inputs"] = inputsJson(a, units);
    if (a.outputs)
        j["outputs"] = outputsJson(*a.outputs, units);
    Diagnostics notes;
    for (const Diagnostic& d : a.forward)
        if (d.severity == Severity::Note)
            notes.push_back(d);
    if (!notes.empty())
        j["notes"] = textArray(notes, units);
    const ordered_json sections = pedestrianSectionsJson(a, units);
    for (const auto& [key, value] : sections.items())
        j[key] = value;
    j["warnings"] = stringArray(pedestrianWarnings(a, units));
    return j;
}

} // namespace trajecta::core
