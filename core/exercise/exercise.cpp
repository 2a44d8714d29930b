// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "exercise/exercise.h"

#include "casefile/jsonlimits.h"
#include "diagnostics/diagnostic.h"
#include "output/json.h"
#include "pedestrian/typeone.h"
#include "units/regularfile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>

namespace trajecta::core {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const std::vector<std::string> kExerciseKeys{"brief",  "topic", "level",
                                             "hidden", "tasks", "stripped"};
const std::vector<std::string> kTaskKeys{"id",        "question", "ask",         "unit",
                                         "tolerance", "hints",    "explanation", "truth"};
const std::vector<std::string> kAskKinds{"input", "output",      "type_one",
                                         "skid",  "uncertainty", "edr"};
const std::vector<std::string> kToleranceKeys{"absolute", "relative"};
const std::vector<std::string> kTruthKeys{"value", "source"};
const std::vector<std::string> kPercentiles{"p05", "p50", "p95"};
const std::vector<std::string> kEdrResults{"dv_cg_x", "dv_cg_y",       "dv_cg",
                                           "pdof",    "closing_speed", "pulse_end"};

std::string listNames(const std::vector<std::string>& names)
{
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s;
}

bool contains(const std::vector<std::string>& names, std::string_view name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

/// "unknown topic 'trhow'; did you mean 'throw-distance'?" or the list of known names.
std::string unknownName(const std::string& what, const std::string& name,
                        const std::vector<std::string>& known)
{
    std::string msg = "unknown " + what + " '" + name + "'";
    const std::string near = nearestName(name, known);
    if (!near.empty())
        return msg + "; did you mean '" + near + "'?";
    return msg + "; expected one of: " + listNames(known);
}

/// A string that must be one of `known`.
std::optional<std::string> oneOf(JsonReader& r, const json& obj, const std::string& ptr,
                                 std::string_view key, const std::string& what,
                                 const std::vector<std::string>& known)
{
    auto s = r.string(obj, ptr, key, true);
    if (s && !contains(known, *s)) {
        r.problem(childPointer(ptr, key), unknownName(what, *s, known));
        return std::nullopt;
    }
    return s;
}

std::vector<std::string> typeOneKeys()
{
    std::vector<std::string> keys;
    for (TypeOneFormula f : typeOneFormulas())
        keys.push_back(typeOneKey(f));
    return keys;
}

std::vector<std::string> recorderNames(const Case& c)
{
    std::vector<std::string> names;
    if (c.edr)
        for (const auto& rec : c.edr->recorders)
            names.push_back(rec.recorder.name);
    return names;
}

/// The `edr` ask: a result of a named recorder, optionally a Monte Carlo percentile.
bool readEdrAsk(JsonReader& r, const json& obj, const std::string& ptr, const Case& c,
                ExerciseAsk& a)
{
    if (!c.edr) {
        r.problem(childPointer(ptr, "edr"), "the case has no edr section; expected an "
                                            "input or output of its pedestrian section");
        return false;
    }
    auto result = oneOf(r, obj, ptr, "edr", "EDR result", kEdrResults);
    auto recorder = oneOf(r, obj, ptr, "recorder", "recorder", recorderNames(c));
    if (!result || !recorder)
        return false;
    a.kind = ExerciseAsk::Kind::Edr;
    a.name = *result;
    a.recorder = *recorder;
    if (obj.contains("percentile")) {
        auto p = oneOf(r, obj, ptr, "percentile", "percentile", kPercentiles);
        if (!p)
            return false;
        if (a.name == "pulse_end") {
            r.problem(childPointer(ptr, "percentile"),
                      "the end of the pulse has no Monte Carlo percentile; expected the "
                      "percentile of dv_cg_x, dv_cg_y, dv_cg, pdof or closing_speed");
            return false;
        }
        a.percentile = *p;
    }
    for (const auto& rec : c.edr->recorders)
        if (rec.recorder.name == a.recorder && a.name == "pulse_end" && !rec.recorder.pulse) {
            r.problem(childPointer(ptr, "edr"), "recorder '" + a.recorder +
                                                    "' has no pulse table; expected a "
                                                    "recorder read from its pulse");
            return false;
        }
    return true;
}

/// The pedestrian asks: input, output, type_one, skid, uncertainty.
bool readPedestrianAsk(JsonReader& r, const json& obj, const std::string& ptr, const Case& c,
                       const std::string& kind, ExerciseAsk& a)
{
    const std::string kp = childPointer(ptr, kind);
    if (!c.pedestrian) {
        r.problem(kp, "the case has no pedestrian section; expected an edr result");
        return false;
    }
    const PedestrianCase& pc = *c.pedestrian;
    std::optional<std::string> name;
    if (kind == "input") {
        std::vector<std::string> inputs;
        for (const auto& i : pedestrianInputInfo())
            inputs.emplace_back(i.name);
        name = oneOf(r, obj, ptr, kind, "input", inputs);
        a.kind = ExerciseAsk::Kind::Input;
    } else if (kind == "output") {
        std::vector<std::string> outputs;
        for (const auto& o : pedestrianOutputInfo())
            if (!(o.vehicle && pc.impact == ImpactType::RiderVault))
                outputs.emplace_back(o.name);
        name = oneOf(r, obj, ptr, kind, "output", outputs);
        a.kind = ExerciseAsk::Kind::Output;
    } else if (kind == "type_one") {
        name = oneOf(r, obj, ptr, kind, "Type I formula", typeOneKeys());
        a.kind = ExerciseAsk::Kind::TypeOne;
    } else if (kind == "skid") {
        name = oneOf(r, obj, ptr, kind, "skid result", {"speed"});
        if (name && !pc.skid) {
            r.problem(kp, "the case has no pedestrian.skid; expected a skid to ask about");
            return false;
        }
        a.kind = ExerciseAsk::Kind::Skid;
    } else {
        name = oneOf(r, obj, ptr, kind, "percentile", kPercentiles);
        a.kind = ExerciseAsk::Kind::Uncertainty;
    }
    if (!name)
        return false;
    a.name = *name;
    return true;
}

std::optional<ExerciseAsk> readAsk(JsonReader& r, const json& obj, const std::string& ptr,
                                   const Case& c)
{
    if (!r.expectObject(obj, ptr))
        return std::nullopt;
    std::vector<std::string> kinds;
    for (const auto& k : kAskKinds)
        if (obj.contains(k))
            kinds.push_back(k);
    std::vector<std::string> known = kAskKinds;
    if (kinds.size() == 1 && kinds[0] == "edr")
        known.insert(known.end(), {"recorder", "percentile"});
    r.checkKeys(obj, ptr, known);
    if (kinds.size() != 1) {
        r.problem(ptr, "found " + std::to_string(kinds.size()) +
                           " quantities; expected exactly one of: " + listNames(kAskKinds) +
                           ", such as {\"input\": \"vc0\"}");
        return std::nullopt;
    }
    ExerciseAsk a;
    const bool good = kinds[0] == "edr" ? readEdrAsk(r, obj, ptr, c, a)
                                        : readPedestrianAsk(r, obj, ptr, c, kinds[0], a);
    if (!good)
        return std::nullopt;
    setExerciseAskDimension(c, a);
    return a;
}

std::optional<ExerciseTolerance> readTolerance(JsonReader& r, const json& obj,
                                               const std::string& ptr, Dimension d)
{
    if (!r.expectObject(obj, ptr))
        return std::nullopt;
    r.checkKeys(obj, ptr, kToleranceKeys);
    if (obj.size() != 1 || !(obj.contains("absolute") || obj.contains("relative"))) {
        r.problem(ptr, "expected exactly one of absolute or relative, such as "
                       "{\"absolute\": \"2 mph\"} or {\"relative\": 0.05}");
        return std::nullopt;
    }
    ExerciseTolerance t;
    if (obj.contains("relative")) {
        auto rel = r.number(obj, ptr, "relative", true);
        if (rel && !(*rel > 0.0 && *rel < 0.5)) {
            r.problem(childPointer(ptr, "relative"),
                      "found " + formatNumber(*rel) +
                          "; expected a fraction above 0 and below 0.5 (0.05 is 5 %)");
            return std::nullopt;
        }
        if (!rel)
            return std::nullopt;
        t.relative = true;
        t.value = *rel;
        return t;
    }
    auto abs = r.quantity(obj, ptr, "absolute", d, true);
    if (abs && !(abs->si > 0.0)) {
        r.problem(childPointer(ptr, "absolute"),
                  "found " + abs->toText() + "; expected a tolerance above zero");
        return std::nullopt;
    }
    if (!abs)
        return std::nullopt;
    t.absolute = *abs;
    t.value = abs->si;
    return t;
}

std::optional<ExerciseTruth> readTruth(JsonReader& r, const json& obj, const std::string& ptr,
                                       Dimension d)
{
    if (!r.expectObject(obj, ptr))
        return std::nullopt;
    r.checkKeys(obj, ptr, kTruthKeys);
    auto value = r.quantity(obj, ptr, "value", d, true);
    auto source = r.string(obj, ptr, "source", true);
    if (source && source->empty())
        r.problem(childPointer(ptr, "source"), "empty; expected where the truth was measured");
    if (!value || !source || source->empty())
        return std::nullopt;
    return ExerciseTruth{*value, *source};
}

std::vector<std::string> readStrings(JsonReader& r, const json& obj, const std::string& ptr,
                                     std::string_view key, const std::string& example)
{
    std::vector<std::string> out;
    if (!obj.contains(key))
        return out;
    const std::string p = childPointer(ptr, key);
    const json& v = obj.at(key);
    if (!v.is_array()) {
        r.problem(p, "expected an array of strings such as " + example);
        return out;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i].is_string())
            out.push_back(v[i].get<std::string>());
        else
            r.problem(childPointer(p, i), "expected a string such as " + example);
    }
    return out;
}

bool validTaskId(const std::string& id)
{
    return !id.empty() && id.size() <= 64 &&
           std::all_of(id.begin(), id.end(), [](unsigned char ch) {
               return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
           });
}

std::optional<ExerciseTask> readTask(JsonReader& r, const json& obj, const std::string& ptr,
                                     const Case& c)
{
    if (!r.expectObject(obj, ptr))
        return std::nullopt;
    r.checkKeys(obj, ptr, kTaskKeys);
    ExerciseTask t;
    auto id = r.string(obj, ptr, "id", true);
    if (id && !validTaskId(*id))
        r.problem(childPointer(ptr, "id"),
                  "found \"" + *id +
                      "\"; expected letters, digits, '_', '-' or '.' (at most 64), such as "
                      "\"speed\"");
    auto question = r.string(obj, ptr, "question", true);
    if (question && question->empty())
        r.problem(childPointer(ptr, "question"),
                  "empty; expected the question as the student reads it");
    std::optional<ExerciseAsk> ask;
    if (obj.contains("ask"))
        ask = readAsk(r, obj.at("ask"), childPointer(ptr, "ask"), c);
    else
        r.problem(childPointer(ptr, "ask"), "missing; expected the quantity asked for, such "
                                            "as {\"input\": \"vc0\"}");
    if (!id || !validTaskId(*id) || !question || !ask)
        return std::nullopt;
    t.id = *id;
    t.question = *question;
    t.ask = *ask;
    if (auto unit = r.string(obj, ptr, "unit")) {
        try {
            if (unitInfo(*unit).dimension != ask->dimension)
                throw UnitError("'" + *unit + "' is not a unit of " +
                                dimensionName(ask->dimension));
            t.unit = *unit;
        } catch (const UnitError& e) {
            r.problem(childPointer(ptr, "unit"), std::string(e.what()) + "; expected a unit of " +
                                                     dimensionName(ask->dimension));
        }
    }
    const std::string tp = childPointer(ptr, "tolerance");
    if (!obj.contains("tolerance"))
        r.problem(tp, "missing; expected {\"absolute\": QUANTITY} or {\"relative\": FRACTION}");
    else if (auto tol = readTolerance(r, obj.at("tolerance"), tp, ask->dimension))
        t.tolerance = *tol;
    t.hints = readStrings(r, obj, ptr, "hints", "[\"Solve for vc0 from the throw distance.\"]");
    if (auto ex = r.string(obj, ptr, "explanation"))
        t.explanation = *ex;
    if (obj.contains("truth"))
        t.truth = readTruth(r, obj.at("truth"), childPointer(ptr, "truth"), ask->dimension);
    return t;
}

/// `hidden`: pedestrian inputs that the case's fit or solve can find.
void readHidden(JsonReader& r, const json& obj, const std::string& ptr, const Case& c,
                ExerciseSpec& s)
{
    s.hidden = readStrings(r, obj, ptr, "hidden", "[\"vc0\"]");
    const std::string hp = childPointer(ptr, "hidden");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < s.hidden.size(); ++i) {
        const std::string& name = s.hidden[i];
        const std::string p = childPointer(hp, i);
        if (!findPedestrianInput(name) || !c.pedestrian) {
            r.problem(p, "'" + name +
                             "' is not an input of the case's pedestrian section; "
                             "expected a model input such as \"vc0\"");
            continue;
        }
        if (!seen.insert(name).second)
            r.problem(p, "'" + name + "' is listed twice; expected each hidden input once");
        const PedestrianCase& pc = *c.pedestrian;
        const bool present = pc.inputs.count(name) != 0;
        if (!s.stripped && !present)
            r.problem(p, "'" + name +
                             "' has no value in /pedestrian/inputs; expected the "
                             "hidden value in the trainer's copy");
        if (s.stripped && present)
            r.problem(p, "'" + name +
                             "' has a value in /pedestrian/inputs of a student's copy; "
                             "expected it removed (trajecta-cli exercise strip)");
        const bool solved = pc.solve && pc.solve->unknown == name;
        const bool fitted = pc.fit && pc.fit->free.count(name) != 0;
        // A student's copy may leave the solve and the fit to the student.
        if (!s.stripped && !solved && !fitted)
            r.problem(p, "'" + name +
                             "' is neither the solve's unknown nor free in the fit, "
                             "so the student could not find it; expected an input "
                             "that the case's solve or fit determines");
    }
}

ExerciseSpec readSpec(JsonReader& r, const json& obj, const Case& c)
{
    const std::string ptr = "/exercise";
    ExerciseSpec s;
    s.title = c.title;
    if (!r.expectObject(obj, ptr))
        return s;
    r.checkKeys(obj, ptr, kExerciseKeys);
    if (auto stripped = r.boolean(obj, ptr, "stripped"))
        s.stripped = *stripped;
    s.brief = r.string(obj, ptr, "brief", true).value_or("");
    if (obj.contains("brief") && obj.at("brief").is_string() && s.brief.empty())
        r.problem(childPointer(ptr, "brief"),
                  "empty; expected what happened, what the student must find and where the "
                  "data come from");
    s.topic = oneOf(r, obj, ptr, "topic", "topic", exerciseTopics()).value_or("");
    s.level = oneOf(r, obj, ptr, "level", "level", exerciseLevels()).value_or("");
    readHidden(r, obj, ptr, c, s);
    const std::string tp = childPointer(ptr, "tasks");
    if (!obj.contains("tasks") || !obj.at("tasks").is_array() || obj.at("tasks").empty()) {
        r.problem(tp, "expected a non-empty array of tasks, each with id, question, ask and "
                      "tolerance");
        return s;
    }
    std::set<std::string> ids;
    for (std::size_t i = 0; i < obj.at("tasks").size(); ++i) {
        const std::string p = childPointer(tp, i);
        auto t = readTask(r, obj.at("tasks")[i], p, c);
        if (!t)
            continue;
        if (!ids.insert(t->id).second)
            r.problem(childPointer(p, "id"),
                      "task id '" + t->id + "' is used twice; expected a unique id");
        if (s.stripped && (t->truth || !t->explanation.empty()))
            r.problem(p, "a student's copy holds a truth or an explanation; expected them "
                         "removed (trajecta-cli exercise strip)");
        s.tasks.push_back(std::move(*t));
    }
    return s;
}

/// The pulse tables of a case's recorders, written inline in ms and mph (or km/h).
void inlinePulses(Case& c)
{
    if (!c.edr)
        return;
    const std::string speedUnit = c.units == UnitSystem::Imperial ? "mph" : "km/h";
    for (auto& cr : c.edr->recorders) {
        if (!cr.pulseSource || !cr.pulseSource->file || !cr.recorder.pulse)
            continue;
        EdrPulseSource src;
        src.timeUnit = "ms";
        src.unit = speedUnit;
        for (const EdrPulseSample& s : cr.recorder.pulse->samples()) {
            src.time.push_back(roundForOutput(fromSI(s.time, "ms")));
            src.longitudinal.push_back(roundForOutput(fromSI(s.longitudinal, speedUnit)));
            src.lateral.push_back(roundForOutput(fromSI(s.lateral, speedUnit)));
        }
        cr.pulseSource = std::move(src);
    }
}

/// The block of a student's copy: marked stripped, no truths, no explanations.
ordered_json strippedBlock(ordered_json block)
{
    block["stripped"] = true;
    if (block.contains("tasks") && block["tasks"].is_array())
        for (auto& t : block["tasks"])
            if (t.is_object()) {
                t.erase("truth");
                t.erase("explanation");
            }
    return block;
}

} // namespace

const std::vector<std::string>& exerciseTopics()
{
    static const std::vector<std::string> topics{
        "throw-distance", "rest-separation",   "fitting",   "rider-vault",   "type-one",
        "edr-cg",         "edr-closing-speed", "edr-trust", "edr-pulse-end", "uncertainty"};
    return topics;
}

const char* exerciseTopicLabel(std::string_view topic)
{
    static const std::pair<const char*, const char*> labels[] = {
        {"throw-distance", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic",
                                                   "Impact speed from throw distance")},
        {"rest-separation", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic",
                                                    "Speed from rest-position separation")},
        {"fitting", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "Fitting to the evidence")},
        {"rider-vault", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "Vaulted rider: a lower bound")},
        {"type-one", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "Type I against Type II")},
        {"edr-cg", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "EDR: correcting to the CG")},
        {"edr-closing-speed", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "EDR: closing speed")},
        {"edr-trust", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "EDR: which recorder to trust")},
        {"edr-pulse-end", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "EDR: the end of the pulse")},
        {"uncertainty", TRAJECTA_TRANSLATE_NOOP("ExerciseTopic", "Reading an uncertainty range")},
    };
    for (const auto& [key, label] : labels)
        if (topic == key)
            return label;
    return nullptr;
}

const std::vector<std::string>& exerciseLevels()
{
    static const std::vector<std::string> levels{"introductory", "intermediate", "advanced"};
    return levels;
}

const char* exerciseLevelLabel(std::string_view level)
{
    static const std::pair<const char*, const char*> labels[] = {
        {"introductory", TRAJECTA_TRANSLATE_NOOP("ExerciseLevel", "introductory")},
        {"intermediate", TRAJECTA_TRANSLATE_NOOP("ExerciseLevel", "intermediate")},
        {"advanced", TRAJECTA_TRANSLATE_NOOP("ExerciseLevel", "advanced")},
    };
    for (const auto& [key, label] : labels)
        if (level == key)
            return label;
    return nullptr;
}

void setExerciseAskDimension(const Case& c, ExerciseAsk& a)
{
    a.style = SpeedStyle::Kinematic;
    a.dimension = Dimension::Speed;
    switch (a.kind) {
    case ExerciseAsk::Kind::Input:
        if (const PedestrianInputInfo* info = findPedestrianInput(a.name))
            a.dimension = info->dimension;
        break;
    case ExerciseAsk::Kind::Output:
        if (const PedestrianOutputInfo* info = findPedestrianOutput(a.name))
            a.dimension = info->dimension;
        break;
    case ExerciseAsk::Kind::TypeOne:
    case ExerciseAsk::Kind::Skid:
        break;
    case ExerciseAsk::Kind::Uncertainty: {
        // The Monte Carlo's quantity: the solve's unknown, else the throw distance.
        const PedestrianInputInfo* unknown = c.pedestrian && c.pedestrian->solve
                                                 ? findPedestrianInput(c.pedestrian->solve->unknown)
                                                 : nullptr;
        a.dimension = unknown ? unknown->dimension : Dimension::Length;
        break;
    }
    case ExerciseAsk::Kind::Edr:
        a.style = SpeedStyle::Road;
        a.dimension = a.name == "pdof"        ? Dimension::Angle
                      : a.name == "pulse_end" ? Dimension::Time
                                              : Dimension::Speed;
        break;
    }
}

std::string ExerciseAsk::describe() const
{
    switch (kind) {
    case Kind::Input:
        return "input " + name;
    case Kind::Output:
        return "output " + name;
    case Kind::TypeOne:
        return "type_one " + name;
    case Kind::Skid:
        return "skid " + name;
    case Kind::Uncertainty:
        return "uncertainty " + name;
    case Kind::Edr:
        return "edr " + name + " of " + recorder + (percentile.empty() ? "" : ", " + percentile);
    }
    return name;
}

double ExerciseTolerance::at(double expectedSI) const
{
    return relative ? value * std::abs(expectedSI) : value;
}

const ExerciseTask* ExerciseSpec::task(std::string_view id) const
{
    for (const auto& t : tasks)
        if (t.id == id)
            return &t;
    return nullptr;
}

bool ExerciseSpec::isHidden(std::string_view input) const
{
    return contains(hidden, input);
}

bool hasExerciseBlock(const std::string& text)
{
    const json doc = json::parse(text, nullptr, false);
    return doc.is_object() && doc.contains("exercise");
}

Exercise readExercise(const std::string& text, const std::string& fileName,
                      const std::filesystem::path& baseDir)
{
    // The case part is read by the case reader itself, so that an exercise is a case with
    // every check of a case (and its layout and block text); the block is checked against it.
    Exercise e;
    e.c = readCase(text, fileName, baseDir);
    if (e.c.exercise.empty())
        throw CaseFileError(fileName, {{"/exercise", "missing; expected an exercise block "
                                                     "(docs/exercises.md)"}});
    // nlohmann::json sorts keys; the block is kept in the trainer's order (the text already
    // passed the case reader's limits).
    const ordered_json block = ordered_json::parse(e.c.exercise, nullptr, false);
    JsonReader r(fileName);
    e.spec = readSpec(r, json(block), e.c);
    r.throwIfProblems();
    e.spec.block = block;
    return e;
}

Exercise readExerciseFile(const std::filesystem::path& path)
{
    std::string text;
    try {
        text = readRegularFile(path, kMaxCaseFileBytes, "exercise file");
    } catch (const FileReadError& err) {
        throw CaseFileError(
            path.string(),
            {{"", std::string(err.what()) + "; expected a readable .trajecta.json exercise file"}});
    }
    return readExercise(text, path.string(), path.parent_path());
}

Case readCaseOrExercise(const std::string& text, const std::string& fileName,
                        const std::filesystem::path& baseDir)
{
    Case c = readCase(text, fileName, baseDir);
    if (c.exercise.empty())
        return c;
    return readExercise(text, fileName, baseDir).c;
}

Case readCaseOrExerciseFile(const std::filesystem::path& path)
{
    std::string text;
    try {
        text = readRegularFile(path, kMaxCaseFileBytes, "case file");
    } catch (const FileReadError& err) {
        throw CaseFileError(path.string(), {{"", std::string(err.what()) +
                                                     "; expected a readable .trajecta.json file"}});
    }
    return readCaseOrExercise(text, path.string(), path.parent_path());
}

std::vector<std::string> studentHiddenInputs(const Case& c)
{
    std::vector<std::string> hidden;
    if (c.exercise.empty() || !c.pedestrian)
        return hidden;
    const json block = json::parse(c.exercise, nullptr, false);
    if (!block.is_object() || !block.contains("hidden") || !block.at("hidden").is_array())
        return hidden;
    for (const json& name : block.at("hidden"))
        if (name.is_string() && !c.pedestrian->inputs.count(name.get<std::string>()))
            hidden.push_back(name.get<std::string>());
    return hidden;
}

bool isStudentCase(const Case& c)
{
    if (c.exercise.empty())
        return false;
    const json block = json::parse(c.exercise, nullptr, false);
    return block.is_object() && block.contains("stripped") && block.at("stripped") == true;
}

std::string exerciseBlockText(const ordered_json& block)
{
    std::string text;
    for (char ch : block.dump(2, ' ', false, ordered_json::error_handler_t::replace)) {
        text += ch;
        if (ch == '\n')
            text += "  ";
    }
    return text;
}

std::string writeExercise(const Exercise& e)
{
    Case c = e.c;
    if (c.exercise.empty() || ordered_json::parse(c.exercise, nullptr, false) != e.spec.block)
        c.exercise = exerciseBlockText(e.spec.block);
    return writeCase(c);
}

void writeExerciseFile(const Exercise& e, const std::filesystem::path& path)
{
    const std::string text = writeExercise(e);
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write '" + path.string() + "'");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("cannot write '" + path.string() + "': " + ec.message());
    }
}

namespace {

ordered_json askJson(const ExerciseAsk& a)
{
    ordered_json j = ordered_json::object();
    switch (a.kind) {
    case ExerciseAsk::Kind::Input:
        j["input"] = a.name;
        break;
    case ExerciseAsk::Kind::Output:
        j["output"] = a.name;
        break;
    case ExerciseAsk::Kind::TypeOne:
        j["type_one"] = a.name;
        break;
    case ExerciseAsk::Kind::Skid:
        j["skid"] = a.name;
        break;
    case ExerciseAsk::Kind::Uncertainty:
        j["uncertainty"] = a.name;
        break;
    case ExerciseAsk::Kind::Edr:
        j["edr"] = a.name;
        j["recorder"] = a.recorder;
        if (!a.percentile.empty())
            j["percentile"] = a.percentile;
        break;
    }
    return j;
}

ordered_json taskJson(const ExerciseTask& t)
{
    ordered_json j = ordered_json::object();
    j["id"] = t.id;
    j["question"] = t.question;
    j["ask"] = askJson(t.ask);
    if (!t.unit.empty())
        j["unit"] = t.unit;
    j["tolerance"] = t.tolerance.relative
                         ? ordered_json{{"relative", t.tolerance.value}}
                         : ordered_json{{"absolute", toOrderedJson(t.tolerance.absolute)}};
    if (!t.hints.empty())
        j["hints"] = t.hints;
    if (!t.explanation.empty())
        j["explanation"] = t.explanation;
    if (t.truth) {
        ordered_json truth = ordered_json::object();
        truth["value"] = toOrderedJson(t.truth->value);
        truth["source"] = t.truth->source;
        j["truth"] = truth;
    }
    return j;
}

} // namespace

ordered_json exerciseBlockJson(const ExerciseSpec& spec)
{
    ordered_json b = ordered_json::object();
    b["brief"] = spec.brief;
    b["topic"] = spec.topic;
    b["level"] = spec.level;
    b["hidden"] = spec.hidden;
    ordered_json tasks = ordered_json::array();
    for (const auto& t : spec.tasks)
        tasks.push_back(taskJson(t));
    b["tasks"] = tasks;
    if (spec.stripped)
        b["stripped"] = true;
    return b;
}

Exercise makeExercise(const Case& c, const ExerciseSpec& spec)
{
    Case withBlock = c;
    withBlock.exercise = exerciseBlockText(exerciseBlockJson(spec));
    return readExercise(writeCase(withBlock), c.title.empty() ? "exercise" : c.title, c.baseDir);
}

Exercise stripExercise(const Exercise& e, bool keepRequests)
{
    Exercise s = e;
    s.c = studentCase(e);
    if (!keepRequests && s.c.pedestrian) {
        s.c.pedestrian->solve.reset();
        s.c.pedestrian->fit.reset();
    }
    inlinePulses(s.c);
    s.c.baseDir.clear();
    for (auto& t : s.spec.tasks) {
        t.truth.reset();
        t.explanation.clear();
    }
    s.spec.stripped = true;
    s.spec.block = strippedBlock(e.spec.block);
    return s;
}

Case studentCase(const Exercise& e)
{
    Case c = e.c;
    if (c.pedestrian)
        for (const auto& name : e.spec.hidden)
            c.pedestrian->inputs.erase(name);
    // The EDR section's known true values are the answers of an EDR exercise.
    if (c.edr)
        c.edr->known = {};
    c.exercise = exerciseBlockText(strippedBlock(e.spec.block));
    return c;
}

std::string exerciseTaskUnit(const ExerciseTask& task, UnitSystem units)
{
    if (!task.unit.empty())
        return task.unit;
    return displayUnit(task.ask.dimension, units, task.ask.style);
}

double parseExerciseAnswer(const ExerciseTask& task, std::string_view text)
{
    try {
        const double si = parseQuantity(text, task.ask.dimension).si;
        if (!std::isfinite(si))
            throw UnitError("not a finite number");
        return si;
    } catch (const UnitError& err) {
        const std::string example =
            task.ask.dimension == Dimension::None
                ? "a plain number such as 0.7"
                : dimensionName(task.ask.dimension) + " such as \"" + formatNumber(12.5) + " " +
                      displayUnit(task.ask.dimension, UnitSystem::Imperial, task.ask.style) + "\"";
        // Dimension errors already say what was expected; the others get an example.
        std::string message = err.what();
        if (message.find("expected") == std::string::npos)
            message += "; expected " + example;
        // The answer as given, unless the parser's message already quotes it.
        const std::string quoted = "'" + std::string(text) + "'";
        if (message.find(quoted) == std::string::npos)
            message = quoted + ": " + message;
        throw ExerciseError(task.id, "answer '" + task.id + "': " + message);
    }
}

} // namespace trajecta::core
