// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// EDR engine speed (targets: 10^6 Monte Carlo samples of the whole chain for one recorder
// in <= 10 ms on 2 cores (issue 13; the whole command-line run against numpy is
// cli_vs_numpy.sh); a 400 x 160 position map in <= 5 ms). Inputs: recorder A of the
// 2018 IPTM crash test 3 with the published Monte Carlo ranges; and the whole typed analysis
// of the bundled IPTM case (four recorders, 10^5 samples each, diagnostics included).
#include "casefile/casefile.h"
#include "edr/analysis.h"
#include "edr/map.h"
#include "edr/montecarlo.h"
#include "edr/vehicle.h"
#include "units/units.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

using namespace trajecta::core;

namespace {

EdrSampledValue pm(double best, double half)
{
    return EdrSampledValue::uniform(best, best - half, best + half);
}

EdrSampledVehicle vehicle(double weightLb, double lengthIn, double wheelbaseIn, EdrSampledValue rx,
                          EdrSampledValue ry)
{
    EdrSampledVehicle v;
    v.mass = EdrSampledValue::constant(toSI(weightLb, "lb") / kStandardGravity);
    v.macInnis = true;
    v.length = EdrSampledValue::constant(toSI(lengthIn, "in"));
    v.wheelbase = EdrSampledValue::constant(toSI(wheelbaseIn, "in"));
    v.inertiaFactor = pm(1.0, EdrVehicle::kMacInnisScatter);
    v.impulseX = rx;
    v.impulseY = ry;
    return v;
}

EdrMonteCarloInput recorderA()
{
    EdrMonteCarloInput in;
    in.readingLongitudinal = EdrSampledValue::constant(toSI(24.19, "mph"));
    in.readingLateral = EdrSampledValue::constant(toSI(5.09, "mph"));
    in.mountingYaw = EdrSampledValue::constant(toSI(-90.0, "deg"));
    in.positionX = pm(toSI(-7.80, "ft"), toSI(4.0, "in"));
    in.positionY = pm(toSI(-1.50, "ft"), toSI(2.0, "in"));
    in.vehicles[0] = vehicle(2832, 190, 107, pm(toSI(-8.2, "ft"), toSI(4.6, "in")),
                             pm(toSI(1.46, "ft"), toSI(1.0, "in")));
    in.vehicles[1] =
        vehicle(3755, 200, 112,
                EdrSampledValue::uniform(toSI(84.56, "in"), toSI(72.56, "in"), toSI(84.56, "in")),
                EdrSampledValue::constant(toSI(1.3, "ft")));
    in.theta2 = pm(toSI(-90.0, "deg"), toSI(5.0, "deg"));
    in.restitution = EdrSampledValue::uniform(0.15, 0.05, 0.25);
    return in;
}

} // namespace

static void BM_EdrMonteCarlo(benchmark::State& state)
{
    const EdrMonteCarloInput in = recorderA();
    EdrMonteCarloSettings s;
    s.samples = static_cast<std::size_t>(state.range(0));
    s.seed = 2018;
    s.threads = static_cast<unsigned>(state.range(1));
    // Warm: the run's columns are allocated once and kept between runs (a GUI slider, a
    // case's recorders); the first run's allocation is in the command-line figure
    // (cli_vs_numpy.sh).
    EdrMonteCarlo mc;
    benchmark::DoNotOptimize(mc.run(in, s).accepted);
    for (auto _ : state) {
        EdrMonteCarloResult r = mc.run(in, s);
        benchmark::DoNotOptimize(r.outputs[4].p50);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
// With --benchmark_repetitions=N also the fastest repetition: on a shared virtual machine
// the other tenants' work only ever adds time, so the minimum is the steadiest figure.
BENCHMARK(BM_EdrMonteCarlo)
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", [](const std::vector<double>& v) {
        return *std::min_element(v.begin(), v.end());
    });

static void BM_EdrMap(benchmark::State& state)
{
    auto s = edrMapPreset("iptm-test3", {});
    EdrMapGrid g;
    g.xMin = toSI(-109.44, "in");
    g.xMax = toSI(80.56, "in");
    g.yMin = toSI(-34.7, "in");
    g.yMax = toSI(34.7, "in");
    g.nx = static_cast<int>(state.range(0));
    g.ny = static_cast<int>(state.range(1));
    const double k2 = EdrVehicle::kMacInnisCoefficient * toSI(190.0, "in") * toSI(107.0, "in");
    EdrMap map;
    for (auto _ : state) {
        map.compute(g, k2, *s);
        benchmark::DoNotOptimize(map.dvxAbs().data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
}
BENCHMARK(BM_EdrMap)->Args({400, 160})->Args({200, 80})->Unit(benchmark::kMillisecond);

static void BM_EdrCaseAnalysis(benchmark::State& state)
{
    const Case c = readCaseFile(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");
    EdrAnalysisOptions o;
    o.threads = static_cast<unsigned>(state.range(0));
    for (auto _ : state) {
        const EdrAnalysis a = analyseEdr(*c.edr, o);
        benchmark::DoNotOptimize(a.recorders.back().montecarlo->outputs[4].p50);
    }
    state.SetItemsProcessed(state.iterations() * 4 * 100000);
}
BENCHMARK(BM_EdrCaseAnalysis)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
