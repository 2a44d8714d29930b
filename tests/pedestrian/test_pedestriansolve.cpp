// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Inverse problems of the Han-Brach model (pedestriansolve.h): solve after forward returns
// the input; no root, several roots and infeasible brackets give their messages; the
// published rest-separation, EDR point-of-impact and skid-to-impact examples
// (docs/pedestrian-throw.md, "Inverse problems users solve").
#include "pedestrian/solve.h"
#include "publishedcases.h"
#include "pedestrian/error.h"
#include "units/units.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {

/// The published rest-separation example: wrap, a0 = a2 = 0.9 g, fp = mu = 0.8, h = 4 ft,
/// s1 = 0, xL = 2 ft, alpha = 1, theta = 5 deg, phi = 0, m = 93.24 slug, mp = 5.44 slug.
PedestrianInputs restSeparationExample(double s0ft)
{
    PedestrianInputs in;
    in.a0 = in.a2 = 0.9;
    in.fp = in.mu = 0.8;
    in.h = toSI(4.0, "ft");
    in.xL = toSI(2.0, "ft");
    in.alpha = 1.0;
    in.theta = toSI(5.0, "deg");
    in.m = toSI(93.24, "slug");
    in.mp = toSI(5.44, "slug");
    in.s0 = toSI(s0ft, "ft");
    return in;
}

bool contains(const std::string& text, const char* part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

class TestPedestrianSolve : public QObject {
    Q_OBJECT
private slots:
    void solveAfterForward_data();
    void solveAfterForward();
    void noRoot();
    void multipleRoots();
    void infeasibleBracket();
    void bracketRestrictedToFeasiblePart();
    void badProblems();
    void solveMonotoneMatchesRobustSolve();
    void solveMonotoneFollowsTheUnknown_data();
    void solveMonotoneFollowsTheUnknown();
    void restSeparationPublished();
    void pointOfImpactFromEdr();
    void skidToImpact();
};

void TestPedestrianSolve::solveAfterForward_data()
{
    QTest::addColumn<QString>("unknown");
    QTest::addColumn<QString>("target");
    QTest::addColumn<double>("lo"); // bracket, SI (lo == hi: the default bracket)
    QTest::addColumn<double>("hi");
    QTest::newRow("vc0 from sp") << "vc0"
                                 << "sp" << 0.0 << 0.0;
    QTest::newRow("vc0 from d") << "vc0"
                                << "d" << 0.0 << 0.0;
    QTest::newRow("vc0 from R") << "vc0"
                                << "R" << 0.0 << 0.0;
    QTest::newRow("vc0 from s") << "vc0"
                                << "s" << 0.0 << 0.0;
    QTest::newRow("vc0 from tp") << "vc0"
                                 << "tp" << 0.0 << 0.0;
    QTest::newRow("fp from sp") << "fp"
                                << "sp" << 0.0 << 0.0;
    QTest::newRow("s0 from sc") << "s0"
                                << "sc" << 0.0 << 0.0;
    QTest::newRow("mu from s") << "mu"
                               << "s" << 0.0 << 0.0;
    QTest::newRow("theta from R") << "theta"
                                  << "R" << 0.0 << toSI(30.0, "deg");
    QTest::newRow("h from R") << "h"
                              << "R" << 0.0 << 0.0;
}

void TestPedestrianSolve::solveAfterForward()
{
    QFETCH(QString, unknown);
    QFETCH(QString, target);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const PedestrianInputs in = arcCsiS8();
    const PedestrianOutputs out = evaluatePedestrianChecked(in, ImpactType::Wrap);
    const PedestrianInputInfo* ui = findPedestrianInput(unknown.toStdString());
    const PedestrianOutputInfo* oi = findPedestrianOutput(target.toStdString());
    QVERIFY(ui && oi);
    PedestrianSolveProblem p;
    p.type = ImpactType::Wrap;
    p.inputs = in;
    p.inputs.*ui->member = 1.234; // ignored by the solve
    p.unknown = unknown.toStdString();
    p.target = target.toStdString();
    p.targetSI = out.*oi->member;
    if (hi > lo)
        p.bracket = std::make_pair(lo, hi);
    const PedestrianSolveResult r = solvePedestrian(p);
    QVERIFY2(r.status == PedestrianSolveResult::Status::Ok, r.message.c_str());
    const double expected = in.*ui->member;
    QVERIFY2(std::abs(r.value - expected) < 1e-8 * std::max(1.0, std::abs(expected)),
             qPrintable(QString("%1 vs %2").arg(r.value, 0, 'g', 12).arg(expected, 0, 'g', 12)));
    QVERIFY(std::abs(r.outputs.*oi->member - p.targetSI) < 1e-9);
    QCOMPARE(r.roots.size(), std::size_t(1));
}

void TestPedestrianSolve::noRoot()
{
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = toSI(5000.0, "ft");
    p.units = UnitSystem::Imperial;
    const PedestrianSolveResult r = solvePedestrian(p);
    QCOMPARE(r.status, PedestrianSolveResult::Status::NoRoot);
    QVERIFY(std::isnan(r.value));
    QVERIFY2(contains(r.message, "no vc0 in") && contains(r.message, "sp ranges from") &&
                 contains(r.message, "ft"),
             r.message.c_str());
    QVERIFY(r.targetMax < p.targetSI);
}

void TestPedestrianSolve::multipleRoots()
{
    // The flight range is largest near 40 deg: a range below the maximum is reached at a
    // low and at a high launch angle.
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.unknown = "theta";
    p.target = std::string(1, 'R'); // not = "R": GCC 12 -Wrestrict false positive
    p.targetSI = evaluatePedestrianChecked(arcCsiS8(), ImpactType::Wrap).R;
    p.bracket = std::make_pair(0.0, toSI(85.0, "deg"));
    const PedestrianSolveResult r = solvePedestrian(p);
    QCOMPARE(r.status, PedestrianSolveResult::Status::MultipleRoots);
    QCOMPARE(r.roots.size(), std::size_t(2));
    QVERIFY(std::isnan(r.value)); // never guessed
    QVERIFY(std::abs(r.roots[0] - arcCsiS8().theta) < 1e-8);
    QVERIFY(r.roots[1] > toSI(45.0, "deg"));
    QVERIFY2(contains(r.message, "2 values of theta") && contains(r.message, "not unique"),
             r.message.c_str());
}

void TestPedestrianSolve::infeasibleBracket()
{
    // S8: the vehicle needs vc0 > sqrt(2 a0 g s0) = 18.0 ft/s to reach separation.
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = toSI(20.0, "ft");
    p.bracket = std::make_pair(toSI(1.0, "ft/s"), toSI(15.0, "ft/s"));
    p.units = UnitSystem::Imperial;
    const PedestrianSolveResult r = solvePedestrian(p);
    QCOMPARE(r.status, PedestrianSolveResult::Status::Infeasible);
    QVERIFY2(contains(r.message, "stops before separation"), r.message.c_str());
    QVERIFY2(contains(r.message, "17.996 ft/s"), r.message.c_str());

    // An unknown other than vc0: a0 so large the vehicle stops within s0 everywhere.
    PedestrianSolveProblem q;
    q.inputs = arcCsiS8();
    q.inputs.vc0 = toSI(10.0, "ft/s");
    q.unknown = "a0";
    q.target = "sp";
    q.targetSI = toSI(20.0, "ft");
    q.ties = {{"a2", "a0"}};
    q.bracket = std::make_pair(0.5, 1.0);
    const PedestrianSolveResult rq = solvePedestrian(q);
    QCOMPARE(rq.status, PedestrianSolveResult::Status::Infeasible);
    QVERIFY2(contains(rq.message, "undefined for every a0"), rq.message.c_str());
}

void TestPedestrianSolve::bracketRestrictedToFeasiblePart()
{
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = toSI(74.9, "ft");
    p.bracket = std::make_pair(toSI(1.0, "ft/s"), toSI(100.0, "ft/s"));
    const PedestrianSolveResult r = solvePedestrian(p);
    QCOMPARE(r.status, PedestrianSolveResult::Status::Ok);
    QVERIFY(std::abs(fromSI(r.value, "ft/s") - 49.867) < 0.01);
    const double vmin = minimumSeparationSpeed(arcCsiS8());
    QVERIFY(std::abs(r.bracketUsed.first - vmin) < 1e-9);
    QVERIFY(!r.notes.empty());
    QVERIFY2(contains(r.notes.front(), "restricted") &&
                 contains(r.notes.front(), "stops before separation"),
             r.notes.front().c_str());

    // Unknown s0: beyond vc0^2 / (2 a0 g) the vehicle stops in contact; the scan finds the
    // edge and says so.
    PedestrianSolveProblem q;
    q.inputs = arcCsiS8();
    q.unknown = "s0";
    q.target = "sc";
    q.targetSI = evaluatePedestrianChecked(arcCsiS8(), ImpactType::Wrap).sc;
    q.bracket = std::make_pair(0.0, 30.0);
    const PedestrianSolveResult rq = solvePedestrian(q);
    QCOMPARE(rq.status, PedestrianSolveResult::Status::Ok);
    QVERIFY(std::abs(rq.value - arcCsiS8().s0) < 1e-8);
    const double edge = arcCsiS8().vc0 * arcCsiS8().vc0 / (2.0 * arcCsiS8().a0 * arcCsiS8().g);
    QVERIFY(std::abs(rq.bracketUsed.second - edge) < 1e-6);
    QVERIFY(!rq.notes.empty() && contains(rq.notes.back(), "feasible part"));
}

void TestPedestrianSolve::badProblems()
{
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = 10.0;
    p.unknown = "speed";
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, solvePedestrian(p));
    p.unknown = "vc0";
    p.target = "distance";
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, solvePedestrian(p));
    p.target = "sp";
    p.bracket = std::make_pair(10.0, 5.0);
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, solvePedestrian(p));
    p.bracket.reset();
    p.type = ImpactType::RiderVault;
    p.target = "d"; // the rider vault ignores the vehicle
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, solvePedestrian(p));
    // An impossible other input is a ModelError naming it.
    p.type = ImpactType::Wrap;
    p.target = "sp";
    p.inputs.h = -1.0;
    try {
        solvePedestrian(p);
        QFAIL("no error for h < 0");
    } catch (const ModelError& e) {
        QCOMPARE(e.field(), std::string("h"));
    } catch (const std::exception& e) {
        // evaluatePedestrian refuses h < 0 everywhere: an infeasible bracket is fine too.
        QFAIL(e.what());
    }
}

void TestPedestrianSolve::solveMonotoneMatchesRobustSolve()
{
    PedestrianInputs in = arcCsiS8();
    PedestrianOutputs out;
    double root = 0.0;
    const double target = toSI(60.0, "ft");
    QVERIFY(solveMonotone(in, ImpactType::Wrap, &PedestrianInputs::vc0, &PedestrianOutputs::sp,
                          target, 0.5, 100.0, root, out));
    PedestrianSolveProblem p;
    p.inputs = arcCsiS8();
    p.target = "sp";
    p.targetSI = target;
    QVERIFY(std::abs(solvePedestrian(p).value - root) < 1e-9);
    QVERIFY(std::abs(out.sp - target) < 1e-9);
    // Not bracketed: false, never a guess.
    QVERIFY(!solveMonotone(in, ImpactType::Wrap, &PedestrianInputs::vc0, &PedestrianOutputs::sp,
                           toSI(5000.0, "ft"), 0.5, 100.0, root, out));
}

void TestPedestrianSolve::solveMonotoneFollowsTheUnknown_data()
{
    QTest::addColumn<int>("type");
    QTest::addColumn<QString>("unknown");
    QTest::addColumn<double>("lo"); // bracket, SI
    QTest::addColumn<double>("hi");
    QTest::newRow("wrap, vc0") << int(ImpactType::Wrap) << "vc0" << 0.5 << 100.0;
    QTest::newRow("wrap, theta") << int(ImpactType::Wrap) << "theta" << 0.0 << toSI(30.0, "deg");
    QTest::newRow("wrap, phi") << int(ImpactType::Wrap) << "phi" << toSI(-5.0, "deg")
                               << toSI(5.0, "deg");
    QTest::newRow("rider vault, fp (mu = fp)") << int(ImpactType::RiderVault) << "fp" << 0.2 << 1.5;
}

void TestPedestrianSolve::solveMonotoneFollowsTheUnknown()
{
    // The solve resolves the impact type's fixed inputs and the angles' sines and cosines
    // once and keeps them between evaluations: at the root the outputs must be the model's
    // at the root's inputs, to the bit (stale angles or a stale mu = fp would differ).
    QFETCH(int, type);
    QFETCH(QString, unknown);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const ImpactType t = ImpactType(type);
    const PedestrianInputInfo* ui = findPedestrianInput(unknown.toStdString());
    QVERIFY(ui);
    const PedestrianInputs truth = applyImpactType(arcCsiS8(), t);
    const double target = evaluatePedestrianChecked(truth, t).sp;
    PedestrianInputs in = truth;
    in.*ui->member = 0.5 * (lo + hi);
    double root = 0.0;
    PedestrianOutputs out;
    QVERIFY(solveMonotone(in, t, ui->member, &PedestrianOutputs::sp, target, lo, hi, root, out));
    QCOMPARE(in.*ui->member, root);
    QVERIFY2(
        std::abs(root - truth.*ui->member) < 1e-8 * std::max(1.0, std::abs(root)),
        qPrintable(QString("%1 vs %2").arg(root, 0, 'g', 12).arg(truth.*ui->member, 0, 'g', 12)));
    const PedestrianOutputs fresh = evaluatePedestrianChecked(in, t);
    QCOMPARE(applyImpactType(in, t).mu, in.mu);
    for (const PedestrianOutputInfo& o : pedestrianOutputInfo())
        QVERIFY2(std::memcmp(&(out.*o.member), &(fresh.*o.member), sizeof(double)) == 0, o.name);
}

void TestPedestrianSolve::restSeparationPublished()
{
    // Pedestrian 20 ft beyond the car, d = -20 ft: "about 66.6 ft/s, 45 mph". The paper
    // does not give s0; s0 = 3.4 ft reproduces it (the solve for s0 at vc0 = 66.6 ft/s
    // below gives 3.38 ft; s0 = 0 would give 58.7 ft/s).
    PedestrianSolveProblem p;
    p.inputs = restSeparationExample(3.4);
    p.target = std::string(1, 'd'); // not = "d": GCC 12 -Wrestrict false positive
    p.targetSI = toSI(-20.0, "ft");
    p.ties = {{"a2", "a0"}};
    const PedestrianSolveResult r = solvePedestrian(p);
    QCOMPARE(r.status, PedestrianSolveResult::Status::Ok);
    QVERIFY2(std::abs(fromSI(r.value, "ft/s") - 66.6) < 0.1,
             qPrintable(QString::number(fromSI(r.value, "ft/s"))));
    QVERIFY(std::abs(fromSI(r.value, "mph") - 45.0) < 0.5);
    QVERIFY(std::abs(fromSI(r.outputs.d, "ft") + 20.0) < 1e-9);

    PedestrianSolveProblem q = p;
    q.inputs.vc0 = toSI(66.6, "ft/s");
    q.unknown = "s0";
    const PedestrianSolveResult rs = solvePedestrian(q);
    QCOMPARE(rs.status, PedestrianSolveResult::Status::Ok);
    QVERIFY(std::abs(fromSI(rs.value, "ft") - 3.38) < 0.01);
}

void TestPedestrianSolve::pointOfImpactFromEdr()
{
    // Published: EDR 29 mph pre-impact, vehicle and driver 3803 lb, pedestrian 135 lb:
    // momentum gives 0.99 mph against 1.03 mph recorded.
    const double v = toSI(29.0, "mph");
    const double m = parseQuantity("3803 lb", Dimension::Mass).si;
    const double mp = parseQuantity("135 lb", Dimension::Mass).si;
    QVERIFY(std::abs(fromSI(momentumDeltaV(v, m, mp), "mph") - 0.99) < 0.005);
    const DeltaVCheck c = checkDeltaV(v, m, mp, toSI(1.03, "mph"));
    QVERIFY(std::abs(fromSI(c.difference, "mph") + 0.036) < 0.005);
    QVERIFY(c.relative < 0.0 && c.relative > -0.05);

    // With fp = 0.65 the paper's s_p is 40.6 ft; it does not give the other inputs. With
    // a0 = a2 = 0.7 g, s0 = 5 ft, xL = 3 ft, h = 3 ft, theta = 5 deg, the impulse ratio
    // that gives s_p = 40.6 ft is solved for (it lands inside the published 0.3-1.0).
    PedestrianSolveProblem p;
    p.inputs.vc0 = v;
    p.inputs.a0 = p.inputs.a2 = 0.7;
    p.inputs.fp = 0.65;
    p.inputs.s0 = toSI(5.0, "ft");
    p.inputs.xL = toSI(3.0, "ft");
    p.inputs.h = toSI(3.0, "ft");
    p.inputs.theta = toSI(5.0, "deg");
    p.inputs.alpha = 1.0;
    p.inputs.m = m;
    p.inputs.mp = mp;
    p.unknown = "mu";
    p.target = "sp";
    p.targetSI = toSI(40.6, "ft");
    const PedestrianSolveResult r = solvePedestrian(p);
    QVERIFY2(r.status == PedestrianSolveResult::Status::Ok, r.message.c_str());
    QVERIFY(r.value > 0.65 && r.value < 1.0);

    // The pedestrian rests 120 ft down the road: impact at 120 - 40.6 = 79.4 ft, vehicle
    // rest at the impact plus s_c.
    const PointOfImpactResult poi = pointOfImpact(r.inputs, ImpactType::Wrap, toSI(120.0, "ft"));
    QVERIFY(std::abs(fromSI(poi.sp, "ft") - 40.6) < 1e-9);
    QVERIFY(std::abs(fromSI(poi.impact, "ft") - 79.4) < 1e-9);
    QVERIFY(std::abs(poi.vehicleRest - (poi.impact + poi.sc)) < 1e-12);
    QVERIFY(std::abs(poi.vehicleRest - poi.pedestrianRest - poi.outputs.d) < 1e-12);
}

void TestPedestrianSolve::skidToImpact()
{
    // v^2 = v_i^2 + 2 f g L. Published: 53.9 ft/s at impact, 41.5 ft at f = 0.35 ->
    // "62.4 ft/s, 42.6 mph". The formula as printed gives 61.97 ft/s (42.25 mph): the
    // published figure is 0.7 % higher (not reproducible from the stated inputs; 43.9 ft
    // or f = 0.37 would give it). The formula is checked exactly, the published value
    // within 1 %.
    const double vi = toSI(53.9, "ft/s"), L = toSI(41.5, "ft");
    const double v = skidToImpactSpeed(vi, 0.35, L);
    QVERIFY(std::abs(v * v - (vi * vi + 2.0 * 0.35 * kStandardGravity * L)) < 1e-9);
    QVERIFY(std::abs(fromSI(v, "ft/s") - 61.97) < 0.01);
    QVERIFY(std::abs(fromSI(v, "ft/s") - 62.4) / 62.4 < 0.01);
    QCOMPARE(skidToImpactSpeed(vi, 0.35, 0.0), vi);
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, skidToImpactSpeed(vi, -0.1, L));
    QVERIFY_THROWS_EXCEPTION(ReconstructionError, skidToImpactSpeed(vi, 0.35, -1.0));
}

QTEST_APPLESS_MAIN(TestPedestrianSolve)
#include "test_pedestriansolve.moc"
