// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "casefile/casefile.h"

#include "casefile/edrsection.h"
#include "casefile/jsonlimits.h"
#include "units/regularfile.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

namespace trajecta::core {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const std::vector<std::string> kTopKeys{"trajecta", "title", "notes",      "investigator",
                                        "agency",   "date",  "units",      "pedestrian",
                                        "edr",      "exercise"};
const std::vector<std::string> kPedestrianKeys{"impact", "inputs", "measured",    "fit",
                                               "solve",  "skid",   "impact_point"};
const std::vector<std::string> kImpactPointKeys{"rest_position", "recorded_dv"};
const std::vector<std::string> kSkidKeys{"length", "f"};
const std::vector<std::string> kFitKeys{"free", "tie", "weights", "limits"};
const std::vector<std::string> kSolveKeys{"unknown", "target", "bracket"};

// Built once: they are asked for at every unknown key, and a file can hold a million.
const std::vector<std::string>& inputNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& i : pedestrianInputInfo())
            v.emplace_back(i.name);
        return v;
    }();
    return names;
}

const std::vector<std::string>& outputNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& o : pedestrianOutputInfo())
            v.emplace_back(o.name);
        return v;
    }();
    return names;
}

std::string listNames(const std::vector<std::string>& names)
{
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "" : " ") + n;
    return s;
}

/// "unknown input 'vco'; did you mean 'vc0'?" or the list of known names.
std::string unknownName(const std::string& what, const std::string& name,
                        const std::vector<std::string>& known)
{
    std::string msg = "unknown " + what + " '" + name + "'";
    const std::string near = nearestName(name, known);
    if (!near.empty())
        return msg + "; did you mean '" + near + "'?";
    return msg + "; expected one of: " + listNames(known);
}

bool contains(const std::vector<std::string>& names, const std::string& name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

void readPedestrianInputs(JsonReader& r, const json& obj, const std::string& ptr,
                          PedestrianCase& pc)
{
    if (!r.expectObject(obj, ptr))
        return;
    for (const auto& [key, value] : obj.items()) {
        const PedestrianInputInfo* info = findPedestrianInput(key);
        if (!info) {
            r.problem(childPointer(ptr, key), unknownName("input", key, inputNames()));
            continue;
        }
        if (auto q = r.uncertainValue(value, childPointer(ptr, key), info->dimension))
            pc.inputs[key] = *q;
    }
}

void readMeasured(JsonReader& r, const json& obj, const std::string& ptr, PedestrianCase& pc)
{
    if (!r.expectObject(obj, ptr))
        return;
    for (const auto& [key, value] : obj.items()) {
        if (!contains(measuredOutputNames(), key)) {
            r.problem(childPointer(ptr, key),
                      unknownName("measured output", key, measuredOutputNames()));
            continue;
        }
        const PedestrianOutputInfo* info = findPedestrianOutput(key);
        if (auto q = r.uncertainValue(value, childPointer(ptr, key), info->dimension))
            pc.measured[key] = *q;
    }
}

PedestrianFitSpec readFit(JsonReader& r, const json& obj, const std::string& ptr)
{
    PedestrianFitSpec fit;
    r.checkKeys(obj, ptr, kFitKeys);
    if (obj.contains("free")) {
        const std::string p = childPointer(ptr, "free");
        if (r.expectObject(obj.at("free"), p)) {
            for (const auto& [key, value] : obj.at("free").items()) {
                const PedestrianInputInfo* info = findPedestrianInput(key);
                if (!info) {
                    r.problem(childPointer(p, key), unknownName("input", key, inputNames()));
                    continue;
                }
                if (auto iv = r.interval(value, childPointer(p, key), info->dimension))
                    fit.free[key] = *iv;
            }
        }
    }
    if (obj.contains("tie")) {
        const std::string p = childPointer(ptr, "tie");
        if (r.expectObject(obj.at("tie"), p)) {
            for (const auto& [key, value] : obj.at("tie").items()) {
                const std::string kp = childPointer(p, key);
                const PedestrianInputInfo* info = findPedestrianInput(key);
                if (!info) {
                    r.problem(kp, unknownName("input", key, inputNames()));
                    continue;
                }
                if (!value.is_string()) {
                    r.problem(kp, "expected the name of the input that " + key +
                                      " follows, such as \"a0\"");
                    continue;
                }
                const std::string to = value.get<std::string>();
                const PedestrianInputInfo* target = findPedestrianInput(to);
                if (!target) {
                    r.problem(kp, unknownName("input", to, inputNames()));
                    continue;
                }
                if (to == key) {
                    r.problem(kp, "an input cannot be tied to itself; expected another input");
                    continue;
                }
                if (target->dimension != info->dimension) {
                    r.problem(kp, key + " is " + dimensionName(info->dimension) + " but " + to +
                                      " is " + dimensionName(target->dimension) +
                                      "; expected an input of the same dimension");
                    continue;
                }
                fit.tie[key] = to;
            }
        }
    }
    if (obj.contains("weights")) {
        const std::string p = childPointer(ptr, "weights");
        if (r.expectObject(obj.at("weights"), p)) {
            for (const auto& [key, value] : obj.at("weights").items()) {
                if (!contains(measuredOutputNames(), key)) {
                    r.problem(childPointer(p, key),
                              unknownName("measured output", key, measuredOutputNames()));
                    continue;
                }
                if (auto w = r.number(obj.at("weights"), p, key, true, 0.0))
                    fit.weights[key] = *w;
            }
        }
    }
    if (obj.contains("limits")) {
        const std::string p = childPointer(ptr, "limits");
        if (r.expectObject(obj.at("limits"), p)) {
            for (const auto& [key, value] : obj.at("limits").items()) {
                const PedestrianOutputInfo* info = findPedestrianOutput(key);
                if (!info) {
                    r.problem(childPointer(p, key), unknownName("output", key, outputNames()));
                    continue;
                }
                if (auto iv = r.interval(value, childPointer(p, key), info->dimension))
                    fit.limits[key] = *iv;
            }
        }
    }
    return fit;
}

std::optional<PedestrianSolveSpec> readSolve(JsonReader& r, const json& obj, const std::string& ptr)
{
    PedestrianSolveSpec solve;
    bool good = true;
    r.checkKeys(obj, ptr, kSolveKeys);
    if (auto unknown = r.string(obj, ptr, "unknown")) {
        if (!findPedestrianInput(*unknown)) {
            r.problem(childPointer(ptr, "unknown"), unknownName("input", *unknown, inputNames()));
            good = false;
        } else {
            solve.unknown = *unknown;
        }
    }
    const std::string tp = childPointer(ptr, "target");
    if (!obj.contains("target")) {
        r.problem(tp, "missing; expected one output and its value, such as {\"sp\": \"74.9 ft\"}");
        good = false;
    } else if (r.expectObject(obj.at("target"), tp)) {
        const json& target = obj.at("target");
        if (target.size() != 1) {
            r.problem(tp, "found " + std::to_string(target.size()) +
                              " outputs; expected exactly one, such as {\"sp\": \"74.9 ft\"}");
            good = false;
        } else {
            const std::string key = target.begin().key();
            const PedestrianOutputInfo* info = findPedestrianOutput(key);
            if (!info) {
                r.problem(childPointer(tp, key), unknownName("output", key, outputNames()));
                good = false;
            } else if (auto q = r.quantity(target, tp, key, info->dimension, true)) {
                solve.target = key;
                solve.targetValue = *q;
            } else {
                good = false;
            }
        }
    } else {
        good = false;
    }
    if (obj.contains("bracket")) {
        const PedestrianInputInfo* info = findPedestrianInput(solve.unknown);
        if (info && good)
            solve.bracket =
                r.interval(obj.at("bracket"), childPointer(ptr, "bracket"), info->dimension);
    }
    if (!good)
        return std::nullopt;
    return solve;
}

std::optional<PedestrianImpactPointSpec> readImpactPoint(JsonReader& r, const json& obj,
                                                         const std::string& ptr)
{
    r.checkKeys(obj, ptr, kImpactPointKeys);
    PedestrianImpactPointSpec spec;
    auto rest = r.quantity(obj, ptr, "rest_position", Dimension::Length, true);
    if (rest)
        spec.restPosition = *rest;
    if (obj.contains("recorded_dv")) {
        spec.recordedDv = r.quantity(obj, ptr, "recorded_dv", Dimension::Speed);
        if (spec.recordedDv && !(spec.recordedDv->si > 0.0)) {
            r.problem(childPointer(ptr, "recorded_dv"),
                      "found " + spec.recordedDv->toText() +
                          "; expected the magnitude of the recorded delta-V, above zero");
            spec.recordedDv.reset();
        }
    }
    if (!rest)
        return std::nullopt;
    return spec;
}

std::optional<PedestrianSkidSpec> readSkid(JsonReader& r, const json& obj, const std::string& ptr)
{
    r.checkKeys(obj, ptr, kSkidKeys);
    PedestrianSkidSpec spec;
    auto length = r.quantity(obj, ptr, "length", Dimension::Length, true);
    if (length && !(length->si >= 0.0)) {
        r.problem(childPointer(ptr, "length"),
                  "found " + length->toText() + "; expected a skid length of zero or more");
        length.reset();
    }
    const auto f = r.number(obj, ptr, "f", true, 0.0);
    if (!length || !f)
        return std::nullopt;
    spec.length = *length;
    spec.f = *f;
    return spec;
}

PedestrianCase readPedestrian(JsonReader& r, const json& obj, const std::string& ptr)
{
    PedestrianCase pc;
    r.checkKeys(obj, ptr, kPedestrianKeys);
    if (auto impact = r.string(obj, ptr, "impact", true)) {
        if (auto t = parseImpactType(*impact))
            pc.impact = *t;
        else
            r.problem(childPointer(ptr, "impact"),
                      "unknown impact type '" + *impact +
                          "'; expected \"wrap\", \"forward-projection\" or \"rider-vault\"");
    }
    if (obj.contains("inputs"))
        readPedestrianInputs(r, obj.at("inputs"), childPointer(ptr, "inputs"), pc);
    else
        r.problem(childPointer(ptr, "inputs"),
                  "missing; expected an object of model inputs such as {\"vc0\": \"34 mph\"}");
    if (obj.contains("measured"))
        readMeasured(r, obj.at("measured"), childPointer(ptr, "measured"), pc);
    if (obj.contains("fit")) {
        const std::string p = childPointer(ptr, "fit");
        if (r.expectObject(obj.at("fit"), p))
            pc.fit = readFit(r, obj.at("fit"), p);
    }
    if (obj.contains("solve")) {
        const std::string p = childPointer(ptr, "solve");
        if (r.expectObject(obj.at("solve"), p))
            pc.solve = readSolve(r, obj.at("solve"), p);
    }
    if (obj.contains("impact_point")) {
        const std::string p = childPointer(ptr, "impact_point");
        if (r.expectObject(obj.at("impact_point"), p))
            pc.impactPoint = readImpactPoint(r, obj.at("impact_point"), p);
    }
    if (obj.contains("skid")) {
        const std::string p = childPointer(ptr, "skid");
        if (r.expectObject(obj.at("skid"), p))
            pc.skid = readSkid(r, obj.at("skid"), p);
    }
    return pc;
}

/// The version problem, if any. A newer major version is refused alone: its other keys
/// may be perfectly good in the version that wrote them.
void readVersion(JsonReader& r, const json& doc, Case& c, bool& newer)
{
    newer = false;
    const std::string p = "/trajecta";
    if (!doc.contains("trajecta")) {
        r.problem(p, "missing format version; expected \"trajecta\": " +
                         std::to_string(kCaseFormatVersion) + " at the top of the file");
        return;
    }
    const json& v = doc.at("trajecta");
    if (!v.is_number() || std::floor(v.get<double>()) != v.get<double>()) {
        r.problem(p, "found " + v.dump() + "; expected the format version as a whole number, " +
                         "\"trajecta\": " + std::to_string(kCaseFormatVersion));
        return;
    }
    const double version = v.get<double>();
    if (version > kCaseFormatVersion) {
        r.problem(p, "this file uses format version " + v.dump() +
                         ", written by a newer Trajecta; this Trajecta (" TRAJECTA_VERSION
                         ") reads format version " +
                         std::to_string(kCaseFormatVersion) +
                         " and older. Please open it with a newer Trajecta");
        newer = true;
        return;
    }
    if (version < 1) {
        r.problem(p, "format version " + v.dump() + " does not exist; expected \"trajecta\": " +
                         std::to_string(kCaseFormatVersion));
        return;
    }
    c.version = static_cast<int>(version);
}

Case readDocument(JsonReader& r, const json& doc, const std::filesystem::path& baseDir)
{
    Case c;
    if (!doc.is_object()) {
        r.problem("", "the file holds " + std::string(doc.type_name()) +
                          "; expected a JSON object such as {\"trajecta\": 1, ...}");
        return c;
    }
    bool newer = false;
    readVersion(r, doc, c, newer);
    if (newer)
        return c;
    r.checkKeys(doc, "", kTopKeys);
    if (auto s = r.string(doc, "", "title"))
        c.title = *s;
    if (auto s = r.string(doc, "", "notes"))
        c.notes = *s;
    if (auto s = r.string(doc, "", "investigator"))
        c.investigator = *s;
    if (auto s = r.string(doc, "", "agency"))
        c.agency = *s;
    if (auto s = r.string(doc, "", "date"))
        c.date = *s;
    if (auto s = r.string(doc, "", "units")) {
        try {
            c.units = parseUnitSystem(*s);
        } catch (const UnitError&) {
            r.problem("/units", "unknown unit system '" + *s +
                                    "'; expected \"imperial\", \"metric\" or \"si\"");
        }
    }
    if (doc.contains("pedestrian") && r.expectObject(doc.at("pedestrian"), "/pedestrian"))
        c.pedestrian = readPedestrian(r, doc.at("pedestrian"), "/pedestrian");
    if (doc.contains("edr") && r.expectObject(doc.at("edr"), "/edr"))
        c.edr = readEdrCase(r, doc.at("edr"), "/edr", baseDir);
    // The block's content is checked by the exercise module (core/exercise), which knows
    // its keys; the case keeps its text (readCase).
    if (doc.contains("exercise"))
        r.expectObject(doc.at("exercise"), "/exercise");
    return c;
}

/// Decimals of the number that starts `text` ("57.25 ft/s": 2), -1 for none or an exponent.
int enteredDecimals(const std::string& text)
{
    const std::size_t end = text.find_first_of(" \t");
    const std::string number = text.substr(0, end);
    if (number.find_first_of("eE") != std::string::npos)
        return -1;
    const std::size_t point = number.find('.');
    return point == std::string::npos ? 0 : static_cast<int>(number.size() - point - 1);
}

/// `v` rounded for the file: to `decimals` (the precision the value was entered with) or to
/// six significant digits, whichever keeps more, then in the shortest digits that read back
/// to that rounded value.
double roundForFile(double v, int decimals)
{
    if (v == 0.0 || !std::isfinite(v))
        return v;
    std::array<char, 64> buf{};
    std::snprintf(buf.data(), buf.size(), "%.5e", v);
    const double significant = std::strtod(buf.data(), nullptr);
    if (decimals < 0)
        return significant;
    std::snprintf(buf.data(), buf.size(), "%.*f", std::min(decimals, 15), v);
    const double entered = std::strtod(buf.data(), nullptr);
    return std::abs(entered - v) < std::abs(significant - v) ? entered : significant;
}

ordered_json toOrdered(const Quantity& q)
{
    if (!q.text.empty() && q.si == q.textSi)
        return ordered_json(toJson(q)); // as the user wrote it
    if (q.unit.empty() && (q.jsonNumber || q.text.empty()))
        return roundForFile(q.si, q.text.empty() ? -1 : enteredDecimals(q.text));
    // A mass written as a weight ("2832 lb") goes back as a weight.
    const UnitInfo& u = unitInfo(q.unit);
    double si = q.si;
    if (q.dimension == Dimension::Mass && u.dimension == Dimension::Force)
        si *= kStandardGravity;
    const double v =
        roundForFile(fromSI(si, q.unit), q.text.empty() ? -1 : enteredDecimals(q.text));
    const std::string number = formatNumber(v);
    return q.unit.empty() ? number : number + " " + q.unit;
}

/// An uncertain quantity with "value" first, as users write it.
ordered_json toOrdered(const UncertainQuantity& q)
{
    return toOrderedJson(q, [](const Quantity& x) { return toOrdered(x); });
}

ordered_json toOrdered(const std::pair<Quantity, Quantity>& iv)
{
    return ordered_json::array({toOrdered(iv.first), toOrdered(iv.second)});
}

ordered_json pedestrianToJson(const PedestrianCase& pc)
{
    ordered_json o = ordered_json::object();
    o["impact"] = impactTypeName(pc.impact);
    ordered_json inputs = ordered_json::object();
    for (const auto& info : pedestrianInputInfo())
        if (auto it = pc.inputs.find(info.name); it != pc.inputs.end())
            inputs[info.name] = toOrdered(it->second);
    o["inputs"] = inputs;
    if (!pc.measured.empty()) {
        ordered_json measured = ordered_json::object();
        for (const auto& name : measuredOutputNames())
            if (auto it = pc.measured.find(name); it != pc.measured.end())
                measured[name] = toOrdered(it->second);
        o["measured"] = measured;
    }
    if (pc.fit) {
        const PedestrianFitSpec& f = *pc.fit;
        ordered_json fit = ordered_json::object();
        if (!f.free.empty()) {
            ordered_json free = ordered_json::object();
            for (const auto& info : pedestrianInputInfo())
                if (auto it = f.free.find(info.name); it != f.free.end())
                    free[info.name] = toOrdered(it->second);
            fit["free"] = free;
        }
        if (!f.tie.empty()) {
            ordered_json tie = ordered_json::object();
            for (const auto& info : pedestrianInputInfo())
                if (auto it = f.tie.find(info.name); it != f.tie.end())
                    tie[info.name] = it->second;
            fit["tie"] = tie;
        }
        if (!f.weights.empty()) {
            ordered_json weights = ordered_json::object();
            for (const auto& name : measuredOutputNames())
                if (auto it = f.weights.find(name); it != f.weights.end())
                    weights[name] = it->second;
            fit["weights"] = weights;
        }
        if (!f.limits.empty()) {
            ordered_json limits = ordered_json::object();
            for (const auto& info : pedestrianOutputInfo())
                if (auto it = f.limits.find(info.name); it != f.limits.end())
                    limits[info.name] = toOrdered(it->second);
            fit["limits"] = limits;
        }
        o["fit"] = fit;
    }
    if (pc.solve) {
        const PedestrianSolveSpec& s = *pc.solve;
        ordered_json solve = ordered_json::object();
        solve["unknown"] = s.unknown;
        ordered_json target = ordered_json::object();
        target[s.target] = toOrdered(s.targetValue);
        solve["target"] = target;
        if (s.bracket)
            solve["bracket"] = toOrdered(*s.bracket);
        o["solve"] = solve;
    }
    if (pc.impactPoint) {
        ordered_json ip = ordered_json::object();
        ip["rest_position"] = toOrdered(pc.impactPoint->restPosition);
        if (pc.impactPoint->recordedDv)
            ip["recorded_dv"] = toOrdered(*pc.impactPoint->recordedDv);
        o["impact_point"] = ip;
    }
    if (pc.skid) {
        ordered_json skid = ordered_json::object();
        skid["length"] = toOrdered(pc.skid->length);
        skid["f"] = pc.skid->f;
        o["skid"] = skid;
    }
    return o;
}

} // namespace

namespace {
std::map<std::string, bool> readLayout(const std::string& text);
std::string topLevelObjectText(const std::string& text, const std::string& key);
} // namespace

Case readCase(const std::string& text, const std::string& fileName,
              const std::filesystem::path& baseDir)
{
    // Size, depth and number range are checked while parsing, in linear time and memory.
    const LimitedJson parsed = parseLimitedJson(text, fileName);
    const json& doc = parsed.document;
    JsonReader r(fileName);
    for (const auto& p : parsed.duplicateKeys)
        r.problem(p.pointer, p.message);
    // The edr section is typed here, once, with pulse files relative to the case file.
    Case c = readDocument(r, doc, baseDir);
    r.throwIfProblems();
    c.baseDir = baseDir;
    c.layout = readLayout(text);
    if (doc.is_object() && doc.contains("exercise"))
        c.exercise = topLevelObjectText(text, "exercise");
    return c;
}

Case readCaseFile(const std::filesystem::path& path)
{
    std::string text;
    try {
        text = readRegularFile(path, kMaxCaseFileBytes, "case file");
    } catch (const FileReadError& e) {
        throw CaseFileError(path.string(), {{"", std::string(e.what()) +
                                                     "; expected a readable .trajecta.json file"}});
    }
    return readCase(text, path.string(), path.parent_path());
}

std::vector<CaseProblem> checkCase(const std::string& text, const std::string& fileName,
                                   const std::filesystem::path& baseDir)
{
    try {
        readCase(text, fileName, baseDir);
    } catch (const CaseFileError& e) {
        return e.problems();
    }
    return {};
}

namespace {

/// A scalar as JSON text. Invalid UTF-8 in program-made text is replaced, not thrown on:
/// saving must not crash.
std::string scalarText(const ordered_json& j)
{
    return j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

bool onlyScalars(const ordered_json& j)
{
    return std::all_of(j.begin(), j.end(),
                       [](const ordered_json& v) { return !v.is_structured(); });
}

/// `j` on one line, with the spaces users type: {"mu": "fp"}, ["20 ft/s", "100 ft/s"].
std::string oneLine(const ordered_json& j)
{
    if (!j.is_structured())
        return scalarText(j);
    std::string out(1, j.is_object() ? '{' : '[');
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first)
            out += ", ";
        first = false;
        if (j.is_object())
            out += scalarText(ordered_json(it.key())) + ": ";
        out += oneLine(*it);
    }
    return out + (j.is_object() ? '}' : ']');
}

/// The JSON pointer token of a key ('~' and '/' escaped).
std::string pointerToken(const std::string& key)
{
    std::string t;
    for (char ch : key)
        t += ch == '~' ? std::string("~0") : ch == '/' ? std::string("~1") : std::string(1, ch);
    return t;
}

void writeLaidOut(const ordered_json& j, const std::string& pointer, int indent,
                  const std::map<std::string, bool>& layout, std::string& out)
{
    if (!j.is_structured() || j.empty()) {
        out += j.is_structured() ? (j.is_object() ? "{}" : "[]") : scalarText(j);
        return;
    }
    const auto known = layout.find(pointer);
    const std::string single = oneLine(j);
    const bool compact = known != layout.end()
                             ? known->second
                             : !pointer.empty() && onlyScalars(j) && indent + single.size() <= 80;
    if (compact) {
        out += single;
        return;
    }
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    out += j.is_object() ? "{\n" : "[\n";
    std::size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
        out += pad;
        std::string child = pointer + "/";
        if (j.is_object()) {
            out += scalarText(ordered_json(it.key())) + ": ";
            child += pointerToken(it.key());
        } else {
            child += std::to_string(i);
        }
        writeLaidOut(*it, child, indent + 2, layout, out);
        out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<std::size_t>(indent), ' ') + (j.is_object() ? '}' : ']');
}

/// For each object and array of JSON `text` (valid: it has been parsed), whether it opens
/// and closes on the same line.
std::map<std::string, bool> readLayout(const std::string& text)
{
    struct Frame {
        std::string pointer;
        bool object;
        std::size_t line;
        std::size_t index = 0;
        bool expectKey = true;
        std::string key;
    };
    std::map<std::string, bool> layout;
    std::vector<Frame> stack;
    std::size_t line = 0;
    const auto childPointer = [&]() -> std::string {
        if (stack.empty())
            return "";
        const Frame& f = stack.back();
        return f.pointer + "/" + (f.object ? pointerToken(f.key) : std::to_string(f.index));
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '\n') {
            ++line;
        } else if (ch == '"') {
            std::string s;
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\' && i + 1 < text.size())
                    ++i; // an escape: its character is not the end (keys rarely hold one)
                s += text[i];
            }
            if (!stack.empty() && stack.back().object && stack.back().expectKey) {
                stack.back().key = s;
                stack.back().expectKey = false;
            }
        } else if (ch == '{' || ch == '[') {
            stack.push_back(Frame{childPointer(), ch == '{', line, 0, true, {}});
        } else if (ch == '}' || ch == ']') {
            if (stack.empty())
                break;
            layout[stack.back().pointer] = stack.back().line == line;
            stack.pop_back();
        } else if (ch == ',' && !stack.empty()) {
            ++stack.back().index;
            stack.back().expectKey = true;
        }
    }
    return layout;
}

/// The index after the string that opens at text[i] (a '"'), its escapes skipped.
std::size_t afterString(const std::string& text, std::size_t i)
{
    for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\')
            ++i;
    return i + 1;
}

/// The text of the object that is top-level member `key` of JSON `text` (valid: it has been
/// parsed, and has no duplicate keys), exactly as written; "" when there is none.
std::string topLevelObjectText(const std::string& text, const std::string& key)
{
    int depth = 0;
    bool keyNext = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '"') {
            const std::size_t end = afterString(text, i);
            if (depth == 1 && keyNext) {
                keyNext = false;
                std::size_t v = text.find(':', end);
                v = v == std::string::npos ? v : text.find_first_not_of(" \t\r\n", v + 1);
                // Compared raw: the key the format names has no escapes.
                if (v != std::string::npos && text[v] == '{' &&
                    text.compare(i + 1, end - i - 2, key) == 0) {
                    int inner = 0;
                    for (std::size_t j = v; j < text.size(); ++j) {
                        if (text[j] == '"')
                            j = afterString(text, j) - 1;
                        else if (text[j] == '{' || text[j] == '[')
                            ++inner;
                        else if ((text[j] == '}' || text[j] == ']') && --inner == 0)
                            return text.substr(v, j - v + 1);
                    }
                    return {};
                }
            }
            i = end - 1;
        } else if (ch == '{' || ch == '[') {
            ++depth;
            keyNext = depth == 1;
        } else if (ch == '}' || ch == ']') {
            --depth;
        } else if (ch == ',' && depth == 1) {
            keyNext = true;
        }
    }
    return {};
}

} // namespace

ordered_json caseToOrderedJson(const Case& c)
{
    ordered_json o = ordered_json::object();
    o["trajecta"] = c.version;
    if (!c.title.empty())
        o["title"] = c.title;
    if (!c.notes.empty())
        o["notes"] = c.notes;
    if (!c.investigator.empty())
        o["investigator"] = c.investigator;
    if (!c.agency.empty())
        o["agency"] = c.agency;
    if (!c.date.empty())
        o["date"] = c.date;
    o["units"] = unitSystemName(c.units);
    if (c.pedestrian)
        o["pedestrian"] = pedestrianToJson(*c.pedestrian);
    if (c.edr)
        o["edr"] = edrCaseToJson(*c.edr);
    return o;
}

json caseToJson(const Case& c)
{
    return json(caseToOrderedJson(c));
}

std::string writeCase(const Case& c)
{
    std::string out;
    writeLaidOut(caseToOrderedJson(c), "", 0, c.layout, out);
    if (!c.exercise.empty()) {
        // The last member, as read: the top-level object ends in "\n}" (one member a line)
        // or in "}" (the whole file on one line).
        const bool lines = out.size() >= 2 && out.compare(out.size() - 2, 2, "\n}") == 0;
        out.insert(out.size() - (lines ? 2 : 1),
                   std::string(lines ? ",\n  " : ", ") + "\"exercise\": " + c.exercise);
    }
    return out + "\n";
}

void writeCaseFile(const Case& c, const std::filesystem::path& path)
{
    const std::string text = writeCase(c);
    std::random_device rd;
    std::filesystem::path tmp = path;
    tmp += ".tmp-" + std::to_string(rd() % 1000000u);
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f)
            throw CaseFileError(path.string(),
                                {{"", std::string("cannot write the file: ") +
                                          std::strerror(errno) + "; expected a writable folder"}});
        f << text;
        f.flush();
        if (!f) {
            f.close();
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw CaseFileError(path.string(), {{"", "cannot write the file (disk full?)"}});
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw CaseFileError(path.string(), {{"", "cannot replace the file: " + ec.message()}});
    }
}

} // namespace trajecta::core
