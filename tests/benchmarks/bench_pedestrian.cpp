// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Forward evaluations of the Han-Brach model per second (target: >= 10 million on one core).
#include "publishedcases.h"
#include "pedestrian/model.h"

#include <benchmark/benchmark.h>

using namespace trajecta::core;
using namespace trajecta::testing;

static void BM_PedestrianForward(benchmark::State& state)
{
    PedestrianInputs in = arcCsiS8();
    const double dv = 1e-6;
    PedestrianOutputs out;
    for (auto _ : state) {
        in.vc0 += dv; // defeat hoisting: every evaluation sees new input
        benchmark::DoNotOptimize(evaluatePedestrian(in, ImpactType::Wrap, out));
        benchmark::DoNotOptimize(out.sp);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PedestrianForward);

BENCHMARK_MAIN();
