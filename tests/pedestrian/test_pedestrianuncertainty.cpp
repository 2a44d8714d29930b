// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Tornado and Monte Carlo of the pedestrian reconstruction (pedestrianuncertainty.h):
// reproducible by seed and independent of the thread count, percentiles that converge
// with their stated sampling error, truncation and out-of-domain samples counted.
#include "pedestrian/error.h"
#include "pedestrian/solve.h"
#include "pedestrian/uncertainty.h"
#include "publishedcases.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {

/// Impact speed from a measured throw distance: s_p = 74.9 +- 2 ft, fp, mu, theta, h
/// uncertain.
PedestrianUncertaintyProblem speedFromThrow()
{
    PedestrianUncertaintyProblem p;
    p.inputs = arcCsiS8();
    p.uncertain["fp"] = plusMinus(0.548, 0.08);
    p.uncertain["mu"] = plusMinus(0.684, 0.1);
    p.uncertain["theta"] = plusMinus(toSI(15.996, "deg"), toSI(5.0, "deg"));
    p.uncertain["h"] = normal(toSI(3.5, "ft"), toSI(0.2, "ft"));
    p.uncertain["a0"] = plusMinus(0.719, 0.1);
    p.ties = {{"a2", "a0"}};
    p.quantity.solve = true;
    p.quantity.unknown = "vc0";
    p.quantity.target = "sp";
    p.quantity.targetValue = plusMinus(toSI(74.9, "ft"), toSI(2.0, "ft"));
    return p;
}

} // namespace

class TestPedestrianUncertainty : public QObject {
    Q_OBJECT
private slots:
    void tornadoForward();
    void tornadoSolve();
    void reproducibleBySeedAndThreads();
    void percentilesConverge();
    void singleInputStaysInsideTornado();
    void truncationAndDomainCounted();
    void histogramCountsEverySample();
    void cancel();
};

void TestPedestrianUncertainty::tornadoForward()
{
    PedestrianUncertaintyProblem p;
    p.inputs = arcCsiS8();
    p.uncertain["vc0"] = plusMinus(arcCsiS8().vc0, toSI(3.0, "ft/s"));
    p.uncertain["fp"] = plusMinus(0.548, 0.05);
    p.uncertain["m"] = plusMinus(arcCsiS8().m, 1.0); // barely matters
    p.quantity.output = "sp";
    const TornadoResult t = pedestrianTornado(p);
    QCOMPARE(t.rows.size(), std::size_t(3));
    QVERIFY(std::abs(t.best - evaluatePedestrianChecked(arcCsiS8(), ImpactType::Wrap).sp) < 1e-12);
    QCOMPARE(t.rows.front().input, std::string("vc0")); // largest swing first
    QCOMPARE(t.rows.back().input, std::string("m"));
    for (std::size_t i = 1; i < t.rows.size(); ++i)
        QVERIFY(t.rows[i - 1].swing >= t.rows[i].swing);
    const TornadoRow& v = t.rows.front();
    QVERIFY(v.atLow < t.best && v.atHigh > t.best); // s_p grows with speed
    QCOMPARE(v.inputLow, arcCsiS8().vc0 - toSI(3.0, "ft/s"));
}

void TestPedestrianUncertainty::tornadoSolve()
{
    const PedestrianUncertaintyProblem p = speedFromThrow();
    const TornadoResult t = pedestrianTornado(p);
    QCOMPARE(t.quantity, std::string("vc0"));
    QCOMPARE(t.rows.size(), std::size_t(6)); // five inputs and the measured target
    QVERIFY(std::abs(fromSI(t.best, "ft/s") - 49.867) < 0.05);
    bool sawTarget = false;
    for (const TornadoRow& r : t.rows) {
        QVERIFY2(std::isfinite(r.atLow) && std::isfinite(r.atHigh), r.note.c_str());
        if (r.input == "sp") {
            sawTarget = true;
            QVERIFY(r.atLow < t.best && r.atHigh > t.best);
        }
    }
    QVERIFY(sawTarget);
}

void TestPedestrianUncertainty::reproducibleBySeedAndThreads()
{
    const PedestrianUncertaintyProblem p = speedFromThrow();
    MonteCarloOptions o;
    o.samples = 20000;
    o.seed = 42;
    o.threads = 1;
    const MonteCarloResult a = pedestrianMonteCarlo(p, o);
    o.threads = 2;
    const MonteCarloResult b = pedestrianMonteCarlo(p, o);
    o.threads = 3;
    const MonteCarloResult c = pedestrianMonteCarlo(p, o);
    QCOMPARE(a.status, MonteCarloResult::Status::Ok);
    for (const MonteCarloResult* r : {&b, &c}) {
        QCOMPARE(r->p05.value, a.p05.value);
        QCOMPARE(r->p50.value, a.p50.value);
        QCOMPARE(r->p95.value, a.p95.value);
        QCOMPARE(r->mean, a.mean);
        QCOMPARE(r->min, a.min);
        QCOMPARE(r->max, a.max);
        QCOMPARE(r->valid, a.valid);
        QCOMPARE(r->redraws, a.redraws);
        QVERIFY(r->binCounts == a.binCounts);
    }
    o.seed = 43;
    const MonteCarloResult d = pedestrianMonteCarlo(p, o);
    QVERIFY(d.p50.value != a.p50.value);
    // Same distribution: the two medians agree within their sampling errors.
    QVERIFY(std::abs(d.p50.value - a.p50.value) <
            (a.p50.ciHigh - a.p50.ciLow) + (d.p50.ciHigh - d.p50.ciLow));
    QVERIFY(std::abs(fromSI(a.best, "ft/s") - 49.867) < 0.05);
}

void TestPedestrianUncertainty::percentilesConverge()
{
    const PedestrianUncertaintyProblem p = speedFromThrow();
    MonteCarloOptions o;
    o.seed = 7;
    o.samples = 2000;
    const MonteCarloResult small = pedestrianMonteCarlo(p, o);
    o.samples = 128000;
    const MonteCarloResult large = pedestrianMonteCarlo(p, o);
    for (auto [s, l] : {std::pair{small.p05, large.p05}, std::pair{small.p50, large.p50},
                        std::pair{small.p95, large.p95}}) {
        QVERIFY(s.ciLow <= s.value && s.value <= s.ciHigh);
        // The large run's percentile lies inside the small run's confidence interval
        // (95 %; the seed is fixed, so this is a fixed check, not a flaky one).
        QVERIFY2(l.value >= s.ciLow && l.value <= s.ciHigh,
                 qPrintable(QString("p%1: %2 not in [%3, %4]")
                                .arg(s.p)
                                .arg(l.value)
                                .arg(s.ciLow)
                                .arg(s.ciHigh)));
        // The interval shrinks about as 1 / sqrt(N): 8x here, at least 5x.
        QVERIFY((s.ciHigh - s.ciLow) > 5.0 * (l.ciHigh - l.ciLow));
    }
    QVERIFY(large.p05.value < large.p50.value && large.p50.value < large.p95.value);
    QVERIFY(large.min <= large.p05.value && large.p95.value <= large.max);
}

void TestPedestrianUncertainty::singleInputStaysInsideTornado()
{
    // One uniform input through a monotone model: every sample lies between the tornado's
    // low and high values.
    PedestrianUncertaintyProblem p;
    p.inputs = arcCsiS8();
    p.uncertain["vc0"] = plusMinus(arcCsiS8().vc0, toSI(5.0, "ft/s"));
    p.quantity.output = "sp";
    const TornadoResult t = pedestrianTornado(p);
    MonteCarloOptions o;
    o.samples = 5000;
    const MonteCarloResult m = pedestrianMonteCarlo(p, o);
    QVERIFY(m.min >= t.rows[0].atLow - 1e-12);
    QVERIFY(m.max <= t.rows[0].atHigh + 1e-12);
    QCOMPARE(m.valid, std::size_t(5000));
    QCOMPARE(m.outsideDomain, std::size_t(0));
}

void TestPedestrianUncertainty::truncationAndDomainCounted()
{
    // fp normal with a large sd: draws <= 0 are redrawn and counted. vc0 reaching below
    // sqrt(2 a0 g s0) = 18 ft/s: those samples are outside the domain, counted by reason.
    PedestrianUncertaintyProblem p;
    p.inputs = arcCsiS8();
    p.uncertain["fp"] = normal(0.3, 0.3);
    p.uncertain["vc0"] = plusMinus(toSI(25.0, "ft/s"), toSI(10.0, "ft/s"));
    p.quantity.output = "sp";
    MonteCarloOptions o;
    o.samples = 10000;
    const MonteCarloResult m = pedestrianMonteCarlo(p, o);
    QCOMPARE(m.status, MonteCarloResult::Status::Ok);
    QVERIFY(m.redraws > 0);
    QCOMPARE(m.redrawsByInput.at("fp"), m.redraws);
    QVERIFY(m.outsideDomain > 0);
    QCOMPARE(m.outsideReasons.at("vehicle stops before separation"), m.outsideDomain);
    QCOMPARE(m.valid + m.outsideDomain, std::size_t(10000));
    // About (18.0 - 15) / 20 = 15 % of the speeds are too low.
    QVERIFY(m.outsideDomain > 1000 && m.outsideDomain < 2000);
    // The percentiles and the histogram use the valid samples only.
    std::size_t counted = 0;
    for (std::size_t c : m.binCounts)
        counted += c;
    QCOMPARE(counted, m.valid);
    for (const Percentile* q : {&m.p05, &m.p50, &m.p95})
        QVERIFY(std::isfinite(q->value) && q->value >= m.min && q->value <= m.max);
}

void TestPedestrianUncertainty::histogramCountsEverySample()
{
    const PedestrianUncertaintyProblem p = speedFromThrow();
    MonteCarloOptions o;
    o.samples = 3000;
    o.bins = 17;
    const MonteCarloResult m = pedestrianMonteCarlo(p, o);
    QCOMPARE(m.binCounts.size(), std::size_t(17));
    QCOMPARE(m.binEdges.size(), std::size_t(18));
    std::size_t total = 0;
    for (std::size_t c : m.binCounts)
        total += c;
    QCOMPARE(total, m.valid);
    QCOMPARE(m.binEdges.front(), m.min);
    QVERIFY(std::abs(m.binEdges.back() - m.max) < 1e-9);
}

void TestPedestrianUncertainty::cancel()
{
    const PedestrianUncertaintyProblem p = speedFromThrow();
    MonteCarloOptions o;
    o.samples = 50000;
    o.chunkSize = 1000;
    o.progress = [](double f) { return f < 0.1; };
    QCOMPARE(pedestrianMonteCarlo(p, o).status, MonteCarloResult::Status::Cancelled);
    o.progress = nullptr;
    o.samples = 0;
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, pedestrianMonteCarlo(p, o));
    o.samples = 20'000'000;
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, pedestrianMonteCarlo(p, o));
}

QTEST_APPLESS_MAIN(TestPedestrianUncertainty)
#include "test_pedestrianuncertainty.moc"
