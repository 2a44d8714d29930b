// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/uncertainty.h"

#include "pedestrian/detail.h"
#include "pedestrian/error.h"
#include "pedestrian/rules.h"
#include "pedestrian/solve.h"
#include "stats/percentile.h"
#include "stats/random.h"
#include "stats/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

namespace trajecta::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxSamples = 10'000'000;

/// Why a sample has no value (index into kReasons).
enum Reason : unsigned char {
    None,
    StopsBeforeSeparation,
    NeverStops,
    NoVehicleStop,
    BadInput,
    NoRoot,
    Truncated,
    ReasonCount
};
const char* const kReasons[ReasonCount] = {
    "",
    "vehicle stops before separation",
    "pedestrian never stops",
    "vehicle never stops",
    "inputs outside the model's domain",
    "target not reached inside the bracket",
    "no draw inside the physical limits",
};

Reason reasonOf(ModelStatus s)
{
    switch (s) {
    case ModelStatus::Ok:
        return None;
    case ModelStatus::StopsBeforeSeparation:
        return StopsBeforeSeparation;
    case ModelStatus::NeverStops:
        return NeverStops;
    case ModelStatus::NoVehicleStop:
        return NoVehicleStop;
    case ModelStatus::BadInput:
        return BadInput;
    }
    return BadInput;
}

struct SampledInput {
    std::string name;
    double PedestrianInputs::*member; // nullptr: the solve target
    const UncertainQuantity* q;
    PhysicalLimits limits;
    Sampler sampler; // the shared distribution of q truncated to the limits (stats/sampling.h)
};

/// The quantity's evaluator, resolved once.
class Evaluator {
public:
    explicit Evaluator(const PedestrianUncertaintyProblem& p)
        : m_problem(p), m_fixed(detail::fixedInputs(p.type))
    {
        m_ties = detail::resolveTies(p.ties, "tie");
        const UncertaintyTarget& t = p.quantity;
        if (t.solve) {
            const auto& unk = detail::inputByName(t.unknown, "unknown");
            const auto& tgt = detail::outputByName(t.target, p.type, "target");
            m_unknown = unk.member;
            m_output = tgt.member;
            m_dimension = unk.dimension;
            m_name = t.unknown;
            m_bracket = t.bracket ? *t.bracket : defaultSolveBracket(t.unknown);
            if (!(m_bracket.first < m_bracket.second))
                throw ReconstructionError("bracket",
                                          "the bracket of '" + t.unknown + "' must have lo < hi");
            // Every tie follows the unknown during the root search, as in solvePedestrian.
            for (const detail::ResolvedTie& tie : m_ties)
                m_solveTies.push_back({tie.input, tie.source, tie.factor});
        } else {
            const auto& out = detail::outputByName(t.output, p.type, "output");
            m_output = out.member;
            m_dimension = out.dimension;
            m_name = t.output;
        }
    }
    const std::string& name() const { return m_name; }
    Dimension dimension() const { return m_dimension; }
    bool solve() const { return m_problem.quantity.solve; }

    /// Value for sampled inputs (ties not yet applied). No allocation.
    Reason operator()(PedestrianInputs in, double target, double& value) const noexcept
    {
        detail::applyTies(in, m_ties);
        m_fixed.apply(in);
        PedestrianOutputs out;
        if (!solve()) {
            const ModelStatus s = evaluatePedestrian(in, m_problem.type, out);
            if (s != ModelStatus::Ok)
                return reasonOf(s);
            value = out.*m_output;
            return None;
        }
        double root;
        if (!solveMonotone(in, m_problem.type, m_unknown, m_output, target, m_bracket.first,
                           m_bracket.second, root, out, std::span<const SolveTie>(m_solveTies)))
            return NoRoot;
        value = root;
        return None;
    }

    /// Best estimate, robustly (the full solve with its multiple-root detection).
    double best(const PedestrianInputs& base, double target, std::string& note) const
    {
        if (!solve()) {
            PedestrianInputs in = base;
            detail::applyTies(in, m_ties);
            const PedestrianOutputs out = evaluatePedestrianChecked(in, m_problem.type);
            return out.*m_output;
        }
        PedestrianSolveProblem sp;
        sp.type = m_problem.type;
        sp.inputs = base;
        sp.unknown = m_problem.quantity.unknown;
        sp.target = m_problem.quantity.target;
        sp.targetSI = target;
        sp.bracket = m_bracket;
        sp.ties = m_problem.ties;
        const PedestrianSolveResult r = solvePedestrian(sp);
        if (r.status != PedestrianSolveResult::Status::Ok) {
            note = r.message;
            return kNaN;
        }
        return r.value;
    }

private:
    const PedestrianUncertaintyProblem& m_problem;
    const detail::FixedInputs& m_fixed; ///< of m_problem.type
    std::vector<detail::ResolvedTie> m_ties;
    double PedestrianInputs::*m_unknown = nullptr;
    double PedestrianOutputs::*m_output = nullptr;
    Dimension m_dimension = Dimension::None;
    std::string m_name;
    std::pair<double, double> m_bracket{0.0, 0.0};
    std::vector<SolveTie> m_solveTies;
};

/// True when `name` takes its value from another input by a tie (mu = fp).
bool isTied(const PedestrianUncertaintyProblem& p, const std::string& name)
{
    return std::any_of(p.ties.begin(), p.ties.end(),
                       [&](const auto& t) { return t.first == name; });
}

std::vector<SampledInput> sampledInputs(const PedestrianUncertaintyProblem& p, int maxRedraws)
{
    std::vector<SampledInput> r;
    const auto add = [&](const std::string& name, double PedestrianInputs::*member,
                         const UncertainQuantity& q, PhysicalLimits lim) {
        r.push_back({name, member, &q, lim, Sampler(SampledValue::from(q, lim), maxRedraws)});
    };
    for (const auto& [name, q] : p.uncertain) {
        const auto& info = detail::inputByName(name, "inputs/" + name);
        if (p.quantity.solve && name == p.quantity.unknown)
            continue; // solved for: its distribution does not enter
        if (isTied(p, name))
            continue; // follows its tie's source in every sample: its own spread does not enter
        if (q.uncertain())
            add(name, info.member, q, physicalLimits(name));
    }
    if (p.quantity.solve && p.quantity.targetValue.uncertain()) {
        PhysicalLimits lim;
        const PedestrianOutputInfo* o = findPedestrianOutput(p.quantity.target);
        if (o && p.quantity.target != "d" &&
            (o->dimension == Dimension::Length || o->dimension == Dimension::Time))
            lim.lo = 0.0;
        add(p.quantity.target, nullptr, p.quantity.targetValue, lim);
    }
    return r;
}

/// Notes on uncertain inputs a tie overrides (their spread does not enter).
std::vector<std::string> tiedNotes(const PedestrianUncertaintyProblem& p)
{
    std::vector<std::string> notes;
    for (const auto& [input, source] : p.ties)
        if (auto it = p.uncertain.find(input); it != p.uncertain.end() && it->second.uncertain())
            notes.push_back(input + " = " + source + " (tie): the uncertainty given for " + input +
                            " does not enter; it follows " + source + " in every evaluation");
    return notes;
}

/// Percentile with a distribution-free 95 % confidence interval: the number of samples
/// below the true p-quantile is binomial(n, p), so the order statistics at
/// n p -+ 1.96 sqrt(n p (1 - p)) bracket it with about 95 % probability.
// The 0-based ranks of the interval's ends among n values (n >= 1).
std::pair<std::size_t, std::size_t> confidenceRanks(std::size_t count, double p)
{
    const double n = double(count);
    const double half = 1.96 * std::sqrt(n * p * (1.0 - p));
    const double lo = std::floor(n * p - half) - 1.0, hi = std::ceil(n * p + half) - 1.0;
    return {std::size_t(std::clamp(lo, 0.0, n - 1.0)), std::size_t(std::clamp(hi, 0.0, n - 1.0))};
}

// `s` holds at least the order statistics percentile() reads at their ranks (sorted, or
// placed there by selectOrderStatistics).
Percentile percentile(const std::vector<double>& s, double p)
{
    Percentile r;
    r.p = p;
    if (s.empty())
        return r;
    r.value = s[percentileRank(p, s.size())]; // the shared rule (stats/percentile.h)
    const auto [lo, hi] = confidenceRanks(s.size(), p);
    r.ciLow = s[lo];
    r.ciHigh = s[hi];
    return r;
}

constexpr double kSummaryPercentiles[3] = {0.05, 0.50, 0.95};

// Reorders `values` so that each of the summary's order statistics (extremes, percentiles
// and their intervals' ends) sits at its rank, as after a sort: nth_element for each rank
// in turn on what lies above the last, about a linear pass each instead of the sort's
// log2(n) passes. The values at those ranks are the sorted ones exactly.
void selectOrderStatistics(std::vector<double>& values)
{
    const std::size_t n = values.size();
    std::vector<std::size_t> ranks{0, n - 1};
    for (double p : kSummaryPercentiles) {
        const auto [lo, hi] = confidenceRanks(n, p);
        ranks.insert(ranks.end(), {percentileRank(p, n), lo, hi});
    }
    std::sort(ranks.begin(), ranks.end());
    ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
    auto from = values.begin();
    for (std::size_t k : ranks) {
        const auto at = values.begin() + static_cast<std::ptrdiff_t>(k);
        std::nth_element(from, at, values.end());
        from = at + 1;
    }
}

} // namespace

PhysicalLimits physicalLimits(const std::string& input)
{
    // The rule table's physical limits (pedestrian/rules.h); none for an unknown name.
    PhysicalLimits l;
    if (const PedestrianInputRule* r = findPedestrianInputRule(input))
        l = {r->physical.lo, r->physical.hi, r->physical.loOpen, r->physical.hiOpen};
    return l;
}

TornadoResult pedestrianTornado(const PedestrianUncertaintyProblem& problem)
{
    const Evaluator eval(problem);
    const auto inputs = sampledInputs(problem, kMaxRedraws);
    TornadoResult res;
    res.quantity = eval.name();
    res.dimension = eval.dimension();
    const double target = problem.quantity.targetValue.si();
    std::string note;
    res.best = eval.best(problem.inputs, target, note);
    if (!note.empty())
        res.notes.push_back("best estimate: " + note);
    for (const SampledInput& s : inputs) {
        TornadoRow row;
        row.input = s.name;
        row.inputDimension = s.member ? detail::inputByName(s.name, "inputs").dimension
                                      : findPedestrianOutput(s.name)->dimension;
        row.inputLow = s.q->lowerSI();
        row.inputHigh = s.q->upperSI();
        auto at = [&](double v, double& result) {
            if (!s.limits.contains(v)) {
                // A normal's mean - 2 sd can cross a physical limit: use the limit's inside.
                row.note = "end outside the physical range of " + s.name + "; not evaluated";
                return;
            }
            PedestrianInputs in = problem.inputs;
            double t = target;
            if (s.member)
                in.*s.member = v;
            else
                t = v;
            std::string n;
            try {
                result = eval.best(in, t, n);
            } catch (const ModelError& e) {
                n = e.what();
            }
            if (!n.empty())
                row.note = n;
        };
        at(row.inputLow, row.atLow);
        at(row.inputHigh, row.atHigh);
        row.swing = std::isfinite(row.atLow) && std::isfinite(row.atHigh)
                        ? std::abs(row.atHigh - row.atLow)
                        : 0.0;
        res.rows.push_back(row);
    }
    std::stable_sort(res.rows.begin(), res.rows.end(),
                     [](const TornadoRow& a, const TornadoRow& b) { return a.swing > b.swing; });
    res.notes.push_back("one input at a time at the ends of its uncertainty (uniform: the "
                        "support; normal: mean -+ 2 sd), all others at their best estimates");
    for (std::string& n : tiedNotes(problem))
        res.notes.push_back(std::move(n));
    return res;
}

namespace {

/// The per-sample results of a run, by sample index (so independent of the threads).
struct SampleRun {
    std::vector<double> values;
    std::vector<unsigned char> reasons;
    std::vector<std::vector<std::size_t>> redraws; // per thread, per input
    bool stopped = false;
};

/// Samples [begin, end) of chunk `c` from the shared generator's stream (seed, c): every
/// sampled input drawn from its truncated distribution, the ties and the impact type applied
/// by the evaluator, then the quantity.
void drawChunk(const PedestrianUncertaintyProblem& problem, const Evaluator& eval,
               const std::vector<SampledInput>& inputs, std::uint64_t seed, std::size_t c,
               std::size_t begin, std::size_t end, SampleRun& run,
               std::vector<std::size_t>& redraws)
{
    RandomStream rng(seed, c);
    const double target = problem.quantity.targetValue.si();
    for (std::size_t i = begin; i < end; ++i) {
        PedestrianInputs in = problem.inputs;
        double tv = target;
        bool rejected = false;
        for (std::size_t k = 0; k < inputs.size(); ++k) {
            const SampledInput& s = inputs[k];
            const double v = s.sampler(rng, redraws[k], rejected);
            if (s.member)
                in.*s.member = v;
            else
                tv = v;
        }
        if (rejected) {
            run.reasons[i] = Truncated;
            continue;
        }
        double value = kNaN;
        const Reason r = eval(in, tv, value);
        run.reasons[i] = r;
        if (r == None)
            run.values[i] = value;
    }
}

/// Runs every chunk on `threads` threads; the caller's thread reports progress.
SampleRun runSamples(const PedestrianUncertaintyProblem& problem, const Evaluator& eval,
                     const std::vector<SampledInput>& inputs, const MonteCarloOptions& options,
                     unsigned threads, std::size_t chunk)
{
    const std::size_t N = options.samples;
    const std::size_t chunks = (N + chunk - 1) / chunk;
    SampleRun run;
    run.values.assign(N, kNaN);
    run.reasons.assign(N, None);
    run.redraws.assign(threads, std::vector<std::size_t>(inputs.size(), 0));
    std::atomic<std::size_t> nextChunk{0}, doneChunks{0};
    std::atomic<bool> stop{false};
    auto work = [&](unsigned t, bool caller) {
        for (;;) {
            if (stop.load(std::memory_order_relaxed) ||
                (options.cancel && options.cancel->load(std::memory_order_relaxed))) {
                stop = true;
                return;
            }
            const std::size_t c = nextChunk.fetch_add(1);
            if (c >= chunks)
                return;
            drawChunk(problem, eval, inputs, options.seed, c, c * chunk,
                      std::min(N, (c + 1) * chunk), run, run.redraws[t]);
            const std::size_t done = doneChunks.fetch_add(1) + 1;
            if (caller && options.progress && !options.progress(double(done) / double(chunks)))
                stop = true;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work, t, false);
    work(0, true);
    for (auto& th : pool)
        th.join();
    run.stopped = stop;
    return run;
}

/// Counts of redraws and of samples without a value; returns the valid values in sample
/// order.
std::vector<double> tally(const SampleRun& run, const std::vector<SampledInput>& inputs,
                          MonteCarloResult& res)
{
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        std::size_t total = 0;
        for (const auto& perThread : run.redraws)
            total += perThread[k];
        if (total) {
            res.redrawsByInput[inputs[k].name] = total;
            res.redraws += total;
        }
    }
    std::vector<double> valid;
    valid.reserve(run.values.size());
    std::size_t byReason[ReasonCount] = {};
    for (std::size_t i = 0; i < run.values.size(); ++i) {
        ++byReason[run.reasons[i]];
        if (run.reasons[i] == None)
            valid.push_back(run.values[i]);
    }
    for (int r = 1; r < ReasonCount; ++r)
        if (byReason[r])
            res.outsideReasons[kReasons[r]] = byReason[r];
    res.valid = valid.size();
    res.outsideDomain = run.values.size() - res.valid;
    return valid;
}

/// Mean, sd, extremes, percentiles and histogram of the valid values (sorted here when the
/// samples are kept, else only their order statistics selected).
void summarise(std::vector<double>& values, const MonteCarloOptions& options, MonteCarloResult& res)
{
    // Stable statistics: sum in sample order (independent of the thread count).
    double sum = 0.0;
    for (double v : values)
        sum += v;
    res.mean = sum / double(values.size());
    double ss = 0.0;
    for (double v : values)
        ss += (v - res.mean) * (v - res.mean);
    res.sd = values.size() > 1 ? std::sqrt(ss / double(values.size() - 1)) : 0.0;
    if (options.keepSamples)
        std::sort(values.begin(), values.end());
    else
        selectOrderStatistics(values);
    res.min = values.front();
    res.max = values.back();
    res.p05 = percentile(values, kSummaryPercentiles[0]);
    res.p50 = percentile(values, kSummaryPercentiles[1]);
    res.p95 = percentile(values, kSummaryPercentiles[2]);
    const int bins = std::max(1, options.bins);
    res.binEdges.resize(std::size_t(bins) + 1);
    res.binCounts.assign(std::size_t(bins), 0);
    const double width = (res.max - res.min) / bins;
    for (int b = 0; b <= bins; ++b)
        res.binEdges[std::size_t(b)] = res.min + width * b;
    for (double v : values) {
        int b = width > 0.0 ? int((v - res.min) / width) : 0;
        res.binCounts[std::size_t(std::clamp(b, 0, bins - 1))] += 1;
    }
}

} // namespace

MonteCarloResult pedestrianMonteCarlo(const PedestrianUncertaintyProblem& problem,
                                      const MonteCarloOptions& options)
{
    // Every sample's value is kept until the percentiles are taken: 10 million samples
    // are 90 MB, far more than the percentiles' sampling error needs.
    if (options.samples == 0 || options.samples > kMaxSamples)
        throw ReconstructionError("samples", "the number of Monte Carlo samples must be between "
                                             "1 and " +
                                                 std::to_string(kMaxSamples));
    const Evaluator eval(problem);
    const auto inputs = sampledInputs(problem, options.maxRedraws);
    MonteCarloResult res;
    res.quantity = eval.name();
    res.dimension = eval.dimension();
    res.requested = options.samples;
    res.seed = options.seed;
    {
        std::string note;
        res.best = eval.best(problem.inputs, problem.quantity.targetValue.si(), note);
        if (!note.empty())
            res.notes.push_back("best estimate: " + note);
    }
    const std::size_t N = options.samples;
    const std::size_t chunk = std::max<std::size_t>(1, options.chunkSize);
    const std::size_t chunks = (N + chunk - 1) / chunk;
    unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(1u, std::min<unsigned>(threads, unsigned(std::max<std::size_t>(1, chunks))));
    res.threadsUsed = threads;

    const SampleRun run = runSamples(problem, eval, inputs, options, threads, chunk);
    if (run.stopped) {
        res.status = MonteCarloResult::Status::Cancelled;
        res.message = "Monte Carlo cancelled";
        return res;
    }
    std::vector<double> values = tally(run, inputs, res);
    if (values.empty()) {
        res.status = MonteCarloResult::Status::NoValidSample;
        res.message = "no sample gave a value (" + std::to_string(res.outsideDomain) +
                      " outside the physical domain)";
        return res;
    }
    summarise(values, options, res);
    if (options.keepSamples)
        res.samples = values;
    if (res.outsideDomain)
        res.notes.push_back(std::to_string(res.outsideDomain) + " of " + std::to_string(N) +
                            " samples fell outside the physical domain and were left out");
    if (res.redraws)
        res.notes.push_back(std::to_string(res.redraws) +
                            " draws outside physical limits were redrawn (truncation)");
    res.notes.push_back("percentile confidence intervals: 95 %, distribution-free (binomial "
                        "order statistics)");
    for (std::string& n : tiedNotes(problem))
        res.notes.push_back(std::move(n));
    return res;
}

} // namespace trajecta::core
