// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Pedestrian CG and vehicle positions through the phases, and the throw-distance band:
// the phase boundaries must land on the model's own outputs (Han-Brach, docs/pedestrian-throw.md).

#include "pedestrian/trajectory.h"
#include "publishedcases.h"

#include <QTest>

#include <cmath>

using namespace trajecta::core;
using namespace trajecta::testing;

namespace {
constexpr double kTol = 1e-9; // m: the same equations, to rounding
} // namespace

class TestPedestrianTrajectory : public QObject {
    Q_OBJECT
private slots:
    void phaseBoundaries_data();
    void phaseBoundaries();
    void pathIsContinuousAndOrdered();
    void bandContainsCurve();
    void bandWithoutUncertaintyIsTheCurve();
};

void TestPedestrianTrajectory::phaseBoundaries_data()
{
    QTest::addColumn<double>("phiDeg");
    QTest::addColumn<double>("s1Ft");
    QTest::newRow("level, braking throughout") << 0.0 << 0.0;
    QTest::newRow("uphill 4 deg, 6 ft coasting") << 4.0 << 6.0;
    QTest::newRow("downhill 3 deg") << -3.0 << 0.0;
}

void TestPedestrianTrajectory::phaseBoundaries()
{
    QFETCH(double, phiDeg);
    QFETCH(double, s1Ft);
    PedestrianInputs in = arcCsiS8();
    in.phi = toSI(phiDeg, "deg");
    in.s1 = toSI(s1Ft, "ft");
    PedestrianOutputs out;
    QCOMPARE(evaluatePedestrian(in, ImpactType::Wrap, out), ModelStatus::Ok);

    const TrajectoryPoint launch = pedestrianAt(in, out, ImpactType::Wrap, out.t0);
    QVERIFY(std::abs(launch.x - in.xL) < kTol);
    QVERIFY(std::abs(launch.y - in.h) < kTol);
    // Landing: the flight range R from the launch point, on the road.
    const TrajectoryPoint landing = pedestrianAt(in, out, ImpactType::Wrap, out.tpI);
    QVERIFY(std::abs(landing.x - (in.xL + out.R)) < 1e-6);
    QVERIFY(std::abs(landing.y) < 1e-6);
    // Rest: the throw distance s_p.
    const TrajectoryPoint rest = pedestrianAt(in, out, ImpactType::Wrap, out.tp);
    QVERIFY(std::abs(rest.x - out.sp) < 1e-6);
    QCOMPARE(pedestrianAt(in, out, ImpactType::Wrap, out.tp + 5.0).phase, PedestrianPhase::Rest);
    // Vehicle: s0 at separation, s0 + s1 when braking starts, s_c at rest.
    QVERIFY(std::abs(vehicleFrontAt(in, out, ImpactType::Wrap, out.t0) - in.s0) < 1e-9);
    QVERIFY(std::abs(vehicleFrontAt(in, out, ImpactType::Wrap, out.tc1) - (in.s0 + in.s1)) < 1e-9);
    QVERIFY(std::abs(vehicleFrontAt(in, out, ImpactType::Wrap, out.tc) - out.sc) < 1e-6);
    QCOMPARE(vehicleFrontAt(in, out, ImpactType::Wrap, out.tc + 3.0), out.sc);
}

void TestPedestrianTrajectory::pathIsContinuousAndOrdered()
{
    const PedestrianInputs in = arcCsiS8();
    PedestrianOutputs out;
    QCOMPARE(evaluatePedestrian(in, ImpactType::Wrap, out), ModelStatus::Ok);
    const auto path = pedestrianPath(in, out, ImpactType::Wrap, 120);
    QVERIFY(path.size() >= 120);
    double apex = 0.0;
    for (size_t i = 1; i < path.size(); ++i) {
        QVERIFY(path[i].t >= path[i - 1].t);
        QVERIFY(path[i].x >= path[i - 1].x - 1e-12); // no drag back along the road
        QVERIFY(path[i].y >= 0.0);
        apex = std::max(apex, path[i].y);
    }
    QCOMPARE(path.back().phase, PedestrianPhase::Rest);
    QVERIFY(std::abs(path.back().x - out.sp) < 1e-6);
    // Apex of the parabola: h + (v_p0 sin theta)^2 / (2 g), sampled finely enough to 1 cm.
    const double vy = out.vp0 * std::sin(in.theta);
    QVERIFY(std::abs(apex - (in.h + vy * vy / (2.0 * in.g))) < 0.01);
}

void TestPedestrianTrajectory::bandContainsCurve()
{
    const PedestrianInputs in = arcCsiS8();
    UncertainInput fp;
    fp.member = &PedestrianInputs::fp;
    fp.mean = in.fp;
    fp.sd = 0.09;
    UncertainInput theta;
    theta.member = &PedestrianInputs::theta;
    theta.lo = toSI(10.0, "deg");
    theta.hi = toSI(22.0, "deg");
    const double v0 = toSI(20.0, "ft/s"), v1 = toSI(100.0, "ft/s");
    const ThrowBand a = throwDistanceBand(in, ImpactType::Wrap, v0, v1, 21, {fp, theta}, 300, 7);
    const ThrowBand b = throwDistanceBand(in, ImpactType::Wrap, v0, v1, 21, {fp, theta}, 300, 7);
    QCOMPARE(a.speed.size(), size_t(21));
    for (size_t i = 0; i < a.speed.size(); ++i) {
        QVERIFY(a.lo[i] <= a.sp[i] && a.sp[i] <= a.hi[i]);
        QVERIFY(a.hi[i] > a.lo[i]);
        QCOMPARE(a.lo[i], b.lo[i]); // fixed seed: reproducible
        if (i > 0)
            QVERIFY(a.sp[i] > a.sp[i - 1]); // throw distance grows with speed
    }
}

void TestPedestrianTrajectory::bandWithoutUncertaintyIsTheCurve()
{
    PedestrianInputs in = arcCsiS8();
    const ThrowBand c =
        throwDistanceBand(in, ImpactType::Wrap, toSI(49.867, "ft/s"), toSI(60.0, "ft/s"), 5);
    // At the published S8 speed the curve gives the published s_p = 74.9 ft (+-0.03).
    QVERIFY(std::abs(fromSI(c.sp.front(), "ft") - 74.9) < 0.03);
    for (size_t i = 0; i < c.sp.size(); ++i)
        QCOMPARE(c.lo[i], c.sp[i]);
    // Below the separation speed the model is undefined: NaN, not a number made up.
    const ThrowBand low = throwDistanceBand(in, ImpactType::Wrap, 0.5, 1.0, 3);
    QVERIFY(std::isnan(low.sp.front()));
}

QTEST_APPLESS_MAIN(TestPedestrianTrajectory)
#include "test_pedestriantrajectory.moc"
