// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The rule table of the Han-Brach model's inputs and outputs (docs/pedestrian-throw.md,
// "Parameters"): for every input its names, dimension, physical limits, the published
// validation range, what each impact type does with it (required, optional with a default
// tie, fixed, ignored) and the default search range of a solve; for every output its names,
// dimension, whether it describes the vehicle and whether it can be measured evidence, with
// its default fit weight. Every other list of inputs or outputs in the core (the case reader,
// PedestrianCase::modelInputs, applyImpactType, validatePedestrianInputs, physicalLimits,
// defaultSolveBracket, defaultFitWeight, the default ties) is derived from this table.

#include "diagnostics/diagnostic.h"
#include "pedestrian/model.h"

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trajecta::core {

/// An interval of values, SI. An open end excludes the limit itself.
struct ValueRange {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;
    bool hiOpen = false;
    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
};

/// What an impact type does with an input.
enum class InputRole {
    Required, ///< must be in the case
    Optional, ///< may be absent; its default (InputValueRule) fills it
    Fixed,    ///< the impact type sets it, whatever the case says (rider vault: x_L = 0)
    Ignored,  ///< not needed: the impact type ignores it (rider vault: a0, a2, m, mp)
};

/// A value taken from a constant or from another input: x_L = 0, mu = f_p, a2 = a0,
/// g = standard gravity.
struct InputValueRule {
    double value = 0.0;           ///< the constant, SI, when `source` is null
    const char* source = nullptr; ///< the input whose value it takes ("fp", "a0")
};

/// The published validation range of an input for one impact type (the ranges of the
/// ARC-CSI 2017 tests). A value outside is a warning, not an error.
struct ValidationRange {
    bool applies = false;
    double lo = 0.0, hi = 0.0; ///< SI
    /// Precision the range was published at, SI (1 deg, 0.1): the value is rounded to it
    /// before the comparison, so that the published tests' own inputs do not warn. 0: exact.
    double step = 0.0;
    const char* basis = ""; ///< where the range comes from, for the warning
};

/// One model input.
struct PedestrianInputRule {
    const char* name;   ///< case-file key, "vc0"
    const char* symbol; ///< the papers' symbol, "v_c0"
    const char* label;  ///< "vehicle speed at first contact"
    Dimension dimension;
    double PedestrianInputs::*member;
    ValueRange physical;                 ///< outside: physically impossible (an error)
    std::array<InputRole, 3> roles;      ///< by ImpactType: wrap, forward projection, rider vault
    std::array<InputValueRule, 3> value; ///< the fixed value (Fixed) or the default (Optional)
    std::array<ValidationRange, 3> validated; ///< by ImpactType
    /// Default search range of a solve for this input, SI (absent: the user gives one).
    std::optional<std::pair<double, double>> solveBracket;
};

/// One model output.
struct PedestrianOutputRule {
    const char* name;
    const char* symbol;
    const char* label;
    Dimension dimension;
    double PedestrianOutputs::*member;
    bool vehicle; ///< depends on the vehicle's motion (absent for the rider vault)
    /// Position in the case format's `measured` list (sp sc tp tc R s d), from 1; 0: not
    /// accepted by `measured` and `fit.weights`.
    int measuredOrder;
    /// Published default fit weight: per ft (distances), per s (times), per ft/s (speeds).
    double fitWeight;
};

inline constexpr std::size_t kPedestrianInputCount = 15;
inline constexpr std::size_t kPedestrianOutputCount = 13;

/// The input rules, in the model's symbol order (vc0 a0 a2 s0 s1 xL h theta alpha mu fp phi m
/// mp g).
const std::array<PedestrianInputRule, kPedestrianInputCount>& pedestrianInputRules();
/// The output rules, in the case format's order.
const std::array<PedestrianOutputRule, kPedestrianOutputCount>& pedestrianOutputRules();

const PedestrianInputRule* findPedestrianInputRule(std::string_view name);
const PedestrianOutputRule* findPedestrianOutputRule(std::string_view name);
/// Index of an input in pedestrianInputRules(), or kPedestrianInputCount.
std::size_t pedestrianInputIndex(std::string_view name);

/// The role of input `rule` under impact type `type`.
InputRole inputRole(const PedestrianInputRule& rule, ImpactType type);
/// True when the case may leave the input out (Optional, Fixed or Ignored).
bool inputMayBeAbsent(const PedestrianInputRule& rule, ImpactType type);

/// The names of the outputs `measured` and `fit.weights` accept, in the case format's order.
std::vector<std::string> measurableOutputNames();

/// The ties a case's fit, solve and Monte Carlo apply to every evaluation: the case's own
/// `fit.tie` entries, then each absent Optional input's default tie to another input
/// (a2 = a0) when the impact type uses it and the fit does not tie it otherwise.
std::vector<std::pair<std::string, std::string>>
defaultInputTies(ImpactType type, const std::vector<std::string>& present,
                 const std::vector<std::pair<std::string, std::string>>& caseTies);

/// Diagnostics of inputs outside their physical limits or of a model that cannot run
/// (the vehicle stops before separation, the pedestrian never stops): Error severity,
/// code "pedestrian.input.limit" / "pedestrian.model.*", location
/// "/pedestrian/inputs/<name>". Empty when the inputs can be evaluated. `in` must have the
/// impact type's fixed values applied.
Diagnostics pedestrianInputErrors(const PedestrianInputs& in, ImpactType type);

/// Inputs outside the published validation ranges: Warning diagnostics (code
/// "pedestrian.input.range" and "pedestrian.input.ratio"), and for the rider vault the
/// lower-bound warning. `in` must have the impact type's fixed values applied.
Diagnostics pedestrianRangeDiagnostics(const PedestrianInputs& in, ImpactType type);

/// JSON pointer of a pedestrian input in the case file ("/pedestrian/inputs/vc0").
std::string pedestrianInputLocation(std::string_view name);

} // namespace trajecta::core
