// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/typeone.h"

#include <cmath>
#include <limits>

namespace trajecta::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Wood & Simms (2000) hybrid model: V = c_W sqrt(S_T), c_W in m/s per sqrt(m). The three
// coefficients are the ones that reproduce the published use quoted in docs/pedestrian-throw.md
// (S_T = 40.6 ft -> 19.7, 28.3 and 35.4 mph); they were derived from that example, to two
// significant digits, because the original table was not at hand.
constexpr double kWoodMinimum = 2.5;
constexpr double kWoodMean = 3.6;
constexpr double kWoodMaximum = 4.5;

} // namespace

std::string typeOneKey(TypeOneFormula f)
{
    switch (f) {
    case TypeOneFormula::WoodMinimum:
        return "wood_min";
    case TypeOneFormula::WoodMean:
        return "wood_mean";
    case TypeOneFormula::WoodMaximum:
        return "wood_max";
    case TypeOneFormula::Searle1983Min:
        return "searle1983_min";
    case TypeOneFormula::Searle1983Max:
        return "searle1983_max";
    case TypeOneFormula::Searle1993Min:
        return "searle1993_min";
    case TypeOneFormula::Searle1993Max:
        return "searle1993_max";
    }
    return {};
}

std::string typeOneLabel(TypeOneFormula f)
{
    switch (f) {
    case TypeOneFormula::WoodMinimum:
        return "Wood hybrid, minimum";
    case TypeOneFormula::WoodMean:
        return "Wood hybrid, mean";
    case TypeOneFormula::WoodMaximum:
        return "Wood hybrid, maximum";
    case TypeOneFormula::Searle1983Min:
        return "Searle 1983, minimum over launch angle (tan theta = mu)";
    case TypeOneFormula::Searle1983Max:
        return "Searle 1983, horizontal launch (theta = 0)";
    case TypeOneFormula::Searle1993Min:
        return "Searle 1993 with CG height change, minimum over launch angle";
    case TypeOneFormula::Searle1993Max:
        return "Searle 1993 with CG height change, horizontal launch (theta = 0)";
    }
    return {};
}

std::string typeOneSource(TypeOneFormula f)
{
    switch (f) {
    case TypeOneFormula::WoodMinimum:
    case TypeOneFormula::WoodMean:
    case TypeOneFormula::WoodMaximum:
        return "D. P. Wood, C. K. Simms, \"A hybrid model for pedestrian impact and "
               "projection\", Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = "
               "2.5 / 3.6 / 4.5 m/s per sqrt(m) (minimum / mean / maximum; coefficients as "
               "reproduced from the published use s_p = 40.6 ft -> 19.7, 28.3, 35.4 mph)";
    case TypeOneFormula::Searle1983Min:
    case TypeOneFormula::Searle1983Max:
        return "J. A. Searle, A. Searle, \"The trajectories of pedestrians, motorcycles, "
               "motorcyclists, etc., following a road accident\", SAE 831622, 1983: V = "
               "sqrt(2 mu g s) / (cos theta + mu sin theta)";
    case TypeOneFormula::Searle1993Min:
    case TypeOneFormula::Searle1993Max:
        return "J. A. Searle, \"The physics of throw distance in accident reconstruction\", "
               "SAE 930659, 1993: V = sqrt(2 mu g (s + mu H)) / (cos theta + mu sin theta), "
               "H the CG height change, positive up";
    }
    return {};
}

const std::vector<TypeOneFormula>& typeOneFormulas()
{
    static const std::vector<TypeOneFormula> all{
        TypeOneFormula::WoodMinimum,   TypeOneFormula::WoodMean,      TypeOneFormula::WoodMaximum,
        TypeOneFormula::Searle1983Min, TypeOneFormula::Searle1983Max, TypeOneFormula::Searle1993Min,
        TypeOneFormula::Searle1993Max,
    };
    return all;
}

double woodCoefficient(TypeOneFormula f)
{
    switch (f) {
    case TypeOneFormula::WoodMinimum:
        return kWoodMinimum;
    case TypeOneFormula::WoodMean:
        return kWoodMean;
    case TypeOneFormula::WoodMaximum:
        return kWoodMaximum;
    default:
        return kNaN;
    }
}

double searle1983Speed(double sp, double mu, double theta, double g)
{
    if (!(sp >= 0.0) || !(mu > 0.0))
        return kNaN;
    return std::sqrt(2.0 * mu * g * sp) / (std::cos(theta) + mu * std::sin(theta));
}

double searle1993Speed(double sp, double mu, double H, double theta, double g)
{
    const double reach = sp + mu * H;
    if (!(reach >= 0.0) || !(mu > 0.0))
        return kNaN;
    return std::sqrt(2.0 * mu * g * reach) / (std::cos(theta) + mu * std::sin(theta));
}

double typeOneSpeed(TypeOneFormula f, double sp, const TypeOneParameters& p)
{
    if (!(sp >= 0.0))
        return kNaN;
    // cos(theta) + mu sin(theta) is largest, sqrt(1 + mu^2), at tan(theta) = mu: that angle
    // gives the smallest speed for a given distance.
    const double minAngle = std::atan(p.mu);
    switch (f) {
    case TypeOneFormula::WoodMinimum:
    case TypeOneFormula::WoodMean:
    case TypeOneFormula::WoodMaximum:
        return woodCoefficient(f) * std::sqrt(sp);
    case TypeOneFormula::Searle1983Min:
        return searle1983Speed(sp, p.mu, minAngle, p.g);
    case TypeOneFormula::Searle1983Max:
        return searle1983Speed(sp, p.mu, 0.0, p.g);
    case TypeOneFormula::Searle1993Min:
        return searle1993Speed(sp, p.mu, p.H, minAngle, p.g);
    case TypeOneFormula::Searle1993Max:
        return searle1993Speed(sp, p.mu, p.H, 0.0, p.g);
    }
    return kNaN;
}

double typeOneThrowDistance(TypeOneFormula f, double v, const TypeOneParameters& p)
{
    if (!(v >= 0.0))
        return kNaN;
    const double denomMin = 1.0 + p.mu * p.mu; // (cos + mu sin)^2 at tan(theta) = mu
    switch (f) {
    case TypeOneFormula::WoodMinimum:
    case TypeOneFormula::WoodMean:
    case TypeOneFormula::WoodMaximum: {
        const double c = woodCoefficient(f);
        return v * v / (c * c);
    }
    case TypeOneFormula::Searle1983Min:
        return v * v * denomMin / (2.0 * p.mu * p.g);
    case TypeOneFormula::Searle1983Max:
        return v * v / (2.0 * p.mu * p.g);
    case TypeOneFormula::Searle1993Min:
        return v * v * denomMin / (2.0 * p.mu * p.g) - p.mu * p.H;
    case TypeOneFormula::Searle1993Max:
        return v * v / (2.0 * p.mu * p.g) - p.mu * p.H;
    }
    return kNaN;
}

std::vector<TypeOneResult> typeOneChecks(double sp, const TypeOneParameters& p)
{
    std::vector<TypeOneResult> r;
    for (TypeOneFormula f : typeOneFormulas())
        r.push_back({f, typeOneKey(f), typeOneLabel(f), typeOneSource(f), typeOneSpeed(f, sp, p)});
    return r;
}

TypeOneCurve typeOneCurve(TypeOneFormula f, double vLo, double vHi, int n,
                          const TypeOneParameters& p)
{
    TypeOneCurve c{f, {}, {}};
    if (n < 2)
        n = 2;
    c.speed.reserve(n);
    c.throwDistance.reserve(n);
    for (int i = 0; i < n; ++i) {
        const double v = vLo + (vHi - vLo) * i / (n - 1);
        c.speed.push_back(v);
        const double s = typeOneThrowDistance(f, v, p);
        c.throwDistance.push_back(s >= 0.0 ? s : kNaN);
    }
    return c;
}

} // namespace trajecta::core
