// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Global least-squares fits of the Han-Brach model (pedestrianfit.h) against the published
// ARC-CSI 2017 trials (docs/pedestrian-throw.md, "Validation data"), synthetic data from the
// forward model, output limits as constraints, and the vaulted rider.
//
// Published fits: free a0 (= a2), fp, mu and theta (wrap, alpha = 1) or alpha (forward
// projection, theta = 0) inside the published bounds; vc0, s0, xL, h and the masses at the
// published values. The spec's targets are Q <= 0.330 (S8), 1.232 (M6), 0.081 (S2a), all
// below Q at the published parameters with the consistent tau_c (0.355, 1.233, 0.120).
#include "pedestrian/fit.h"
#include "publishedcases.h"
#include "pedestrian/error.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {

/// The published fit of one trial: four measurements s_p, s_c, tau_p, tau_c.
PedestrianFitProblem publishedProblem(const QString& test)
{
    PedestrianFitProblem p;
    double sp = 0, sc = 0, tp = 0, tc = 0;
    if (test == "S8") {
        p.type = ImpactType::Wrap;
        p.inputs = arcCsiS8();
        sp = 74.9, sc = 52.2, tp = 2.867, tc = 2.067;
    } else if (test == "M6") {
        p.type = ImpactType::Wrap;
        p.inputs = arcCsiM6();
        sp = 57.1, sc = 51.7, tp = 2.3, tc = 2.133;
    } else {
        p.type = ImpactType::ForwardProjection;
        p.inputs = arcCsiS2a();
        sp = 69.1, sc = 37.1, tp = 2.9, tc = 1.778;
    }
    p.free = {{"a0", 0.5, 0.9}, {"fp", 0.3, 1.0}, {"mu", 0.3, 1.0}};
    if (p.type == ImpactType::Wrap)
        p.free.push_back({"theta", 0.0, toSI(30.0, "deg")});
    else
        p.free.push_back({"alpha", 1.0, 1.3});
    p.ties = {{"a2", "a0", 1.0}};
    p.measured = {{"sp", toSI(sp, "ft"), defaultFitWeight("sp")},
                  {"sc", toSI(sc, "ft"), defaultFitWeight("sc")},
                  {"tp", tp, defaultFitWeight("tp")},
                  {"tc", tc, defaultFitWeight("tc")}};
    return p;
}

} // namespace

class TestPedestrianFit : public QObject {
    Q_OBJECT
private slots:
    void defaultWeights();
    void qualityAtPublishedParameters_data();
    void qualityAtPublishedParameters();
    void publishedTrials_data();
    void publishedTrials();
    void deterministic();
    void syntheticRecovery();
    void syntheticUnderdetermined();
    void outputLimitIsAConstraint();
    void infeasibleLimits();
    void cancel();
    void badProblems_data();
    void badProblems();
    void riderVault();
};

void TestPedestrianFit::defaultWeights()
{
    QCOMPARE(defaultFitWeight("sp"), 1.0);
    QCOMPARE(defaultFitWeight("sc"), 1.0);
    QCOMPARE(defaultFitWeight("tp"), 10.0);
    QCOMPARE(defaultFitWeight("tc"), 10.0);
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, defaultFitWeight("spp"));
}

void TestPedestrianFit::qualityAtPublishedParameters_data()
{
    QTest::addColumn<QString>("test");
    QTest::addColumn<double>("q");
    // The spec's Q at the published parameters with tau_c from v''_c0.
    QTest::newRow("S8") << "S8" << 0.355;
    QTest::newRow("M6") << "M6" << 1.233;
    QTest::newRow("S2a") << "S2a" << 0.120;
}

void TestPedestrianFit::qualityAtPublishedParameters()
{
    QFETCH(QString, test);
    QFETCH(double, q);
    const PedestrianFitProblem p = publishedProblem(test);
    // Inputs are published to three decimals: +-0.003 in Q.
    QVERIFY2(std::abs(fitQuality(p, p.inputs) - q) < 0.003,
             qPrintable(QString::number(fitQuality(p, p.inputs))));
}

void TestPedestrianFit::publishedTrials_data()
{
    QTest::addColumn<QString>("test");
    QTest::addColumn<double>("target");
    QTest::newRow("S8") << "S8" << 0.330;
    QTest::newRow("M6") << "M6" << 1.232;
    QTest::newRow("S2a") << "S2a" << 0.081;
}

void TestPedestrianFit::publishedTrials()
{
    QFETCH(QString, test);
    QFETCH(double, target);
    const PedestrianFitProblem p = publishedProblem(test);
    const PedestrianFitResult r = fitPedestrian(p);
    QCOMPARE(r.status, PedestrianFitResult::Status::Ok);
    QVERIFY2(r.Q <= target, qPrintable(QString("Q = %1 > %2").arg(r.Q).arg(target)));
    QVERIFY(r.Q < fitQuality(p, p.inputs)); // better than the published parameters
    // The reported Q is the quality function at the reported inputs, nothing added.
    QVERIFY(std::abs(fitQuality(p, r.inputs) - r.Q) < 1e-12);
    QCOMPARE(r.inputs.a2, r.inputs.a0); // the tie holds
    QCOMPARE(r.parameters.size(), std::size_t(4));
    for (const FitParameterResult& par : r.parameters) {
        QVERIFY(par.value >= par.lo && par.value <= par.hi);
        QVERIFY(par.profileLo <= par.value + 1e-12 && par.profileHi >= par.value - 1e-12);
        // Global: no point of any profile (the others re-fitted from many values of this
        // one) beats the reported minimum.
        QCOMPARE(par.profileX.size(), std::size_t(21));
        QCOMPARE(par.profileQ.size(), std::size_t(21));
        for (double q : par.profileQ)
            QVERIFY2(q >= r.Q - 1e-9, qPrintable(QString("%1 < %2").arg(q).arg(r.Q)));
    }
    // Residuals add up to Q.
    double sum = 0.0;
    for (const FitResidual& res : r.residuals)
        sum += res.contribution;
    QVERIFY(std::abs(sum - r.Q) < 1e-9);
    // a0 is fixed by s_c and tau_c (the vehicle outputs depend on it alone): determined,
    // with a finite standard error. Four measurements cannot fix four parameters along
    // the ridge: at least one parameter is flagged.
    QVERIFY(r.parameters[0].determined);
    QVERIFY(std::isfinite(r.parameters[0].stdError));
    int flagged = 0;
    for (const FitParameterResult& par : r.parameters)
        flagged += par.determined ? 0 : 1;
    QVERIFY(flagged >= 1);
}

void TestPedestrianFit::deterministic()
{
    const PedestrianFitProblem p = publishedProblem("M6");
    const PedestrianFitResult a = fitPedestrian(p), b = fitPedestrian(p);
    QCOMPARE(a.Q, b.Q);
    for (std::size_t k = 0; k < a.parameters.size(); ++k)
        QCOMPARE(a.parameters[k].value, b.parameters[k].value);
}

void TestPedestrianFit::syntheticRecovery()
{
    // Data from the forward model at known parameters; six measurements fix four inputs.
    PedestrianInputs truth =
        imperialInputs(49.867, 0.70, 0.55, 3.5, 0, 5.0, 1.0, 12.0, 0.75, 86.871, 1.834, 7.0);
    const PedestrianOutputs out = evaluatePedestrianChecked(truth, ImpactType::Wrap);
    PedestrianFitProblem p;
    p.type = ImpactType::Wrap;
    p.inputs = imperialInputs(49.867, 0.6, 0.6, 3.5, 0, 5.0, 1.0, 10.0, 0.6, 86.871, 1.834, 7.0);
    p.free = {
        {"a0", 0.5, 0.9}, {"fp", 0.3, 1.0}, {"mu", 0.3, 1.0}, {"theta", 0.0, toSI(30.0, "deg")}};
    p.ties = {{"a2", "a0", 1.0}};
    p.measured = {{"sp", out.sp, 1},  {"sc", out.sc, 1}, {"tp", out.tp, 10},
                  {"tc", out.tc, 10}, {"R", out.R, 1},   {"s", out.s, 1}};
    const PedestrianFitResult r = fitPedestrian(p);
    QCOMPARE(r.status, PedestrianFitResult::Status::Ok);
    QVERIFY(r.Q < 1e-10);
    const double expected[] = {truth.a0, truth.fp, truth.mu, truth.theta};
    for (std::size_t k = 0; k < 4; ++k) {
        const FitParameterResult& par = r.parameters[k];
        QVERIFY2(std::abs(par.value - expected[k]) < 1e-4 * (par.hi - par.lo),
                 qPrintable(QString::fromStdString(par.name)));
        QVERIFY2(par.determined, qPrintable(QString::fromStdString(par.note)));
        QVERIFY(std::isfinite(par.stdError));
    }
    QCOMPARE(r.correlation.size(), std::size_t(16));
    QVERIFY(std::abs(r.correlation[0] - 1.0) < 1e-9);
}

void TestPedestrianFit::syntheticUnderdetermined()
{
    // Only s_p and s_c: fp and mu trade off along a ridge of zero Q.
    PedestrianInputs truth =
        imperialInputs(49.867, 0.70, 0.55, 3.5, 0, 5.0, 1.0, 12.0, 0.75, 86.871, 1.834, 7.0);
    const PedestrianOutputs out = evaluatePedestrianChecked(truth, ImpactType::Wrap);
    PedestrianFitProblem p;
    p.type = ImpactType::Wrap;
    p.inputs = truth;
    p.free = {{"a0", 0.5, 0.9}, {"fp", 0.3, 1.0}, {"mu", 0.3, 1.0}};
    p.ties = {{"a2", "a0", 1.0}};
    p.measured = {{"sp", out.sp, 1}, {"sc", out.sc, 1}};
    const PedestrianFitResult r = fitPedestrian(p);
    QVERIFY(r.Q < 1e-10);
    QVERIFY(r.parameters[0].determined); // a0 from s_c
    QVERIFY(std::abs(r.parameters[0].value - truth.a0) < 1e-4);
    QVERIFY(!r.parameters[1].determined || !r.parameters[2].determined);
    QVERIFY(!std::isfinite(r.parameters[1].stdError));
    bool noted = false;
    for (const auto& n : r.notes)
        noted = noted || n.find("cannot determine") != std::string::npos;
    QVERIFY(noted);
}

void TestPedestrianFit::outputLimitIsAConstraint()
{
    PedestrianFitProblem p = publishedProblem("M6");
    const PedestrianFitResult free = fitPedestrian(p);
    // A flight-range window that excludes the unconstrained optimum's R.
    const double R0 = free.outputs.R;
    const double lo = R0 + toSI(2.0, "ft"), hi = R0 + toSI(4.0, "ft");
    p.limits = {{"R", lo, hi}};
    const PedestrianFitResult r = fitPedestrian(p);
    QCOMPARE(r.status, PedestrianFitResult::Status::Ok);
    QVERIFY(r.limitsSatisfied);
    QVERIFY2(r.outputs.R >= lo - 1e-9 && r.outputs.R <= hi + 1e-9,
             qPrintable(QString::number(fromSI(r.outputs.R, "ft"))));
    // Q is the plain quality function (no penalty term), and cannot beat the free fit.
    QVERIFY(std::abs(fitQuality(p, r.inputs) - r.Q) < 1e-12);
    QVERIFY(r.Q >= free.Q - 1e-9);
}

void TestPedestrianFit::infeasibleLimits()
{
    PedestrianFitProblem p = publishedProblem("M6");
    p.limits = {{"R", toSI(500.0, "ft"), toSI(600.0, "ft")}}; // out of reach
    const PedestrianFitResult r = fitPedestrian(p);
    QCOMPARE(r.status, PedestrianFitResult::Status::Infeasible);
    QVERIFY(!r.limitsSatisfied);
    QVERIFY(r.message.find("limits") != std::string::npos);
}

void TestPedestrianFit::cancel()
{
    const PedestrianFitProblem p = publishedProblem("S8");
    PedestrianFitOptions o;
    int calls = 0;
    o.progress = [&](double f) {
        ++calls;
        return f < 0.2;
    };
    const PedestrianFitResult r = fitPedestrian(p, o);
    QCOMPARE(r.status, PedestrianFitResult::Status::Cancelled);
    QVERIFY(calls > 0);

    std::atomic<bool> stop{true};
    PedestrianFitOptions o2;
    o2.cancel = &stop;
    QCOMPARE(fitPedestrian(p, o2).status, PedestrianFitResult::Status::Cancelled);

    // A cancel that arrives while NLopt polishes (the flag is set once the scan is done, and
    // the progress callback keeps saying "go on") must stop the fit too: NLopt wraps the
    // objective's exception in its own, which must not be taken for a failed step.
    std::atomic<bool> late{false};
    PedestrianFitOptions o3;
    o3.cancel = &late;
    o3.profilePoints = 0;
    o3.progress = [&](double f) {
        if (f > 0.0)
            late = true;
        return true;
    };
    QCOMPARE(fitPedestrian(p, o3).status, PedestrianFitResult::Status::Cancelled);
}

void TestPedestrianFit::badProblems_data()
{
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("field");
    QTest::newRow("unknown input") << 0 << "free";
    QTest::newRow("lo > hi") << 1 << "free/fp";
    QTest::newRow("tie to itself") << 2 << "tie/a2";
    QTest::newRow("unknown output") << 3 << "measured/spp";
    QTest::newRow("no measurement") << 4 << "measured";
    QTest::newRow("free and tied") << 5 << "tie/a2";
}

void TestPedestrianFit::badProblems()
{
    QFETCH(int, which);
    QFETCH(QString, field);
    PedestrianFitProblem p = publishedProblem("S8");
    switch (which) {
    case 0:
        p.free.push_back({"speed", 0.0, 1.0});
        break;
    case 1:
        p.free[1] = {"fp", 1.0, 0.3};
        break;
    case 2:
        p.ties = {{"a2", "a2", 1.0}};
        break;
    case 3:
        p.measured.push_back({"spp", 1.0, 1.0});
        break;
    case 4:
        p.measured.clear();
        break;
    case 5:
        p.free.push_back({"a2", 0.5, 0.9});
        break;
    }
    try {
        fitPedestrian(p);
        QFAIL("no ReconstructionError");
    } catch (const ReconstructionError& e) {
        QCOMPARE(QString::fromStdString(e.field()), field);
        QVERIFY(std::string(e.what()).size() > 10);
    }
}

void TestPedestrianFit::riderVault()
{
    // Published (docs/pedestrian-throw.md, "Inverse problems"): R = 43.8 ft, s = 32.4 ft gave
    // 53.9 ft/s, fp = 0.76, theta = 9.9 deg; h is not given. With theta held at 9.9 deg,
    // h = 3.3 ft reproduces the published speed and fp (found by scanning h).
    PedestrianFitProblem p;
    p.type = ImpactType::RiderVault;
    p.inputs.h = toSI(3.3, "ft");
    p.inputs.theta = toSI(9.9, "deg");
    p.inputs.fp = 0.7;
    p.inputs.vc0 = toSI(50.0, "ft/s");
    p.free = {{"vc0", toSI(20.0, "ft/s"), toSI(100.0, "ft/s")}, {"fp", 0.3, 1.2}};
    p.measured = {{"R", toSI(43.8, "ft"), 1.0}, {"s", toSI(32.4, "ft"), 1.0}};
    const PedestrianFitResult r = fitPedestrian(p);
    QCOMPARE(r.status, PedestrianFitResult::Status::Ok);
    QVERIFY(r.Q < 1e-8);
    QVERIFY(std::abs(fromSI(r.parameters[0].value, "ft/s") - 53.9) < 0.05);
    QVERIFY(std::abs(fromSI(r.parameters[0].value, "mph") - 36.8) < 0.05);
    QVERIFY(std::abs(r.parameters[1].value - 0.76) < 0.005);
    QCOMPARE(r.inputs.mu, r.inputs.fp); // mu tied to fp by the impact type
    QCOMPARE(r.inputs.xL, 0.0);
    bool lowerBound = false;
    for (const auto& n : r.notes)
        lowerBound = lowerBound || n.find("lower bound") != std::string::npos;
    QVERIFY(lowerBound);

    // With theta free as well, two measurements cannot fix three parameters: a zero-Q
    // ridge, theta flagged, and the speed's profile spans the published value.
    p.free.push_back({"theta", 0.0, toSI(30.0, "deg")});
    const PedestrianFitResult r3 = fitPedestrian(p);
    QVERIFY(r3.Q < 1e-8);
    QVERIFY(!r3.parameters[2].determined);
    QVERIFY(r3.parameters[0].profileLo < toSI(53.9, "ft/s"));
    QVERIFY(r3.parameters[0].profileHi > toSI(53.9, "ft/s"));
}

QTEST_APPLESS_MAIN(TestPedestrianFit)
#include "test_pedestrianfit.moc"
