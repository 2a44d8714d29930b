// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "exercise/exercisejson.h"

#include "output/json.h"

namespace trajecta::core {

using nlohmann::ordered_json;

namespace {

ordered_json toleranceJson(const ExerciseTask& t, const std::string& unit)
{
    ordered_json j = ordered_json::object();
    if (t.tolerance.relative)
        j["relative"] = roundForOutput(t.tolerance.value);
    else
        j["absolute"] = quantityJson(t.tolerance.value, unit);
    return j;
}

} // namespace

ordered_json exerciseShowJson(const Exercise& e, UnitSystem units)
{
    ordered_json doc = ordered_json::object();
    doc["title"] = e.spec.title;
    doc["brief"] = e.spec.brief;
    doc["topic"] = e.spec.topic;
    doc["level"] = e.spec.level;
    doc["hidden"] = e.spec.hidden;
    ordered_json tasks = ordered_json::array();
    for (const auto& t : e.spec.tasks) {
        const std::string unit = exerciseTaskUnit(t, units);
        ordered_json j = ordered_json::object();
        j["id"] = t.id;
        j["ask"] = t.question;
        j["quantity"] = t.ask.describe();
        j["unit"] = unit;
        j["tolerance"] = toleranceJson(t, unit);
        j["hints"] = t.hints;
        tasks.push_back(j);
    }
    doc["tasks"] = tasks;
    return doc;
}

ordered_json exerciseGradeJson(const Exercise& e, const ExerciseGrade& g, UnitSystem units)
{
    ordered_json doc = ordered_json::object();
    doc["title"] = e.spec.title;
    doc["score"] = {{"correct", g.correct}, {"tasks", g.tasks.size()}};
    ordered_json tasks = ordered_json::array();
    for (const auto& tg : g.tasks) {
        const ExerciseTask& t = *tg.task;
        const std::string unit = exerciseTaskUnit(t, units);
        ordered_json j = ordered_json::object();
        j["id"] = t.id;
        j["answer"] = tg.answer ? quantityJson(*tg.answer, unit) : ordered_json();
        j["expected"] = quantityJson(tg.expected, unit);
        if (t.truth) {
            ordered_json truth = quantityJson(t.truth->value.si, unit);
            truth["source"] = t.truth->source;
            j["truth"] = truth;
        } else {
            j["truth"] = nullptr;
        }
        j["error"] = tg.error ? quantityJson(*tg.error, unit) : ordered_json();
        j["tolerance"] = toleranceJson(t, unit);
        j["correct"] = tg.correct;
        tasks.push_back(j);
    }
    doc["tasks"] = tasks;
    return doc;
}

} // namespace trajecta::core
