// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "pedestrian/rules.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trajecta::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kHalfPi = std::numbers::pi / 2.0;

using R = InputRole;
constexpr std::array<R, 3> kAll{R::Required, R::Required, R::Required};
/// Needed by the vehicle models, fixed by the rider vault.
constexpr std::array<R, 3> kVaultFixed{R::Required, R::Required, R::Fixed};
/// Needed by the vehicle models, ignored by the rider vault (its vehicle is ignored).
constexpr std::array<R, 3> kVaultIgnored{R::Required, R::Required, R::Ignored};

constexpr std::array<InputValueRule, 3> kNoValue{};
constexpr std::array<InputValueRule, 3> kVaultZero{};
constexpr std::array<ValidationRange, 3> kNoRange{};

/// [lo, hi] or (lo, hi], SI.
constexpr ValueRange closed(double lo, double hi)
{
    return {lo, hi, false, false};
}
constexpr ValueRange openLow(double lo, double hi)
{
    return {lo, hi, true, false};
}

ValidationRange range(double lo, double hi, const char* basis, double step = 0.0)
{
    return {true, lo, hi, step, basis};
}

/// A range that applies to the two vehicle models only.
std::array<ValidationRange, 3> vehicleRange(const ValidationRange& r)
{
    return {r, r, ValidationRange{}};
}
std::array<ValidationRange, 3> everyRange(const ValidationRange& r)
{
    return {r, r, r};
}

// Physical limits. Outside them the model is not a description of a real crash (a negative
// height), or its outputs stop being finite numbers (a drag factor of 1e-308 slides for
// 1e300 m): they are errors. The bounds are far outside anything a road crash shows, so that
// no real case meets them, and hold every default search range below.
// clang-format off
// The labels are marked for lupdate (context "Quantity"): the GUI and the report show them
// translated, as they do the diagnostic catalogue.
std::array<PedestrianInputRule, kPedestrianInputCount> makeInputRules()
{
    using D = Dimension;
    using P = PedestrianInputs;
    const char* tests = "the range seen in the ARC-CSI 2017 validation tests";
    return {{
        {"vc0", "v_c0", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle speed at first contact"), D::Speed, &P::vc0,
         closed(0.1, 150.0), kAll, kNoValue, kNoRange, std::pair{0.5, 100.0}},
        {"a0", "a0", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle deceleration during contact (g)"), D::None, &P::a0,
         closed(0.0, 2.0), kVaultIgnored, kNoValue,
         vehicleRange(range(0.5, 0.9, "the fitted bounds of the ARC-CSI 2017 tests")),
         std::pair{0.01, 1.5}},
        {"a2", "a2", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle deceleration after separation (g)"), D::None, &P::a2,
         closed(0.001, 2.0), {R::Optional, R::Optional, R::Ignored},
         {InputValueRule{0.0, "a0"}, InputValueRule{0.0, "a0"}, InputValueRule{}}, kNoRange,
         std::pair{0.01, 1.5}},
        {"s0", "s0", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle travel during contact"), D::Length, &P::s0,
         closed(0.0, 50.0), kVaultFixed, kVaultZero, vehicleRange(range(5.0 * kFt, 14.0 * kFt, tests)),
         std::pair{0.0, 30.0}},
        {"s1", "s1", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle travel at constant speed after separation"), D::Length, &P::s1,
         closed(0.0, 50.0), kVaultFixed, kVaultZero, kNoRange, std::pair{0.0, 30.0}},
        {"xL", "x_L", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian CG travel from first contact to launch"), D::Length, &P::xL,
         closed(0.0, 50.0), kVaultFixed, kVaultZero,
         {range(5.0 * kFt, 10.0 * kFt, "the range seen in the ARC-CSI 2017 wrap tests"),
          ValidationRange{}, ValidationRange{}},
         std::pair{0.0, 30.0}},
        {"h", "h", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian CG height at launch"), D::Length, &P::h,
         closed(0.0, 5.0), kAll, kNoValue, everyRange(range(2.0 * kFt, 5.0 * kFt, tests)),
         std::pair{0.0, 3.0}},
        {"theta", "theta", TRAJECTA_TRANSLATE_NOOP("Quantity", "launch angle above the road"), D::Angle, &P::theta,
         {-kHalfPi, kHalfPi, true, true}, kAll, kNoValue,
         {range(5.0 * kDeg, 25.0 * kDeg, "the range seen in the ARC-CSI 2017 wrap impacts", kDeg),
          range(-1.0 * kDeg, 1.0 * kDeg,
                "the near-horizontal launch of a forward projection (theta about 0)"),
          ValidationRange{}},
         std::pair{-30.0 * kDeg, 60.0 * kDeg}},
        {"alpha", "alpha", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian launch speed / vehicle speed"), D::None, &P::alpha,
         openLow(0.0, 5.0), kVaultFixed,
         {InputValueRule{}, InputValueRule{}, InputValueRule{1.0, nullptr}},
         vehicleRange(range(1.0, 1.3, "the bounds of the ARC-CSI 2017 fits")),
         std::pair{0.5, 2.0}},
        {"mu", "mu", TRAJECTA_TRANSLATE_NOOP("Quantity", "impulse ratio of the pedestrian-ground impact"), D::None, &P::mu,
         closed(0.0, 5.0), kVaultFixed,
         {InputValueRule{}, InputValueRule{}, InputValueRule{0.0, "fp"}},
         vehicleRange(range(0.3, 1.0, "the bounds of the ARC-CSI 2017 fits")),
         std::pair{0.05, 2.0}},
        {"fp", "f_p", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian-road drag factor (g)"), D::None, &P::fp,
         closed(0.01, 5.0), kAll, kNoValue,
         everyRange(range(0.38, 0.9, "the published fitted (ARC-CSI 2017) and literature values")),
         std::pair{0.05, 2.0}},
        {"phi", "phi", TRAJECTA_TRANSLATE_NOOP("Quantity", "road grade, positive uphill"), D::Angle, &P::phi,
         {-kHalfPi, kHalfPi, true, true}, kAll, kNoValue, kNoRange,
         std::pair{-20.0 * kDeg, 20.0 * kDeg}},
        {"m", "m", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle mass"), D::Mass, &P::m,
         openLow(0.0, 1e5), kVaultIgnored, kNoValue, kNoRange, std::pair{50.0, 50000.0}},
        {"mp", "m_p", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian mass"), D::Mass, &P::mp,
         openLow(0.0, 500.0), kVaultIgnored, kNoValue, kNoRange, std::pair{2.0, 300.0}},
        {"g", "g", TRAJECTA_TRANSLATE_NOOP("Quantity", "gravity"), D::Acceleration, &P::g,
         closed(1.0, 30.0), {R::Optional, R::Optional, R::Optional},
         {InputValueRule{kStandardGravity, nullptr}, InputValueRule{kStandardGravity, nullptr},
          InputValueRule{kStandardGravity, nullptr}},
         kNoRange, std::nullopt},
    }};
}

std::array<PedestrianOutputRule, kPedestrianOutputCount> makeOutputRules()
{
    using D = Dimension;
    using O = PedestrianOutputs;
    // Default weights as published: 1 per ft for distances, 10 per s for times (speeds,
    // never measured, 1 per ft/s).
    return {{
        {"vpp", "v''_c0", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle speed after the momentum exchange"), D::Speed, &O::vpp, false, 0, 1.0},
        {"vp0", "v_p0", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian launch speed"), D::Speed, &O::vp0, false, 0, 1.0},
        {"t0", "tau0", TRAJECTA_TRANSLATE_NOOP("Quantity", "end of contact"), D::Time, &O::t0, false, 0, 10.0},
        {"R", "R", TRAJECTA_TRANSLATE_NOOP("Quantity", "flight range"), D::Length, &O::R, false, 5, 1.0},
        {"tpI", "tau_pI", TRAJECTA_TRANSLATE_NOOP("Quantity", "first ground contact"), D::Time, &O::tpI, false, 0, 10.0},
        {"s", "s", TRAJECTA_TRANSLATE_NOOP("Quantity", "slide/tumble distance to rest"), D::Length, &O::s, false, 6, 1.0},
        {"sp", "s_p", TRAJECTA_TRANSLATE_NOOP("Quantity", "throw distance, first contact to rest"), D::Length, &O::sp, false, 1, 1.0},
        {"tp", "tau_p", TRAJECTA_TRANSLATE_NOOP("Quantity", "pedestrian at rest"), D::Time, &O::tp, false, 3, 10.0},
        {"tc1", "tau_c1", TRAJECTA_TRANSLATE_NOOP("Quantity", "end of constant-speed travel"), D::Time, &O::tc1, true, 0, 10.0},
        {"s2", "s2", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle braking distance after separation"), D::Length, &O::s2, true, 0, 1.0},
        {"sc", "s_c", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle travel, first contact to rest"), D::Length, &O::sc, true, 2, 1.0},
        {"tc", "tau_c", TRAJECTA_TRANSLATE_NOOP("Quantity", "vehicle at rest"), D::Time, &O::tc, true, 4, 10.0},
        {"d", "d", TRAJECTA_TRANSLATE_NOOP("Quantity", "rest separation s_c - s_p"), D::Length, &O::d, true, 7, 1.0},
    }};
}
// clang-format on

/// The published mu/fp ratio of the ARC-CSI 2017 fits, compared at one decimal.
constexpr double kRatioLo = 0.9, kRatioHi = 2.2, kRatioStep = 0.1;

double roundTo(double v, double step)
{
    return step > 0.0 ? std::round(v / step) * step : v;
}

Diagnostic inputDiagnostic(const char* code, Severity s, const PedestrianInputRule& r)
{
    Diagnostic d;
    d.code = code;
    d.severity = s;
    d.location = pedestrianInputLocation(r.name);
    d.args.push_back(DiagnosticArg::textArg("input", r.name));
    d.args.push_back(DiagnosticArg::textArg("label", r.label));
    return d;
}

/// The limit diagnostic of a value outside `r.physical`: the wording follows the side that
/// is crossed, so that "must be positive" is said where positive is what is meant.
Diagnostic limitDiagnostic(const PedestrianInputRule& r, double v)
{
    const ValueRange& p = r.physical;
    const bool below = p.loOpen ? !(v > p.lo) : !(v >= p.lo);
    const char* code = "pedestrian.input.limit";
    if (below && p.lo == 0.0)
        code = p.loOpen ? "pedestrian.input.positive" : "pedestrian.input.negative";
    else if (below && p.lo > 0.0)
        code = "pedestrian.input.minimum";
    else if (!below && p.lo >= 0.0)
        code = "pedestrian.input.maximum";
    Diagnostic d = inputDiagnostic(code, Severity::Error, r);
    d.args.push_back(DiagnosticArg::quantity("value", v, r.dimension));
    d.args.push_back(DiagnosticArg::quantity("lo", p.lo, r.dimension));
    d.args.push_back(DiagnosticArg::quantity("hi", p.hi, r.dimension));
    return d;
}

} // namespace

const std::array<PedestrianInputRule, kPedestrianInputCount>& pedestrianInputRules()
{
    static const auto rules = makeInputRules();
    return rules;
}

const std::array<PedestrianOutputRule, kPedestrianOutputCount>& pedestrianOutputRules()
{
    static const auto rules = makeOutputRules();
    return rules;
}

const PedestrianInputRule* findPedestrianInputRule(std::string_view name)
{
    for (const auto& r : pedestrianInputRules())
        if (name == r.name)
            return &r;
    return nullptr;
}

const PedestrianOutputRule* findPedestrianOutputRule(std::string_view name)
{
    for (const auto& r : pedestrianOutputRules())
        if (name == r.name)
            return &r;
    return nullptr;
}

std::size_t pedestrianInputIndex(std::string_view name)
{
    const auto& rules = pedestrianInputRules();
    for (std::size_t i = 0; i < rules.size(); ++i)
        if (name == rules[i].name)
            return i;
    return rules.size();
}

InputRole inputRole(const PedestrianInputRule& rule, ImpactType type)
{
    return rule.roles[static_cast<std::size_t>(type)];
}

bool inputMayBeAbsent(const PedestrianInputRule& rule, ImpactType type)
{
    return inputRole(rule, type) != InputRole::Required;
}

std::vector<std::string> measurableOutputNames()
{
    std::vector<const PedestrianOutputRule*> measurable;
    for (const PedestrianOutputRule& r : pedestrianOutputRules())
        if (r.measuredOrder > 0)
            measurable.push_back(&r);
    std::sort(measurable.begin(), measurable.end(),
              [](const auto* a, const auto* b) { return a->measuredOrder < b->measuredOrder; });
    std::vector<std::string> names;
    for (const PedestrianOutputRule* r : measurable)
        names.emplace_back(r->name);
    return names;
}

std::vector<std::pair<std::string, std::string>>
defaultInputTies(ImpactType type, const std::vector<std::string>& present,
                 const std::vector<std::pair<std::string, std::string>>& caseTies)
{
    std::vector<std::pair<std::string, std::string>> ties = caseTies;
    auto has = [](const auto& names, const std::string& n) {
        return std::find(names.begin(), names.end(), n) != names.end();
    };
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        const InputValueRule& v = r.value[static_cast<std::size_t>(type)];
        const bool tied = std::any_of(caseTies.begin(), caseTies.end(),
                                      [&](const auto& t) { return t.first == r.name; });
        if (inputRole(r, type) == InputRole::Optional && v.source && !has(present, r.name) && !tied)
            ties.emplace_back(r.name, v.source);
    }
    return ties;
}

Diagnostics pedestrianInputErrors(const PedestrianInputs& in, ImpactType type)
{
    Diagnostics out;
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        const InputRole role = inputRole(r, type);
        if (role == InputRole::Ignored)
            continue;
        const double v = in.*r.member;
        if (!std::isfinite(v))
            out.push_back(inputDiagnostic("pedestrian.input.not_finite", Severity::Error, r));
        else if (!r.physical.contains(v))
            out.push_back(limitDiagnostic(r, v));
    }
    if (!out.empty())
        return out;
    // Conditions between inputs: the pedestrian must come to rest on the grade, the
    // vehicle must reach separation.
    if (in.fp * std::cos(in.phi) + std::sin(in.phi) <= 0.0) {
        Diagnostic d = inputDiagnostic("pedestrian.model.never_stops", Severity::Error,
                                       *findPedestrianInputRule("phi"));
        d.args.push_back(DiagnosticArg::quantity("phi", in.phi, Dimension::Angle));
        d.args.push_back(DiagnosticArg::number("fp", in.fp));
        out.push_back(d);
    }
    if (type != ImpactType::RiderVault && in.vc0 * in.vc0 < 2.0 * in.a0 * in.g * in.s0) {
        Diagnostic d = inputDiagnostic("pedestrian.model.stops_before_separation", Severity::Error,
                                       *findPedestrianInputRule("vc0"));
        d.args.push_back(DiagnosticArg::quantity("value", in.vc0, Dimension::Speed));
        d.args.push_back(DiagnosticArg::quantity("minimum", std::sqrt(2.0 * in.a0 * in.g * in.s0),
                                                 Dimension::Speed));
        out.push_back(d);
    }
    return out;
}

Diagnostics pedestrianRangeDiagnostics(const PedestrianInputs& in, ImpactType type)
{
    Diagnostics out;
    const std::size_t t = static_cast<std::size_t>(type);
    for (const PedestrianInputRule& r : pedestrianInputRules()) {
        const ValidationRange& v = r.validated[t];
        if (!v.applies || inputRole(r, type) == InputRole::Fixed ||
            inputRole(r, type) == InputRole::Ignored)
            continue;
        const double x = roundTo(in.*r.member, v.step);
        // Rounding to a step leaves a few ulps; the published ends themselves are inside.
        const double eps = 1e-9 * std::max(std::abs(v.lo), std::abs(v.hi));
        if (x >= v.lo - eps && x <= v.hi + eps)
            continue;
        Diagnostic d = inputDiagnostic("pedestrian.input.range", Severity::Warning, r);
        d.args.push_back(DiagnosticArg::quantity("value", in.*r.member, r.dimension));
        d.args.push_back(DiagnosticArg::quantity("lo", v.lo, r.dimension));
        d.args.push_back(DiagnosticArg::quantity("hi", v.hi, r.dimension));
        d.args.push_back(DiagnosticArg::textArg("basis", v.basis));
        out.push_back(d);
    }
    if (in.fp > 0.0) {
        const double ratio = in.mu / in.fp;
        const double published = roundTo(ratio, kRatioStep);
        if (published < kRatioLo - 1e-9 || published > kRatioHi + 1e-9) {
            Diagnostic d;
            d.code = "pedestrian.input.ratio";
            d.severity = Severity::Warning;
            d.location = pedestrianInputLocation("mu");
            d.args.push_back(DiagnosticArg::number("ratio", std::round(ratio * 100.0) / 100.0));
            d.args.push_back(DiagnosticArg::number("lo", kRatioLo));
            d.args.push_back(DiagnosticArg::number("hi", kRatioHi));
            out.push_back(d);
        }
    }
    if (type == ImpactType::RiderVault)
        out.push_back(
            {"pedestrian.rider_vault.lower_bound", Severity::Warning, "/pedestrian/impact", {}});
    return out;
}

std::string pedestrianInputLocation(std::string_view name)
{
    // Input names are plain identifiers: nothing to escape in the pointer.
    return "/pedestrian/inputs/" + std::string(name);
}

} // namespace trajecta::core
