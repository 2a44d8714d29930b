// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Type I (empirical and simple-mechanics) pedestrian throw formulas, used to check a Type II
// reconstruction (docs/pedestrian-throw.md, "Type I checks"). Every formula carries its source;
// outputs name it. SI in and out (m, m/s).

#include "units/units.h"

#include <string>
#include <vector>

namespace trajecta::core {

/// The Type I formulas the application offers.
enum class TypeOneFormula {
    WoodMinimum,   ///< Wood & Simms (2000) hybrid model, lower bound
    WoodMean,      ///< Wood & Simms (2000) hybrid model, mean
    WoodMaximum,   ///< Wood & Simms (2000) hybrid model, upper bound
    Searle1983Min, ///< Searle & Searle (1983), minimum over theta (tan theta = mu)
    Searle1983Max, ///< Searle & Searle (1983), theta = 0: sqrt(2 mu g s)
    Searle1993Min, ///< Searle (1993), with CG height change H, minimum over theta
    Searle1993Max, ///< Searle (1993), with CG height change H, theta = 0
};

/// Short key for output ("wood_min", "searle1983_min", ...).
std::string typeOneKey(TypeOneFormula f);
/// Human-readable name ("Wood hybrid, minimum").
std::string typeOneLabel(TypeOneFormula f);
/// Full source citation for reports.
std::string typeOneSource(TypeOneFormula f);
/// Every formula, in report order.
const std::vector<TypeOneFormula>& typeOneFormulas();

/// Parameters of the formulas that need them (Wood needs none).
struct TypeOneParameters {
    double mu = 0.7; ///< pedestrian-ground friction (Searle), plain number
    double H = 0.0;  ///< CG height change from launch to rest, positive up, m (Searle 1993)
    double g = kStandardGravity;
};

/// Wood hybrid coefficient c_W for V = c_W sqrt(s_p), in m/s per sqrt(m).
double woodCoefficient(TypeOneFormula f);

/// Impact speed from throw distance s_p (m -> m/s). Returns NaN where the formula has no
/// real value (Searle 1993 with s + mu H < 0).
double typeOneSpeed(TypeOneFormula f, double sp, const TypeOneParameters& p = {});
/// Inverse: throw distance for an impact speed (m/s -> m), for the throw-vs-speed plot.
double typeOneThrowDistance(TypeOneFormula f, double v, const TypeOneParameters& p = {});

/// Searle (1983) for a given launch angle: V = sqrt(2 mu g s) / (cos theta + mu sin theta).
double searle1983Speed(double sp, double mu, double theta, double g = kStandardGravity);
/// Searle (1993) for a given launch angle: V = sqrt(2 mu g (s + mu H)) / (cos theta + mu sin
/// theta).
double searle1993Speed(double sp, double mu, double H, double theta, double g = kStandardGravity);

/// One evaluated check.
struct TypeOneResult {
    TypeOneFormula formula;
    std::string key, label, source;
    double speed = 0.0; ///< m/s (NaN when undefined)
};
/// Every formula at one throw distance.
std::vector<TypeOneResult> typeOneChecks(double sp, const TypeOneParameters& p = {});

/// A curve for the throw-distance-vs-speed plot: n speeds evenly from vLo to vHi and the
/// throw distance of formula f at each (m/s, m).
struct TypeOneCurve {
    TypeOneFormula formula;
    std::vector<double> speed;
    std::vector<double> throwDistance;
};
TypeOneCurve typeOneCurve(TypeOneFormula f, double vLo, double vHi, int n,
                          const TypeOneParameters& p = {});

} // namespace trajecta::core
