// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Speed targets of the pedestrian reconstruction (issue 3):
//   one 4-parameter fit to 4 measurements          <= 20 ms
//   100 000 speed-from-throw-distance samples      <= 0.5 s on 2 cores
// plus the robust solve (grid scan + Brent) and the fast monotone solve used per sample.
#include "publishedcases.h"
#include "pedestrian/fit.h"
#include "pedestrian/solve.h"
#include "pedestrian/uncertainty.h"

#include <benchmark/benchmark.h>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {

/// The published S8 fit: a0 (= a2), fp, mu, theta free; s_p, s_c, tau_p, tau_c measured.
PedestrianFitProblem s8Fit()
{
    PedestrianFitProblem p;
    p.inputs = arcCsiS8();
    p.free = {
        {"a0", 0.5, 0.9}, {"fp", 0.3, 1.0}, {"mu", 0.3, 1.0}, {"theta", 0.0, toSI(30.0, "deg")}};
    p.ties = {{"a2", "a0", 1.0}};
    p.measured = {{"sp", toSI(74.9, "ft"), 1.0},
                  {"sc", toSI(52.2, "ft"), 1.0},
                  {"tp", 2.867, 10.0},
                  {"tc", 2.067, 10.0}};
    return p;
}

} // namespace

/// Search and covariance only (no profiles).
static void BM_FitSearch(benchmark::State& state)
{
    const PedestrianFitProblem p = s8Fit();
    PedestrianFitOptions o;
    o.profilePoints = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(fitPedestrian(p, o).Q);
}
BENCHMARK(BM_FitSearch)->Unit(benchmark::kMillisecond);

/// The default fit as the CLI and GUI run it: search, covariance and the profiles.
static void BM_FitWithProfiles(benchmark::State& state)
{
    const PedestrianFitProblem p = s8Fit();
    for (auto _ : state)
        benchmark::DoNotOptimize(fitPedestrian(p).Q);
}
BENCHMARK(BM_FitWithProfiles)->Unit(benchmark::kMillisecond);

/// Robust solve: vc0 from s_p with the default bracket (400-point scan + Brent).
static void BM_SolveRobust(benchmark::State& state)
{
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = toSI(74.9, "ft");
    for (auto _ : state)
        benchmark::DoNotOptimize(solvePedestrian(p).value);
}
BENCHMARK(BM_SolveRobust)->Unit(benchmark::kMicrosecond);

/// The per-sample solve of the Monte Carlo: Brent on s_p(vc0).
static void BM_SolveMonotone(benchmark::State& state)
{
    PedestrianInputs in = arcCsiS8();
    PedestrianOutputs out;
    double root = 0.0, target = toSI(74.9, "ft");
    for (auto _ : state) {
        target += 1e-9;
        benchmark::DoNotOptimize(solveMonotone(in, ImpactType::Wrap, &PedestrianInputs::vc0,
                                               &PedestrianOutputs::sp, target, 0.5, 100.0, root,
                                               out));
    }
}
BENCHMARK(BM_SolveMonotone)->Unit(benchmark::kMicrosecond);

/// 100 000 speed-from-throw-distance samples (one solve each), all cores.
static void BM_MonteCarloSpeedFromThrow100k(benchmark::State& state)
{
    PedestrianUncertaintyProblem p;
    p.inputs = arcCsiS8();
    p.uncertain["fp"] = plusMinus(0.548, 0.08);
    p.uncertain["mu"] = plusMinus(0.684, 0.1);
    p.uncertain["theta"] = plusMinus(toSI(16.0, "deg"), toSI(5.0, "deg"));
    p.uncertain["h"] = plusMinus(toSI(3.5, "ft"), toSI(0.3, "ft"));
    p.uncertain["a0"] = plusMinus(0.719, 0.1);
    p.ties = {{"a2", "a0"}};
    p.quantity.solve = true;
    p.quantity.unknown = "vc0";
    p.quantity.target = "sp";
    p.quantity.targetValue = plusMinus(toSI(74.9, "ft"), toSI(2.0, "ft"));
    MonteCarloOptions o;
    o.samples = 100000;
    o.threads = unsigned(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(pedestrianMonteCarlo(p, o).p50.value);
    state.SetItemsProcessed(state.iterations() * std::int64_t(o.samples));
}
BENCHMARK(BM_MonteCarloSpeedFromThrow100k)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
