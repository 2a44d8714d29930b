// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The shared sampler of every Monte Carlo (core/stats): the generator and its seeding rule
// pinned against an independent implementation of splitmix64, xoshiro256+ and the
// Marsaglia polar method; the distributions of case-file uncertainties and their
// truncation; the one percentile rule; the same bytes for any thread count in the
// pedestrian and the EDR Monte Carlo; and ties applied to every sample of a solve.
#include "edr/montecarlo.h"
#include "edr/vehicle.h"
#include "pedestrian/solve.h"
#include "pedestrian/uncertainty.h"
#include "stats/percentile.h"
#include "stats/random.h"
#include "stats/sampling.h"
#include "stats/workers.h"
#include "units/units.h"

#include "publishedcases.h"

#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

using namespace trajecta::core;
using trajecta::testing::plusMinus;

namespace {

UncertainQuantity withDistribution(double value, Distribution d, double a, double b = 0.0)
{
    UncertainQuantity q;
    q.value.si = value;
    q.distribution = d;
    switch (d) {
    case Distribution::PlusMinus:
        q.pm.si = a;
        break;
    case Distribution::Range:
        q.lo.si = a;
        q.hi.si = b;
        break;
    case Distribution::Relative:
        q.rel = a;
        break;
    case Distribution::Normal:
        q.sd.si = a;
        break;
    case Distribution::None:
        break;
    }
    return q;
}

// S8 (wrap) with the tie mu = fp, solving fp for the measured s_p = 74.9 ft; `spread` is
// the relative half-width of h, theta and vc0 (a tiny one: the Monte Carlo must then give
// the best estimate).
PedestrianUncertaintyProblem tiedS8Solve(double spread)
{
    PedestrianUncertaintyProblem p;
    p.type = ImpactType::Wrap;
    p.inputs = trajecta::testing::arcCsiS8();
    p.inputs.mu = p.inputs.fp;
    for (const char* name : {"h", "theta", "vc0"}) {
        const double v = p.inputs.*findPedestrianInput(name)->member;
        p.uncertain[name] = plusMinus(v, spread * std::abs(v));
    }
    p.ties = {{"mu", "fp"}};
    p.quantity.solve = true;
    p.quantity.unknown = "fp";
    p.quantity.target = "sp";
    p.quantity.targetValue.value.si = toSI(74.9, "ft");
    return p;
}

bool sameResult(const MonteCarloResult& a, const MonteCarloResult& b)
{
    return a.valid == b.valid && a.outsideDomain == b.outsideDomain && a.redraws == b.redraws &&
           a.mean == b.mean && a.sd == b.sd && a.min == b.min && a.max == b.max &&
           a.p05.value == b.p05.value && a.p50.value == b.p50.value && a.p95.value == b.p95.value &&
           a.p50.ciLow == b.p50.ciLow && a.binCounts == b.binCounts && a.samples == b.samples;
}

} // namespace

class TestStats : public QObject {
    Q_OBJECT
private slots:
    void generatorPinned();
    void seedingRule();
    void fillColumnsIsFill();
    void normalPinned();
    void moments();
    void samplerFromQuantity_data();
    void samplerFromQuantity();
    void truncationByRedraw();
    void constantsDrawNothing();
    void percentileRule();
    void edrPercentilesAreOrderStatistics();
    void pedestrianSameBytesAnyThreads();
    void edrSameBytesAnyThreads();
    void workersRunEachCallOnce();
    void tiedSolveMedianIsBestEstimate();
    void tiedInputLeavesTheTornado();
};

void TestStats::generatorPinned()
{
    // Reference values of the published algorithms (and of an independent implementation).
    std::uint64_t x = 0;
    QCOMPARE(splitmix64(x), 0xe220a8397b1dcdafULL);
    Xoshiro256Plus g{{1, 2, 3, 4}};
    QCOMPARE(g.nextBits(), std::uint64_t(5));
    QCOMPARE(g.nextBits(), std::uint64_t(211106232532999ULL));
    QCOMPARE(g.nextBits(), std::uint64_t(211106635186183ULL));
    QCOMPARE(g.nextBits(), std::uint64_t(9223759065350669058ULL));
    // The first uniforms of stream (seed 1, chunk 0): exact, they are 53-bit integers / 2^53.
    RandomStream r(1, 0);
    const double want[] = {0.42761466013232063, 0.7968678356757792,  0.4933391929477995,
                           0.8166402112464051,  0.07587266739679166, 0.9399422016074009};
    for (double w : want)
        QCOMPARE(r.uniform(), w);
    RandomStream r2(2018, 3);
    for (double w :
         {0.37712485194042833, 0.7612309896002453, 0.5284302007330646, 0.5171067649154567})
        QCOMPARE(r2.uniform(), w);
}

void TestStats::seedingRule()
{
    // The documented rule: lane l of stream (seed, k) starts from four splitmix64 outputs of
    // seed ^ ((4k + l) * 0xd1342543de82ef95 + 0x2545f4914f6cdd1d); uniforms cycle the lanes.
    const std::uint64_t seed = 77, chunk = 5;
    Xoshiro256Plus lanes[4];
    for (std::uint64_t l = 0; l < 4; ++l) {
        std::uint64_t x = seed ^ ((chunk * 4 + l) * 0xd1342543de82ef95ULL + 0x2545f4914f6cdd1dULL);
        for (auto& w : lanes[l].s)
            w = splitmix64(x);
    }
    // 10^5 numbers (several hundred buffers), one by one and by fill().
    RandomStream r(seed, chunk), byFill(seed, chunk);
    std::vector<double> filled(100000);
    filled[0] = byFill.uniform(); // fill() then starts inside a buffer
    byFill.fill(filled.data() + 1, filled.size() - 1);
    // fill() in pieces that start and end anywhere in a buffer and in a group of four.
    RandomStream pieces(seed, chunk);
    std::vector<double> byPieces(filled.size());
    for (std::size_t at = 0, k = 0; at < byPieces.size(); ++k) {
        const std::size_t sizes[] = {1, 7, 300, 3, 1000, 2, 255, 4, 513};
        const std::size_t n = std::min(sizes[k % 9], byPieces.size() - at);
        pieces.fill(byPieces.data() + at, n);
        at += n;
    }
    for (std::size_t i = 0; i < filled.size(); ++i) {
        const double want = lanes[i % 4].next();
        QCOMPARE(r.uniform(), want);
        QCOMPARE(filled[i], want);
        QCOMPARE(byPieces[i], want);
    }
    // Every version of the lanes' loop (scalar, and AVX2 and AVX-512 where the processor
    // has them) gives the same bits as the lanes one by one.
    for (XoshiroIsa isa : {XoshiroIsa::Scalar, XoshiroIsa::Avx2, XoshiroIsa::Avx512}) {
        if (!xoshiroIsaAvailable(isa)) {
            qInfo("this processor does not run xoshiro version %d", int(isa));
            continue;
        }
        Xoshiro256Plus g[4], one[4];
        for (std::uint64_t l = 0; l < 4; ++l) {
            std::uint64_t x = seed ^ (l * 0xd1342543de82ef95ULL + 0x2545f4914f6cdd1dULL);
            for (auto& w : g[l].s)
                w = splitmix64(x);
            one[l] = g[l];
        }
        std::vector<double> out(4096);
        for (int round = 0; round < 50; ++round) {
            xoshiroFillLanes(g, out.data(), out.size(), isa);
            for (std::size_t i = 0; i < out.size(); ++i) {
                const double want = one[i % 4].next();
                if (std::memcmp(&out[i], &want, sizeof want) != 0)
                    QFAIL(qPrintable(QString("version %1: number %2 differs").arg(int(isa)).arg(i)));
            }
        }
    }
    // Another chunk, another stream; the same chunk later, the same stream.
    RandomStream a(seed, chunk), b(seed, chunk + 1), again(seed, chunk);
    const double first = a.uniform();
    QVERIFY(first != b.uniform());
    QCOMPARE(again.uniform(), first);
}

void TestStats::fillColumnsIsFill()
{
    // Uniforms drawn straight into columns (x = (base + width u) - offset, sample i's number
    // in slot s being i stride + s) are fill()'s numbers with that arithmetic, bit for bit,
    // with every version: any stride (groups of four slots and the last three, two or one),
    // widths whose 2^-53 multiple is not exact (then u is kept) or is, -0 and NaN ones,
    // offsets +0 (not subtracted), -0 (subtracted: -0 - -0 is +0) and others, and the
    // stream left where fill() leaves it.
    const double tiny = 0x1.0p-1060; // width 2^-53 would be subnormal, inexact
    for (XoshiroIsa isa : {XoshiroIsa::Scalar, XoshiroIsa::Avx2, XoshiroIsa::Avx512}) {
        if (!xoshiroIsaAvailable(isa))
            continue;
        for (std::size_t stride : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 15, 21, 32, 33}) {
            for (int kind = 0; kind < 3; ++kind) {
                const std::size_t samples = 12;
                std::vector<std::vector<double>> x(stride, std::vector<double>(samples));
                std::vector<UniformColumn> c(stride);
                for (std::size_t s = 0; s < stride; ++s) {
                    double w = 0.1 * double(s + 1) - 0.35; // negative ones too
                    double base = 1.0 + double(s) / 3.0, offset = s % 3 == 1 ? 0.7 : 0.0;
                    if (kind == 1 && s == stride / 2)
                        w = s % 2 ? tiny : std::nan("");
                    if (kind == 2 && s == 0) {
                        w = -0.0;
                        base = -0.0; // x = -0 before the offset
                        offset = stride % 2 ? -0.0 : 0.0;
                    }
                    c[s] = {base, w, offset, x[s].data()};
                }
                Xoshiro256Plus g[4], one[4];
                for (std::uint64_t l = 0; l < 4; ++l) {
                    std::uint64_t z = 3 ^ (l * 0xd1342543de82ef95ULL + stride);
                    for (auto& w : g[l].s)
                        w = splitmix64(z);
                    one[l] = g[l];
                }
                std::vector<double> scratch(samples * stride + 1);
                for (int round = 0; round < 2; ++round) {
                    xoshiroFillColumns(g, c.data(), stride, samples, scratch.data(), isa);
                    std::vector<double> u(samples * stride);
                    xoshiroFillLanes(one, u.data(), u.size(), XoshiroIsa::Scalar);
                    for (std::size_t i = 0; i < samples; ++i)
                        for (std::size_t s = 0; s < stride; ++s) {
                            const double want =
                                (c[s].base + c[s].width * u[i * stride + s]) - c[s].offset;
                            if (std::memcmp(&x[s][i], &want, sizeof want) != 0)
                                QFAIL(qPrintable(QString("version %1, stride %2, kind %3: sample "
                                                         "%4, slot %5 differs")
                                                     .arg(int(isa))
                                                     .arg(stride)
                                                     .arg(kind)
                                                     .arg(i)
                                                     .arg(s)));
                        }
                }
                for (int l = 0; l < 4; ++l)
                    QCOMPARE(g[l].nextBits(), one[l].nextBits());
            }
        }
    }
    // A stream part way through a buffer goes through fill(); then straight from the lanes.
    RandomStream r(5, 1), byFill(5, 1);
    QCOMPARE(r.uniform(), byFill.uniform());
    const std::size_t stride = 9, samples = 128;
    std::vector<std::vector<double>> x(stride, std::vector<double>(samples));
    std::vector<UniformColumn> c(stride);
    for (std::size_t s = 0; s < stride; ++s)
        c[s] = {-2.0 + double(s), 0.25 + double(s), s == 4 ? 1.5 : 0.0, x[s].data()};
    std::vector<double> scratch(samples * stride + 1), u(samples * stride);
    for (int round = 0; round < 3; ++round) {
        r.fillColumns(c.data(), stride, round == 1 ? 124 : samples, scratch.data());
        byFill.fill(u.data(), (round == 1 ? 124 : samples) * stride);
        for (std::size_t i = 0; i < (round == 1 ? 124 : samples); ++i)
            for (std::size_t s = 0; s < stride; ++s)
                QCOMPARE(x[s][i], (c[s].base + c[s].width * u[i * stride + s]) - c[s].offset);
    }
    QCOMPARE(r.uniform(), byFill.uniform());
}

void TestStats::normalPinned()
{
    // Marsaglia polar pairs from stream (1, 0); the second of a pair is returned next. The
    // values need log, whose last bit may differ between C libraries: compared to 1e-15.
    RandomStream r(1, 0);
    const double want[] = {-0.3324721578079331, 1.3635397732651622,  -0.028423171329055637,
                           1.3511754511717409,  -0.6059456805344938, 0.7168170685366613};
    for (double w : want)
        QVERIFY2(std::abs(r.normal() - w) <= 1e-15 * std::max(1.0, std::abs(w)),
                 qPrintable(QString::number(w, 'g', 17)));
}

void TestStats::moments()
{
    // 10^6 draws: the sample mean is within 5 standard errors of the true one.
    const int n = 1000000;
    RandomStream r(3, 0);
    double su = 0, su2 = 0, sn = 0, sn2 = 0;
    for (int i = 0; i < n; ++i) {
        const double u = r.uniform(), z = r.normal();
        QVERIFY(u >= 0.0 && u < 1.0);
        su += u;
        su2 += u * u;
        sn += z;
        sn2 += z * z;
    }
    QVERIFY(std::abs(su / n - 0.5) < 5 * std::sqrt(1.0 / 12 / n));
    QVERIFY(std::abs(su2 / n - 1.0 / 3) < 5 * std::sqrt(4.0 / 45 / n));
    QVERIFY(std::abs(sn / n) < 5 / std::sqrt(double(n)));
    QVERIFY(std::abs(sn2 / n - 1.0) < 5 * std::sqrt(2.0 / n));
}

void TestStats::samplerFromQuantity_data()
{
    QTest::addColumn<int>("distribution");
    QTest::addColumn<double>("a");
    QTest::addColumn<double>("b");
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    QTest::newRow("pm") << int(Distribution::PlusMinus) << 0.5 << 0.0 << 9.5 << 10.5;
    QTest::newRow("range") << int(Distribution::Range) << 9.0 << 12.0 << 9.0 << 12.0;
    QTest::newRow("rel") << int(Distribution::Relative) << 0.2 << 0.0 << 8.0 << 12.0;
}

void TestStats::samplerFromQuantity()
{
    // pm, range and rel: uniform on the support, the same as a + (b - a) u of the stream.
    QFETCH(int, distribution);
    QFETCH(double, a);
    QFETCH(double, b);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const SampledValue v =
        SampledValue::from(withDistribution(10.0, Distribution(distribution), a, b));
    QCOMPARE(v.kind, SampledValue::Kind::Uniform);
    QCOMPARE(v.best, 10.0);
    QCOMPARE(v.lo, lo);
    QCOMPARE(v.hi, hi);
    const Sampler s(v);
    RandomStream r(9, 0), ref(9, 0);
    bool rejected = false;
    for (int i = 0; i < 100; ++i)
        QCOMPARE(s(r, rejected), lo + (hi - lo) * ref.uniform());
    QVERIFY(!rejected);
    // sd: a normal around the value.
    const SampledValue n = SampledValue::from(withDistribution(10.0, Distribution::Normal, 2.0));
    QCOMPARE(n.kind, SampledValue::Kind::Normal);
    QCOMPARE(n.sd, 2.0);
    const Sampler sn(n);
    RandomStream r2(9, 0), ref2(9, 0);
    for (int i = 0; i < 100; ++i)
        QCOMPARE(sn(r2, rejected), 10.0 + 2.0 * ref2.normal());
}

void TestStats::truncationByRedraw()
{
    // A normal around 0 truncated to v > 0: every draw positive, about one redraw per draw.
    const Sampler s(SampledValue::from(withDistribution(0.0, Distribution::Normal, 1.0),
                                       SampleLimits::above(0.0)));
    RandomStream r(11, 0);
    std::size_t redraws = 0;
    bool rejected = false;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        QVERIFY(s(r, redraws, rejected) > 0.0);
    QVERIFY(!rejected);
    QVERIFY(std::abs(double(redraws) / n - 1.0) < 0.05);
    // A uniform crossing its limit is truncated too.
    const Sampler u(SampledValue::from(withDistribution(0.0, Distribution::PlusMinus, 1.0),
                                       SampleLimits::closed(0.0, 10.0)));
    for (int i = 0; i < 1000; ++i)
        QVERIFY(u(r, redraws, rejected) >= 0.0);
    // Limits no draw can meet: rejected after kMaxRedraws redraws, the best estimate given.
    const Sampler never(SampledValue::from(withDistribution(0.0, Distribution::Normal, 1.0),
                                           SampleLimits::above(100.0)));
    redraws = 0;
    QCOMPARE(never(r, redraws, rejected), 0.0);
    QVERIFY(rejected);
    QCOMPARE(redraws, std::size_t(kMaxRedraws));
}

void TestStats::constantsDrawNothing()
{
    // A constant, a zero-width uniform and a zero sd cost no random number.
    RandomStream r(5, 0), ref(5, 0);
    bool rejected = false;
    for (const SampledValue& v : {SampledValue::constant(3.0), SampledValue::uniform(3.0, 3.0, 3.0),
                                  SampledValue::normal(3.0, 0.0)})
        QCOMPARE(Sampler(v)(r, rejected), 3.0);
    QCOMPARE(r.uniform(), ref.uniform());
}

void TestStats::percentileRule()
{
    // k = round(p (n - 1)), 0-based, a half away from zero.
    QCOMPARE(percentileRank(0.5, 5), std::size_t(2));
    QCOMPARE(percentileRank(0.5, 4), std::size_t(2));    // 1.5 -> 2
    QCOMPARE(percentileRank(0.05, 20), std::size_t(1));  // 0.95 -> 1
    QCOMPARE(percentileRank(0.95, 20), std::size_t(18)); // 18.05 -> 18
    QCOMPARE(percentileRank(0.05, 1), std::size_t(0));
    QCOMPARE(percentileRank(1.0, 7), std::size_t(6));
    QVERIFY(std::isnan(percentileOfSorted({}, 0.5)));
    // Selection and sorting agree, and the result is one of the values.
    RandomStream r(21, 0);
    for (std::size_t n : {1u, 2u, 3u, 10u, 101u, 1000u}) {
        std::vector<double> v(n);
        for (double& x : v)
            x = r.normal();
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        for (double p : {0.0, 0.05, 0.5, 0.95, 1.0}) {
            std::vector<double> work = v;
            const double s = selectPercentile(work, p);
            QCOMPARE(s, percentileOfSorted(sorted, p));
            QCOMPARE(s, sorted[percentileRank(p, n)]);
        }
    }
}

void TestStats::edrPercentilesAreOrderStatistics()
{
    // Only the restitution varies, one uniform per sample: the closing speed falls with it,
    // so its p05 / p50 / p95 are the chain at the restitution of ranks n-1-k of the draws.
    EdrMonteCarloInput in;
    in.readingLongitudinal = SampledValue::constant(toSI(24.19, "mph"));
    in.readingLateral = SampledValue::constant(toSI(5.09, "mph"));
    in.mountingYaw = SampledValue::constant(toSI(-90.0, "deg"));
    in.positionX = SampledValue::constant(toSI(-7.8, "ft"));
    in.positionY = SampledValue::constant(toSI(-1.5, "ft"));
    for (auto& v : in.vehicles) {
        v.mass = SampledValue::constant(1300.0);
        v.length = SampledValue::constant(4.8);
        v.wheelbase = SampledValue::constant(2.7);
        v.inertiaFactor = SampledValue::constant(1.0);
    }
    in.vehicles[0].impulseX = SampledValue::constant(toSI(-8.2, "ft"));
    in.vehicles[0].impulseY = SampledValue::constant(toSI(1.46, "ft"));
    in.vehicles[1].impulseX = SampledValue::constant(toSI(84.56, "in"));
    in.vehicles[1].impulseY = SampledValue::constant(toSI(1.3, "ft"));
    in.theta2 = SampledValue::constant(toSI(-90.0, "deg"));
    in.restitution = SampledValue::uniform(0.15, 0.05, 0.25);
    EdrMonteCarloSettings s;
    s.samples = 40001;
    s.seed = 12;
    const EdrMonteCarloResult r = EdrMonteCarlo().run(in, s);
    QCOMPARE(r.accepted, s.samples);
    std::vector<double> eps;
    for (std::size_t c = 0; c * EdrMonteCarlo::kChunk < s.samples; ++c) {
        RandomStream rng(s.seed, c);
        const std::size_t n =
            std::min(EdrMonteCarlo::kChunk, s.samples - c * EdrMonteCarlo::kChunk);
        for (std::size_t i = 0; i < n; ++i)
            eps.push_back(0.05 + 0.2 * rng.uniform());
    }
    std::sort(eps.begin(), eps.end());
    const EdrDistribution& cs = r[EdrOutput::ClosingSpeed];
    const std::pair<double, double> checks[] = {{0.05, cs.p05}, {0.5, cs.p50}, {0.95, cs.p95}};
    for (const auto& [p, got] : checks) {
        EdrChainInput ci = bestChainInput(in);
        ci.restitution = eps[s.samples - 1 - percentileRank(p, s.samples)];
        EdrChainResult chain;
        QCOMPARE(solveEdrChain(ci, chain), EdrStatus::Ok);
        QVERIFY2(std::abs(got - chain.closingSpeed) < 1e-12 * chain.closingSpeed,
                 qPrintable(QString("p = %1: %2, chain %3")
                                .arg(p)
                                .arg(got, 0, 'g', 17)
                                .arg(chain.closingSpeed, 0, 'g', 17)));
    }
}

void TestStats::pedestrianSameBytesAnyThreads()
{
    // A solve per sample with a normal (truncated) and uniforms: 1 and 4 threads agree.
    PedestrianUncertaintyProblem p = tiedS8Solve(0.05);
    p.uncertain["a0"] = withDistribution(p.inputs.a0, Distribution::Normal, 0.3);
    MonteCarloOptions o;
    o.samples = 9001;
    o.seed = 2017;
    o.keepSamples = true;
    o.threads = 1;
    const MonteCarloResult one = pedestrianMonteCarlo(p, o);
    o.threads = 4;
    const MonteCarloResult four = pedestrianMonteCarlo(p, o);
    QCOMPARE(one.status, MonteCarloResult::Status::Ok);
    QVERIFY(one.redraws > 0); // a0 >= 0 truncates the normal
    QCOMPARE(one.threadsUsed, 1u);
    QCOMPARE(four.threadsUsed, 4u);
    QVERIFY(sameResult(one, four));
    // The percentiles are the shared rule's order statistics of the kept samples.
    QCOMPARE(one.p05.value, percentileOfSorted(one.samples, 0.05));
    QCOMPARE(one.p50.value, percentileOfSorted(one.samples, 0.50));
    QCOMPARE(one.p95.value, percentileOfSorted(one.samples, 0.95));
    // Without the samples kept, the summary selects its order statistics instead of
    // sorting: the same extremes, percentiles and interval ends, bit for bit.
    o.keepSamples = false;
    const MonteCarloResult selected = pedestrianMonteCarlo(p, o);
    QVERIFY(selected.samples.empty());
    for (const auto& [a, b] : {std::pair{one.p05, selected.p05}, std::pair{one.p50, selected.p50},
                               std::pair{one.p95, selected.p95}}) {
        QCOMPARE(b.value, a.value);
        QCOMPARE(b.ciLow, a.ciLow);
        QCOMPARE(b.ciHigh, a.ciHigh);
    }
    QCOMPARE(selected.min, one.min);
    QCOMPARE(selected.max, one.max);
    QCOMPARE(selected.binCounts, one.binCounts);
    QCOMPARE(selected.mean, one.mean);
}

void TestStats::edrSameBytesAnyThreads()
{
    EdrMonteCarloInput in;
    in.readingLongitudinal = SampledValue::from(plusMinus(toSI(24.19, "mph"), toSI(0.5, "mph")));
    in.readingLateral = SampledValue::constant(toSI(5.09, "mph"));
    in.mountingYaw = SampledValue::from(
        withDistribution(toSI(-90.0, "deg"), Distribution::Normal, toSI(2.0, "deg")));
    in.positionX = SampledValue::from(plusMinus(toSI(-7.8, "ft"), toSI(4.0, "in")));
    in.positionY = SampledValue::from(plusMinus(toSI(-1.5, "ft"), toSI(2.0, "in")));
    for (auto& v : in.vehicles) {
        v.mass = SampledValue::from(withDistribution(1300.0, Distribution::Normal, 400.0),
                                    SampleLimits::above(0.0));
        v.length = SampledValue::constant(4.8);
        v.wheelbase = SampledValue::constant(2.7);
        v.inertiaFactor = SampledValue::uniform(1.0, 1.0 - EdrVehicle::kMacInnisScatter,
                                                1.0 + EdrVehicle::kMacInnisScatter);
    }
    in.vehicles[0].impulseX = SampledValue::constant(toSI(-8.2, "ft"));
    in.vehicles[0].impulseY = SampledValue::constant(toSI(1.46, "ft"));
    in.vehicles[1].impulseX = SampledValue::constant(toSI(84.56, "in"));
    in.vehicles[1].impulseY = SampledValue::constant(toSI(1.3, "ft"));
    in.theta2 = SampledValue::from(plusMinus(toSI(-90.0, "deg"), toSI(5.0, "deg")));
    in.restitution = SampledValue::uniform(0.15, 0.05, 0.25);
    EdrMonteCarloSettings s;
    s.samples = 70001;
    s.seed = 5;
    s.threads = 1;
    EdrMonteCarlo mc;
    const EdrMonteCarloResult one = mc.run(in, s);
    s.threads = 4;
    const EdrMonteCarloResult four = EdrMonteCarlo().run(in, s);
    QCOMPARE(one.accepted + one.failed + one.cut, s.samples);
    QCOMPARE(one.accepted, four.accepted);
    QCOMPARE(one.failed, four.failed);
    // The same object again with 4, 2 and 3 threads: its kept threads (stats/workers.h)
    // serve runs with fewer and with more threads than it has.
    std::vector<EdrMonteCarloResult> others{four};
    for (const unsigned t : {4u, 2u, 3u}) {
        s.threads = t;
        others.push_back(mc.run(in, s));
    }
    for (const EdrMonteCarloResult& other : others)
        for (int j = 0; j < kEdrOutputCount; ++j) {
            const EdrDistribution &a = one.outputs[j], &b = other.outputs[j];
            QVERIFY(a.min == b.min && a.max == b.max && a.p05 == b.p05 && a.p50 == b.p50 &&
                    a.p95 == b.p95 && a.histogram.counts == b.histogram.counts);
        }
}

// Every phase calls its job once for each index and for no other, whatever the threads
// kept from earlier phases, and a job's exception reaches the caller without losing the
// team.
void TestStats::workersRunEachCallOnce()
{
    Workers workers;
    const unsigned sizes[] = {3, 1, 2, 5, 2, 1, 4};
    std::atomic<unsigned> calls[5];
    for (int round = 0; round < 300; ++round) {
        const unsigned n = sizes[round % 7];
        for (auto& c : calls)
            c = 0;
        workers.run(n, [&](unsigned t) {
            QVERIFY(t < n);
            ++calls[t];
        });
        for (unsigned t = 0; t < 5; ++t)
            QCOMPARE(calls[t].load(), t < n ? 1u : 0u);
    }
    QCOMPARE(workers.kept(), std::size_t(4));
    bool thrown = false;
    try {
        workers.run(3, [](unsigned t) {
            if (t == 2)
                throw std::runtime_error("job 2");
        });
    } catch (const std::runtime_error& e) {
        thrown = QByteArray(e.what()) == "job 2";
    }
    QVERIFY(thrown);
    std::atomic<unsigned> sum{0};
    workers.run(4, [&](unsigned t) { sum += t + 1; });
    QCOMPARE(sum.load(), 10u);
}

void TestStats::tiedSolveMedianIsBestEstimate()
{
    // S8 with mu = fp, fp solved for s_p = 74.9 ft: as the input spread tends to zero the
    // Monte Carlo median tends to the best estimate (0.6052; without the tie inside the
    // per-sample solve it went to 0.6483).
    MonteCarloOptions o;
    o.samples = 2001;
    o.seed = 1;
    double previous = 1.0;
    for (double spread : {1e-3, 1e-5, 1e-8}) {
        const MonteCarloResult m = pedestrianMonteCarlo(tiedS8Solve(spread), o);
        QCOMPARE(m.status, MonteCarloResult::Status::Ok);
        QCOMPARE(m.valid, o.samples);
        QVERIFY2(std::abs(m.best - 0.6052) < 5e-5, qPrintable(QString::number(m.best, 'g', 8)));
        const double gap = std::abs(m.p50.value - m.best);
        QVERIFY2(gap <= std::max(previous * 0.1, 1e-9),
                 qPrintable(QString("spread %1: median %2, best %3")
                                .arg(spread)
                                .arg(m.p50.value, 0, 'g', 10)
                                .arg(m.best, 0, 'g', 10)));
        previous = gap;
    }
    QVERIFY(previous < 1e-7);
    // Every sample solves what solvePedestrian solves: one sample at the best inputs.
    o.samples = 1;
    const MonteCarloResult single = pedestrianMonteCarlo(tiedS8Solve(0.0), o);
    QVERIFY(std::abs(single.p50.value - single.best) < 1e-9);
}

void TestStats::tiedInputLeavesTheTornado()
{
    // An uncertainty on the tied mu does not enter: no tornado row, no sampled spread.
    PedestrianUncertaintyProblem p = tiedS8Solve(0.05);
    p.uncertain["mu"] = plusMinus(p.inputs.mu, 0.2);
    const TornadoResult t = pedestrianTornado(p);
    for (const TornadoRow& row : t.rows)
        QVERIFY(row.input != "mu");
    QVERIFY(std::any_of(t.notes.begin(), t.notes.end(), [](const std::string& n) {
        return n.find("mu = fp (tie)") != std::string::npos;
    }));
    // The tornado's own solves keep mu = fp: the vc0 row moves fp like the tied solve.
    PedestrianSolveProblem sp;
    sp.inputs = p.inputs;
    sp.inputs.vc0 = p.uncertain.at("vc0").upperSI();
    sp.unknown = "fp";
    sp.target = "sp";
    sp.targetSI = toSI(74.9, "ft");
    sp.ties = p.ties;
    const PedestrianSolveResult high = solvePedestrian(sp);
    QCOMPARE(high.status, PedestrianSolveResult::Status::Ok);
    const auto vc0 = std::find_if(t.rows.begin(), t.rows.end(),
                                  [](const TornadoRow& r) { return r.input == "vc0"; });
    QVERIFY(vc0 != t.rows.end());
    QCOMPARE(vc0->atHigh, high.value);
}

QTEST_GUILESS_MAIN(TestStats)
#include "test_stats.moc"
