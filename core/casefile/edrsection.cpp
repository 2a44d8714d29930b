// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "casefile/edrsection.h"

#include "edr/rules.h"

#include <cmath>
#include <cstdint>
#include <set>

namespace trajecta::core {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const std::vector<std::string> kEdrKeys = {"vehicles", "restitution", "recorders",
                                           "corridor", "montecarlo",  "known"};
// Dimensions first: the suggestion for a tie ("lenght") should be the likelier key.
const std::vector<std::string> kVehicleKeys = {
    "name",        "length",       "wheelbase",   "width",   "weight",          "mass",
    "yaw_inertia", "axle_weights", "front_to_cg", "heading", "impulse_centroid"};
const std::vector<std::string> kRecorderKeys = {"name", "vehicle", "position", "mounting",
                                                "dv",   "pulse",   "corridor"};
const std::vector<std::string> kMountingKeys = {"yaw", "mirrored"};
const std::vector<std::string> kPulseKeys = {"time", "time_unit", "longitudinal", "lateral",
                                             "unit", "end",       "file"};
const std::vector<std::string> kCorridorKeys = {"threshold", "offset", "lower_factor",
                                                "upper_factor"};
const std::vector<std::string> kMonteCarloKeys = {"samples", "seed", "corridor", "bins", "cuts"};
const std::vector<std::string> kCutKeys = {"dv1_cg", "dw1", "dw2"};
const std::vector<std::string> kKnownKeys = {"dv1_cg_x", "dv1_cg_y", "dv1_cg", "closing_speed"};
/// More recorders than any crash has (one or two airbag modules per vehicle): each read
/// recorder takes about 3 kB, so a hostile array of a million `{}` would take gigabytes.
constexpr std::size_t kMaxRecorders = 64;

using UQPair = std::pair<UncertainQuantity, UncertainQuantity>;

/// Checks `q` against the rule table's physical limits of `input` (over its whole
/// uncertainty when the rule says so; else the best estimate, and a uniform's support).
bool withinLimits(JsonReader& r, const std::optional<UncertainQuantity>& q, const std::string& ptr,
                  EdrInput input)
{
    if (!q)
        return true;
    const EdrInputRule& rule = edrInputRule(input);
    const bool normal = q->distribution == Distribution::Normal;
    const bool ends = rule.wholeUncertainty || !normal;
    const bool ok =
        rule.physical.contains(q->si()) &&
        (!ends || (rule.physical.contains(q->lowerSI()) && rule.physical.contains(q->upperSI())));
    if (!ok)
        r.problem(ptr, rule.outside);
    return ok;
}

std::optional<UQPair> readPair(JsonReader& r, const json& obj, const std::string& ptr,
                               const std::string& key, EdrInput input, bool required,
                               const std::string& what)
{
    const Dimension dim = edrInputRule(input).dimension;
    const std::string p = childPointer(ptr, key);
    if (!obj.contains(key)) {
        if (required)
            r.problem(p, "missing; expected " + what);
        return std::nullopt;
    }
    const json& v = obj.at(key);
    if (!v.is_array() || v.size() != 2) {
        r.problem(p, "expected " + what);
        return std::nullopt;
    }
    auto x = r.uncertainValue(v[0], childPointer(p, size_t{0}), dim);
    auto y = r.uncertainValue(v[1], childPointer(p, size_t{1}), dim);
    if (!x || !y)
        return std::nullopt;
    // Both components against the rule table's limits: a value no vehicle or recorder can
    // have is refused here, before it can overflow a product in the correction.
    const bool xOk = withinLimits(r, x, childPointer(p, size_t{0}), input);
    const bool yOk = withinLimits(r, y, childPointer(p, size_t{1}), input);
    if (!xOk || !yOk)
        return std::nullopt;
    return UQPair{*x, *y};
}

EdrVehicle readVehicle(JsonReader& r, const json& v, const std::string& ptr, int number)
{
    EdrVehicle veh;
    if (!r.expectObject(v, ptr))
        return veh;
    r.checkKeys(v, ptr, kVehicleKeys);
    if (auto s = r.string(v, ptr, "name"))
        veh.name = *s;
    else
        veh.name = "vehicle " + std::to_string(number);
    const bool hasWeight = v.contains("weight"), hasMass = v.contains("mass");
    if (hasWeight && hasMass)
        r.problem(ptr + "/mass", "both weight and mass given; expected one of them");
    else if (!hasWeight && !hasMass)
        r.problem(ptr + "/weight", "missing; expected the vehicle's weight such as \"2832 lb\" "
                                   "(or its mass)");
    else {
        const std::string key = hasWeight ? "weight" : "mass";
        auto m = r.uncertain(v, ptr, key, Dimension::Mass, true);
        if (m && withinLimits(r, m, childPointer(ptr, key), EdrInput::Mass))
            veh.mass = *m;
        veh.massWrittenAsWeight = hasWeight;
    }
    veh.yawInertia = r.uncertain(v, ptr, "yaw_inertia", Dimension::MomentOfInertia);
    withinLimits(r, veh.yawInertia, ptr + "/yaw_inertia", EdrInput::YawInertia);
    const bool needDims = !v.contains("yaw_inertia");
    auto L = r.uncertain(v, ptr, "length", Dimension::Length, needDims);
    auto WB = r.uncertain(v, ptr, "wheelbase", Dimension::Length, needDims);
    if (L && withinLimits(r, L, ptr + "/length", EdrInput::Length))
        veh.length = *L;
    if (WB && withinLimits(r, WB, ptr + "/wheelbase", EdrInput::Wheelbase))
        veh.wheelbase = *WB;
    if (L && WB && WB->si() >= L->si())
        r.problem(ptr + "/wheelbase", "the wheelbase " + WB->value.toText() +
                                          " is not shorter than the length " + L->value.toText() +
                                          "; expected wheelbase < length");
    veh.width = r.uncertain(v, ptr, "width", Dimension::Length);
    withinLimits(r, veh.width, ptr + "/width", EdrInput::Width);
    if (v.contains("axle_weights")) {
        const std::string p = ptr + "/axle_weights";
        const json& a = v.at("axle_weights");
        if (!a.is_array() || a.size() != 2)
            r.problem(p, "expected [front, rear] axle weights such as [\"1806 lb\", \"1026 lb\"]");
        else {
            auto f = r.quantityValue(a[0], p + "/0", Dimension::Mass);
            auto b = r.quantityValue(a[1], p + "/1", Dimension::Mass);
            const SampleLimits& lim = edrInputRule(EdrInput::AxleWeight).physical;
            if (f && b) {
                if (!lim.contains(f->si) || !lim.contains(b->si) || f->si + b->si <= 0.0)
                    r.problem(p, edrInputRule(EdrInput::AxleWeight).outside);
                else {
                    veh.frontAxleWeight = *f;
                    veh.rearAxleWeight = *b;
                }
            }
        }
    }
    veh.frontToCg = r.quantity(v, ptr, "front_to_cg", Dimension::Length);
    if (veh.frontToCg && L &&
        (!edrInputRule(EdrInput::FrontToCg).physical.contains(veh.frontToCg->si) ||
         veh.frontToCg->si >= L->si())) {
        r.problem(ptr + "/front_to_cg", edrInputRule(EdrInput::FrontToCg).outside);
        veh.frontToCg.reset();
    }
    if (auto ic = readPair(r, v, ptr, "impulse_centroid", EdrInput::ImpulseCentroid, true,
                           "[x, y] from the CG such as [\"-8.2 ft\", \"1.46 ft\"]")) {
        veh.impulseX = ic->first;
        veh.impulseY = ic->second;
    }
    if (number == 1 && v.contains("heading"))
        r.problem(ptr + "/heading", "vehicle 1 is the reference frame; the heading belongs to "
                                    "vehicle 2 (relative to vehicle 1)");
    if (number == 2) {
        veh.heading = r.uncertain(v, ptr, "heading", Dimension::Angle, true);
        if (!withinLimits(r, veh.heading, ptr + "/heading", EdrInput::Heading))
            veh.heading.reset();
    }
    return veh;
}

std::optional<std::vector<double>> numberArray(JsonReader& r, const json& obj,
                                               const std::string& ptr, const std::string& key)
{
    const std::string p = childPointer(ptr, key);
    if (!obj.contains(key)) {
        r.problem(p, "missing; expected an array of numbers");
        return std::nullopt;
    }
    const json& a = obj.at(key);
    if (!a.is_array() || a.empty()) {
        r.problem(p, "expected a non-empty array of numbers");
        return std::nullopt;
    }
    std::vector<double> out;
    for (size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number() || !std::isfinite(a[i].get<double>())) {
            r.problem(childPointer(p, i), "expected a number (the unit is given once, in " +
                                              std::string(key == "time" ? "time_unit" : "unit") +
                                              ")");
            return std::nullopt;
        }
        out.push_back(a[i].get<double>());
    }
    return out;
}

std::optional<std::string> unitOf(JsonReader& r, const json& obj, const std::string& ptr,
                                  const std::string& key, Dimension dim)
{
    auto u = r.string(obj, ptr, key, true);
    if (!u)
        return std::nullopt;
    try {
        if (unitInfo(*u).dimension == dim)
            return u;
    } catch (const UnitError&) {
    }
    r.problem(childPointer(ptr, key), "'" + *u + "' is not a unit of " + dimensionName(dim) +
                                          "; expected for example " +
                                          (dim == Dimension::Time ? "\"ms\"" : "\"mph\""));
    return std::nullopt;
}

/// The `pulse` object: its table (SI) and, in `src`, what was written (to write it back).
std::optional<EdrPulse> readPulse(JsonReader& r, const json& p, const std::string& ptr,
                                  const std::filesystem::path& baseDir, EdrPulseSource& src)
{
    if (!r.expectObject(p, ptr))
        return std::nullopt;
    r.checkKeys(p, ptr, kPulseKeys);
    if (p.contains("file")) {
        for (const char* k : {"time", "time_unit", "longitudinal", "lateral", "unit"})
            if (p.contains(k))
                r.problem(childPointer(ptr, k), "a pulse from a file takes only 'file' and "
                                                "'end'; expected the table in the file");
        auto f = r.string(p, ptr, "file", true);
        if (!f)
            return std::nullopt;
        src.file = *f;
        const std::filesystem::path path =
            baseDir.empty() ? std::filesystem::path(*f) : baseDir / *f;
        try {
            return EdrPulse::readCsv(path);
        } catch (const EdrPulseError& e) {
            r.problem(ptr + "/file", e.what());
            return std::nullopt;
        }
    }
    auto tu = unitOf(r, p, ptr, "time_unit", Dimension::Time);
    auto vu = unitOf(r, p, ptr, "unit", Dimension::Speed);
    auto t = numberArray(r, p, ptr, "time");
    auto lo = numberArray(r, p, ptr, "longitudinal");
    auto la = numberArray(r, p, ptr, "lateral");
    if (!tu || !vu || !t || !lo || !la)
        return std::nullopt;
    src.timeUnit = *tu;
    src.unit = *vu;
    src.time = *t;
    src.longitudinal = *lo;
    src.lateral = *la;
    if (lo->size() != t->size() || la->size() != t->size()) {
        r.problem(ptr, "time, longitudinal and lateral have " + std::to_string(t->size()) + ", " +
                           std::to_string(lo->size()) + " and " + std::to_string(la->size()) +
                           " entries; expected the same number");
        return std::nullopt;
    }
    std::vector<EdrPulseSample> samples;
    for (size_t i = 0; i < t->size(); ++i)
        samples.push_back({toSI((*t)[i], *tu), toSI((*lo)[i], *vu), toSI((*la)[i], *vu)});
    try {
        return EdrPulse(std::move(samples));
    } catch (const EdrPulseError& e) {
        r.problem(ptr + "/time", e.what());
        return std::nullopt;
    }
}

std::optional<EdrCorridorSpec> readCorridor(JsonReader& r, const json& c, const std::string& ptr)
{
    if (!r.expectObject(c, ptr))
        return std::nullopt;
    r.checkKeys(c, ptr, kCorridorKeys);
    EdrCorridorSpec s;
    s.threshold = r.quantity(c, ptr, "threshold", Dimension::Speed);
    s.offset = r.quantity(c, ptr, "offset", Dimension::Speed);
    const auto factor = [&](EdrInput input) {
        const SampleLimits& lim = edrInputRule(input).physical;
        return r.number(c, ptr, edrInputRule(input).key, false, lim.lo, lim.hi);
    };
    s.lowerFactor = factor(EdrInput::CorridorLowerFactor);
    s.upperFactor = factor(EdrInput::CorridorUpperFactor);
    for (const auto& [q, input] : {std::pair{&s.threshold, EdrInput::CorridorThreshold},
                                   std::pair{&s.offset, EdrInput::CorridorOffset}}) {
        const EdrInputRule& rule = edrInputRule(input);
        if (*q && !rule.physical.contains((*q)->si))
            r.problem(childPointer(ptr, rule.key), rule.outside);
    }
    return s;
}

EdrCaseRecorder readRecorder(JsonReader& r, const json& v, const std::string& ptr,
                             const std::filesystem::path& baseDir)
{
    EdrCaseRecorder cr;
    EdrRecorder& rec = cr.recorder;
    if (!r.expectObject(v, ptr))
        return cr;
    r.checkKeys(v, ptr, kRecorderKeys);
    if (auto s = r.string(v, ptr, "name", true))
        rec.name = *s;
    if (v.contains("vehicle")) {
        const json& vv = v.at("vehicle");
        if (vv == "1" || vv == 1)
            rec.vehicle = 1;
        else if (vv == "2" || vv == 2)
            rec.vehicle = 2;
        else
            r.problem(ptr + "/vehicle", "found " + vv.dump() + "; expected \"1\" or \"2\"");
    }
    if (auto p = readPair(r, v, ptr, "position", EdrInput::Position, true,
                          "[x, y] from the vehicle's CG such as [\"-7.80 ft\", \"-1.50 ft\"]")) {
        rec.positionX = p->first;
        rec.positionY = p->second;
    }
    if (v.contains("mounting")) {
        const std::string mp = ptr + "/mounting";
        const json& m = v.at("mounting");
        if (r.expectObject(m, mp)) {
            r.checkKeys(m, mp, kMountingKeys);
            rec.hasMounting = true;
            rec.mounting.yaw = r.uncertain(m, mp, "yaw", Dimension::Angle);
            if (!withinLimits(r, rec.mounting.yaw, mp + "/yaw", EdrInput::MountingYaw))
                rec.mounting.yaw.reset();
            if (auto b = r.boolean(m, mp, "mirrored"))
                rec.mounting.mirrored = *b;
        }
    }
    const bool hasDv = v.contains("dv"), hasPulse = v.contains("pulse");
    if (hasDv && hasPulse)
        r.problem(ptr + "/pulse", "both dv and pulse given; expected one of them");
    else if (!hasDv && !hasPulse)
        r.problem(ptr + "/dv", "missing; expected [longitudinal, lateral] delta-V such as "
                               "[\"5.09 mph\", \"-24.19 mph\"], or a pulse");
    else if (hasDv) {
        if (auto dv = readPair(r, v, ptr, "dv", EdrInput::DeltaV, true,
                               "[longitudinal, lateral] such as [\"5.09 mph\", \"-24.19 mph\"]")) {
            rec.dvLongitudinal = dv->first;
            rec.dvLateral = dv->second;
        }
    } else {
        const json& pulse = v.at("pulse");
        EdrPulseSource src;
        rec.pulse = readPulse(r, pulse, ptr + "/pulse", baseDir, src);
        cr.pulseSource = std::move(src);
        if (pulse.is_object())
            rec.pulseEnd = r.quantity(pulse, ptr + "/pulse", "end", Dimension::Time);
        if (rec.pulse && rec.pulseEnd) {
            try {
                rec.pulse->indexAt(rec.pulseEnd->si);
            } catch (const EdrPulseError& e) {
                r.problem(ptr + "/pulse/end", e.what());
                rec.pulseEnd.reset();
            }
        }
    }
    if (v.contains("corridor"))
        cr.corridor = readCorridor(r, v.at("corridor"), ptr + "/corridor");
    return cr;
}

std::optional<std::pair<Quantity, Quantity>>
readCut(JsonReader& r, const json& c, const std::string& ptr, const char* key, Dimension dim)
{
    if (!c.contains(key))
        return std::nullopt;
    auto iv = r.interval(c.at(key), childPointer(ptr, key), dim);
    if (iv && iv->first.si < 0.0) {
        r.problem(childPointer(ptr, key), "a cut bounds a magnitude; expected lo >= 0");
        return std::nullopt;
    }
    return iv;
}

/// `known`: speeds inside the rule table's delta-V limits, the magnitudes not negative.
EdrKnownValues readKnown(JsonReader& r, const json& k, const std::string& ptr)
{
    EdrKnownValues out;
    if (!r.expectObject(k, ptr))
        return out;
    r.checkKeys(k, ptr, kKnownKeys);
    const SampleLimits& limits = edrInputRule(EdrInput::DeltaV).physical;
    const auto speed = [&](const char* key, bool magnitude) -> std::optional<Quantity> {
        auto q = r.quantity(k, ptr, key, Dimension::Speed);
        if (q && (!limits.contains(q->si) || (magnitude && q->si < 0.0))) {
            r.problem(childPointer(ptr, key),
                      magnitude ? "expected a speed from 0 to 100 m/s (224 mph) such as \"27 mph\""
                                : "expected a delta-V between -100 m/s and 100 m/s (224 mph, "
                                  "360 kph) such as \"-6.30 mph\"");
            return std::nullopt;
        }
        return q;
    };
    out.dvCgX = speed("dv1_cg_x", false);
    out.dvCgY = speed("dv1_cg_y", false);
    out.dvCg = speed("dv1_cg", true);
    out.closingSpeed = speed("closing_speed", true);
    return out;
}

std::optional<EdrMonteCarloSpec> readMonteCarlo(JsonReader& r, const json& m,
                                                const std::string& ptr)
{
    if (!r.expectObject(m, ptr))
        return std::nullopt;
    r.checkKeys(m, ptr, kMonteCarloKeys);
    EdrMonteCarloSpec s;
    const auto integer = [&](std::string_view key, double lo, double hi) -> std::optional<double> {
        auto x = r.number(m, ptr, key, false, lo, hi);
        if (x && *x != std::floor(*x)) {
            r.problem(childPointer(ptr, key), "expected a whole number");
            return std::nullopt;
        }
        return x;
    };
    const auto ruled = [&](EdrInput input) {
        const EdrInputRule& rule = edrInputRule(input);
        return integer(rule.key, rule.physical.lo, rule.physical.hi);
    };
    if (auto n = ruled(EdrInput::Samples))
        s.samples = static_cast<std::size_t>(*n);
    if (auto n = ruled(EdrInput::Seed))
        s.seed = static_cast<std::uint64_t>(*n);
    if (auto n = ruled(EdrInput::Bins))
        s.bins = static_cast<int>(*n);
    if (auto b = r.boolean(m, ptr, "corridor"))
        s.corridor = *b;
    if (m.contains("cuts")) {
        const std::string cp = ptr + "/cuts";
        const json& c = m.at("cuts");
        if (r.expectObject(c, cp)) {
            r.checkKeys(c, cp, kCutKeys);
            s.cutDv1Cg = readCut(r, c, cp, "dv1_cg", Dimension::Speed);
            s.cutDw1 = readCut(r, c, cp, "dw1", Dimension::AngularRate);
            s.cutDw2 = readCut(r, c, cp, "dw2", Dimension::AngularRate);
        }
    }
    return s;
}

ordered_json pairJson(const UncertainQuantity& a, const UncertainQuantity& b)
{
    return ordered_json::array({toOrderedJson(a), toOrderedJson(b)});
}

ordered_json corridorJson(const EdrCorridorSpec& s)
{
    ordered_json o = ordered_json::object();
    if (s.threshold)
        o["threshold"] = toOrderedJson(*s.threshold);
    if (s.offset)
        o["offset"] = toOrderedJson(*s.offset);
    if (s.lowerFactor)
        o["lower_factor"] = *s.lowerFactor;
    if (s.upperFactor)
        o["upper_factor"] = *s.upperFactor;
    return o;
}

ordered_json vehicleJson(const EdrVehicle& v, int number)
{
    ordered_json o = ordered_json::object();
    o["name"] = v.name;
    o[v.massWrittenAsWeight ? "weight" : "mass"] = toOrderedJson(v.mass);
    if (v.frontAxleWeight && v.rearAxleWeight)
        o["axle_weights"] = ordered_json::array(
            {toOrderedJson(*v.frontAxleWeight), toOrderedJson(*v.rearAxleWeight)});
    if (!v.length.value.unit.empty())
        o["length"] = toOrderedJson(v.length);
    if (v.width)
        o["width"] = toOrderedJson(*v.width);
    if (!v.wheelbase.value.unit.empty())
        o["wheelbase"] = toOrderedJson(v.wheelbase);
    if (v.yawInertia)
        o["yaw_inertia"] = toOrderedJson(*v.yawInertia);
    if (v.frontToCg)
        o["front_to_cg"] = toOrderedJson(*v.frontToCg);
    o["impulse_centroid"] = pairJson(v.impulseX, v.impulseY);
    if (number == 2 && v.heading)
        o["heading"] = toOrderedJson(*v.heading);
    return o;
}

/// A number as written: whole numbers without a fraction ("10", not "10.0").
ordered_json writtenNumber(double x)
{
    if (x == std::floor(x) && std::abs(x) < 9007199254740992.0)
        return static_cast<std::int64_t>(x);
    return x;
}

ordered_json numbersJson(const std::vector<double>& xs)
{
    ordered_json a = ordered_json::array();
    for (double x : xs)
        a.push_back(writtenNumber(x));
    return a;
}

ordered_json pulseJson(const EdrPulseSource& src, const EdrRecorder& rec)
{
    ordered_json p = ordered_json::object();
    if (src.file) {
        p["file"] = *src.file;
    } else {
        p["time"] = numbersJson(src.time);
        p["time_unit"] = src.timeUnit;
        p["longitudinal"] = numbersJson(src.longitudinal);
        p["lateral"] = numbersJson(src.lateral);
        p["unit"] = src.unit;
    }
    if (rec.pulseEnd)
        p["end"] = toOrderedJson(*rec.pulseEnd);
    return p;
}

ordered_json recorderJson(const EdrCaseRecorder& cr)
{
    const EdrRecorder& rec = cr.recorder;
    ordered_json r = ordered_json::object();
    r["name"] = rec.name;
    r["vehicle"] = std::to_string(rec.vehicle);
    r["position"] = pairJson(rec.positionX, rec.positionY);
    if (rec.hasMounting) {
        ordered_json m = ordered_json::object();
        if (rec.mounting.yaw)
            m["yaw"] = toOrderedJson(*rec.mounting.yaw);
        if (rec.mounting.mirrored)
            m["mirrored"] = true;
        r["mounting"] = m;
    }
    if (cr.pulseSource)
        r["pulse"] = pulseJson(*cr.pulseSource, rec);
    else if (rec.dvLongitudinal && rec.dvLateral)
        r["dv"] = pairJson(*rec.dvLongitudinal, *rec.dvLateral);
    if (cr.corridor)
        r["corridor"] = corridorJson(*cr.corridor);
    return r;
}

ordered_json monteCarloJson(const EdrMonteCarloSpec& m)
{
    ordered_json mc = ordered_json::object();
    if (m.samples)
        mc["samples"] = *m.samples;
    if (m.seed)
        mc["seed"] = *m.seed;
    mc["corridor"] = m.corridor;
    if (m.bins)
        mc["bins"] = *m.bins;
    ordered_json cuts = ordered_json::object();
    const auto cut = [&](const char* key, const auto& iv) {
        if (iv)
            cuts[key] = ordered_json::array({toOrderedJson(iv->first), toOrderedJson(iv->second)});
    };
    cut("dv1_cg", m.cutDv1Cg);
    cut("dw1", m.cutDw1);
    cut("dw2", m.cutDw2);
    if (!cuts.empty())
        mc["cuts"] = cuts;
    return mc;
}

} // namespace

EdrCase readEdrCase(JsonReader& r, const json& edr, const std::string& ptr,
                    const std::filesystem::path& baseDir)
{
    EdrCase c;
    if (!r.expectObject(edr, ptr))
        return c;
    r.checkKeys(edr, ptr, kEdrKeys);
    const std::string vp = ptr + "/vehicles";
    if (!edr.contains("vehicles"))
        r.problem(vp, "missing; expected {\"1\": {...}, \"2\": {...}}, the two vehicles");
    else if (r.expectObject(edr.at("vehicles"), vp)) {
        const json& vs = edr.at("vehicles");
        r.checkKeys(vs, vp, {"1", "2"});
        for (int k = 1; k <= 2; ++k) {
            const std::string key = std::to_string(k);
            if (!vs.contains(key))
                r.problem(childPointer(vp, key), "missing; expected vehicle " + key +
                                                     (k == 1 ? " (the reference frame)"
                                                             : " (the partner, with its heading)"));
            else
                c.vehicles[k - 1] = readVehicle(r, vs.at(key), childPointer(vp, key), k);
        }
    }
    c.restitution = r.uncertain(edr, ptr, "restitution", Dimension::None);
    withinLimits(r, c.restitution, ptr + "/restitution", EdrInput::Restitution);
    if (edr.contains("corridor"))
        c.corridor = readCorridor(r, edr.at("corridor"), ptr + "/corridor");
    const std::string rp = ptr + "/recorders";
    if (!edr.contains("recorders"))
        r.problem(rp, "missing; expected an array of recorders");
    else if (!edr.at("recorders").is_array() || edr.at("recorders").empty())
        r.problem(rp, "expected a non-empty array of recorders");
    else if (edr.at("recorders").size() > kMaxRecorders)
        r.problem(rp, "found " + std::to_string(edr.at("recorders").size()) +
                          " recorders; expected at most " + std::to_string(kMaxRecorders));
    else {
        const json& rs = edr.at("recorders");
        // The names seen so far in a set: comparing with every earlier recorder was
        // quadratic, 37 s for a hostile file of 30,000 recorders.
        std::set<std::string> names;
        for (size_t i = 0; i < rs.size(); ++i) {
            c.recorders.push_back(readRecorder(r, rs[i], childPointer(rp, i), baseDir));
            const std::string& name = c.recorders.back().recorder.name;
            if (!name.empty() && !names.insert(name).second)
                r.problem(childPointer(rp, i) + "/name",
                          "the name '" + name +
                              "' is used twice; expected a unique name per recorder");
        }
    }
    if (edr.contains("montecarlo"))
        c.montecarlo = readMonteCarlo(r, edr.at("montecarlo"), ptr + "/montecarlo");
    if (edr.contains("known"))
        c.known = readKnown(r, edr.at("known"), ptr + "/known");
    return c;
}

ordered_json edrCaseToJson(const EdrCase& c)
{
    ordered_json o = ordered_json::object();
    ordered_json vehicles = ordered_json::object();
    vehicles["1"] = vehicleJson(c.vehicles[0], 1);
    vehicles["2"] = vehicleJson(c.vehicles[1], 2);
    o["vehicles"] = vehicles;
    if (c.restitution)
        o["restitution"] = toOrderedJson(*c.restitution);
    if (c.corridor)
        o["corridor"] = corridorJson(*c.corridor);
    ordered_json recs = ordered_json::array();
    for (const auto& cr : c.recorders)
        recs.push_back(recorderJson(cr));
    o["recorders"] = recs;
    if (c.montecarlo)
        o["montecarlo"] = monteCarloJson(*c.montecarlo);
    if (!c.known.empty()) {
        ordered_json known = ordered_json::object();
        for (const auto& [key, q] :
             {std::pair{"dv1_cg_x", &c.known.dvCgX}, std::pair{"dv1_cg_y", &c.known.dvCgY},
              std::pair{"dv1_cg", &c.known.dvCg},
              std::pair{"closing_speed", &c.known.closingSpeed}})
            if (*q)
                known[key] = toOrderedJson(**q);
        o["known"] = known;
    }
    return o;
}

} // namespace trajecta::core
