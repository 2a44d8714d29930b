// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/montecarlo.h"

#include "edr/montecarlobatch.h"
#include "edr/montecarlosummary.h"
#include "edr/vehicle.h"
#include "stats/percentile.h"
#include "stats/random.h"
#include "stats/workers.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <latch>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace trajecta::core {

namespace {

constexpr double kHuge = std::numeric_limits<double>::infinity();

// A vehicle's samplers: mass, k^2 (MacInnis or measured) and the impulse centroid.
struct VehicleSampler {
    Sampler mass, length, wheelbase, factor, inertia, rx, ry;
    bool macInnis;
    explicit VehicleSampler(const EdrSampledVehicle& v)
        : mass(v.mass), length(v.length), wheelbase(v.wheelbase), factor(v.inertiaFactor),
          inertia(v.yawInertia), rx(v.impulseX), ry(v.impulseY), macInnis(v.macInnis)
    {
    }
    // m, k^2, r
    [[gnu::always_inline]] void operator()(RandomStream& rng, double& m, double& k2, Vec2& r,
                                           bool& rejected) const
    {
        m = mass(rng, rejected);
        if (macInnis) {
            // In turn: the operands of one product would be drawn in an unspecified order.
            const double l = length(rng, rejected);
            const double wb = wheelbase(rng, rejected);
            const double f = factor(rng, rejected);
            k2 = EdrVehicle::kMacInnisCoefficient * l * wb * f;
        } else
            k2 = inertia(rng, rejected) / m;
        r = {rx(rng, rejected), ry(rng, rejected)};
    }
    /// True when k^2 differs from sample to sample.
    bool k2Varies() const
    {
        if (macInnis)
            return !length.constant() || !wheelbase.constant() || !factor.constant();
        return !inertia.constant() || !mass.constant();
    }
};

// A vehicle's inputs to k^2 in the blocked loop, kept from block to block (drawBlock).
struct BlockVehicleColumns {
    alignas(64) double length[kEdrBlock]; // or the yaw inertia
    alignas(64) double wheelbase[kEdrBlock];
    alignas(64) double factor[kEdrBlock];
};

double vehicleBestK2(const EdrSampledVehicle& v)
{
    if (v.macInnis)
        return EdrVehicle::kMacInnisCoefficient * v.length.best * v.wheelbase.best *
               v.inertiaFactor.best;
    return v.yawInertia.best / v.mass.best;
}

// sin and cos of x0 + d from those of x0: Taylor polynomials for |d| < 0.35 rad (remainders
// below 1e-18, under double rounding), libm beyond. Angles in a Monte Carlo scatter around
// their best estimate, so this replaces most sincos calls.
[[gnu::always_inline]] inline void sinCosNear(double d, double s0, double c0, double& s, double& c)
{
    if (std::abs(d) < 0.35) {
        const double u = d * d;
        const double sd =
            d * (1.0 +
                 u * (-1.0 / 6 +
                      u * (1.0 / 120 + u * (-1.0 / 5040 +
                                            u * (1.0 / 362880 + u * (-1.0 / 39916800 +
                                                                     u * (1.0 / 6227020800.0)))))));
        const double cd =
            1.0 +
            u * (-0.5 + u * (1.0 / 24 +
                             u * (-1.0 / 720 +
                                  u * (1.0 / 40320 +
                                       u * (-1.0 / 3628800 +
                                            u * (1.0 / 479001600 + u * (-1.0 / 87178291200.0)))))));
        s = s0 * cd + c0 * sd;
        c = c0 * cd - s0 * sd;
        return;
    }
    const double x = std::atan2(s0, c0) + d;
    s = std::sin(x);
    c = std::cos(x);
}

// atan2(y, x) for a small angle (|y| < 0.1 x): the series to t^17 (remainder below 1e-19).
[[gnu::always_inline]] inline double atan2Near(double y, double x)
{
    if (x > 0.0 && std::abs(y) < 0.1 * x) {
        const double t = y / x, u = t * t;
        return t * (1.0 +
                    u * (-1.0 / 3 +
                         u * (1.0 / 5 +
                              u * (-1.0 / 7 +
                                   u * (1.0 / 9 + u * (-1.0 / 11 +
                                                       u * (1.0 / 13 +
                                                            u * (-1.0 / 15 + u * (1.0 / 17)))))))));
    }
    return std::atan2(y, x);
}

// What one Monte Carlo sample needs of the chain. The cut quantities are kept as a value
// and a positive scale (the quantity is value / scale), so that no division is needed.
struct ChainSample {
    Vec2 dv; // own CG delta-V, own frame
    double dvNorm;
    double dv1, dv1Scale; // |Delta v_1^CG|
    double dw1, dw1Scale; // |Delta omega_1|
    double dw2, dw2Scale; // |Delta omega_2|
    double closing;
};

// v / scale inside the cut, for scale > 0.
bool insideScaled(const std::optional<std::pair<double, double>>& cut, double v, double scale)
{
    return !cut || (v >= cut->first * scale && v <= cut->second * scale);
}

// The chain of solveEdrChain (edrcorrection.h) reduced to the Monte Carlo's outputs, with
// its divisions folded into four (a division is the dearest operation of the sample; the
// blocked loop is limited by them):
// - the 2 x 2 system (I + r_A x r / k^2) times k^2, whose determinant is k^4 that of the
//   chain, solved with one division: dv = k^2 adj(M) dv_A / det;
// - 1/gamma = 1 + h^2/k^2 = 1 + (r x dv)^2 / (k^2 |dv|^2) for each vehicle; the other
//   vehicle's delta-V is -(m / m_o) times dv turned into its frame (g), so its term is
//   1 + (r_o x g)^2 / (k_o^2 |dv|^2), and the mass ratio cancels there;
// - |dv_1| / (|dv_1| |cos phi|) is the same for either vehicle's delta-V, so with
//   P = |dv_1 . u| / (m / m_o) for vehicle 2's, the closing speed is
//   ((m_o + m) |dv|^2 k^2 k_o^2 + (r x dv)^2 m_o k_o^2 + m (r_o x g)^2 k^2)
//     / ((1 + e) P m_o k^2 k_o^2), one division.
// The test "monteCarloMatchesChain" holds it to solveEdrChain; chainLane (montecarlobatch.cpp)
// is the same operations in the same order. `c`, `s`: cos and sin of theta2.
[[gnu::always_inline]] inline bool sampleChain(const EdrChainInput& in, double c, double s, int own,
                                               ChainSample& o)
{
    const double k2 = in.k2;
    const Vec2 r = in.r, rA = in.rA;
    const double a = k2 + r.y * rA.y, b = -r.x * rA.y;
    const double cc = -r.y * rA.x, d = k2 + r.x * rA.x;
    const double det = a * d - b * cc;
    if (std::abs(det) < kR0LineTolerance * (k2 * k2))
        return false;
    const double q = k2 / det;
    const Vec2 dv{(d * in.dvA.x - b * in.dvA.y) * q, (-cc * in.dvA.x + a * in.dvA.y) * q};
    const double dv2 = dv.x * dv.x + dv.y * dv.y;
    if (dv2 == 0.0)
        return false;
    const double torque = r.x * dv.y - r.y * dv.x;
    const double m = in.m, mO = in.mOther, k2O = in.k2Other;
    const Vec2 g = own == 0 ? Vec2{c * dv.x + s * dv.y, -s * dv.x + c * dv.y}
                            : Vec2{c * dv.x - s * dv.y, s * dv.x + c * dv.y};
    const double tau = in.rOther.x * g.y - in.rOther.y * g.x;
    const double dvNorm = std::sqrt(dv2);
    const double proj = own == 0 ? std::abs(c * dv.x + s * dv.y) : std::abs(c * g.x + s * g.y);
    if (proj < 1e-9 * dvNorm)
        return false;
    const double num = (mO + m) * dv2 * k2 * k2O + torque * torque * mO * k2O + m * tau * tau * k2;
    o.dv = dv;
    o.dvNorm = dvNorm;
    o.dv1 = own == 0 ? dvNorm : m * dvNorm;
    o.dv1Scale = own == 0 ? 1.0 : mO;
    const double w = std::abs(torque), wO = m * std::abs(tau), wOScale = mO * k2O;
    o.dw1 = own == 0 ? w : wO;
    o.dw1Scale = own == 0 ? k2 : wOScale;
    o.dw2 = own == 0 ? wO : w;
    o.dw2Scale = own == 0 ? wOScale : k2;
    o.closing = num / ((1.0 + in.restitution) * proj * mO * k2 * k2O);
    return true;
}

bool passesCuts(const EdrSelectionCuts& cuts, const ChainSample& r)
{
    return insideScaled(cuts.dv1Cg, r.dv1, r.dv1Scale) && insideScaled(cuts.dw1, r.dw1, r.dw1Scale) &&
           insideScaled(cuts.dw2, r.dw2, r.dw2Scale);
}

// Everything the samples of a run share, prepared once: the samplers, the corridor, the
// cuts, and the best estimates the angles are drawn around (sinCosNear, atan2Near).
struct Kernel {
    int own;
    Sampler readL, readT, yaw, posX, posY, theta, eps;
    VehicleSampler ownV, otherV;
    bool sampleCorridor;
    EdrCorridor corridor;
    EdrSelectionCuts cuts;
    double flip;
    double yawBest, cyBest, syBest;
    double thetaBest, ctBest, stBest;
    Vec2 bestU;        // direction of the best own CG delta-V
    double pdofOrigin; // the best PDOF, the origin of the sampled ones

    // The blocked loop (montecarlobatch.h), `isa` its version. When every draw takes a
    // fixed count of uniforms (fixedDraws), a block's inputs are drawn as columns from its
    // uniforms at once (drawBlock); else sample by sample into the columns (drawSamples).
    bool blocked = false;
    bool fixedDraws = false;
    std::size_t perSample = 0; // uniforms a sample takes, with fixedDraws
    EdrBlockIsa isa = EdrBlockIsa::Baseline;
    EdrBlockConstants block;

    Kernel(const EdrMonteCarloInput& in, const EdrMonteCarloResult& best,
           EdrMonteCarloSettings::Loop loop)
        : own(in.ownVehicle == 2 ? 1 : 0), readL(in.readingLongitudinal), readT(in.readingLateral),
          yaw(in.mountingYaw), posX(in.positionX), posY(in.positionY), theta(in.theta2),
          eps(in.restitution), ownV(in.vehicles[own]), otherV(in.vehicles[1 - own]),
          sampleCorridor(in.sampleCorridor), corridor(in.corridor), cuts(in.cuts),
          flip(in.mirrored ? -1.0 : 1.0), yawBest(in.mountingYaw.best), cyBest(std::cos(yawBest)),
          syBest(std::sin(yawBest)), thetaBest(in.theta2.best), ctBest(std::cos(thetaBest)),
          stBest(std::sin(thetaBest))
    {
        const Vec2 dv = best.bestChain.dvCg[own];
        const double n = std::hypot(dv.x, dv.y);
        const bool ok = best.bestStatus == EdrStatus::Ok && n > 0.0;
        bestU = ok ? Vec2{dv.x / n, dv.y / n} : Vec2{1.0, 0.0};
        pdofOrigin = ok ? best.bestChain.pdof : 0.0;
        chooseLoop(loop);
    }

    // The samplers in the order draw() draws them; null for the corridor's two uniforms.
    std::vector<const Sampler*> drawOrder() const
    {
        std::vector<const Sampler*> order{&readL, &readT};
        if (sampleCorridor)
            order.insert(order.end(), {nullptr, nullptr});
        order.insert(order.end(), {&yaw, &posX, &posY});
        for (const VehicleSampler* v : {&ownV, &otherV}) {
            order.push_back(&v->mass);
            if (v->macInnis)
                order.insert(order.end(), {&v->length, &v->wheelbase, &v->factor});
            else
                order.push_back(&v->inertia);
            order.insert(order.end(), {&v->rx, &v->ry});
        }
        order.insert(order.end(), {&theta, &eps});
        return order;
    }

    void chooseLoop(EdrMonteCarloSettings::Loop loop)
    {
        using Loop = EdrMonteCarloSettings::Loop;
        bool fixed = true;
        for (const Sampler* p : drawOrder())
            fixed = fixed && (!p || p->fixedDraw());
        blocked = loop != Loop::Reference;
        fixedDraws = fixed;
        perSample = 0;
        for (const Sampler* p : drawOrder())
            perSample += !p || !p->constant() ? 1 : 0;
        const bool avx2 = edrBlockAvx2Available(), avx512 = edrBlockAvx512Available();
        isa = (loop == Loop::Auto || loop == Loop::Avx512) && avx512 ? EdrBlockIsa::Avx512
              : loop != Loop::Baseline && loop != Loop::Reference && avx2 ? EdrBlockIsa::Avx2
                                                                          : EdrBlockIsa::Baseline;
        block.own = own;
        block.flip = flip;
        block.yawVaries = !yaw.constant();
        block.thetaVaries = !theta.constant();
        block.cyBest = cyBest;
        block.syBest = syBest;
        block.ctBest = ctBest;
        block.stBest = stBest;
        block.bestUx = bestU.x;
        block.bestUy = bestU.y;
        block.pdofOrigin = pdofOrigin;
        const auto setCut = [](const std::optional<std::pair<double, double>>& c, bool& on,
                               double& lo, double& hi) {
            on = c.has_value();
            lo = on ? c->first : 0.0;
            hi = on ? c->second : 0.0;
        };
        setCut(cuts.dv1Cg, block.cutDv1, block.dv1Lo, block.dv1Hi);
        setCut(cuts.dw1, block.cutDw1, block.dw1Lo, block.dw1Hi);
        setCut(cuts.dw2, block.cutDw2, block.dw2Lo, block.dw2Hi);
    }

    // Draws the chain input of one sample (the corridor applied to the reading) and the
    // heading's cos and sin. False when a value had no draw inside its limits.
    [[gnu::always_inline]] bool draw(RandomStream& rng, EdrChainInput& c, double& ct,
                                     double& st) const
    {
        bool rejected = false;
        double l = readL(rng, rejected), t = readT(rng, rejected);
        if (sampleCorridor) {
            const double l0 = corridor.lower(l), l1 = corridor.upper(l);
            const double t0 = corridor.lower(t), t1 = corridor.upper(t);
            l = l0 + (l1 - l0) * rng.uniform();
            t = t0 + (t1 - t0) * rng.uniform();
        }
        t *= flip;
        double cy = cyBest, sy = syBest;
        if (!yaw.constant())
            sinCosNear(yaw(rng, rejected) - yawBest, syBest, cyBest, sy, cy);
        c.dvA = {cy * l - sy * t, sy * l + cy * t};
        c.rA = {posX(rng, rejected), posY(rng, rejected)};
        ownV(rng, c.m, c.k2, c.r, rejected);
        otherV(rng, c.mOther, c.k2Other, c.rOther, rejected);
        ct = ctBest;
        st = stBest;
        if (!theta.constant())
            sinCosNear(theta(rng, rejected) - thetaBest, stBest, ctBest, st, ct);
        c.restitution = eps(rng, rejected);
        return !rejected;
    }
    // A block's inputs, the values draw() would give: a whole block's uniforms from the
    // stream (RandomStream::fillColumns; kEdrBlock perSample of them, more than the n
    // samples need in the last block of a chunk, whose stream is then done with), sample
    // i's numbers i perSample on, one for each input that varies, in draw order, straight
    // into the inputs' columns as (base + width u) - offset. `scratch` holds kEdrBlock
    // perSample + 1 doubles. Whole blocks, so that the loops vectorise without a
    // remainder. The columns of constant inputs keep their values from block to block:
    // they are filled in the first block of a chunk (`first`), and the corridor's, which
    // it overwrites, in every block.
    void drawBlock(RandomStream& rng, double* scratch, std::size_t n, EdrBlockInputs& in,
                   BlockVehicleColumns (&vehicles)[2], bool first) const
    {
        // The varying inputs' columns in slot order: at most 21 slots, one for each input
        // and two for the corridor.
        UniformColumn slots[21];
        std::size_t count = 0;
        const auto column = [&](const Sampler& p, double* x, double offset = 0.0,
                                bool refill = false) {
            if (p.constant()) {
                if (first || refill)
                    std::fill(x, x + kEdrBlock, p.base() - offset);
                return;
            }
            slots[count++] = {p.base(), p.width(), offset, x};
        };
        // The corridor's uniforms as they are: (0 + 1 u) - 0 is u.
        alignas(64) double corridorU[2][kEdrBlock];
        column(readL, in.l, 0.0, sampleCorridor);
        column(readT, in.t, 0.0, sampleCorridor);
        if (sampleCorridor) {
            slots[count++] = {0.0, 1.0, 0.0, corridorU[0]};
            slots[count++] = {0.0, 1.0, 0.0, corridorU[1]};
        }
        column(yaw, in.yawD, yawBest);
        column(posX, in.rAx);
        column(posY, in.rAy);
        const auto vehicle = [&](const VehicleSampler& v, BlockVehicleColumns& c, double* m,
                                 double* rx, double* ry) {
            column(v.mass, m);
            if (v.macInnis) {
                column(v.length, c.length);
                column(v.wheelbase, c.wheelbase);
                column(v.factor, c.factor);
            } else
                column(v.inertia, c.length);
            column(v.rx, rx);
            column(v.ry, ry);
        };
        vehicle(ownV, vehicles[0], in.m, in.rx, in.ry);
        vehicle(otherV, vehicles[1], in.mO, in.rxO, in.ryO);
        column(theta, in.thetaD, thetaBest);
        column(eps, in.eps);
        rng.fillColumns(slots, count, kEdrBlock, scratch); // count == perSample
        if (sampleCorridor)
            for (std::size_t i = 0; i < n; ++i) {
                const double l0 = corridor.lower(in.l[i]), l1 = corridor.upper(in.l[i]);
                const double t0 = corridor.lower(in.t[i]), t1 = corridor.upper(in.t[i]);
                in.l[i] = l0 + (l1 - l0) * corridorU[0][i];
                in.t[i] = t0 + (t1 - t0) * corridorU[1][i];
            }
        const auto k2Column = [&](const VehicleSampler& v, const BlockVehicleColumns& c,
                                  const double* m, double* k2) {
            if (!first && !v.k2Varies())
                return;
            if (v.macInnis && v.length.constant() && v.wheelbase.constant())
                edrScaledColumn(isa,
                                EdrVehicle::kMacInnisCoefficient * c.length[0] * c.wheelbase[0],
                                c.factor, k2); // ((c l) wb) f: the constants' product once
            else if (v.macInnis)
                edrMacInnisColumn(isa, EdrVehicle::kMacInnisCoefficient, c.length, c.wheelbase,
                                  c.factor, k2);
            else
                for (std::size_t i = 0; i < kEdrBlock; ++i)
                    k2[i] = c.length[i] / m[i];
        };
        k2Column(ownV, vehicles[0], in.m, in.k2);
        k2Column(otherV, vehicles[1], in.mO, in.k2O);
    }
    // A block's inputs drawn sample by sample, in draw()'s order with its expressions, so
    // from the same random numbers: for normal or truncated inputs, whose draws take a
    // varying count of them. rejected[i]: a value of sample i had no draw inside its limits.
    void drawSamples(RandomStream& rng, std::size_t n, EdrBlockInputs& in, bool* rejected) const
    {
        for (std::size_t i = 0; i < n; ++i) {
            bool r = false;
            double l = readL(rng, r), t = readT(rng, r);
            if (sampleCorridor) {
                const double l0 = corridor.lower(l), l1 = corridor.upper(l);
                const double t0 = corridor.lower(t), t1 = corridor.upper(t);
                l = l0 + (l1 - l0) * rng.uniform();
                t = t0 + (t1 - t0) * rng.uniform();
            }
            in.l[i] = l;
            in.t[i] = t;
            in.yawD[i] = yaw.constant() ? 0.0 : yaw(rng, r) - yawBest;
            in.rAx[i] = posX(rng, r);
            in.rAy[i] = posY(rng, r);
            Vec2 rv;
            ownV(rng, in.m[i], in.k2[i], rv, r);
            in.rx[i] = rv.x;
            in.ry[i] = rv.y;
            otherV(rng, in.mO[i], in.k2O[i], rv, r);
            in.rxO[i] = rv.x;
            in.ryO[i] = rv.y;
            in.thetaD[i] = theta.constant() ? 0.0 : theta(rng, r) - thetaBest;
            in.eps[i] = eps(rng, r);
            rejected[i] = r;
        }
    }
    // Sample i of a block by the reference's own chain (sinCosNear, sampleChain, and
    // outputs with atan2Near): for the samples the block loop leaves to it. 0 accepted
    // (v filled), 1 failed, 2 cut.
    int referenceLane(const EdrBlockInputs& in, std::size_t i, double* v) const
    {
        double cy = cyBest, sy = syBest, ct = ctBest, st = stBest;
        if (!yaw.constant())
            sinCosNear(in.yawD[i], syBest, cyBest, sy, cy);
        if (!theta.constant())
            sinCosNear(in.thetaD[i], stBest, ctBest, st, ct);
        const double l = in.l[i], t = in.t[i] * flip;
        EdrChainInput c;
        c.ownVehicle = own + 1;
        c.dvA = {cy * l - sy * t, sy * l + cy * t};
        c.rA = {in.rAx[i], in.rAy[i]};
        c.m = in.m[i];
        c.k2 = in.k2[i];
        c.r = {in.rx[i], in.ry[i]};
        c.mOther = in.mO[i];
        c.k2Other = in.k2O[i];
        c.rOther = {in.rxO[i], in.ryO[i]};
        c.restitution = in.eps[i];
        ChainSample r;
        if (!sampleChain(c, ct, st, own, r))
            return kEdrFailed;
        if (!passesCuts(cuts, r))
            return kEdrCut;
        outputs(r, v);
        return kEdrAccepted;
    }
    // The outputs of an accepted sample: the PDOF as an angle from the best one, so that it
    // is continuous across +-180 deg.
    [[gnu::always_inline]] void outputs(const ChainSample& r, double* v) const
    {
        const double pdof = pdofOrigin + atan2Near(bestU.x * r.dv.y - bestU.y * r.dv.x,
                                                   bestU.x * r.dv.x + bestU.y * r.dv.y);
        v[0] = r.dv.x;
        v[1] = r.dv.y;
        v[2] = r.dvNorm;
        v[3] = pdof;
        v[4] = r.closing;
    }
};

// What a chunk reports: its counts and the extremes of its accepted outputs.
struct ChunkTally {
    std::size_t accepted = 0, failed = 0, cut = 0;
    std::array<double, kEdrOutputCount> lo, hi;
};

ChunkTally chunkTally(std::size_t accepted, std::size_t failed, std::size_t cut, const double* lo,
                      const double* hi)
{
    ChunkTally tally;
    tally.accepted = accepted;
    tally.failed = failed;
    tally.cut = cut;
    std::copy(lo, lo + kEdrOutputCount, tally.lo.begin());
    std::copy(hi, hi + kEdrOutputCount, tally.hi.begin());
    return tally;
}

// Samples [begin, end) from the stream (seed, chunk) one by one (the reference);
// `sink(v)` receives the outputs of every accepted sample, in sample order.
template <class Sink>
ChunkTally runChunkReference(const Kernel& kernel, std::uint64_t seed, std::uint64_t chunk,
                             std::size_t begin, std::size_t end, Sink& sink)
{
    // A local copy: the compiler then knows the output stores cannot change it.
    const Kernel k = kernel;
    RandomStream rng(seed, chunk);
    // Local extremes and counts, not a returned tally's: the output stores cannot alias them.
    double lo[kEdrOutputCount], hi[kEdrOutputCount];
    std::fill(lo, lo + kEdrOutputCount, kHuge);
    std::fill(hi, hi + kEdrOutputCount, -kHuge);
    std::size_t failed = 0, cut = 0, accepted = 0;
    EdrChainInput c;
    c.ownVehicle = k.own + 1;
    ChainSample r;
    for (std::size_t i = begin; i < end; ++i) {
        double ct, st;
        if (!k.draw(rng, c, ct, st) || !sampleChain(c, ct, st, k.own, r)) {
            ++failed;
            continue;
        }
        if (!passesCuts(k.cuts, r)) {
            ++cut;
            continue;
        }
        double v[kEdrOutputCount];
        k.outputs(r, v);
        for (int j = 0; j < kEdrOutputCount; ++j) {
            lo[j] = std::min(lo[j], v[j]);
            hi[j] = std::max(hi[j], v[j]);
        }
        sink(v);
        ++accepted;
    }
    return chunkTally(accepted, failed, cut, lo, hi);
}


// The same samples in blocks of kEdrBlock: the block's uniforms in one go, its inputs
// one array each (drawBlock), the chain over the block (edrChainBlock, vectorised), then
// the accepted samples to the sink in sample order, the reference redoing the few the
// block loop leaves to it. The numbers, and so the bits, are the reference's.
template <class Sink>
ChunkTally runChunkBlocked(const Kernel& kernel, std::uint64_t seed, std::uint64_t chunk,
                           std::size_t begin, std::size_t end, Sink& sink)
{
    const Kernel k = kernel;
    RandomStream rng(seed, chunk);
    // Value-initialised once: the block loop reads whole blocks, past n too. On the stack
    // (21 kB): from the heap, each chunk's allocation came back as fresh zeroed pages.
    EdrBlockInputs inputs{};
    EdrBlockOutputs outputs{};
    EdrBlockInputs* const in = &inputs;
    BlockVehicleColumns vehicleColumns[2];
    EdrBlockOutputs* const out = &outputs;
    std::vector<double> u(kEdrBlock * k.perSample + 1); // + 1: never empty
    bool rejected[kEdrBlock] = {};
    double lo[kEdrOutputCount], hi[kEdrOutputCount];
    std::fill(lo, lo + kEdrOutputCount, kHuge);
    std::fill(hi, hi + kEdrOutputCount, -kHuge);
    std::size_t failed = 0, cut = 0, accepted = 0;
    for (std::size_t b = begin; b < end; b += kEdrBlock) {
        const std::size_t n = std::min(kEdrBlock, end - b);
        if (k.fixedDraws)
            k.drawBlock(rng, u.data(), n, *in, vehicleColumns, b == begin);
        else
            k.drawSamples(rng, n, *in, rejected);
        edrChainBlock(k.isa, k.block, *in, n, *out);
        if (!k.fixedDraws)
            for (std::size_t i = 0; i < n; ++i)
                if (rejected[i])
                    out->status[i] = kEdrFailed;
        // A whole block accepted (most are) goes on as columns: its extremes vectorised
        // (sample by sample again when one is zero, whose sign the order decides) and the
        // sink taking the block at once when it can.
        if constexpr (requires { sink.block(out->v, n); }) {
            if (n == kEdrBlock && edrAllZero(out->status)) { // every sample accepted (0.0)
                double l[kEdrOutputCount], h[kEdrOutputCount];
                std::copy(lo, lo + kEdrOutputCount, l);
                std::copy(hi, hi + kEdrOutputCount, h);
                edrBlockExtremes(k.isa, out->v, l, h);
                bool zero = false;
                for (int j = 0; j < kEdrOutputCount; ++j)
                    zero = zero || l[j] == 0.0 || h[j] == 0.0;
                if (!zero) {
                    std::copy(l, l + kEdrOutputCount, lo);
                    std::copy(h, h + kEdrOutputCount, hi);
                    sink.block(out->v, n);
                    accepted += n;
                    continue;
                }
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            double v[kEdrOutputCount];
            int status = static_cast<int>(out->status[i]);
            if (status == kEdrReference)
                status = k.referenceLane(*in, i, v);
            else
                for (int j = 0; j < kEdrOutputCount; ++j)
                    v[j] = out->v[j][i];
            if (status != kEdrAccepted) {
                failed += status == kEdrFailed;
                cut += status == kEdrCut;
                continue;
            }
            for (int j = 0; j < kEdrOutputCount; ++j) {
                lo[j] = std::min(lo[j], v[j]);
                hi[j] = std::max(hi[j], v[j]);
            }
            sink(v);
            ++accepted;
        }
    }
    return chunkTally(accepted, failed, cut, lo, hi);
}

// Samples [begin, end) of chunk `chunk` by the loop the kernel chose.
template <class Sink>
ChunkTally runChunk(const Kernel& kernel, std::uint64_t seed, std::uint64_t chunk,
                    std::size_t begin, std::size_t end, Sink& sink)
{
    if (kernel.blocked)
        return runChunkBlocked(kernel, seed, chunk, begin, end, sink);
    return runChunkReference(kernel, seed, chunk, begin, end, sink);
}

// `bins` equal bins of [lo, lo + span]: the bin of a value. Signed conversion: one
// instruction, where double -> size_t needs a branch. The position is clamped to [0, last]
// before the conversion: an infinite span (extreme inputs) makes it NaN or infinite, and
// converting those is undefined. Written so that NaN gives 0 and both clamps stay
// branch-free (maxsd/minsd). The same function bins the kept columns and the re-drawn
// samples, so both summaries count alike.
struct Binning {
    double lo = 0.0, scale = 0.0, last = 0.0;
    Binning() = default;
    Binning(double lo_, double span, std::size_t bins)
        : lo(lo_), scale(span > 0.0 ? static_cast<double>(bins) / span : 0.0),
          last(static_cast<double>(static_cast<std::int64_t>(bins) - 1))
    {
    }
    [[gnu::always_inline]] std::size_t operator()(double v) const
    {
        return edrBinOf(v, lo, scale, last);
    }
    /// Bin b's own interval (the edges of a bin refined further).
    Binning inner(std::size_t b, std::size_t bins) const
    {
        if (scale == 0.0)
            return Binning(lo, 0.0, bins);
        const double l = lo + static_cast<double>(b) / scale;
        return Binning(l, lo + static_cast<double>(b + 1) / scale - l, bins);
    }
};

// The fine histogram (up to 128 sub-bins per reported bin, at most 65535 in all so that a
// sample's sub-bin fits 16 bits) that locates the percentiles, over [min, max].
Binning fineBinning(const EdrDistribution& d, int bins, std::size_t& sub)
{
    const std::size_t coarse = static_cast<std::size_t>(std::max(bins, 1));
    sub = std::clamp<std::size_t>(65535 / coarse, 1, 128);
    return Binning(d.min, d.max - d.min, coarse * sub);
}

// A value's reported bin: its fine bin (fineBinning) over `sub`, as b / sub =
// (b ceil(2^32 / sub)) >> 32 (exact for b, sub < 2^16), a multiplication where a division
// cost most of the summary's loop over the bins.
struct CoarseBin {
    Binning fine;
    std::uint64_t inverse;
    CoarseBin(const Binning& f, std::size_t sub)
        : fine(f), inverse(((std::uint64_t(1) << 32) + sub - 1) / sub)
    {
    }
    [[gnu::always_inline]] std::size_t operator()(double v) const
    {
        return static_cast<std::size_t>((fine(v) * inverse) >> 32);
    }
};

// Where the samples of ranks[q] sit: their bin and the samples before it.
struct RankBins {
    std::array<std::size_t, 3> bin{}, before{};
};

RankBins locateRanks(const std::vector<std::uint32_t>& fine,
                     const std::array<std::size_t, 3>& ranks)
{
    RankBins rb;
    std::size_t cum = 0, b = 0; // the ranks ascend: each search goes on from the last
    for (int q = 0; q < 3; ++q) {
        while (cum + fine[b] <= ranks[q])
            cum += fine[b++];
        rb.bin[q] = b;
        rb.before[q] = cum;
    }
    return rb;
}

std::array<std::size_t, 3> percentileRanks(std::size_t n)
{
    return {percentileRank(0.05, n), percentileRank(0.50, n), percentileRank(0.95, n)};
}

std::size_t checkedSamples(std::size_t n)
{
    if (n > kEdrMaxSamples)
        throw std::invalid_argument("Monte Carlo samples: " + std::to_string(n) +
                                    " is more than the " + std::to_string(kEdrMaxSamples) +
                                    " a run keeps");
    return n;
}

unsigned threadCount(unsigned requested, std::size_t chunks)
{
    unsigned threads = requested ? requested : std::thread::hardware_concurrency();
    return static_cast<unsigned>(
        std::clamp<std::size_t>(threads ? threads : 1, 1, chunks ? chunks : 1));
}

// One pass over the samples: every chunk from `first` on, on `threads` threads,
// `work(thread, chunk, begin, end)`; progress is reported as done0 + share * (fraction of
// this pass). `prologue(thread)` runs on each thread before its first chunk, and
// `epilogue(thread)` after its last. False when the progress callback cancelled.
struct NoHook {
    void operator()(unsigned) const {}
};

template <class Work, class Prologue = NoHook, class Epilogue = NoHook>
bool sweep(Workers& workers, std::size_t n, unsigned threads, const EdrMonteCarloSettings& s,
           double done0, double share, Work&& work, std::size_t first = 0, Prologue&& prologue = {},
           Epilogue&& epilogue = {})
{
    const std::size_t chunks = (n + EdrMonteCarlo::kChunk - 1) / EdrMonteCarlo::kChunk;
    const std::size_t total = n - std::min(n, first * EdrMonteCarlo::kChunk);
    std::atomic<std::size_t> next{first}, done{0};
    std::atomic<bool> cancel{false};
    const auto worker = [&](unsigned thread) {
        prologue(thread);
        for (;;) {
            const std::size_t chunk = next.fetch_add(1);
            if (chunk >= chunks || cancel.load(std::memory_order_relaxed))
                break;
            const std::size_t begin = chunk * EdrMonteCarlo::kChunk;
            const std::size_t end = std::min(n, begin + EdrMonteCarlo::kChunk);
            work(thread, chunk, begin, end);
            const std::size_t d = done.fetch_add(end - begin) + (end - begin);
            const double f = std::min(1.0, done0 + share * static_cast<double>(d) / double(total));
            if (s.progress && !s.progress(f))
                cancel = true;
        }
        epilogue(thread);
    };
    workers.run(threads, worker);
    return !cancel.load();
}

// Adds up the chunks' counts and returns the columns' extremes.
std::array<std::pair<double, double>, kEdrOutputCount>
addTallies(EdrMonteCarloResult& result, const std::vector<ChunkTally>& tallies)
{
    std::array<std::pair<double, double>, kEdrOutputCount> range;
    range.fill({kHuge, -kHuge});
    for (const ChunkTally& t : tallies) {
        result.accepted += t.accepted;
        result.failed += t.failed;
        result.cut += t.cut;
        for (int j = 0; j < kEdrOutputCount; ++j)
            range[j] = {std::min(range[j].first, t.lo[j]), std::max(range[j].second, t.hi[j])};
    }
    return range;
}

// Each output's best estimate and extremes, before its histogram and percentiles.
void startDistributions(EdrMonteCarloResult& result, int own,
                        const std::array<std::pair<double, double>, kEdrOutputCount>& range)
{
    const Vec2 bestDv = result.bestChain.dvCg[own];
    const double best[kEdrOutputCount] = {bestDv.x, bestDv.y, std::hypot(bestDv.x, bestDv.y),
                                          result.bestChain.pdof, result.bestChain.closingSpeed};
    for (int j = 0; j < kEdrOutputCount; ++j) {
        EdrDistribution& d = result.outputs[j];
        d.best = best[j];
        if (result.accepted == 0)
            continue;
        d.min = d.histogram.lo = range[j].first;
        d.max = d.histogram.hi = range[j].second;
    }
}

// ---- Above the in-memory limit: the same summary from samples drawn again ----------------
//
// A chunk's samples depend only on (seed, chunk), so a pass can draw them again instead of
// keeping them. Chunk 0, drawn first, gives provisional bins (its range widened, 65535
// bins). Pass 1 counts, finds the extremes and histograms every output on the provisional
// bins, which locates the bin of each percentile's rank; pass 2 counts the reported
// histogram on the exact range (the kept columns' bins) and gathers the samples of the
// located bins, whose order statistic at the rank is the percentile, as for kept columns.
// A bin holding more than gatherLimit (kEdrGatherLimit) samples (a heavy tail stretches the range,
// or the provisional range missed) is divided again, 4096 ways, in a further pass, until it holds
// few enough or a single value. The percentiles are therefore the same exact order
// statistics, with memory bounded by the histograms and the gathered bins.

constexpr std::size_t kRefineBins = 4096;
constexpr std::size_t kPilotBins = 65535;
constexpr int kMaxRefinements = 24;

// One percentile being found: the nested bins its rank lies in, its rank among the samples
// of the innermost bin, and how many samples that bin holds.
struct RankSearch {
    int column = 0;
    double* result = nullptr;
    std::vector<std::pair<Binning, std::size_t>> chain; // binning and the bin taken
    std::size_t rank = 0, count = 0;
    bool done = false;
    EdrMonteCarloResult* owner = nullptr; // where the first search pass stores the histograms
    /// True when v lies in the bins inside the outermost one (the caller checked that).
    [[gnu::always_inline]] bool holdsInner(const double* v) const
    {
        const double x = v[column];
        for (std::size_t k = 1; k < chain.size(); ++k)
            if (chain[k].first(x) != chain[k].second)
                return false;
        return true;
    }
};

// What one thread finds in a pass for one search: the gathered samples, or the counts of
// the innermost bin divided again and the extremes of its samples.
struct SearchScratch {
    std::vector<double> bucket;
    std::vector<std::uint32_t> counts;
    double lo = kHuge, hi = -kHuge;
};

// The provisional bins: chunk 0's extremes widened by their spread on each side, 65535
// bins. Samples outside fall into the end bins; a search that lands there divides them
// further (or, with kept columns, bins their samples one by one).
std::array<Binning, kEdrOutputCount> pilotFromChunk(const ChunkTally& t,
                                                    std::size_t bins = kPilotBins)
{
    std::array<Binning, kEdrOutputCount> binning;
    for (int j = 0; j < kEdrOutputCount; ++j) {
        const bool any = t.lo[j] <= t.hi[j]; // chunk 0 accepted a sample
        const double lo = any ? t.lo[j] : 0.0, w = any ? t.hi[j] - t.lo[j] : 0.0;
        binning[j] = Binning(lo - w, 3.0 * w, bins);
    }
    return binning;
}

// The bins of the first re-drawn pass: from chunk 0, drawn once more beforehand (1/64 of
// the samples at 2^20).
std::array<Binning, kEdrOutputCount> pilotBinning(const Kernel& kernel,
                                                  const EdrMonteCarloSettings& s, std::size_t n)
{
    auto none = [](const double*) {};
    return pilotFromChunk(runChunk(kernel, s.seed, 0, 0, std::min(n, EdrMonteCarlo::kChunk), none));
}

// Pass 1: the counts, the extremes, and the histograms on the pilot's bins, added up over
// the threads; starts the searches of the three percentiles of each output.
bool countingPass(Workers& workers, const Kernel& kernel, const EdrMonteCarloSettings& s,
                  unsigned threads, EdrMonteCarloResult& result, std::vector<RankSearch>& searches)
{
    const std::size_t n = result.samples;
    const auto pilot = pilotBinning(kernel, s, n);
    std::vector<ChunkTally> tallies((n + EdrMonteCarlo::kChunk - 1) / EdrMonteCarlo::kChunk);
    std::vector<std::vector<std::uint32_t>> counts(threads * kEdrOutputCount,
                                                   std::vector<std::uint32_t>(kPilotBins, 0));
    const bool ok = sweep(workers, n, threads, s, 0.0, 0.5,
                          [&](unsigned t, std::size_t chunk, std::size_t b, std::size_t e) {
                              std::vector<std::uint32_t>* c = &counts[t * kEdrOutputCount];
                              auto sink = [&](const double* v) {
                                  for (int j = 0; j < kEdrOutputCount; ++j)
                                      ++c[j][pilot[j](v[j])];
                              };
                              tallies[chunk] = runChunk(kernel, s.seed, chunk, b, e, sink);
                          });
    startDistributions(result, kernel.own, addTallies(result, tallies));
    if (!ok || result.accepted == 0)
        return ok;
    const std::array<std::size_t, 3> ranks = percentileRanks(result.accepted);
    for (int j = 0; j < kEdrOutputCount; ++j) {
        std::vector<std::uint32_t>& fine = counts[static_cast<std::size_t>(j)];
        for (unsigned t = 1; t < threads; ++t)
            for (std::size_t b = 0; b < kPilotBins; ++b)
                fine[b] += counts[t * kEdrOutputCount + static_cast<std::size_t>(j)][b];
        EdrDistribution& d = result.outputs[j];
        const RankBins rb = locateRanks(fine, ranks);
        double* targets[3] = {&d.p05, &d.p50, &d.p95};
        for (int q = 0; q < 3; ++q)
            searches.push_back({j,
                                targets[q],
                                {{pilot[j], rb.bin[q]}},
                                ranks[q] - rb.before[q],
                                fine[rb.bin[q]],
                                false});
    }
    return ok;
}

// The reported histograms, counted during the first search pass: the kept columns' fine
// bins over [min, max] (fineBinning), `sub` of them to a reported bin.
struct HistogramCounter {
    std::vector<CoarseBin> coarseOf;
    std::vector<std::vector<std::uint64_t>> counts; // [thread * outputs + output][bin]
    HistogramCounter(const EdrMonteCarloResult& result, int bins, unsigned threads)
        : counts(threads * kEdrOutputCount,
                 std::vector<std::uint64_t>(static_cast<std::size_t>(std::max(bins, 1)), 0))
    {
        for (int j = 0; j < kEdrOutputCount; ++j) {
            std::size_t sub = 1;
            const Binning fine = fineBinning(result.outputs[j], bins, sub);
            coarseOf.emplace_back(fine, sub);
        }
    }
    [[gnu::always_inline]] void add(unsigned t, const double* v)
    {
        std::vector<std::uint64_t>* c = &counts[t * kEdrOutputCount];
        for (int j = 0; j < kEdrOutputCount; ++j)
            ++c[j][coarseOf[j](v[j])];
    }
    void store(EdrMonteCarloResult& result) const
    {
        for (std::size_t j = 0; j < std::size_t(kEdrOutputCount); ++j) {
            auto& h = result.outputs[j].histogram.counts;
            h.assign(counts[j].size(), 0);
            for (std::size_t t = 0; t < counts.size() / kEdrOutputCount; ++t)
                for (std::size_t b = 0; b < h.size(); ++b)
                    h[b] += counts[t * kEdrOutputCount + j][b];
        }
    }
};

// What a pass found for one search, over all threads: selects the percentile from the
// gathered samples, or takes the refined bin that holds the rank.
void advanceSearch(RankSearch& r, const std::vector<SearchScratch*>& parts, bool gathered,
                   const Binning& refine)
{
    if (gathered) {
        std::vector<double> all;
        all.reserve(r.count);
        for (const SearchScratch* p : parts)
            all.insert(all.end(), p->bucket.begin(), p->bucket.end());
        if (r.rank >= all.size()) // cannot happen: a pass draws the same samples again
            throw std::logic_error("EDR Monte Carlo: a re-drawn pass differs from the first");
        const auto k = all.begin() + static_cast<std::ptrdiff_t>(r.rank);
        std::nth_element(all.begin(), k, all.end());
        *r.result = *k;
        r.done = true;
        return;
    }
    double lo = kHuge, hi = -kHuge;
    std::vector<std::uint32_t> counts(kRefineBins, 0);
    for (const SearchScratch* p : parts) {
        lo = std::min(lo, p->lo);
        hi = std::max(hi, p->hi);
        for (std::size_t b = 0; b < kRefineBins; ++b)
            counts[b] += p->counts[b];
    }
    if (lo == hi) { // every sample of the bin has the same value
        *r.result = lo;
        r.done = true;
        return;
    }
    std::size_t before = 0, b = 0;
    while (before + counts[b] <= r.rank)
        before += counts[b++];
    r.chain.push_back({refine, b});
    r.rank -= before;
    r.count = counts[b];
}

// Passes 3, 4, ...: gathers the samples of every search's bin that holds few enough, and
// divides the others again, until every percentile is found.
bool searchPasses(Workers& workers, const Kernel& kernel, const EdrMonteCarloSettings& s,
                  unsigned threads, std::size_t n, std::vector<RankSearch>& searches,
                  HistogramCounter& histograms, std::size_t& passes)
{
    for (int pass = 0;; ++pass) {
        std::vector<RankSearch*> open;
        for (RankSearch& r : searches)
            if (!r.done)
                open.push_back(&r);
        if (open.empty())
            return true;
        const std::size_t m = open.size();
        std::vector<char> gather(m);
        std::vector<Binning> refine(m);
        for (std::size_t i = 0; i < m; ++i) {
            gather[i] = open[i]->count <= s.gatherLimit || pass >= kMaxRefinements;
            const auto& [binning, bin] = open[i]->chain.back();
            refine[i] = binning.inner(bin, kRefineBins);
        }
        std::vector<SearchScratch> scratch(threads * m);
        for (std::size_t i = 0; i < threads * m; ++i)
            if (!gather[i % m])
                scratch[i].counts.assign(kRefineBins, 0);
        // Progress: pass 1 was the first half, each search pass half of what is left.
        const double share = 0.5 * std::pow(0.5, pass);
        // Every search's outermost bins are its output's pilot bins (countingPass): a
        // sample's pilot bin is found once per output, and a search looks further only
        // when the sample lies in its outermost bin (few do).
        std::array<bool, kEdrOutputCount> pilotNeeded{};
        std::array<Binning, kEdrOutputCount> pilot{};
        std::vector<int> column(m);
        std::vector<std::size_t> outer(m);
        for (std::size_t i = 0; i < m; ++i) {
            column[i] = open[i]->column;
            outer[i] = open[i]->chain.front().second;
            pilotNeeded[column[i]] = true;
            pilot[column[i]] = open[i]->chain.front().first;
        }
        const auto work = [&](unsigned t, std::size_t chunk, std::size_t b, std::size_t e) {
            SearchScratch* own = &scratch[t * m];
            auto sink = [&](const double* v) {
                if (pass == 0)
                    histograms.add(t, v);
                std::size_t bin[kEdrOutputCount];
                for (int j = 0; j < kEdrOutputCount; ++j)
                    bin[j] = pilotNeeded[j] ? pilot[j](v[j]) : 0;
                for (std::size_t i = 0; i < m; ++i) {
                    if (bin[column[i]] != outer[i] || !open[i]->holdsInner(v))
                        continue;
                    const double x = v[open[i]->column];
                    if (gather[i]) {
                        own[i].bucket.push_back(x);
                        continue;
                    }
                    ++own[i].counts[refine[i](x)];
                    own[i].lo = std::min(own[i].lo, x);
                    own[i].hi = std::max(own[i].hi, x);
                }
            };
            runChunk(kernel, s.seed, chunk, b, e, sink);
        };
        const bool ok = sweep(workers, n, threads, s, 1.0 - share, share, work);
        ++passes;
        if (!ok)
            return false;
        if (pass == 0)
            histograms.store(*searches.front().owner);
        for (std::size_t i = 0; i < m; ++i) {
            std::vector<SearchScratch*> parts;
            for (unsigned t = 0; t < threads; ++t)
                parts.push_back(&scratch[t * m + i]);
            advanceSearch(*open[i], parts, gather[i], refine[i]);
        }
    }
}

// A column of n doubles, not zero-filled (every element read was written). On Linux a
// column of 2 MiB or more is aligned to 2 MiB and offered to transparent huge pages: its
// first touch then costs one page fault per 2 MiB instead of one per 4 KiB (the faults
// were a quarter of a 10^6-sample command-line run). A smaller one is not: a huge page is
// zeroed whole on its first touch, which made a 10^4-sample run 2.5 ms dearer.
double* allocateColumn(std::size_t n)
{
    constexpr std::size_t kHuge2M = std::size_t(2) << 20;
    const bool huge = n * sizeof(double) >= kHuge2M;
    const std::size_t align = huge ? kHuge2M : 64;
    const std::size_t bytes = std::max<std::size_t>(
        (n * sizeof(double) + align - 1) / align * align, align);
    void* p = std::aligned_alloc(align, bytes);
    if (!p)
        throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (huge)
        madvise(p, bytes, MADV_HUGEPAGE); // advice only: without it the column works the same
#endif
    return static_cast<double*>(p);
}

// The whole summary from samples drawn again (no column kept).
void redrawnRun(Workers& workers, const Kernel& kernel, const EdrMonteCarloSettings& s,
                unsigned threads, EdrMonteCarloResult& result)
{
    std::vector<RankSearch> searches;
    result.cancelled = !countingPass(workers, kernel, s, threads, result, searches);
    result.passes = 1;
    if (result.cancelled || result.accepted == 0)
        return;
    for (RankSearch& r : searches)
        r.owner = &result;
    HistogramCounter histograms(result, s.bins, threads);
    // Each pass of the searches draws the samples once more.
    result.cancelled =
        !searchPasses(workers, kernel, s, threads, result.samples, searches, histograms,
                      result.passes);
}

// ---- Kept in memory: the summary from columns binned while sampling ----------------------
//
// Up to keepLimit samples a run keeps, of each accepted sample, dv_cg_x, dv_cg_y and the
// closing speed (|dv_cg| and the PDOF follow from the first two by the chain's own
// operations, so they are not stored), and each output's bin among the provisional bins
// of pilotFromChunk (16 bits). Chunk 0 is drawn first and sets them; every block is binned
// while its outputs are still in the cache, into each thread's counts, so the columns are
// written once and never read whole again:
// - the counts, added up, say which provisional bin holds each percentile's rank; its
//   samples are gathered and the order statistic selected among them (nth_element);
// - the reported histogram is over [min, max], known only at the end. Binning is
//   monotonic, so a provisional bin whose values all fall inside one reported bin adds its
//   count to that bin; only the samples of the few provisional bins that straddle an edge
//   of a reported bin (about one per edge) are binned one by one from their values.
// One scan of the 16-bit bins finds the samples of both kinds. The counts and percentiles
// are those of binning and sorting every value.

constexpr int kKeptColumns = 3;
constexpr int kKeptColumnOf[kEdrOutputCount] = {0, 1, -1, -1, 2}; // -1: derived

// With SSE2 the stores bypass the cache: the columns are read back only in a few places,
// after every chunk is done; finish() orders them before that.
template <class T> void streamCopy(T* __restrict dst, const T* __restrict src, std::size_t n)
{
    std::size_t i = 0;
#if defined(__SSE2__)
    constexpr std::size_t kStep = 16 / sizeof(T);
    for (; i < n && reinterpret_cast<std::uintptr_t>(dst + i) % 16 != 0; ++i)
        dst[i] = src[i];
    for (; i + kStep <= n; i += kStep)
        _mm_stream_si128(reinterpret_cast<__m128i*>(dst + i),
                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
#endif
    for (; i < n; ++i)
        dst[i] = src[i];
}

// The first chunks' kept columns, written before the provisional bins are known, with
// plain stores: they are read back at once to be binned.
struct ValueSink {
    double* const* values; // kKeptColumns
    std::size_t w;
    void operator()(const double* x)
    {
        for (int j = 0; j < kEdrOutputCount; ++j)
            if (kKeptColumnOf[j] >= 0)
                values[kKeptColumnOf[j]][w] = x[j];
        ++w;
    }
    void block(const double (&v)[kEdrOutputCount][kEdrBlock], std::size_t n)
    {
        for (int j = 0; j < kEdrOutputCount; ++j)
            if (kKeptColumnOf[j] >= 0)
                std::copy(v[j], v[j] + n, values[kKeptColumnOf[j]] + w);
        w += n;
    }
};

// Writes each accepted sample's kept columns and provisional bins from `w` on, and counts
// the bins by group (bin >> shift) in this thread's 16-bit counts of the chunk, which
// finish() adds to its 32-bit ones: a chunk has at most kChunk samples, so none overflows,
// and the 16-bit counts of the five outputs (a few thousand groups at most) stay in the
// first-level cache, where the 65535 bins' 32-bit counts did not.
struct KeptSink {
    double* const* values;        // kKeptColumns
    std::uint16_t* const* bins;   // kEdrOutputCount
    std::uint16_t* const* near;   // kEdrOutputCount, this thread's counts of the chunk
    std::uint32_t* const* counts; // kEdrOutputCount, this thread's counts
    const Binning* pilot;         // kEdrOutputCount
    EdrBlockIsa isa;
    unsigned shift;
    std::size_t groups;
    std::size_t w;
    bool writeValues = true; // false: the values are in the columns already (ValueSink)
    [[gnu::always_inline]] void operator()(const double* v)
    {
        for (int j = 0; j < kEdrOutputCount; ++j) {
            if (kKeptColumnOf[j] >= 0 && writeValues)
                values[kKeptColumnOf[j]][w] = v[j];
            const std::size_t b = pilot[j](v[j]);
            bins[j][w] = static_cast<std::uint16_t>(b);
            ++near[j][b >> shift];
        }
        ++w;
    }
    // A whole block of accepted samples (edrFineBins: vectorised, Binning's bins bit for bit).
    void block(const double (&v)[kEdrOutputCount][kEdrBlock], std::size_t n)
    {
        alignas(64) std::uint16_t idx[kEdrBlock];
        for (int j = 0; j < kEdrOutputCount; ++j) {
            if (kKeptColumnOf[j] >= 0 && writeValues)
                streamCopy(values[kKeptColumnOf[j]] + w, v[j], n);
            const Binning& p = pilot[j];
            edrFineBins(isa, v[j], n, p.lo, p.scale, p.last, shift, idx, near[j]);
            streamCopy(bins[j] + w, idx, n);
        }
        w += n;
    }
    // The end of a chunk.
    void finish() const
    {
#if defined(__SSE2__)
        _mm_sfence();
#endif
        for (int j = 0; j < kEdrOutputCount; ++j)
            edrAddCounts(isa, near[j], counts[j], groups);
    }
};

// |dv_cg| and the PDOF of kept sample i, by the chain's own operations (sampleChain,
// Kernel::outputs, and chainLane in montecarlobatch.cpp), so the same bits.
struct DerivedOutputs {
    const double* dvx;
    const double* dvy;
    double bestUx, bestUy, pdofOrigin;
    [[gnu::always_inline]] double operator()(int j, std::size_t i) const
    {
        const double x = dvx[i], y = dvy[i];
        if (j == int(EdrOutput::DvCg))
            return std::sqrt(x * x + y * y);
        return pdofOrigin + atan2Near(bestUx * y - bestUy * x, bestUx * x + bestUy * y);
    }
};

// What the summary's scan finds for one output on one thread (summariseKept).
struct ScanFound {
    std::vector<std::uint64_t> counts;     // reported bins
    std::vector<std::uint64_t> turns;      // the same four times, and straddles and ignore
    std::vector<std::uint32_t> hits;       // the samples of straddling bins
    std::vector<std::uint32_t> ranked;     // the samples of the ranks' groups
    std::vector<std::uint32_t> rankedBin;  // and their bins, + (1 + their rank set) << 16
};

} // namespace

// What a run keeps between runs: the columns (allocated once, not zero-filled: every element
// read was written), each thread's counts, and the threads.
struct EdrMonteCarlo::Scratch {
    Workers workers;
    std::array<std::unique_ptr<double[], FreeColumn>, kKeptColumns> values;
    std::array<std::unique_ptr<std::uint16_t[], FreeColumn>, kEdrOutputCount> bins;
    std::size_t capacity = 0;
    std::vector<std::vector<std::uint32_t>> counts; // [thread * outputs + output][group]
    std::vector<std::vector<std::uint16_t>> near;   // the same, a chunk's
    std::vector<std::uint8_t> roles;                // [output * groups + group]
    std::vector<std::uint16_t> codes;               // [output * bins + bin], candidates'
    std::vector<std::uint16_t> candidates;          // [thread][kScanBatch + 16]
    // [thread * outputs + output]: kept so that each run reuses the memory (in one build,
    // freed each run, it was faulted in again: a tenth of a run in clearing pages)
    std::vector<ScanFound> found;
    std::size_t kept = 0;                           // accepted samples of the last run
    double bestUx = 1.0, bestUy = 0.0, pdofOrigin = 0.0;
};

namespace {

// A group of provisional bins in the summary: bit 0 (kMixed) set when the group's count
// cannot go to one reported bin, and its samples are placed by their bins; bit 1 + s when
// it holds a percentile's rank and its samples go to rank set s.
constexpr std::uint8_t kMixed = 1;
// What the scan does with a candidate, by its provisional bin (a code of 16 bits): in bits
// 0 to 13 the reported bin it counts in, or the first number past them, `straddles` (binned
// by value), or the next, `ignore` (its group's count is placed already); in bits 14 and
// 15, 1 + the rank set it goes to, if any.
constexpr int kMaxReportedBins = 10000; // the case format's limit (edr/rules.cpp)
constexpr unsigned kRankShift = 14;
// Samples a step of the scan: their candidates' numbers fit the first-level cache.
constexpr std::size_t kScanBatch = 4096;

// The bounds of the values provisional bins can hold, within [lo, hi] (the column's
// extremes): b <= (v - l) scale < b + 1 with two roundings, so v lies within 3 ulps of
// [l + b w, l + (b + 1) w], w = 1 / scale; the margin, with that of b w against b / scale,
// is wider by far. Multiplications only: the summary takes them for every bin.
struct BinBounds {
    Binning p;
    double lo, hi, width, margin;
    BinBounds(const Binning& pilot, double lo_, double hi_)
        : p(pilot), lo(lo_), hi(hi_), width(pilot.scale > 0.0 ? 1.0 / pilot.scale : 0.0),
          margin(1e-12 * (2.0 * std::abs(pilot.lo) + 2.0 * (pilot.last + 1.0) * width))
    {
    }
    [[gnu::always_inline]] std::pair<double, double> operator()(std::size_t b) const
    {
        if (p.scale == 0.0)
            return {lo, hi};
        const double a = p.lo + static_cast<double>(b) * width;
        const double z = p.lo + static_cast<double>(b + 1) * width;
        const double l = b == 0 ? lo : std::max(lo, a - margin);
        const double h = static_cast<double>(b) == p.last ? hi : std::min(hi, z + margin);
        return {l, h};
    }
};


// The samples of one output in the groups below g, from each thread's running sums of its
// counts (edrRunningSums): prefix[g], g = 0 .. groups.
struct RunningSums {
    const std::vector<std::vector<std::uint32_t>>& counts; // [thread * outputs + output]
    unsigned threads;
    int j;
    RunningSums(const std::vector<std::vector<std::uint32_t>>& c, unsigned t, int output)
        : counts(c), threads(t), j(output)
    {
    }
    std::uint64_t operator[](std::size_t g) const
    {
        if (g == 0)
            return 0;
        std::uint64_t sum = 0;
        for (unsigned t = 0; t < threads; ++t)
            sum += counts[t * kEdrOutputCount + j][g - 1];
        return sum;
    }
    /// The first g in [from, to) with prefix[g] > v, or `to` (prefix is nondecreasing).
    std::size_t firstAbove(std::size_t from, std::size_t to, std::uint64_t v) const
    {
        while (from < to) {
            const std::size_t mid = from + (to - from) / 2;
            if ((*this)[mid] > v)
                to = mid;
            else
                from = mid + 1;
        }
        return from;
    }
};

// The summary of the kept columns (see above). `sc.counts` are each thread's counts of the
// provisional bins by group (bin >> shift), as running sums (edrRunningSums); `d` of each
// output holds its best estimate and extremes.
void summariseKept(EdrMonteCarloResult& result, EdrMonteCarlo::Scratch& sc,
                   const std::array<Binning, kEdrOutputCount>& pilot, int bins, unsigned threads,
                   unsigned shift, EdrBlockIsa isa)
{
    const std::size_t n = result.accepted;
    if (n == 0)
        return;
    const std::size_t pilotBins = static_cast<std::size_t>(pilot[0].last) + 1;
    const std::size_t width = std::size_t(1) << shift; // bins a group
    const std::size_t groups = ((pilotBins - 1) >> shift) + 1;
    const std::array<std::size_t, 3> ranks = percentileRanks(n);
    std::vector<CoarseBin> coarseOf;
    std::array<RankBins, kEdrOutputCount> rg; // the ranks' groups, the samples below them
    std::array<std::array<int, 3>, kEdrOutputCount> slot{};
    const std::size_t coarse = static_cast<std::size_t>(std::max(bins, 1));
    const auto straddles = static_cast<std::uint16_t>(coarse);
    const auto ignore = static_cast<std::uint16_t>(coarse + 1);
    sc.roles.assign(kEdrOutputCount * groups, 0);
    if (sc.codes.size() < kEdrOutputCount * pilotBins) // read only where written (candidates')
        sc.codes.resize(kEdrOutputCount * pilotBins);
    for (int j = 0; j < kEdrOutputCount; ++j) {
        std::size_t sub = 1;
        const Binning fine = fineBinning(result.outputs[j], bins, sub);
        coarseOf.emplace_back(fine, sub);
    }
    const unsigned parts = std::clamp<unsigned>(
        static_cast<unsigned>(std::min<std::size_t>(threads, n / 65536)), 1, threads);
    // The scan's test for each output (EdrScanPlan): the reported bins' edges in groups,
    // with a margin of two bins on each side. Where the edges are too close together for
    // it (its window would pass half the groups), every group is checked and every sample
    // is a candidate.
    std::array<EdrScanPlan, kEdrOutputCount> plans;
    std::array<bool, kEdrOutputCount> planned{};
    std::array<double, kEdrOutputCount> origin{}, spacing{}; // the edges: origin + k spacing
    std::array<std::vector<std::uint16_t>, kEdrOutputCount> looked; // each output's groups to look at
    const double groupsPerBin = 1.0 / static_cast<double>(width);
    for (int j = 0; j < kEdrOutputCount; ++j) {
        const EdrDistribution& d = result.outputs[j];
        origin[j] = (d.min - pilot[j].lo) * pilot[j].scale * groupsPerBin;
        spacing[j] = (d.max - d.min) / static_cast<double>(coarse) * pilot[j].scale * groupsPerBin;
        const double margin = 2.0 * groupsPerBin;
        planned[j] = spacing[j] > 2.0 * (1.0 + 2.0 * margin) && std::isfinite(spacing[j]) &&
                     groups >= 2;
        if (planned[j])
            plans[j] = edrScanPlan(origin[j], spacing[j], margin, shift);
        plans[j].shift = shift;
    }
    // Each output's groups sorted into those whose count goes to one reported bin and those
    // to look at, from the running sums: a few hundred groups an output, on this thread. With
    // a plan, only the groups within two of each edge (and the end groups, which reach to the
    // extremes) are checked one by one; each run of groups between them maps to one reported
    // bin (the binning is monotonic and no edge lies within), which its first and last
    // groups' bounds confirm, and adds its count there. A run that is not confirmed is
    // checked group by group. A mixed group's bins get their codes: their reported bin, or
    // `straddles` when their own bounds hold an edge.
    for (int j = 0; j < kEdrOutputCount; ++j) {
        const RunningSums prefix(sc.counts, threads, j);
        const auto count = [&prefix](std::size_t g) { return prefix[g + 1] - prefix[g]; };
        EdrDistribution& d = result.outputs[j];
        const CoarseBin& coarseBin = coarseOf[static_cast<std::size_t>(j)];
        d.histogram.counts.assign(coarse, 0);
        std::uint8_t* roles = sc.roles.data() + j * groups;
        std::uint16_t* codes = sc.codes.data() + j * pilotBins;
        const BinBounds bounds(pilot[j], d.min, d.max);
        const auto binsOf = [&](std::size_t g) {
            return std::pair{g * width, std::min((g + 1) * width, pilotBins)}; // [first, end)
        };
        const auto groupBounds = [&](std::size_t g) {
            const auto [b0, b1] = binsOf(g);
            return std::pair{bounds(b0).first, bounds(b1 - 1).second};
        };
        const auto check = [&](std::size_t g) {
            if (count(g) == 0)
                return;
            const auto [l, h] = groupBounds(g);
            const std::size_t cl = coarseBin(l), ch = coarseBin(h);
            if (cl == ch) {
                d.histogram.counts[cl] += count(g);
                return;
            }
            roles[g] |= kMixed;
            looked[j].push_back(static_cast<std::uint16_t>(g));
            const auto [b0, b1] = binsOf(g);
            for (std::size_t b = b0; b < b1; ++b) {
                const auto [lb, hb] = bounds(b);
                const std::size_t tl = coarseBin(lb);
                codes[b] = tl == coarseBin(hb) ? static_cast<std::uint16_t>(tl) : straddles;
            }
        };
        const auto checkRun = [&](std::size_t g0, std::size_t g1) { // [g0, g1)
            const std::uint64_t below = prefix[g0], sum = prefix[g1] - below;
            if (sum == 0)
                return;
            // The run's first and last groups that hold samples.
            const std::size_t first = prefix.firstAbove(g0 + 1, g1 + 1, below) - 1;
            const std::size_t last = prefix.firstAbove(g0, g1 + 1, prefix[g1] - 1) - 1;
            const std::size_t cl = coarseBin(groupBounds(first).first);
            if (cl == coarseBin(groupBounds(last).second))
                d.histogram.counts[cl] += sum;
            else
                for (std::size_t g = first; g <= last; ++g)
                    check(g);
        };
        if (!planned[j])
            for (std::size_t g = 0; g < groups; ++g)
                check(g);
        else {
            // The groups around each edge, origin + k spacing, two groups to each side.
            std::size_t run = 1;
            check(0);
            const double top = static_cast<double>(groups - 1);
            for (std::size_t k = 0; k <= coarse; ++k) {
                const double at = origin[j] + static_cast<double>(k) * spacing[j];
                const double from = std::clamp(std::floor(at) - 2.0, 1.0, top);
                const double to = std::clamp(std::floor(at) + 3.0, 1.0, top); // exclusive
                const auto g0 = std::max(run, static_cast<std::size_t>(from));
                const auto g1 = static_cast<std::size_t>(to);
                if (g0 >= g1)
                    continue;
                checkRun(run, g0);
                for (std::size_t g = g0; g < g1; ++g)
                    check(g);
                run = g1;
            }
            checkRun(run, groups - 1);
            check(groups - 1);
        }
        for (int q = 0; q < 3; ++q) { // the last g with prefix[g] <= rank
            rg[j].bin[q] = prefix.firstAbove(0, groups + 1, ranks[q]) - 1;
            rg[j].before[q] = prefix[rg[j].bin[q]];
        }
        for (int q = 0, s = -1; q < 3; ++q) {
            s += q == 0 || rg[j].bin[q] != rg[j].bin[q - 1] ? 1 : 0;
            slot[j][q] = s;
            roles[rg[j].bin[q]] |= static_cast<std::uint8_t>(2u << s);
            looked[j].push_back(static_cast<std::uint16_t>(rg[j].bin[q]));
        }
    }
    // The plans checked on the groups to look at themselves: the scan uses a plan only where
    // its test passes every one.
    sc.candidates.resize(parts * (kScanBatch + 16));
    for (int j = 0; j < kEdrOutputCount; ++j) {
        EdrScanPlan& plan = plans[j];
        if (!planned[j])
            continue;
        const std::uint8_t* roles = sc.roles.data() + j * groups;
        for (int q = 0; q < 3; ++q)
            plan.extra[q] = static_cast<std::uint16_t>(rg[j].bin[q]);
        plan.extra[3] = static_cast<std::uint16_t>(roles[0] ? 0 : rg[j].bin[0]);
        plan.extra[4] = static_cast<std::uint16_t>(roles[groups - 1] ? groups - 1 : rg[j].bin[0]);
        // A bin of each group, in whole steps of the vectorised loop.
        std::vector<std::uint16_t> probe;
        for (std::uint16_t g : looked[j])
            probe.push_back(static_cast<std::uint16_t>(std::size_t(g) << shift));
        while (probe.size() % 16 != 0)
            probe.push_back(probe.front());
        plan.arithmetic = true;
        std::vector<std::uint16_t> passed(probe.size() + 16);
        plan.arithmetic =
            edrCandidates(isa, probe.data(), 0, probe.size(), plan, passed.data()) == probe.size();
    }
    // The codes of the other groups the scan takes samples of: those that pass the test (all
    // without it) and the ranks' groups, whose counts are placed already; and the ranks'.
    for (int j = 0; j < kEdrOutputCount; ++j) {
        const std::uint8_t* roles = sc.roles.data() + j * groups;
        std::uint16_t* codes = sc.codes.data() + j * pilotBins;
        for (std::size_t g = 0; g < groups; ++g) {
            if (roles[g] & kMixed)
                continue;
            const std::size_t b0 = g * width, b1 = std::min(b0 + width, pilotBins);
            if (roles[g] || !plans[j].arithmetic ||
                edrScanCandidate(plans[j], static_cast<std::uint16_t>(b0)))
                std::fill(codes + b0, codes + b1, ignore);
        }
        for (int q = 0; q < 3; ++q) {
            const std::size_t b0 = rg[j].bin[q] * width, b1 = std::min(b0 + width, pilotBins);
            for (std::size_t b = b0; b < b1; ++b)
                codes[b] = static_cast<std::uint16_t>((codes[b] & ((1u << kRankShift) - 1)) |
                                                      ((slot[j][q] + 1u) << kRankShift));
        }
    }
    // The scan, the samples split between the threads: each candidate's group and bin say
    // where it goes; the straddling bins' samples are binned by value, and the ranks'
    // groups' samples are kept for the order statistics.
    if (sc.found.size() < parts * kEdrOutputCount)
        sc.found.resize(parts * kEdrOutputCount);
    std::vector<ScanFound>& found = sc.found;
    const DerivedOutputs derived{sc.values[0].get(), sc.values[1].get(), sc.bestUx, sc.bestUy,
                                 sc.pdofOrigin};
    // Output j's values of samples k, in order, to use(v): each load misses the cache, so
    // the lines are asked for `ahead` samples before (dv_cg's two columns for a derived
    // output).
    const auto forValues = [&](int j, const std::vector<std::uint32_t>& k, std::size_t ahead,
                               const auto& use) {
        const double* x = kKeptColumnOf[j] >= 0 ? sc.values[kKeptColumnOf[j]].get() : nullptr;
        for (std::size_t h = 0; h < k.size(); ++h) {
            if (h + ahead < k.size()) {
                __builtin_prefetch((x ? x : sc.values[0].get()) + k[h + ahead]);
                if (!x)
                    __builtin_prefetch(sc.values[1].get() + k[h + ahead]);
            }
            use(x ? x[k[h]] : derived(j, k[h]));
        }
    };
    sc.workers.run(parts, [&](unsigned t) {
        const std::size_t begin = n * t / parts, end = n * (t + 1) / parts;
        std::uint16_t* candidates = sc.candidates.data() + t * (kScanBatch + 16);
        for (int j = 0; j < kEdrOutputCount; ++j) {
            ScanFound& f = found[t * kEdrOutputCount + j];
            // Four counts a bin, taken in turn: most candidates count in the two bins on
            // either side of an edge, and each increment waited for the last.
            const std::size_t stride = coarse + 2;
            f.turns.assign(4 * stride, 0);
            f.hits.clear();
            f.ranked.clear();
            f.rankedBin.clear();
            std::uint64_t* __restrict turns = f.turns.data();
            const std::uint16_t* __restrict codes = sc.codes.data() + j * pilotBins;
            const std::uint16_t* __restrict idx = sc.bins[j].get();
            const EdrScanPlan plan = plans[j];
            const unsigned straddling = straddles;
            for (std::size_t i = begin; i < end; i += kScanBatch) {
                const std::size_t m =
                    edrCandidates(isa, idx, i, std::min(end, i + kScanBatch), plan, candidates);
                // The straddling and ranked ones appended without a branch.
                std::size_t nh = f.hits.size(), nr = f.ranked.size();
                f.hits.resize(nh + m);
                f.ranked.resize(nr + m);
                f.rankedBin.resize(nr + m);
                std::uint32_t* __restrict hits = f.hits.data();
                std::uint32_t* __restrict ranked = f.ranked.data();
                std::uint32_t* __restrict rankedBin = f.rankedBin.data();
                for (std::size_t c = 0; c < m; ++c) {
                    const auto k = static_cast<std::uint32_t>(i + candidates[c]);
                    const std::uint32_t b = idx[k];
                    const std::uint32_t code = codes[b];
                    const std::uint32_t to = code & ((1u << kRankShift) - 1), set = code >> kRankShift;
                    ++turns[(c & 3) * stride + to];
                    hits[nh] = k;
                    nh += to == straddling ? 1 : 0;
                    ranked[nr] = k;
                    rankedBin[nr] = b | set << 16;
                    nr += set != 0 ? 1 : 0;
                }
                f.hits.resize(nh);
                f.ranked.resize(nr);
                f.rankedBin.resize(nr);
            }
            f.counts.assign(coarse, 0);
            for (std::size_t r = 0; r < 4; ++r)
                for (std::size_t b = 0; b < coarse; ++b)
                    f.counts[b] += turns[r * stride + b];
            // The straddling samples binned by value.
            forValues(j, f.hits, 16, [&](double v) { ++f.counts[coarseOf[j](v)]; });
        }
    });
    // The order statistics: each rank's bin within its group, from the kept samples' bins
    // (one pass, without a branch: which set a sample is in was a branch mispredicted a
    // third of the time), then the values of that bin's samples. The outputs split between
    // the threads.
    const auto orderStatistics = [&](int j) {
        EdrDistribution& d = result.outputs[j];
        const RunningSums prefix(sc.counts, threads, j);
        // The first bin of each set's group, less its place in inGroup.
        std::array<std::size_t, 4> base{};
        for (int q = 0; q < 3; ++q)
            base[1 + slot[j][q]] = rg[j].bin[q] * width - slot[j][q] * width;
        std::vector<std::uint64_t> inGroup(3 * width, 0);
        for (unsigned t = 0; t < parts; ++t)
            for (std::uint32_t b : found[t * kEdrOutputCount + j].rankedBin)
                ++inGroup[(b & 0xffffu) - base[b >> 16]];
        std::array<std::uint32_t, 3> want{}; // each rank's bin, as rankedBin holds it
        std::array<std::size_t, 3> within{}; // and its rank among that bin's samples
        for (int q = 0; q < 3; ++q) {
            const int s = slot[j][q];
            const std::size_t g = rg[j].bin[q];
            const std::uint64_t* counts = inGroup.data() + s * width;
            std::uint64_t total = 0;
            for (std::size_t b = 0; b < width; ++b)
                total += counts[b];
            std::size_t k = ranks[q] - rg[j].before[q];
            if (total != prefix[g + 1] - prefix[g] || k >= total)
                throw std::logic_error("EDR Monte Carlo: a kept group lost samples");
            std::size_t bin = 0;
            while (k >= counts[bin])
                k -= counts[bin++];
            want[q] = static_cast<std::uint32_t>((s + 1u) << 16 | (g * width + bin));
            within[q] = k;
        }
        std::array<std::vector<std::uint32_t>, 3> samples;
        for (unsigned t = 0; t < parts; ++t) {
            const ScanFound& f = found[t * kEdrOutputCount + j];
            for (std::size_t r = 0; r < f.ranked.size(); ++r)
                for (int q = 0; q < 3; ++q)
                    if (f.rankedBin[r] == want[q])
                        samples[q].push_back(f.ranked[r]);
        }
        double* targets[3] = {&d.p05, &d.p50, &d.p95};
        for (int q = 0; q < 3; ++q) {
            std::vector<double> v;
            v.reserve(samples[q].size());
            forValues(j, samples[q], 8, [&v](double x) { v.push_back(x); });
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(within[q]), v.end());
            *targets[q] = v[within[q]];
        }
    };
    for (int j = 0; j < kEdrOutputCount; ++j) {
        EdrDistribution& d = result.outputs[j];
        for (unsigned t = 0; t < parts; ++t)
            for (std::size_t b = 0; b < coarse; ++b)
                d.histogram.counts[b] += found[t * kEdrOutputCount + j].counts[b];
    }
    sc.workers.run(parts, [&](unsigned t) {
        for (int j = static_cast<int>(t); j < kEdrOutputCount; j += static_cast<int>(parts))
            orderStatistics(j);
    });
}

// Moves the chunks' accepted samples together in chunk order (independent of the threads).
template <class T>
void compact(const std::vector<ChunkTally>& tallies, T* column)
{
    std::size_t total = 0;
    for (std::size_t k = 0; k < tallies.size(); ++k) {
        const std::size_t begin = k * EdrMonteCarlo::kChunk, accepted = tallies[k].accepted;
        if (begin != total)
            std::copy(column + begin, column + begin + accepted, column + total);
        total += accepted;
    }
}

// The run with kept columns.
void keptRun(const Kernel& kernel, const EdrMonteCarloSettings& s, unsigned threads,
             EdrMonteCarlo::Scratch& sc, EdrMonteCarloResult& result)
{
    const std::size_t n = result.samples;
    const std::size_t chunks = (n + EdrMonteCarlo::kChunk - 1) / EdrMonteCarlo::kChunk;
    if (sc.capacity < n) {
        for (auto& col : sc.values) {
            col.reset();
            col.reset(allocateColumn(n));
        }
        for (auto& col : sc.bins) {
            col.reset();
            col.reset(static_cast<std::uint16_t*>(static_cast<void*>(
                allocateColumn((n * sizeof(std::uint16_t) + sizeof(double) - 1) / sizeof(double)))));
        }
        sc.capacity = n;
    }
    // Fewer provisional bins for fewer samples: their counts (when they were counted bin by
    // bin, 4 bytes a bin, output and thread) were most of a 10^5-sample run's fixed cost; a
    // bin then holds as many samples.
    const std::size_t pilotBins = std::clamp<std::size_t>(n / 16, 1024, kPilotBins);
    // The bins counted by groups of 2^shift: at most kMaxGroups of them, so that the five
    // outputs' counts stay in the first-level cache (16-bit counts, 8 kB an output, of
    // which the samples touch less than half), while a reported bin still spans at least
    // kMinGroupsPerBin groups (the scan's candidates are about 1.2 groups in each reported
    // bin's). A reported bin spans at least pilotBins / (3 bins) provisional bins: the
    // provisional range is chunk 0's widened by its spread on each side, and the reported
    // one holds chunk 0's. 2048 and 8192 groups were slower than 4096 (recorder A, 10^6).
    constexpr std::size_t kMaxGroups = 4096;
    constexpr double kMinGroupsPerBin = 12.0;
    const double binsPerReported =
        static_cast<double>(pilotBins) / (3.0 * static_cast<double>(std::max(s.bins, 1)));
    unsigned shift = 0;
    while (shift < 6 && ((pilotBins - 1) >> shift) + 1 > kMaxGroups &&
           binsPerReported / static_cast<double>(std::size_t(2) << shift) >= kMinGroupsPerBin)
        ++shift;
    const std::size_t groups = ((pilotBins - 1) >> shift) + 1;
    // Sized here, zeroed by the thread that counts into them (firstChunk), in its own cache.
    sc.counts.resize(threads * kEdrOutputCount);
    for (auto& c : sc.counts)
        c.resize(groups);
    sc.near.resize(threads * kEdrOutputCount);
    for (auto& c : sc.near)
        c.resize(groups);
    sc.bestUx = kernel.bestU.x;
    sc.bestUy = kernel.bestU.y;
    sc.pdofOrigin = kernel.pdofOrigin;
    double* values[kKeptColumns];
    for (int c = 0; c < kKeptColumns; ++c)
        values[c] = sc.values[c].get();
    std::uint16_t* binCols[kEdrOutputCount];
    for (int j = 0; j < kEdrOutputCount; ++j)
        binCols[j] = sc.bins[j].get();
    const auto countsOf = [&](unsigned t) {
        std::array<std::uint32_t*, kEdrOutputCount> c;
        for (int j = 0; j < kEdrOutputCount; ++j)
            c[j] = sc.counts[t * kEdrOutputCount + j].data();
        return c;
    };
    const auto nearOf = [&](unsigned t) {
        std::array<std::uint16_t*, kEdrOutputCount> c;
        for (int j = 0; j < kEdrOutputCount; ++j)
            c[j] = sc.near[t * kEdrOutputCount + j].data();
        return c;
    };
    std::vector<ChunkTally> tallies(chunks);
    // Each thread's copy of the provisional bins (the same bins: each computes them from
    // chunk 0), so that no thread waits for another to write them.
    std::vector<std::array<Binning, kEdrOutputCount>> pilots(threads);
    if (n > 0) {
        // The first chunk of each thread is drawn side by side, its kept columns written:
        // chunk 0's extremes set the provisional bins, and the threads wait for it; then
        // each bins its chunk from its columns (dv_cg and the PDOF derived, the same bits)
        // and goes on to the other chunks (chunk 0 drawn alone had left the other threads
        // idle).
        std::latch drawn(static_cast<std::ptrdiff_t>(threads)); // threads <= chunks
        const DerivedOutputs derived{values[0], values[1], kernel.bestU.x, kernel.bestU.y,
                                     kernel.pdofOrigin};
        const auto firstChunk = [&](unsigned t) {
            const std::size_t b = t * EdrMonteCarlo::kChunk;
            const std::size_t e = std::min(n, b + EdrMonteCarlo::kChunk);
            for (int j = 0; j < kEdrOutputCount; ++j) {
                std::fill(sc.counts[t * kEdrOutputCount + j].begin(),
                          sc.counts[t * kEdrOutputCount + j].end(), 0u);
                std::fill(sc.near[t * kEdrOutputCount + j].begin(),
                          sc.near[t * kEdrOutputCount + j].end(), std::uint16_t(0));
            }
            ValueSink sink{values, b};
            tallies[t] = runChunk(kernel, s.seed, t, b, e, sink);
            drawn.arrive_and_wait();
            pilots[t] = pilotFromChunk(tallies[0], pilotBins);
            const auto c = countsOf(t);
            const auto c16 = nearOf(t);
            KeptSink ks{values,       binCols, c16.data(), c.data(), pilots[t].data(),
                        kernel.isa,   shift,   groups,     b,        false};
            alignas(64) double block[kEdrOutputCount][kEdrBlock];
            const std::size_t m = tallies[t].accepted;
            for (std::size_t i = 0; i < m; i += kEdrBlock) {
                // The kept columns, the rest of the block (past k) filled for the
                // vectorised loop, whose values there are ignored.
                const std::size_t k = std::min(kEdrBlock, m - i);
                for (int j = 0; j < kEdrOutputCount; ++j)
                    if (kKeptColumnOf[j] >= 0) {
                        const double* x = values[kKeptColumnOf[j]] + b + i;
                        std::copy(x, x + k, block[j]);
                        std::fill(block[j] + k, block[j] + kEdrBlock, 1.0);
                    }
                if (!edrDerivedBlock(kernel.isa, kernel.bestU.x, kernel.bestU.y,
                                     kernel.pdofOrigin, block, k))
                    for (std::size_t r = 0; r < k; ++r)
                        block[int(EdrOutput::Pdof)][r] = derived(int(EdrOutput::Pdof), b + i + r);
                ks.block(block, k);
            }
            ks.finish();
        };
        const double done0 =
            static_cast<double>(std::min(n, threads * EdrMonteCarlo::kChunk)) / static_cast<double>(n);
        result.cancelled = !sweep(
            sc.workers, n, threads, s, done0, 1.0 - done0,
            [&](unsigned t, std::size_t chunk, std::size_t b, std::size_t e) {
                const auto c = countsOf(t);
                const auto c16 = nearOf(t);
                KeptSink ks{values,     binCols, c16.data(), c.data(), pilots[t].data(),
                            kernel.isa, shift,   groups,     b};
                tallies[chunk] = runChunk(kernel, s.seed, chunk, b, e, ks);
                ks.finish();
            },
            threads, firstChunk,
            [&](unsigned t) {
                // Each thread's counts made running sums for the summary (RunningSums) on the
                // thread that counted them, while the others finish their last chunks: added
                // up over the threads afterwards, half the counts had crossed between the
                // cores' caches.
                for (int j = 0; j < kEdrOutputCount; ++j)
                    edrRunningSums(kernel.isa, sc.counts[t * kEdrOutputCount + j].data(),
                                   groups);
            });
    }
    const std::array<Binning, kEdrOutputCount> pilot = pilots[0];
    const auto range = addTallies(result, tallies);
    for (double* col : values)
        compact(tallies, col);
    for (std::uint16_t* col : binCols)
        compact(tallies, col);
    startDistributions(result, kernel.own, range);
    if (!result.cancelled)
        summariseKept(result, sc, pilot, s.bins, threads, shift, kernel.isa);
    sc.kept = result.cancelled ? 0 : result.accepted;
}

} // namespace

const char* edrOutputKey(EdrOutput o)
{
    switch (o) {
    case EdrOutput::DvCgX:
        return "dv_cg_x";
    case EdrOutput::DvCgY:
        return "dv_cg_y";
    case EdrOutput::DvCg:
        return "dv_cg";
    case EdrOutput::Pdof:
        return "pdof";
    case EdrOutput::ClosingSpeed:
        return "closing_speed";
    }
    return "";
}

EdrChainInput bestChainInput(const EdrMonteCarloInput& in)
{
    EdrChainInput c;
    const int own = in.ownVehicle == 2 ? 1 : 0;
    const EdrSampledVehicle& o = in.vehicles[own];
    const EdrSampledVehicle& p = in.vehicles[1 - own];
    c.ownVehicle = own + 1;
    const Vec2 reading{in.readingLongitudinal.best, in.readingLateral.best};
    const double yaw = in.mountingYaw.best;
    c.dvA = outOfFrame({reading.x, in.mirrored ? -reading.y : reading.y}, yaw);
    c.rA = {in.positionX.best, in.positionY.best};
    c.r = {o.impulseX.best, o.impulseY.best};
    c.m = o.mass.best;
    c.k2 = vehicleBestK2(o);
    c.rOther = {p.impulseX.best, p.impulseY.best};
    c.mOther = p.mass.best;
    c.k2Other = vehicleBestK2(p);
    c.theta2 = in.theta2.best;
    c.restitution = in.restitution.best;
    return c;
}

void EdrMonteCarlo::FreeColumn::operator()(void* p) const noexcept
{
    std::free(p);
}

void EdrMonteCarlo::FreeScratch::operator()(Scratch* p) const noexcept
{
    delete p;
}

EdrMonteCarloResult EdrMonteCarlo::run(const EdrMonteCarloInput& in,
                                       const EdrMonteCarloSettings& settings)
{
    EdrMonteCarloResult result;
    const std::size_t n = checkedSamples(settings.samples);
    if (settings.bins > kMaxReportedBins)
        throw std::invalid_argument("Monte Carlo bins: " + std::to_string(settings.bins) +
                                    " is more than the " + std::to_string(kMaxReportedBins) +
                                    " a histogram has");
    result.samples = n;
    result.bestStatus = solveEdrChain(bestChainInput(in), result.bestChain);
    const Kernel kernel(in, result, settings.loop);
    result.blocked = kernel.blocked;
    if (m_scratch)
        m_scratch->kept = 0;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    const unsigned threads = threadCount(settings.threads, chunks);
    if (!m_scratch)
        m_scratch.reset(new Scratch);
    if (n > settings.keepLimit) {
        redrawnRun(m_scratch->workers, kernel, settings, threads, result);
        return result;
    }
    keptRun(kernel, settings, threads, *m_scratch, result);
    return result;
}

std::vector<double> EdrMonteCarlo::keptSamples(EdrOutput o) const
{
    const Scratch* sc = m_scratch.get();
    if (!sc || sc->kept == 0)
        return {};
    const int j = int(o);
    if (kKeptColumnOf[j] >= 0) {
        const double* x = sc->values[kKeptColumnOf[j]].get();
        return std::vector<double>(x, x + sc->kept);
    }
    const DerivedOutputs derived{sc->values[0].get(), sc->values[1].get(), sc->bestUx, sc->bestUy,
                                 sc->pdofOrigin};
    std::vector<double> v(sc->kept);
    for (std::size_t i = 0; i < sc->kept; ++i)
        v[i] = derived(j, i);
    return v;
}

} // namespace trajecta::core
