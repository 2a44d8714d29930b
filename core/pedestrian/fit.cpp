// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/fit.h"

#include "diagnostics/text.h"
#include "pedestrian/detail.h"
#include "pedestrian/error.h"
#include "pedestrian/rules.h"

#include <Eigen/Dense>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace trajecta::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Q returned where the model is undefined (vehicle stops before separation...): far above
/// any real fit, so the local search steps back into the domain.
constexpr double kUndefinedQ = 1e12;

/// Unit the quality function uses for a dimension: ft and s, as published.
std::string qualityUnit(Dimension d)
{
    switch (d) {
    case Dimension::Length:
        return "ft";
    case Dimension::Time:
        return "s";
    case Dimension::Speed:
        return "ft/s";
    default:
        return "";
    }
}

/// Halton point i (i >= 1) in `dims` dimensions, base = first primes: a fixed,
/// space-filling, deterministic set of starts.
double halton(int i, int base)
{
    double f = 1.0, r = 0.0;
    while (i > 0) {
        f /= base;
        r += f * (i % base);
        i /= base;
    }
    return r;
}
constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};

struct Measurement {
    double PedestrianOutputs::*member;
    double data;  // SI
    double scale; // w * (quality units per SI unit)
};
struct Limit {
    double PedestrianOutputs::*member;
    double lo, hi; // SI
    double scale;  // quality units per SI unit
};

struct Cancelled {};

/// The fit's objective on the unit cube u in [0, 1]^n (x = lo + u (hi - lo)).
class FitEngine {
public:
    FitEngine(const PedestrianFitProblem& p, const PedestrianFitOptions& o)
        : m_problem(p), m_options(o), m_fixed(detail::fixedInputs(p.type))
    {
        if (const Diagnostics problems = checkFitProblem(p); !problems.empty())
            throw detail::reconstructionError(problems.front());
        for (const FitFreeInput& f : p.free) {
            m_free.push_back(findPedestrianInputRule(f.name)->member);
            m_lo.push_back(f.lo);
            m_hi.push_back(f.hi);
        }
        for (const FitTie& t : p.ties)
            m_ties.push_back({findPedestrianInputRule(t.input)->member,
                              findPedestrianInputRule(t.source)->member, t.factor});
        for (const FitMeasurement& m : p.measured) {
            const PedestrianOutputRule& info = *findPedestrianOutputRule(m.output);
            m_meas.push_back(
                {info.member, m.valueSI, m.weight * fromSI(1.0, qualityUnit(info.dimension))});
        }
        for (const FitLimit& l : p.limits) {
            const PedestrianOutputRule& info = *findPedestrianOutputRule(l.output);
            m_limits.push_back({info.member, l.lo, l.hi, fromSI(1.0, qualityUnit(info.dimension))});
        }
        m_base = applyImpactType(p.inputs, p.type);
    }

    int n() const { return int(m_free.size()); }
    int evaluations() const { return m_evals; }
    /// The cancel flag, checked every 64 evaluations (an atomic load is cheap, not free).
    bool cancelRequested() const
    {
        return m_options.cancel && (m_evals & 63) == 0 &&
               m_options.cancel->load(std::memory_order_relaxed);
    }
    bool cancelSet() const
    {
        return m_options.cancel && m_options.cancel->load(std::memory_order_relaxed);
    }
    bool hasLimits() const { return !m_limits.empty(); }

    double toX(int k, double u) const { return m_lo[k] + u * (m_hi[k] - m_lo[k]); }

    /// Inputs for a unit-cube point (ties and impact type applied).
    PedestrianInputs inputsAt(const double* u) const
    {
        PedestrianInputs in = m_base;
        for (int k = 0; k < n(); ++k)
            in.*m_free[k] = toX(k, u[k]);
        detail::applyTies(in, m_ties);
        m_fixed.apply(in);
        return in;
    }

    /// Q at u; `violation` is the largest limit violation (quality units), 0 if none.
    double quality(const double* u, PedestrianOutputs& out, double& violation)
    {
        ++m_evals;
        if (cancelRequested())
            throw Cancelled{};
        const PedestrianInputs in = inputsAt(u);
        violation = 0.0;
        if (evaluatePedestrian(in, m_problem.type, out) != ModelStatus::Ok) {
            violation = kInf;
            return kUndefinedQ;
        }
        double q = 0.0;
        for (const Measurement& m : m_meas) {
            const double r = m.scale * (out.*m.member - m.data);
            q += r * r;
        }
        for (const Limit& l : m_limits) {
            const double v = out.*l.member;
            violation = std::max(violation, std::max(l.lo - v, v - l.hi) * l.scale);
        }
        return std::isfinite(q) ? q : kUndefinedQ;
    }
    double quality(const double* u)
    {
        PedestrianOutputs out;
        double v;
        return quality(u, out, v);
    }

    /// Weighted residuals (quality units) at u, for the Jacobian.
    bool residuals(const double* u, Eigen::VectorXd& r)
    {
        PedestrianOutputs out;
        ++m_evals;
        if (evaluatePedestrian(inputsAt(u), m_problem.type, out) != ModelStatus::Ok)
            return false;
        r.resize(Eigen::Index(m_meas.size()));
        for (std::size_t i = 0; i < m_meas.size(); ++i)
            r[Eigen::Index(i)] = m_meas[i].scale * (out.*m_meas[i].member - m_meas[i].data);
        return true;
    }

    /// Local minimisation from `u` (full vector, modified) with the coordinates in `fixed`
    /// held. BOBYQA without limits, COBYLA with limits (true constraints) or in one
    /// dimension. Returns Q at the result; `feasible` tells whether the limits hold there.
    double polish(std::vector<double>& u, const std::vector<char>& fixed, bool& feasible);

private:
    const PedestrianFitProblem& m_problem;
    const PedestrianFitOptions& m_options;
    const detail::FixedInputs& m_fixed; ///< of m_problem.type
    std::vector<double PedestrianInputs::*> m_free;
    std::vector<double> m_lo, m_hi;
    std::vector<detail::ResolvedTie> m_ties;
    std::vector<Measurement> m_meas;
    std::vector<Limit> m_limits;
    PedestrianInputs m_base;
    int m_evals = 0;
};

struct SubProblem {
    FitEngine* engine;
    std::vector<double>* full;
    const std::vector<int>* map; // sub index -> full index
    // Best feasible point seen, so that a local run that ends on a worse or infeasible
    // point (COBYLA, roundoff) still returns the best it visited.
    double bestQ = kInf;
    std::vector<double> best;
    int limitIndex = 0;
};

double subObjective(unsigned n, const double* x, double*, void* data)
{
    auto* s = static_cast<SubProblem*>(data);
    for (unsigned i = 0; i < n; ++i)
        (*s->full)[std::size_t((*s->map)[i])] = x[i];
    PedestrianOutputs out;
    double viol;
    const double q = s->engine->quality(s->full->data(), out, viol);
    if (viol <= 1e-9 && q < s->bestQ) {
        s->bestQ = q;
        s->best.assign(x, x + n);
    }
    return q;
}

/// COBYLA constraint: the largest limit violation must be <= 0.
double subConstraint(unsigned n, const double* x, double*, void* data)
{
    auto* s = static_cast<SubProblem*>(data);
    for (unsigned i = 0; i < n; ++i)
        (*s->full)[std::size_t((*s->map)[i])] = x[i];
    PedestrianOutputs out;
    double viol;
    s->engine->quality(s->full->data(), out, viol);
    return std::isfinite(viol) ? viol : 1e6;
}

double FitEngine::polish(std::vector<double>& u, const std::vector<char>& fixed, bool& feasible)
{
    std::vector<int> map;
    for (int k = 0; k < n(); ++k)
        if (!fixed[std::size_t(k)])
            map.push_back(k);
    const unsigned m = unsigned(map.size());
    std::vector<double> full = u;
    if (m == 0) {
        PedestrianOutputs out;
        double viol;
        const double q = quality(full.data(), out, viol);
        feasible = viol <= 1e-9;
        return q;
    }
    SubProblem sp{this, &full, &map, kInf, {}, 0};
    const bool constrained = hasLimits();
    const nlopt::algorithm alg = (constrained || m < 2) ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA;
    nlopt::opt opt(alg, m);
    opt.set_lower_bounds(std::vector<double>(m, 0.0));
    opt.set_upper_bounds(std::vector<double>(m, 1.0));
    opt.set_min_objective(subObjective, &sp);
    if (constrained)
        opt.add_inequality_constraint(subConstraint, &sp, 1e-9);
    opt.set_xtol_rel(m_options.xtolRel);
    opt.set_ftol_abs(1e-14);
    opt.set_maxeval(m_options.maxEvalsPerStart);
    std::vector<double> x(m), step(m);
    for (unsigned i = 0; i < m; ++i) {
        x[i] = std::clamp(u[std::size_t(map[i])], 0.0, 1.0);
        // Step towards the inside so the first simplex/model stays in the box.
        step[i] = 0.1;
    }
    opt.set_initial_step(step);
    double fmin = kInf;
    try {
        opt.optimize(x, fmin);
    } catch (const Cancelled&) {
        throw;
    } catch (const std::exception&) {
        // NLopt's C++ wrapper turns an exception thrown by the objective (our Cancelled) into
        // its own failure exception, so a cancel must be recognised here by its flag.
        if (cancelSet())
            throw Cancelled{};
        // Roundoff-limited or a failed model step: keep the best point visited.
    }
    if (sp.best.empty()) {
        // No feasible point visited: report the end point as it is.
        for (unsigned i = 0; i < m; ++i)
            u[std::size_t(map[i])] = x[i];
        PedestrianOutputs out;
        double viol;
        const double q = quality(u.data(), out, viol);
        feasible = viol <= 1e-9;
        return q;
    }
    for (unsigned i = 0; i < m; ++i)
        u[std::size_t(map[i])] = sp.best[i];
    feasible = true;
    return sp.bestQ;
}

/// A diagnostic of the fit located in the case file.
Diagnostic fitDiagnostic(const char* code, Severity s, std::string location,
                         std::vector<DiagnosticArg> args = {})
{
    return {code, s, std::move(location), std::move(args)};
}

std::string freeLocation(const std::string& name)
{
    return "/pedestrian/fit/free/" + name;
}

/// The best point of the search.
struct BestPoint {
    std::vector<double> u;
    double q = kInf;
    bool feasible = false;
};

struct Candidate {
    double q, viol;
    std::vector<double> u;
};

/// Step 1 of the search: the user's values (where inside the bounds) and a fixed Halton
/// set, sorted feasible first (by Q), then by their violation.
std::vector<Candidate> scanCandidates(FitEngine& eng, const PedestrianFitProblem& problem,
                                      const PedestrianFitOptions& options)
{
    const int n = eng.n();
    const int samples = options.samples > 0 ? options.samples : 64 * n;
    std::vector<Candidate> cands;
    cands.reserve(std::size_t(samples) + 1);
    {
        std::vector<double> u0(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) {
            const FitFreeInput& f = problem.free[std::size_t(k)];
            const double x = problem.inputs.*findPedestrianInputRule(f.name)->member;
            u0[std::size_t(k)] = std::clamp((x - f.lo) / (f.hi - f.lo), 0.0, 1.0);
        }
        PedestrianOutputs out;
        double viol;
        const double q = eng.quality(u0.data(), out, viol);
        cands.push_back({q, viol, u0});
    }
    for (int i = 1; i <= samples; ++i) {
        std::vector<double> u(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k)
            u[std::size_t(k)] = halton(i, kPrimes[k % 15]);
        PedestrianOutputs out;
        double viol;
        const double q = eng.quality(u.data(), out, viol);
        cands.push_back({q, viol, std::move(u)});
    }
    std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
        const bool fa = a.viol <= 1e-9, fb = b.viol <= 1e-9;
        if (fa != fb)
            return fa;
        return fa ? a.q < b.q : a.viol < b.viol;
    });
    return cands;
}

/// The best distinct candidates (at least 0.15 apart in the unit cube, so that the starts
/// cover different valleys of a ridge).
std::vector<const Candidate*> distinctStarts(const std::vector<Candidate>& cands, int n, int polish)
{
    std::vector<const Candidate*> starts;
    for (const Candidate& c : cands) {
        if (int(starts.size()) >= std::max(1, polish))
            break;
        bool distinct = true;
        for (const Candidate* s : starts) {
            double d2 = 0.0;
            for (int k = 0; k < n; ++k)
                d2 += (c.u[std::size_t(k)] - s->u[std::size_t(k)]) *
                      (c.u[std::size_t(k)] - s->u[std::size_t(k)]);
            if (d2 < 0.15 * 0.15)
                distinct = false;
        }
        if (distinct)
            starts.push_back(&c);
    }
    return starts;
}

/// Scan, then polish the best distinct starts locally; `best` holds the best point so far
/// when a cancel interrupts (Cancelled propagates).
template <class Report>
void scanAndPolish(FitEngine& eng, const PedestrianFitProblem& problem,
                   const PedestrianFitOptions& options, bool profiles, Report&& report,
                   BestPoint& best)
{
    const int n = eng.n();
    const std::vector<char> noneFixed(std::size_t(n), 0);
    const std::vector<Candidate> cands = scanCandidates(eng, problem, options);
    report(0.05);
    const std::vector<const Candidate*> starts = distinctStarts(cands, n, options.polish);
    const double polishShare = profiles ? 0.45 : 0.9;
    for (std::size_t s = 0; s < starts.size(); ++s) {
        std::vector<double> u = starts[s]->u;
        bool feasible;
        const double q = eng.polish(u, noneFixed, feasible);
        if ((feasible && !best.feasible) || (feasible == best.feasible && q < best.q)) {
            best.q = q;
            best.u = u;
            best.feasible = feasible;
        }
        report(0.05 + polishShare * double(s + 1) / double(starts.size()));
    }
}

void fillResiduals(const PedestrianFitProblem& problem, PedestrianFitResult& res)
{
    for (const FitMeasurement& m : problem.measured) {
        const PedestrianOutputRule& info = *findPedestrianOutputRule(m.output);
        FitResidual r;
        r.output = m.output;
        r.dimension = info.dimension;
        r.measured = m.valueSI;
        r.fitted = res.outputs.*info.member;
        r.residual = r.fitted - r.measured;
        r.weight = m.weight;
        const double wr = m.weight * fromSI(r.residual, qualityUnit(info.dimension));
        r.contribution = wr * wr;
        res.residuals.push_back(r);
    }
}

void fillParameters(const FitEngine& eng, const PedestrianFitProblem& problem,
                    const BestPoint& best, PedestrianFitResult& res)
{
    for (int k = 0; k < eng.n(); ++k) {
        const FitFreeInput& f = problem.free[std::size_t(k)];
        FitParameterResult p;
        p.name = f.name;
        p.dimension = findPedestrianInputRule(f.name)->dimension;
        p.value = eng.toX(k, best.u[std::size_t(k)]);
        p.lo = f.lo;
        p.hi = f.hi;
        p.atBound = best.u[std::size_t(k)] < 1e-6 || best.u[std::size_t(k)] > 1.0 - 1e-6;
        res.parameters.push_back(p);
    }
}

/// The Jacobian of the weighted residuals in the unit cube at `u` (central differences,
/// one-sided at a bound); false where the model fails next to the optimum.
bool residualJacobian(FitEngine& eng, const std::vector<double>& u, int nm, Eigen::MatrixXd& J)
{
    const int n = eng.n();
    J.resize(nm, n);
    for (int k = 0; k < n; ++k) {
        const double h = 1e-6;
        std::vector<double> up = u, um = u;
        double hp = h, hm = h;
        if (up[std::size_t(k)] + h > 1.0)
            hp = 0.0;
        if (um[std::size_t(k)] - h < 0.0)
            hm = 0.0;
        up[std::size_t(k)] += hp;
        um[std::size_t(k)] -= hm;
        Eigen::VectorXd rp, rm;
        if (!(eng.residuals(up.data(), rp) && eng.residuals(um.data(), rm) && hp + hm > 0.0))
            return false;
        J.col(k) = (rp - rm) / (hp + hm);
    }
    return true;
}

/// Standard errors and correlations from the pseudo-inverse of J^T J. SVD of J: directions
/// with a singular value below 1e-7 of the largest are not fixed by the data; a parameter
/// with a component along them has no finite standard error.
void covarianceFromJacobian(const Eigen::MatrixXd& J, const PedestrianFitProblem& problem,
                            PedestrianFitResult& res)
{
    const int n = int(J.cols());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::VectorXd sv = svd.singularValues();
    const Eigen::MatrixXd V = svd.matrixV();
    const double smax = sv.size() ? sv(0) : 0.0;
    const double cut = 1e-7 * smax;
    Eigen::VectorXd inv2 = Eigen::VectorXd::Zero(n);
    std::vector<int> nullDirs;
    for (int c = 0; c < n; ++c) {
        const double sc = c < sv.size() ? sv(c) : 0.0;
        if (sc > cut && sc > 0.0)
            inv2(c) = 1.0 / (sc * sc);
        else
            nullDirs.push_back(c);
    }
    const double smin = sv.size() == n ? sv(n - 1) : 0.0;
    res.conditionNumber = smin > 0.0 ? (smax / smin) * (smax / smin) : kInf;
    const Eigen::MatrixXd C = V * inv2.asDiagonal() * V.transpose();
    std::vector<char> free(std::size_t(n), 1);
    for (int k = 0; k < n; ++k)
        for (int c : nullDirs)
            if (std::abs(V(k, c)) > 1e-4)
                free[std::size_t(k)] = 0;
    bool any = false;
    for (int k = 0; k < n; ++k)
        if (free[std::size_t(k)] && C(k, k) > 0.0) {
            auto& p = res.parameters[std::size_t(k)];
            p.stdError = std::sqrt(C(k, k)) * (p.hi - p.lo);
            any = true;
        }
    if (any) {
        res.correlation.assign(std::size_t(n * n), std::numeric_limits<double>::quiet_NaN());
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (free[std::size_t(i)] && free[std::size_t(j)] && C(i, i) > 0.0 && C(j, j) > 0.0)
                    res.correlation[std::size_t(i * n + j)] =
                        C(i, j) / std::sqrt(C(i, i) * C(j, j));
    }
    if (!nullDirs.empty()) {
        std::string names;
        for (int k = 0; k < n; ++k)
            if (!free[std::size_t(k)])
                names += (names.empty() ? "" : ", ") + problem.free[std::size_t(k)].name;
        res.diagnostics.push_back(
            fitDiagnostic("pedestrian.fit.rank", Severity::Note, "/pedestrian/fit/free",
                          {DiagnosticArg::count("rank", std::size_t(n - int(nullDirs.size()))),
                           DiagnosticArg::count("count", std::size_t(n)),
                           DiagnosticArg::textArg("inputs", names)}));
    }
}

/// One parameter's profile: held on a grid over its bounds with the others re-fitted,
/// walking outwards from the optimum so each step starts from its neighbour's optimum.
/// Returns Q at each grid point (inf where not reached).
std::vector<double> profileQ(FitEngine& eng, int k, const BestPoint& best,
                             const std::vector<double>& grid, double qcut, double tolerance)
{
    const int P = int(grid.size());
    const int n = eng.n();
    std::vector<double> qs(static_cast<std::size_t>(P), kInf);
    std::vector<char> fixed(std::size_t(n), 0);
    fixed[std::size_t(k)] = 1;
    const int i0 = int(std::lround(best.u[std::size_t(k)] * (P - 1)));
    for (int dir : {-1, 1}) {
        std::vector<double> u = best.u;
        for (int i = (dir < 0 ? i0 : i0 + 1); i >= 0 && i < P; i += dir) {
            u[std::size_t(k)] = grid[std::size_t(i)];
            bool feasible;
            const double q = eng.polish(u, fixed, feasible);
            qs[std::size_t(i)] = feasible ? q : kInf;
            // Far beyond the tolerance: the profile only rises further out.
            if (qs[std::size_t(i)] > qcut + 100.0 * tolerance)
                break;
        }
    }
    return qs;
}

/// The range of the unit-cube coordinate where the profile stays below the cut,
/// interpolated at crossings; the optimum `uopt` always belongs to it.
std::pair<double, double> profileRange(const std::vector<double>& grid,
                                       const std::vector<double>& qs, double qcut, double uopt)
{
    const int P = int(grid.size());
    double plo = uopt, phi = uopt;
    for (int i = 0; i < P; ++i) {
        const std::size_t ui = std::size_t(i);
        if (!(qs[ui] <= qcut))
            continue;
        double a = grid[ui], b = grid[ui];
        if (i > 0 && !(qs[ui - 1] <= qcut) && std::isfinite(qs[ui - 1]))
            a = grid[ui] - (grid[ui] - grid[ui - 1]) * (qcut - qs[ui]) / (qs[ui - 1] - qs[ui]);
        if (i + 1 < P && !(qs[ui + 1] <= qcut) && std::isfinite(qs[ui + 1]))
            b = grid[ui] + (grid[ui + 1] - grid[ui]) * (qcut - qs[ui]) / (qs[ui + 1] - qs[ui]);
        plo = std::min(plo, a);
        phi = std::max(phi, b);
    }
    return {plo, phi};
}

/// Profiles of every parameter (Cancelled propagates).
template <class Report>
void profileParameters(FitEngine& eng, const PedestrianFitOptions& options, const BestPoint& best,
                       Report&& report, PedestrianFitResult& res)
{
    const int n = eng.n();
    const int P = options.profilePoints;
    const double qcut = best.q + options.profileTolerance;
    std::vector<double> grid(static_cast<std::size_t>(P));
    for (int i = 0; i < P; ++i)
        grid[std::size_t(i)] = double(i) / (P - 1);
    for (int k = 0; k < n; ++k) {
        const std::vector<double> qs = profileQ(eng, k, best, grid, qcut, options.profileTolerance);
        const auto [plo, phi] = profileRange(grid, qs, qcut, best.u[std::size_t(k)]);
        auto& p = res.parameters[std::size_t(k)];
        for (int i = 0; i < P; ++i) {
            p.profileX.push_back(eng.toX(k, grid[std::size_t(i)]));
            p.profileQ.push_back(qs[std::size_t(i)]);
        }
        const double qmin = *std::min_element(qs.begin(), qs.end());
        if (qmin < best.q - 1e-9 * std::max(1.0, best.q))
            res.diagnostics.push_back(fitDiagnostic(
                "pedestrian.fit.profile_below", Severity::Note, freeLocation(p.name),
                {DiagnosticArg::textArg("input", p.name), DiagnosticArg::number("q", qmin)}));
        p.profileLo = eng.toX(k, plo);
        p.profileHi = eng.toX(k, phi);
        const double frac = phi - plo;
        if (frac > options.undeterminedFraction) {
            p.determined = false;
            p.determination = fitDiagnostic(
                "pedestrian.fit.undetermined", Severity::Warning, freeLocation(p.name),
                {DiagnosticArg::textArg("input", p.name),
                 DiagnosticArg::number("tolerance", options.profileTolerance),
                 DiagnosticArg::count("percent", std::size_t(std::lround(frac * 100)))});
        }
        report(0.5 + 0.5 * double(k + 1) / n);
    }
}

/// Without profiles, parameters are flagged from their linearised standard error.
void flagFromStandardErrors(const PedestrianFitOptions& options, PedestrianFitResult& res)
{
    for (auto& p : res.parameters) {
        if (std::isfinite(p.profileLo) ||
            (std::isfinite(p.stdError) &&
             !(2.0 * p.stdError > options.undeterminedFraction * (p.hi - p.lo))))
            continue;
        p.determined = false;
        std::vector<DiagnosticArg> args{DiagnosticArg::textArg("input", p.name)};
        if (std::isfinite(p.stdError))
            args.push_back(DiagnosticArg::count(
                "percent", std::size_t(std::lround(options.undeterminedFraction * 100))));
        p.determination =
            fitDiagnostic(std::isfinite(p.stdError) ? "pedestrian.fit.poorly_determined"
                                                    : "pedestrian.fit.no_covariance",
                          Severity::Warning, freeLocation(p.name), std::move(args));
    }
}

/// The closing notes: parameters on a bound, too few measurements, the rider vault's
/// lower bound, the units of Q.
void closingNotes(const PedestrianFitProblem& problem, int n, PedestrianFitResult& res)
{
    for (const auto& p : res.parameters)
        if (p.atBound)
            res.diagnostics.push_back(fitDiagnostic("pedestrian.fit.at_bound", Severity::Note,
                                                    freeLocation(p.name),
                                                    {DiagnosticArg::textArg("input", p.name)}));
    const int nm = int(problem.measured.size());
    if (nm < n)
        res.diagnostics.push_back(fitDiagnostic("pedestrian.fit.few_measurements", Severity::Note,
                                                "/pedestrian/measured",
                                                {DiagnosticArg::count("measured", std::size_t(nm)),
                                                 DiagnosticArg::count("count", std::size_t(n))}));
    if (problem.type == ImpactType::RiderVault)
        res.diagnostics.push_back(
            fitDiagnostic("pedestrian.fit.lower_bound", Severity::Warning, "/pedestrian/fit"));
    res.diagnostics.push_back(
        fitDiagnostic("pedestrian.fit.quality_units", Severity::Note, "/pedestrian/fit"));
}

/// The deprecated text fields, from the diagnostics (SI: the fit's notes carry no quantity).
void fillLegacyText(PedestrianFitResult& res)
{
    if (res.statusDiagnostic)
        res.message = diagnosticEnglish(*res.statusDiagnostic, UnitSystem::SI);
    for (auto& p : res.parameters)
        if (p.determination)
            p.note = diagnosticEnglish(*p.determination, UnitSystem::SI);
    res.notes.clear();
    for (const Diagnostic& d : res.diagnostics)
        res.notes.push_back(diagnosticEnglish(d, UnitSystem::SI));
}

} // namespace

double defaultFitWeight(const std::string& output)
{
    const PedestrianOutputRule* o = findPedestrianOutputRule(output);
    if (!o)
        throw ReconstructionError("weights/" + output, "unknown output '" + output + "'");
    return o->fitWeight;
}

Diagnostics checkFitProblem(const PedestrianFitProblem& p)
{
    Diagnostics out;
    auto add = [&](const char* code, std::string location, std::vector<DiagnosticArg> args = {}) {
        out.push_back(fitDiagnostic(code, Severity::Error, std::move(location), std::move(args)));
    };
    if (p.free.empty())
        add("pedestrian.fit.no_free", "/pedestrian/fit/free");
    for (std::size_t i = 0; i < p.free.size(); ++i) {
        const FitFreeInput& f = p.free[i];
        const std::string loc = freeLocation(f.name);
        const PedestrianInputRule* rule = findPedestrianInputRule(f.name);
        if (!rule) {
            out.push_back(detail::unknownInput(f.name, "/pedestrian/fit/free"));
            continue;
        }
        const auto arg = DiagnosticArg::textArg("input", f.name);
        if (!(std::isfinite(f.lo) && std::isfinite(f.hi)) || !(f.lo < f.hi))
            add("pedestrian.fit.bounds", loc, {arg});
        if (inputRole(*rule, p.type) == InputRole::Fixed)
            add("pedestrian.fit.fixed_free", loc,
                {arg, DiagnosticArg::textArg("impact", impactTypeName(p.type))});
        for (std::size_t j = 0; j < i; ++j)
            if (p.free[j].name == f.name)
                add("pedestrian.fit.free_twice", loc, {arg});
    }
    for (const FitTie& t : p.ties) {
        const std::string loc = "/pedestrian/fit/tie/" + t.input;
        const auto arg = DiagnosticArg::textArg("input", t.input);
        if (t.input == t.source) {
            add("pedestrian.problem.tie_self", loc, {arg});
            continue;
        }
        for (const std::string& name : {t.input, t.source})
            if (!findPedestrianInputRule(name))
                out.push_back(detail::unknownInput(name, loc));
        for (const FitFreeInput& f : p.free)
            if (f.name == t.input)
                add("pedestrian.fit.free_and_tied", loc, {arg});
    }
    if (p.measured.empty())
        add("pedestrian.fit.no_measured", "/pedestrian/measured");
    for (const FitMeasurement& m : p.measured) {
        const std::string loc = "/pedestrian/measured/" + m.output;
        if (auto d = detail::outputProblem(m.output, p.type, loc)) {
            out.push_back(*d);
            continue;
        }
        const auto arg = DiagnosticArg::textArg("output", m.output);
        if (!std::isfinite(m.valueSI))
            add("pedestrian.fit.measured_not_finite", loc, {arg});
        if (!(m.weight >= 0.0))
            add("pedestrian.fit.weight", "/pedestrian/fit/weights/" + m.output, {arg});
    }
    for (const FitLimit& l : p.limits) {
        const std::string loc = "/pedestrian/fit/limits/" + l.output;
        if (auto d = detail::outputProblem(l.output, p.type, loc))
            out.push_back(*d);
        else if (!(l.lo <= l.hi))
            add("pedestrian.fit.limits", loc, {DiagnosticArg::textArg("output", l.output)});
    }
    return out;
}

double fitQuality(const PedestrianFitProblem& problem, const PedestrianInputs& in)
{
    PedestrianOutputs out;
    if (evaluatePedestrian(in, problem.type, out) != ModelStatus::Ok)
        return kInf;
    double q = 0.0;
    for (const FitMeasurement& m : problem.measured) {
        const auto& info = detail::outputByName(m.output, problem.type, "measured/" + m.output);
        const double r =
            m.weight * fromSI(out.*info.member - m.valueSI, qualityUnit(info.dimension));
        q += r * r;
    }
    return q;
}

PedestrianFitResult fitPedestrian(const PedestrianFitProblem& problem,
                                  const PedestrianFitOptions& options)
{
    FitEngine eng(problem, options);
    const int n = eng.n();
    PedestrianFitResult res;
    const bool profiles = options.profilePoints >= 2;
    auto report = [&](double f) {
        if (options.progress && !options.progress(std::clamp(f, 0.0, 1.0)))
            throw Cancelled{};
    };
    BestPoint best;
    best.u.assign(std::size_t(n), 0.5);
    try {
        scanAndPolish(eng, problem, options, profiles, report, best);
        res.status = PedestrianFitResult::Status::Ok;
    } catch (const Cancelled&) {
        res.status = PedestrianFitResult::Status::Cancelled;
        res.statusDiagnostic =
            fitDiagnostic("pedestrian.fit.cancelled", Severity::Warning, "/pedestrian/fit");
    }
    if (!best.feasible && res.status == PedestrianFitResult::Status::Ok) {
        res.status = PedestrianFitResult::Status::Infeasible;
        res.statusDiagnostic = fitDiagnostic(best.q >= kUndefinedQ ? "pedestrian.fit.undefined"
                                                                   : "pedestrian.fit.infeasible",
                                             Severity::Warning, "/pedestrian/fit");
    }
    res.Q = best.q;
    res.limitsSatisfied = best.feasible;
    res.inputs = eng.inputsAt(best.u.data());
    evaluatePedestrian(res.inputs, problem.type, res.outputs);
    fillResiduals(problem, res);
    fillParameters(eng, problem, best, res);
    if (res.status != PedestrianFitResult::Status::Cancelled && best.q < kUndefinedQ) {
        Eigen::MatrixXd J;
        if (residualJacobian(eng, best.u, int(problem.measured.size()), J))
            covarianceFromJacobian(J, problem, res);
    }
    if (profiles && res.status == PedestrianFitResult::Status::Ok) {
        try {
            profileParameters(eng, options, best, report, res);
        } catch (const Cancelled&) {
            res.status = PedestrianFitResult::Status::Cancelled;
            res.statusDiagnostic = fitDiagnostic("pedestrian.fit.profile_cancelled",
                                                 Severity::Warning, "/pedestrian/fit");
        }
    }
    if (!profiles || res.status != PedestrianFitResult::Status::Ok)
        flagFromStandardErrors(options, res);
    closingNotes(problem, n, res);
    fillLegacyText(res);
    res.evaluations = eng.evaluations();
    if (options.progress && res.status != PedestrianFitResult::Status::Cancelled)
        options.progress(1.0);
    return res;
}

} // namespace trajecta::core
