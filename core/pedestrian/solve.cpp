// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/solve.h"

#include "diagnostics/text.h"
#include "pedestrian/detail.h"
#include "pedestrian/error.h"
#include "pedestrian/rules.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace trajecta::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Brent's method (R. P. Brent, "Algorithms for Minimization without Derivatives", 1973,
/// ch. 4) on [a, b] with f(a) f(b) <= 0. f returns false where undefined; the caller
/// guarantees the whole interval is defined.
template <class F>
bool brent(F&& f, double a, double fa, double b, double fb, double& root) noexcept
{
    if (fa == 0.0) {
        root = a;
        return true;
    }
    if (fb == 0.0) {
        root = b;
        return true;
    }
    if ((fa > 0.0) == (fb > 0.0))
        return false;
    double c = a, fc = fa, d = b - a, e = d;
    for (int iter = 0; iter < 200; ++iter) {
        if ((fb > 0.0) == (fc > 0.0)) {
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (std::abs(fc) < std::abs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 1e-14;
        const double m = 0.5 * (c - b);
        if (std::abs(m) <= tol || fb == 0.0) {
            root = b;
            return true;
        }
        if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
            double p, q, r;
            const double s = fb / fa;
            if (a == c) {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                q = fa / fc;
                r = fb / fc;
                p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
                q = (q - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0)
                q = -q;
            else
                p = -p;
            if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        if (!f(b, fb))
            return false;
    }
    root = b;
    return true;
}

std::string statusReason(ModelStatus s)
{
    switch (s) {
    case ModelStatus::Ok:
        return "";
    case ModelStatus::StopsBeforeSeparation:
        return "the vehicle stops before separation";
    case ModelStatus::NeverStops:
        return "the pedestrian never stops";
    case ModelStatus::NoVehicleStop:
        return "the vehicle never stops";
    case ModelStatus::BadInput:
        return "the inputs are outside the model's domain";
    }
    return "";
}

} // namespace

double minimumSeparationSpeed(const PedestrianInputs& in) noexcept
{
    const double v2 = 2.0 * in.a0 * in.g * in.s0;
    return v2 > 0.0 ? std::sqrt(v2) : 0.0;
}

std::pair<double, double> defaultSolveBracket(const std::string& unknown)
{
    const PedestrianInputRule* r = findPedestrianInputRule(unknown);
    if (!r || !r->solveBracket)
        throw ReconstructionError("unknown", "input '" + unknown +
                                                 "' has no default search range: give a bracket");
    return *r->solveBracket;
}

Diagnostics checkSolveProblem(const PedestrianSolveProblem& p)
{
    Diagnostics out;
    const auto unknown = DiagnosticArg::textArg("unknown", p.unknown);
    auto add = [&](const char* code, const char* where, std::vector<DiagnosticArg> args) {
        out.push_back(
            {code, Severity::Error, std::string("/pedestrian/solve/") + where, std::move(args)});
    };
    const PedestrianInputRule* rule = findPedestrianInputRule(p.unknown);
    if (!rule)
        out.push_back(detail::unknownInput(p.unknown, "/pedestrian/solve/unknown"));
    else if (inputRole(*rule, p.type) == InputRole::Fixed)
        add("pedestrian.solve.fixed_unknown", "unknown",
            {unknown, DiagnosticArg::textArg("impact", impactTypeName(p.type))});
    if (auto d = detail::outputProblem(p.target, p.type, "/pedestrian/solve/target"))
        out.push_back(*d);
    else if (!std::isfinite(p.targetSI))
        add("pedestrian.solve.target_not_finite", "target", {});
    if (rule && !p.bracket && !rule->solveBracket)
        add("pedestrian.solve.no_bracket", "unknown", {unknown});
    if (p.bracket && (!(std::isfinite(p.bracket->first) && std::isfinite(p.bracket->second)) ||
                      !(p.bracket->first < p.bracket->second)))
        add("pedestrian.solve.bracket", "bracket", {unknown});
    for (const auto& [input, source] : p.ties) {
        const std::string loc = "/pedestrian/fit/tie/" + input;
        if (input == source)
            out.push_back({"pedestrian.problem.tie_self",
                           Severity::Error,
                           loc,
                           {DiagnosticArg::textArg("input", input)}});
        else
            for (const std::string& name : {input, source})
                if (!findPedestrianInputRule(name))
                    out.push_back(detail::unknownInput(name, loc));
    }
    return out;
}

bool solveMonotone(PedestrianInputs& in, ImpactType type, double PedestrianInputs::*unknown,
                   double PedestrianOutputs::*output, double target, double lo, double hi,
                   double& root, PedestrianOutputs& out, bool a2FollowsA0) noexcept
{
    const SolveTie a2{&PedestrianInputs::a2, &PedestrianInputs::a0, 1.0};
    return solveMonotone(in, type, unknown, output, target, lo, hi, root, out,
                         a2FollowsA0 ? std::span<const SolveTie>(&a2, 1)
                                     : std::span<const SolveTie>());
}

bool solveMonotone(PedestrianInputs& in, ImpactType type, double PedestrianInputs::*unknown,
                   double PedestrianOutputs::*output, double target, double lo, double hi,
                   double& root, PedestrianOutputs& out, std::span<const SolveTie> ties) noexcept
{
    const detail::FixedInputs& fixed = detail::fixedInputs(type);
    detail::ModelAngles angles;
    auto f = [&](double x, double& fx) {
        in.*unknown = x;
        for (const SolveTie& t : ties)
            in.*t.input = t.factor * (in.*t.source);
        fixed.apply(in);
        angles.update(in);
        if (detail::evaluatePedestrian(in, type, angles, out) != ModelStatus::Ok)
            return false;
        fx = out.*output - target;
        return true;
    };
    if (unknown == &PedestrianInputs::vc0 && type != ImpactType::RiderVault)
        lo = std::max(lo, minimumSeparationSpeed(in));
    if (!(lo < hi))
        return false;
    double flo, fhi;
    if (!f(lo, flo) || !f(hi, fhi))
        return false;
    if (!brent(f, lo, flo, hi, fhi, root))
        return false;
    double fr;
    return f(root, fr);
}

namespace {

/// The solve's working state: the problem resolved to members and its evaluator.
struct SolveWork {
    const PedestrianSolveProblem& problem;
    const PedestrianInputRule& unk;
    const PedestrianOutputRule& tgt;
    std::vector<detail::ResolvedTie> ties;
    const detail::FixedInputs& fixed; ///< of problem.type
    PedestrianInputs work;
    PedestrianOutputs out;
    ModelStatus lastStatus = ModelStatus::Ok;
    detail::ModelAngles angles;

    /// The target's residual at unknown = x; false where the model is undefined.
    bool eval(double x, double& fx)
    {
        work.*unk.member = x;
        detail::applyTies(work, ties);
        fixed.apply(work);
        angles.update(work);
        lastStatus = detail::evaluatePedestrian(work, problem.type, angles, out);
        if (lastStatus != ModelStatus::Ok)
            return false;
        fx = out.*tgt.member - problem.targetSI;
        return std::isfinite(fx);
    }
    DiagnosticArg unknownValue(const char* name, double si) const
    {
        return DiagnosticArg::quantity(name, si, unk.dimension);
    }
    DiagnosticArg targetValue(const char* name, double si) const
    {
        return DiagnosticArg::quantity(name, si, tgt.dimension);
    }
};

Diagnostic solveDiagnostic(const char* code, Severity s, std::vector<DiagnosticArg> args)
{
    return {code, s, "/pedestrian/solve", std::move(args)};
}

/// Clips [lo, hi] to the unknown's physical limits (fp > 0, h >= 0, ...); false when
/// nothing is left (the result is then Infeasible).
bool clipToPhysical(const SolveWork& w, double& lo, double& hi, PedestrianSolveResult& res)
{
    const ValueRange& lim = w.unk.physical;
    if (!(lo < lim.lo || hi > lim.hi || (lim.loOpen && lo <= lim.lo) ||
          (lim.hiOpen && hi >= lim.hi)))
        return true;
    const auto unknown = DiagnosticArg::textArg("unknown", w.problem.unknown);
    res.diagnostics.push_back(
        solveDiagnostic("pedestrian.solve.clipped", Severity::Note,
                        {w.unknownValue("lo", lo), w.unknownValue("hi", hi), unknown}));
    const double nlo = std::max(lo, lim.lo), nhi = std::min(hi, lim.hi);
    lo = nlo;
    hi = nhi;
    if (lim.loOpen && lo <= lim.lo)
        lo = lim.lo + 1e-9 * std::max(1.0, std::abs(hi - lo));
    if (lim.hiOpen && hi >= lim.hi)
        hi = lim.hi - 1e-9 * std::max(1.0, std::abs(hi - lo));
    if (lo < hi)
        return true;
    res.status = PedestrianSolveResult::Status::Infeasible;
    res.statusDiagnostic =
        solveDiagnostic("pedestrian.solve.outside_physical", Severity::Warning, {unknown});
    return false;
}

/// The other inputs must be valid (a negative height is an error in the case, not an
/// infeasible bracket): checked once with the unknown inside its bracket. Whether the
/// vehicle reaches separation depends on the unknown, and is the scan's business.
void checkOtherInputs(const SolveWork& w, double lo, double hi)
{
    PedestrianInputs check = w.work;
    check.*w.unk.member = 0.5 * (lo + hi);
    detail::applyTies(check, w.ties);
    for (const Diagnostic& e :
         pedestrianInputErrors(applyImpactType(check, w.problem.type), w.problem.type)) {
        const DiagnosticArg* input = e.arg("input");
        if (e.code != "pedestrian.model.stops_before_separation" &&
            !(input && input->text == w.problem.unknown))
            throw ModelError(e);
    }
}

/// vc0 below sqrt(2 a0 g s0) never reaches separation: the bracket is cut there exactly.
/// False when nothing is left.
bool cutAtSeparation(const SolveWork& w, double& lo, double hi, PedestrianSolveResult& res)
{
    if (w.problem.unknown != "vc0" || w.problem.type == ImpactType::RiderVault)
        return true;
    const double vmin = minimumSeparationSpeed(w.work);
    if (!(lo < vmin))
        return true;
    if (hi <= vmin) {
        res.status = PedestrianSolveResult::Status::Infeasible;
        res.statusDiagnostic = solveDiagnostic(
            "pedestrian.solve.below_separation", Severity::Warning,
            {w.unknownValue("lo", lo), w.unknownValue("hi", hi), w.unknownValue("minimum", vmin)});
        res.bracketUsed = {lo, hi};
        return false;
    }
    res.diagnostics.push_back(solveDiagnostic(
        "pedestrian.solve.restricted_separation", Severity::Note,
        {w.unknownValue("lo", lo), w.unknownValue("hi", hi), w.unknownValue("minimum", vmin)}));
    lo = vmin;
    return true;
}

struct Segment {
    double a, b;
    int i0, i1; // grid indices inside
};

/// Scans the bracket: every grid point is evaluated; undefined points split it into
/// feasible segments, whose ends are refined by bisection. `reason` is why the first
/// undefined point is undefined.
std::vector<Segment> feasibleSegments(SolveWork& w, double lo, double hi, std::vector<double>& xs,
                                      std::string& reason)
{
    const int n = std::max(w.problem.gridPoints, 10);
    xs.assign(std::size_t(n + 1), 0.0);
    std::vector<double> fs(std::size_t(n + 1));
    std::vector<char> ok(std::size_t(n + 1));
    for (int i = 0; i <= n; ++i) {
        xs[i] = lo + (hi - lo) * i / n;
        ok[i] = w.eval(xs[i], fs[i]);
        if (!ok[i] && reason.empty())
            reason = statusReason(w.lastStatus);
    }
    auto refineEdge = [&](double good, double bad) {
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (good + bad);
            double fm;
            if (w.eval(mid, fm))
                good = mid;
            else
                bad = mid;
        }
        return good;
    };
    std::vector<Segment> segments;
    for (int i = 0; i <= n;) {
        if (!ok[i]) {
            ++i;
            continue;
        }
        int j = i;
        while (j + 1 <= n && ok[j + 1])
            ++j;
        const double a = i > 0 ? refineEdge(xs[i], xs[i - 1]) : xs[i];
        const double b = j < n ? refineEdge(xs[j], xs[j + 1]) : xs[j];
        segments.push_back({a, b, i, j});
        i = j + 1;
    }
    return segments;
}

/// Sign changes inside each feasible segment, each refined by Brent; the range of the
/// target over the points seen goes to res.targetMin/Max.
std::vector<double> findRoots(SolveWork& w, const std::vector<Segment>& segments,
                              const std::vector<double>& xs, PedestrianSolveResult& res)
{
    auto eval = [&w](double x, double& fx) { return w.eval(x, fx); };
    const double targetSI = w.problem.targetSI;
    std::vector<double> roots;
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (const Segment& s : segments) {
        std::vector<double> sx, sf;
        auto push = [&](double x) {
            double fx;
            if (eval(x, fx)) {
                sx.push_back(x);
                sf.push_back(fx);
                tmin = std::min(tmin, fx + targetSI);
                tmax = std::max(tmax, fx + targetSI);
            }
        };
        if (s.a < xs[s.i0])
            push(s.a);
        for (int i = s.i0; i <= s.i1; ++i)
            push(xs[i]);
        if (s.b > xs[s.i1])
            push(s.b);
        for (std::size_t k = 0; k < sx.size(); ++k) {
            if (sf[k] == 0.0) {
                roots.push_back(sx[k]);
                continue;
            }
            if (k + 1 < sx.size() && sf[k + 1] != 0.0 && (sf[k] > 0.0) != (sf[k + 1] > 0.0)) {
                double r;
                if (brent(eval, sx[k], sf[k], sx[k + 1], sf[k + 1], r))
                    roots.push_back(r);
            }
        }
    }
    res.targetMin = tmin;
    res.targetMax = tmax;
    return roots;
}

/// The status from the roots found: one is the solution, none or several are reported.
void finishWithRoots(SolveWork& w, const std::vector<double>& roots, PedestrianSolveResult& res)
{
    res.roots = roots;
    const auto unknown = DiagnosticArg::textArg("unknown", w.problem.unknown);
    const auto target = DiagnosticArg::textArg("target", w.problem.target);
    const auto value = w.targetValue("value", w.problem.targetSI);
    if (roots.empty()) {
        res.status = PedestrianSolveResult::Status::NoRoot;
        res.statusDiagnostic = solveDiagnostic(
            "pedestrian.solve.no_root", Severity::Warning,
            {unknown, w.unknownValue("lo", res.bracketUsed.first),
             w.unknownValue("hi", res.bracketUsed.second), target, value,
             w.targetValue("min", res.targetMin), w.targetValue("max", res.targetMax)});
        return;
    }
    if (roots.size() > 1) {
        res.status = PedestrianSolveResult::Status::MultipleRoots;
        res.statusDiagnostic = solveDiagnostic(
            "pedestrian.solve.multiple_roots", Severity::Warning,
            {DiagnosticArg::count("count", roots.size()), unknown, target, value,
             w.unknownValue("first", roots.front()), w.unknownValue("last", roots.back())});
        return;
    }
    double fr;
    w.eval(roots.front(), fr);
    res.status = PedestrianSolveResult::Status::Ok;
    res.value = roots.front();
    res.inputs = w.work;
    res.outputs = w.out;
}

/// The solve itself, diagnostics only (solvePedestrian adds the deprecated text).
PedestrianSolveResult solveInBracket(SolveWork& w, double lo, double hi)
{
    PedestrianSolveResult res;
    if (!clipToPhysical(w, lo, hi, res))
        return res;
    checkOtherInputs(w, lo, hi);
    if (!cutAtSeparation(w, lo, hi, res))
        return res;
    std::vector<double> xs;
    std::string reason;
    const std::vector<Segment> segments = feasibleSegments(w, lo, hi, xs, reason);
    const auto unknown = DiagnosticArg::textArg("unknown", w.problem.unknown);
    if (segments.empty()) {
        res.status = PedestrianSolveResult::Status::Infeasible;
        res.statusDiagnostic =
            solveDiagnostic("pedestrian.solve.infeasible", Severity::Warning,
                            {unknown, w.unknownValue("lo", lo), w.unknownValue("hi", hi),
                             DiagnosticArg::textArg("reason", reason)});
        res.bracketUsed = {lo, hi};
        return res;
    }
    if (segments.size() > 1 || segments.front().a > lo || segments.back().b < hi)
        res.diagnostics.push_back(solveDiagnostic(
            segments.size() > 1 ? "pedestrian.solve.feasible_parts"
                                : "pedestrian.solve.feasible_part",
            Severity::Note,
            {DiagnosticArg::count("count", segments.size()),
             w.unknownValue("lo", segments.front().a), w.unknownValue("hi", segments.back().b),
             DiagnosticArg::textArg("reason", reason)}));
    res.bracketUsed = {segments.front().a, segments.back().b};
    finishWithRoots(w, findRoots(w, segments, xs, res), res);
    return res;
}

} // namespace

PedestrianSolveResult solvePedestrian(const PedestrianSolveProblem& problem)
{
    if (const Diagnostics problems = checkSolveProblem(problem); !problems.empty())
        throw detail::reconstructionError(problems.front());
    SolveWork w{problem,
                *findPedestrianInputRule(problem.unknown),
                *findPedestrianOutputRule(problem.target),
                detail::resolveTies(problem.ties, "tie"),
                detail::fixedInputs(problem.type),
                applyImpactType(problem.inputs, problem.type),
                {},
                ModelStatus::Ok,
                {}};
    const auto [lo, hi] = problem.bracket ? *problem.bracket : *w.unk.solveBracket;
    PedestrianSolveResult res = solveInBracket(w, lo, hi);
    if (res.statusDiagnostic)
        res.message = diagnosticEnglish(*res.statusDiagnostic, problem.units);
    for (const Diagnostic& d : res.diagnostics)
        res.notes.push_back(diagnosticEnglish(d, problem.units));
    return res;
}

PointOfImpactResult pointOfImpact(const PedestrianInputs& in, ImpactType type,
                                  double pedestrianRest)
{
    PointOfImpactResult r;
    r.outputs = evaluatePedestrianChecked(in, type);
    r.sp = r.outputs.sp;
    r.sc = r.outputs.sc;
    r.pedestrianRest = pedestrianRest;
    r.impact = pedestrianRest - r.sp;
    r.vehicleRest = r.impact + r.sc;
    return r;
}

double momentumDeltaV(double v, double m, double mp) noexcept
{
    return v * mp / (m + mp);
}

DeltaVCheck checkDeltaV(double v, double m, double mp, double recorded) noexcept
{
    DeltaVCheck c;
    c.implied = momentumDeltaV(v, m, mp);
    c.recorded = recorded;
    c.difference = c.implied - recorded;
    c.relative = recorded != 0.0 ? c.difference / recorded : kNaN;
    return c;
}

double skidToImpactSpeed(double vImpact, double f, double L, double g)
{
    if (!(vImpact >= 0.0))
        throw ReconstructionError("v", "the impact speed must not be negative");
    if (!(f >= 0.0))
        throw ReconstructionError("f", "the skid drag factor f must not be negative");
    if (!(L >= 0.0))
        throw ReconstructionError("L", "the skid length L must not be negative");
    if (!(g > 0.0))
        throw ReconstructionError("g", "gravity g must be positive");
    return std::sqrt(vImpact * vImpact + 2.0 * f * g * L);
}

} // namespace trajecta::core
