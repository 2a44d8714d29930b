// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "casefile/jsonreader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace trajecta::core {

using nlohmann::json;

namespace {

std::string firstProblem(const std::string& file, const std::vector<CaseProblem>& problems)
{
    return problems.empty() ? file + ": invalid case file" : formatProblems(file, {problems[0]});
}

std::string describe(const json& v)
{
    switch (v.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return "a boolean";
    case json::value_t::string:
        return "the text '" + v.get<std::string>() + "'";
    case json::value_t::array:
        return "an array";
    case json::value_t::object:
        return "an object";
    default:
        return "the number " + v.dump();
    }
}

std::string example(Dimension d)
{
    switch (d) {
    case Dimension::None:
        return "a plain number such as 0.7";
    case Dimension::Length:
        return "a length such as \"3.5 ft\" or \"1.07 m\"";
    case Dimension::Time:
        return "a time such as \"2.1 s\"";
    case Dimension::Speed:
        return "a speed such as \"34.2 mph\" or \"55 km/h\"";
    case Dimension::Acceleration:
        return "an acceleration such as \"9.81 m/s^2\"";
    case Dimension::Mass:
        return "a mass or weight such as \"1725 kg\" or \"2832 lb\"";
    case Dimension::Force:
        return "a force such as \"2832 lbf\"";
    case Dimension::Angle:
        return "an angle such as \"15 deg\"";
    case Dimension::AngularRate:
        return "an angular rate such as \"3.2 rad/s\"";
    case Dimension::MomentOfInertia:
        return "a moment of inertia such as \"1836.7 slug*ft^2\"";
    }
    return "a quantity";
}

} // namespace

CaseFileError::CaseFileError(std::string file, std::vector<CaseProblem> problems)
    : std::runtime_error(firstProblem(file, problems)), m_file(std::move(file)),
      m_problems(std::move(problems))
{
}

std::string formatProblems(const std::string& file, const std::vector<CaseProblem>& problems)
{
    std::string out;
    for (const auto& p : problems) {
        if (!out.empty())
            out += '\n';
        out += file + ": " + (p.pointer.empty() ? std::string("/") : p.pointer) + ": " + p.message;
    }
    return out;
}

size_t editDistance(std::string_view a, std::string_view b)
{
    // Two rows of the table, on the stack for the short names this is used for: it runs for
    // every unknown key, and a hostile file can have a million of them.
    constexpr size_t kOnStack = 64;
    std::array<size_t, kOnStack> prevRow{}, curRow{};
    std::vector<size_t> prevHeap, curHeap;
    size_t* prev = prevRow.data();
    size_t* cur = curRow.data();
    if (b.size() + 1 > kOnStack) {
        prevHeap.resize(b.size() + 1);
        curHeap.resize(b.size() + 1);
        prev = prevHeap.data();
        cur = curHeap.data();
    }
    std::iota(prev, prev + b.size() + 1, size_t{0});
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string nearestName(std::string_view name, const std::vector<std::string>& candidates)
{
    std::string best;
    size_t bestDistance = std::max<size_t>(2, name.size() / 2) + 1;
    std::string lowerName(name), lowerC;
    std::transform(lowerName.begin(), lowerName.end(), lowerName.begin(), ::tolower);
    for (const auto& c : candidates) {
        // The distance is at least the difference of the lengths: skip what cannot be nearer.
        if ((c.size() > name.size() ? c.size() - name.size() : name.size() - c.size()) >=
            bestDistance)
            continue;
        lowerC.assign(c);
        std::transform(lowerC.begin(), lowerC.end(), lowerC.begin(), ::tolower);
        const size_t d = lowerName == lowerC ? 0 : editDistance(lowerName, lowerC);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string childPointer(const std::string& parent, std::string_view key)
{
    std::string escaped;
    for (char c : key) {
        if (c == '~')
            escaped += "~0";
        else if (c == '/')
            escaped += "~1";
        else
            escaped += c;
    }
    return parent + "/" + escaped;
}

std::string childPointer(const std::string& parent, size_t index)
{
    return parent + "/" + std::to_string(index);
}

void JsonReader::problem(const std::string& pointer, std::string message)
{
    // At most kMaxListedProblems, then one line saying so: a hostile file of a million
    // unknown keys must not make a million messages (memory and output linear in the file,
    // but hundreds of MB of them), and nobody reads past the first screens anyway.
    if (m_problems.size() < kMaxListedProblems)
        m_problems.push_back({pointer, std::move(message)});
    else if (m_problems.size() == kMaxListedProblems)
        m_problems.push_back({"", "more problems follow (only the first " +
                                      std::to_string(kMaxListedProblems) +
                                      " are listed); expected a case file with fewer problems: "
                                      "fix these and check again"});
}

void JsonReader::throwIfProblems() const
{
    if (!m_problems.empty())
        throw CaseFileError(m_file, m_problems);
}

bool JsonReader::expectObject(const json& value, const std::string& pointer)
{
    if (value.is_object())
        return true;
    problem(pointer, "found " + describe(value) + "; expected an object");
    return false;
}

void JsonReader::checkKeys(const json& object, const std::string& pointer,
                           const std::vector<std::string>& known)
{
    if (!object.is_object())
        return;
    for (const auto& [key, value] : object.items()) {
        if (std::find(known.begin(), known.end(), key) != known.end())
            continue;
        std::string msg = "unknown key '" + key + "'";
        const std::string near = nearestName(key, known);
        if (!near.empty())
            msg += "; did you mean '" + near + "'?";
        else {
            msg += "; expected one of:";
            for (const auto& k : known)
                msg += " " + k;
        }
        problem(childPointer(pointer, key), msg);
    }
}

std::optional<Quantity> JsonReader::quantityValue(const json& value, const std::string& pointer,
                                                  Dimension dimension)
{
    if (value.is_number()) {
        const double v = value.get<double>();
        if (dimension != Dimension::None) {
            problem(pointer, "the bare number " + value.dump() + " has no unit; expected " +
                                 example(dimension));
            return std::nullopt;
        }
        if (!std::isfinite(v)) {
            problem(pointer, "not a finite number");
            return std::nullopt;
        }
        Quantity q = Quantity::fromSI(v, Dimension::None, "");
        q.jsonNumber = true;
        return q;
    }
    if (!value.is_string()) {
        problem(pointer, "found " + describe(value) + "; expected " + example(dimension));
        return std::nullopt;
    }
    try {
        return Quantity::fromText(value.get<std::string>(), dimension);
    } catch (const UnitError& e) {
        // Dimension errors already say what was expected; add an example to the others.
        std::string message = e.what();
        if (message.find("expected") == std::string::npos)
            message += "; expected " + example(dimension);
        problem(pointer, message);
        return std::nullopt;
    }
}

const json* JsonReader::memberOf(const json& object, const std::string& ptr, std::string_view key,
                                 bool required, const std::string& expected)
{
    if (object.is_object()) {
        if (const auto it = object.find(key); it != object.end())
            return &*it;
    }
    if (required)
        problem(ptr, "missing; expected " + expected);
    return nullptr;
}

std::optional<Quantity> JsonReader::quantity(const json& object, const std::string& pointer,
                                             std::string_view key, Dimension dimension,
                                             bool required)
{
    const std::string ptr = childPointer(pointer, key);
    const json* member = memberOf(object, ptr, key, required, example(dimension));
    if (!member)
        return std::nullopt;
    return quantityValue(*member, ptr, dimension);
}

std::optional<UncertainQuantity>
JsonReader::uncertainValue(const json& value, const std::string& pointer, Dimension dimension)
{
    UncertainQuantity u;
    if (!value.is_object()) {
        auto q = quantityValue(value, pointer, dimension);
        if (!q)
            return std::nullopt;
        u.value = *q;
        return u;
    }
    checkKeys(value, pointer, {"value", "pm", "range", "rel", "sd"});
    auto v = quantity(value, pointer, "value", dimension, true);
    const int forms = static_cast<int>(value.contains("pm")) + value.contains("range") +
                      value.contains("rel") + value.contains("sd");
    if (forms > 1) {
        problem(pointer, "more than one of pm, range, rel, sd; expected exactly one");
        return std::nullopt;
    }
    if (!v)
        return std::nullopt;
    u.value = *v;
    bool good = true;
    if (value.contains("pm")) {
        auto pm = quantity(value, pointer, "pm", dimension, true);
        good = pm.has_value();
        if (pm && pm->si < 0.0) {
            problem(childPointer(pointer, "pm"), "negative; expected a half-width >= 0");
            good = false;
        }
        if (good) {
            u.distribution = Distribution::PlusMinus;
            u.pm = *pm;
        }
    } else if (value.contains("range")) {
        const std::string ptr = childPointer(pointer, "range");
        auto r = interval(value.at("range"), ptr, dimension);
        good = r.has_value();
        if (r && (u.value.si < r->first.si || u.value.si > r->second.si)) {
            problem(ptr, "the range does not contain the value " + u.value.toText() +
                             "; expected [lo, hi] around the best estimate");
            good = false;
        }
        if (good) {
            u.distribution = Distribution::Range;
            u.lo = r->first;
            u.hi = r->second;
        }
    } else if (value.contains("rel")) {
        auto rel = number(value, pointer, "rel", true, 0.0, 1.0);
        good = rel.has_value();
        if (good) {
            u.distribution = Distribution::Relative;
            u.rel = *rel;
        }
    } else if (value.contains("sd")) {
        auto sd = quantity(value, pointer, "sd", dimension, true);
        good = sd.has_value();
        if (sd && sd->si < 0.0) {
            problem(childPointer(pointer, "sd"), "negative; expected a standard deviation >= 0");
            good = false;
        }
        if (good) {
            u.distribution = Distribution::Normal;
            u.sd = *sd;
        }
    }
    if (!good)
        return std::nullopt;
    return u;
}

std::optional<UncertainQuantity> JsonReader::uncertain(const json& object,
                                                       const std::string& pointer,
                                                       std::string_view key, Dimension dimension,
                                                       bool required)
{
    const std::string ptr = childPointer(pointer, key);
    const json* member = memberOf(object, ptr, key, required, example(dimension));
    if (!member)
        return std::nullopt;
    return uncertainValue(*member, ptr, dimension);
}

std::optional<std::string> JsonReader::string(const json& object, const std::string& pointer,
                                              std::string_view key, bool required)
{
    const std::string ptr = childPointer(pointer, key);
    const json* member = memberOf(object, ptr, key, required, "text");
    if (!member)
        return std::nullopt;
    const json& v = *member;
    if (!v.is_string()) {
        problem(ptr, "found " + describe(v) + "; expected text in quotes");
        return std::nullopt;
    }
    return v.get<std::string>();
}

std::optional<bool> JsonReader::boolean(const json& object, const std::string& pointer,
                                        std::string_view key)
{
    const json* member = memberOf(object, {}, key, false, {});
    if (!member)
        return std::nullopt;
    const json& v = *member;
    if (!v.is_boolean()) {
        problem(childPointer(pointer, key), "found " + describe(v) + "; expected true or false");
        return std::nullopt;
    }
    return v.get<bool>();
}

std::optional<double> JsonReader::number(const json& object, const std::string& pointer,
                                         std::string_view key, bool required,
                                         std::optional<double> min, std::optional<double> max)
{
    const std::string ptr = childPointer(pointer, key);
    const json* member = memberOf(object, ptr, key, required, "a number");
    if (!member)
        return std::nullopt;
    const json& v = *member;
    if (!v.is_number()) {
        problem(ptr, "found " + describe(v) + "; expected a number");
        return std::nullopt;
    }
    const double x = v.get<double>();
    if ((min && x < *min) || (max && x > *max)) {
        std::string range = min && max
                                ? "between " + formatNumber(*min) + " and " + formatNumber(*max)
                            : min ? "at least " + formatNumber(*min)
                                  : "at most " + formatNumber(*max);
        problem(ptr, "the number " + v.dump() + " is out of range; expected a number " + range);
        return std::nullopt;
    }
    return x;
}

std::optional<std::pair<Quantity, Quantity>>
JsonReader::interval(const json& value, const std::string& pointer, Dimension dimension)
{
    if (!value.is_array() || value.size() != 2) {
        problem(pointer, "found " + describe(value) + "; expected [lo, hi] with " +
                             example(dimension) + " each");
        return std::nullopt;
    }
    auto lo = quantityValue(value[0], childPointer(pointer, size_t{0}), dimension);
    auto hi = quantityValue(value[1], childPointer(pointer, size_t{1}), dimension);
    if (!lo || !hi)
        return std::nullopt;
    if (lo->si > hi->si) {
        problem(pointer,
                "lo " + lo->toText() + " is above hi " + hi->toText() + "; expected lo <= hi");
        return std::nullopt;
    }
    return std::make_pair(*lo, *hi);
}

} // namespace trajecta::core
