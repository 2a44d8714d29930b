// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Grading: the expected answers are read from the analysis of the case as the student works
// it (exercise.h), never from a number typed in the file.
#include "exercise/exercise.h"

#include "edr/montecarlo.h"

#include <cmath>

namespace trajecta::core {

namespace {

[[noreturn]] void noAnswer(const ExerciseTask& t, const std::string& why)
{
    throw ExerciseError("/exercise/tasks/" + t.id,
                        "task '" + t.id + "' (" + t.ask.describe() + "): " + why +
                            "; the exercise's case must give this quantity",
                        false);
}

double percentileOf(const ExerciseTask& t, double p05, double p50, double p95)
{
    const double v = t.ask.name == "p05" || t.ask.percentile == "p05"   ? p05
                     : t.ask.name == "p50" || t.ask.percentile == "p50" ? p50
                                                                        : p95;
    return v;
}

double pedestrianValue(const ExerciseTask& t, const PedestrianAnalysis& a)
{
    switch (t.ask.kind) {
    case ExerciseAsk::Kind::Input:
        if (!a.inputs)
            noAnswer(t, "the analysis has no value of the inputs (a required input is "
                        "missing, or the fit or solve found none)");
        return (*a.inputs).*(findPedestrianInput(t.ask.name)->member);
    case ExerciseAsk::Kind::Output:
        if (!a.outputs)
            noAnswer(t, "the analysis has no forward outputs");
        return (*a.outputs).*(findPedestrianOutput(t.ask.name)->member);
    case ExerciseAsk::Kind::TypeOne:
        if (a.typeOne)
            for (const auto& check : a.typeOne->checks)
                if (check.key == t.ask.name && std::isfinite(check.speed))
                    return check.speed;
        noAnswer(t, "the analysis has no such Type I speed");
    case ExerciseAsk::Kind::Skid:
        if (!a.skid || !a.skid->speed)
            noAnswer(t, "the analysis has no skid speed");
        return *a.skid->speed;
    case ExerciseAsk::Kind::Uncertainty: {
        if (!a.uncertainty || !a.uncertainty->montecarlo ||
            a.uncertainty->montecarlo->status != MonteCarloResult::Status::Ok)
            noAnswer(t, "the analysis ran no Monte Carlo (no input is uncertain)");
        const MonteCarloResult& mc = *a.uncertainty->montecarlo;
        return percentileOf(t, mc.p05.value, mc.p50.value, mc.p95.value);
    }
    case ExerciseAsk::Kind::Edr:
        break;
    }
    noAnswer(t, "not a pedestrian quantity");
}

EdrOutput edrOutput(const std::string& name)
{
    if (name == "dv_cg_x")
        return EdrOutput::DvCgX;
    if (name == "dv_cg_y")
        return EdrOutput::DvCgY;
    if (name == "dv_cg")
        return EdrOutput::DvCg;
    if (name == "pdof")
        return EdrOutput::Pdof;
    return EdrOutput::ClosingSpeed;
}

double edrValue(const ExerciseTask& t, const EdrAnalysis& a)
{
    const EdrRecorderAnalysis* r = nullptr;
    for (const auto& rec : a.recorders)
        if (rec.name == t.ask.recorder)
            r = &rec;
    if (!r)
        noAnswer(t, "the analysis has no recorder '" + t.ask.recorder + "'");
    if (t.ask.name == "pulse_end") {
        if (!r->pulseEnd)
            noAnswer(t, "the recorder has no pulse end");
        return *r->pulseEnd;
    }
    if (!t.ask.percentile.empty()) {
        if (!r->montecarlo || r->montecarlo->accepted == 0)
            noAnswer(t, "the recorder has no Monte Carlo (set montecarlo.samples)");
        const EdrDistribution& d = (*r->montecarlo)[edrOutput(t.ask.name)];
        return percentileOf(t, d.p05, d.p50, d.p95);
    }
    if (r->status != EdrStatus::Ok)
        noAnswer(t, edrStatusMessage(r->status));
    const Vec2 dv = r->chain.dvCg[static_cast<std::size_t>(r->vehicle - 1)];
    if (t.ask.name == "dv_cg_x")
        return dv.x;
    if (t.ask.name == "dv_cg_y")
        return dv.y;
    if (t.ask.name == "dv_cg")
        return std::hypot(dv.x, dv.y);
    if (t.ask.name == "pdof")
        return r->chain.pdof;
    return r->chain.closingSpeed;
}

void refuseStudentCopy(const Exercise& e)
{
    if (e.spec.stripped)
        throw ExerciseError("/exercise/stripped",
                            "this is a student's copy (stripped: its hidden inputs and truths "
                            "are removed); grading needs the trainer's copy of the exercise");
}

} // namespace

std::vector<double> expectedAnswers(const Exercise& e, const CaseAnalysis& analysis)
{
    refuseStudentCopy(e);
    std::vector<double> expected;
    for (const auto& t : e.spec.tasks) {
        double v = 0.0;
        if (t.ask.kind == ExerciseAsk::Kind::Edr) {
            if (!analysis.edr)
                noAnswer(t, "the case has no EDR analysis");
            v = edrValue(t, *analysis.edr);
        } else {
            if (!analysis.pedestrian)
                noAnswer(t, "the case has no pedestrian analysis");
            v = pedestrianValue(t, *analysis.pedestrian);
        }
        if (!std::isfinite(v))
            noAnswer(t, "the analysis gives no finite value");
        expected.push_back(v);
    }
    return expected;
}

std::vector<double> expectedAnswers(const Exercise& e, const AnalysisOptions& options)
{
    refuseStudentCopy(e);
    AnalysisOptions o = options;
    o.stages = AnalysisStages::Full;
    return expectedAnswers(e, analyseCase(studentCase(e), o));
}

ExerciseGrade gradeExercise(const Exercise& e, const std::map<std::string, double>& answers,
                            const std::vector<double>& expected)
{
    for (const auto& [id, value] : answers)
        if (!e.spec.task(id)) {
            std::vector<std::string> ids;
            for (const auto& t : e.spec.tasks)
                ids.push_back(t.id);
            const std::string near = nearestName(id, ids);
            throw ExerciseError(id, "answer '" + id + "': no task has this id; " +
                                        (near.empty() ? "expected one of the exercise's task ids"
                                                      : "did you mean '" + near + "'?"));
        }
    ExerciseGrade g;
    for (std::size_t i = 0; i < e.spec.tasks.size() && i < expected.size(); ++i) {
        const ExerciseTask& t = e.spec.tasks[i];
        ExerciseTaskGrade tg;
        tg.task = &t;
        tg.expected = expected[i];
        tg.tolerance = t.tolerance.at(expected[i]);
        if (auto it = answers.find(t.id); it != answers.end()) {
            tg.answer = it->second;
            tg.error = it->second - expected[i];
            tg.correct = std::abs(*tg.error) <= tg.tolerance;
        }
        g.correct += tg.correct ? 1 : 0;
        g.tasks.push_back(tg);
    }
    return g;
}

ExerciseGrade gradeExercise(const Exercise& e, const std::map<std::string, double>& answers,
                            const AnalysisOptions& options)
{
    // Unknown ids are refused before the (slower) analysis.
    gradeExercise(e, answers, std::vector<double>{});
    return gradeExercise(e, answers, expectedAnswers(e, options));
}

ExerciseReport exerciseReport(const Exercise& e, const std::vector<ExerciseTaskWork>& work,
                              UnitSystem units)
{
    const auto note = [](const char* code, std::vector<DiagnosticArg> args = {}) {
        return Diagnostic{code, Severity::Note, {}, std::move(args)};
    };
    ExerciseReport r;
    r.title = e.spec.title;
    r.brief = e.spec.brief;
    std::size_t checked = 0, correct = 0;
    for (std::size_t i = 0; i < e.spec.tasks.size(); ++i) {
        const ExerciseTask& t = e.spec.tasks[i];
        const ExerciseTaskWork w = i < work.size() ? work[i] : ExerciseTaskWork{};
        const std::string unit = exerciseTaskUnit(t, units);
        // A value in the task's unit with two decimals.
        const auto value = [&](const char* name, double si) {
            return DiagnosticArg::quantity(name, si, t.ask.dimension, t.ask.style).fixed(2, unit);
        };
        ExerciseTaskReport tr;
        tr.id = t.id;
        tr.question = t.question;
        tr.answer = w.answer ? note("exercise.work.answer", {value("answer", *w.answer)})
                             : note("exercise.work.unanswered");
        if (w.checked && w.answer && w.expected) {
            ++checked;
            const bool ok = std::abs(*w.answer - *w.expected) <= t.tolerance.at(*w.expected);
            correct += ok ? 1 : 0;
            if (t.tolerance.relative)
                tr.grade = note(ok ? "exercise.work.correct_relative"
                                   : "exercise.work.incorrect_relative",
                                {DiagnosticArg::number("percent", t.tolerance.value * 100.0)});
            else
                tr.grade = note(ok ? "exercise.work.correct" : "exercise.work.incorrect",
                                {value("tolerance", t.tolerance.value)});
        } else {
            tr.grade = note("exercise.work.unchecked");
        }
        if (w.revealed && w.expected) {
            tr.expected = note("exercise.work.expected", {value("expected", *w.expected)});
            if (t.truth)
                tr.truth = note("exercise.work.truth",
                                {value("truth", t.truth->value.si),
                                 DiagnosticArg::textArg("source", t.truth->source)});
        }
        r.tasks.push_back(std::move(tr));
    }
    r.score = note("exercise.work.score", {DiagnosticArg::count("correct", correct),
                                           DiagnosticArg::count("tasks", e.spec.tasks.size()),
                                           DiagnosticArg::count("checked", checked)});
    return r;
}

} // namespace trajecta::core
