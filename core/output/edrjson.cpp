// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "output/edrjson.h"

#include "diagnostics/text.h"
#include "output/json.h"

#include <cmath>
#include <numbers>

namespace trajecta::core {

using nlohmann::ordered_json;

namespace {

struct Units {
    UnitSystem system;
    std::string length, speed;
    explicit Units(UnitSystem u)
        : system(u), length(displayUnit(Dimension::Length, u)),
          speed(displayUnit(Dimension::Speed, u, SpeedStyle::Road))
    {
    }
    ordered_json q(double si, const std::string& unit) const { return quantityJson(si, unit); }
    ordered_json len(double si) const { return q(si, length); }
    ordered_json spd(double si) const { return q(si, speed); }
    ordered_json lenPair(Vec2 v) const { return ordered_json::array({len(v.x), len(v.y)}); }
    ordered_json spdPair(Vec2 v) const { return ordered_json::array({spd(v.x), spd(v.y)}); }
};

ordered_json distributionJson(const EdrDistribution& d, const std::string& unit, double scale)
{
    // `scale` turns SI into `unit` for angles (deg), where fromSI would need the unit table.
    const auto v = [&](double si) {
        return roundForOutput(unit.empty() ? si * scale : fromSI(si, unit));
    };
    ordered_json o = ordered_json::object();
    o["best"] = v(d.best);
    o["min"] = v(d.min);
    o["max"] = v(d.max);
    o["p05"] = v(d.p05);
    o["p50"] = v(d.p50);
    o["p95"] = v(d.p95);
    o["unit"] = unit;
    ordered_json h = ordered_json::object();
    h["lo"] = v(d.histogram.lo);
    h["hi"] = v(d.histogram.hi);
    h["counts"] = d.histogram.counts;
    o["histogram"] = h;
    return o;
}

ordered_json monteCarloJson(const EdrRecorderAnalysis& r, const Units& u)
{
    const EdrMonteCarloResult& m = *r.montecarlo;
    ordered_json mc = ordered_json::object();
    mc["samples"] = m.samples;
    mc["accepted"] = m.accepted;
    mc["failed"] = m.failed;
    mc["cut"] = m.cut;
    mc["corridor"] = r.corridorSampled;
    if (m.accepted > 0) {
        const double toDeg = 180.0 / std::numbers::pi;
        mc["dv_cg_x"] = distributionJson(m[EdrOutput::DvCgX], u.speed, 1.0);
        mc["dv_cg_y"] = distributionJson(m[EdrOutput::DvCgY], u.speed, 1.0);
        mc["dv_cg"] = distributionJson(m[EdrOutput::DvCg], u.speed, 1.0);
        ordered_json pdof = distributionJson(m[EdrOutput::Pdof], "", toDeg);
        pdof["unit"] = "deg";
        mc["pdof"] = pdof;
        mc["closing_speed"] = distributionJson(m[EdrOutput::ClosingSpeed], u.speed, 1.0);
    }
    return mc;
}

std::vector<std::string> texts(const Diagnostics& d, UnitSystem units)
{
    std::vector<std::string> out;
    for (const Diagnostic& x : d)
        out.push_back(edrDiagnosticText(x, units));
    return out;
}

// The correction's results: the CG delta-V, the partner's, lever arms, closing speeds.
void correctionJson(const EdrRecorderAnalysis& r, const Units& u, ordered_json& j)
{
    j["amplification"] = roundForOutput(1.0 / std::abs(r.chain.R.det));
    const int own = r.vehicle - 1, other = 1 - own;
    const Vec2 dv = r.chain.dvCg[own];
    j["dv_cg"] = u.spdPair(dv);
    j["dv_cg_magnitude"] = u.spd(norm(dv));
    j["pdof"] = u.q(r.chain.pdof, "deg");
    j["dw"] = u.q(r.chain.dw[own], "rad/s");
    ordered_json partner = ordered_json::object();
    partner["vehicle"] = std::to_string(other + 1);
    partner["dv_cg"] = u.spdPair(r.chain.dvCg[other]);
    partner["dv_cg_in_recorder_vehicle_axes"] = u.spdPair(r.chain.dvOtherInOwnAxes);
    partner["dw"] = u.q(r.chain.dw[other], "rad/s");
    j["partner"] = partner;
    if (r.status == EdrStatus::Ok || r.status == EdrStatus::Sideswipe) {
        j["lever_arm"] = ordered_json::array({u.len(r.chain.h[0]), u.len(r.chain.h[1])});
        j["gamma"] = ordered_json::array(
            {roundForOutput(r.chain.gamma[0]), roundForOutput(r.chain.gamma[1])});
        j["closing_speed_pdof"] = u.spd(r.chain.closingPdof);
        j["cos_phi"] = roundForOutput(r.chain.cosPhi);
    }
    if (r.status == EdrStatus::Ok)
        j["closing_speed"] = u.spd(r.chain.closingSpeed);
}

// Where the correction breaks: the R0 point, the threshold, the zero box and corridors.
void breakdownJson(const EdrRecorderAnalysis& r, const Units& u, ordered_json& j)
{
    if (r.r0Point)
        j["r0_point"] = u.lenPair(*r.r0Point);
    j["threshold"] = u.spd(r.threshold);
    if (!r.zero)
        return;
    ordered_json z = ordered_json::object();
    z["x"] = ordered_json::array({u.len(r.zero->rxLo), u.len(r.zero->rxHi)});
    z["y"] = ordered_json::array({u.len(r.zero->ryLo), u.len(r.zero->ryHi)});
    j["zero_box"] = z;
    // The bands themselves: where Delta v_x^A is below the threshold (a range of r_y^A) and
    // where Delta v_y^A is (a range of r_x^A).
    ordered_json zc = ordered_json::object();
    zc["x"] = {{"r_y", ordered_json::array({u.len(r.zero->ryLo), u.len(r.zero->ryHi)})}};
    zc["y"] = {{"r_x", ordered_json::array({u.len(r.zero->rxLo), u.len(r.zero->rxHi)})}};
    j["zero_corridors"] = zc;
}

ordered_json recorderJson(const EdrRecorderAnalysis& r, const Units& u)
{
    ordered_json j = ordered_json::object();
    j["name"] = r.name;
    j["vehicle"] = std::to_string(r.vehicle);
    j["status"] = r.status == EdrStatus::Ok ? "ok" : edrStatusMessage(r.status);
    j["dv_recorder"] = u.spdPair(r.readingRecorder);
    j["dv_vehicle"] = u.spdPair(r.readingVehicle);
    if (r.pulseEnd)
        j["pulse_end"] = u.q(*r.pulseEnd, "ms");
    const OffAxisMatrix& R = r.chain.R;
    j["matrix"] =
        ordered_json::array({ordered_json::array({roundForOutput(R.a), roundForOutput(R.b)}),
                             ordered_json::array({roundForOutput(R.c), roundForOutput(R.d)})});
    j["det"] = roundForOutput(R.det);
    if (r.status != EdrStatus::OnR0Line) {
        correctionJson(r, u, j);
        breakdownJson(r, u, j);
        if (r.montecarlo)
            j["montecarlo"] = monteCarloJson(r, u);
    }
    j["warnings"] = texts(r.diagnostics, u.system);
    return j;
}

ordered_json pairsJson(const EdrAnalysis& a, const Units& u)
{
    ordered_json pairs = ordered_json::array();
    for (const auto& p : a.pairs) {
        ordered_json j = ordered_json::object();
        j["recorders"] = {a.recorders[p.recorder1].name, a.recorders[p.recorder2].name};
        j["closing_speed_pdof"] = u.spd(p.closingPdof);
        j["closing_speed"] = u.spd(p.closingSpeed);
        j["momentum_ratio"] = roundForOutput(p.momentumRatio);
        pairs.push_back(j);
    }
    return pairs;
}

ordered_json r0LineJson(const EdrAnalysis& a, const Units& u, int k)
{
    ordered_json l = ordered_json::object();
    l["vehicle"] = std::to_string(k + 1);
    if (a.r0Lines[k].exists) {
        l["points"] =
            ordered_json::array({u.lenPair(a.r0LineEnds[k][0]), u.lenPair(a.r0LineEnds[k][1])});
        l["distance"] = u.len(norm(a.r0Lines[k].foot));
    }
    return l;
}

} // namespace

std::string edrDiagnosticText(const Diagnostic& d, UnitSystem units)
{
    return diagnosticEnglish(d, units);
}

ordered_json edrAnalysisToJson(const EdrAnalysis& a, UnitSystem units)
{
    const Units u(units);
    ordered_json o = ordered_json::object();
    ordered_json recs = ordered_json::array();
    for (const auto& r : a.recorders)
        recs.push_back(recorderJson(r, u));
    o["recorders"] = recs;
    if (!a.pairs.empty())
        o["pairs"] = pairsJson(a, u);
    o["r0_line"] = r0LineJson(a, u, 0);
    o["r0_lines"] = ordered_json::array({r0LineJson(a, u, 0), r0LineJson(a, u, 1)});
    // Every warning once more at the top, a recorder's after its name.
    std::vector<std::string> warnings = texts(a.diagnostics, units);
    for (const auto& r : a.recorders)
        for (const Diagnostic& d : r.diagnostics)
            warnings.push_back(r.name + ": " + edrDiagnosticText(d, units));
    o["warnings"] = warnings;
    return o;
}

EdrRunResult runEdr(const EdrCase& c, UnitSystem units, const EdrAnalysisOptions& options)
{
    const EdrAnalysis a = analyseEdr(c, options);
    EdrRunResult r;
    r.json = edrAnalysisToJson(a, units);
    for (const Diagnostic& d : a.allDiagnostics())
        if (d.severity == Severity::Error)
            r.errors.push_back(d.location + ": " + edrDiagnosticText(d, units));
    return r;
}

} // namespace trajecta::core
