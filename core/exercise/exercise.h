// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Training exercises (docs/exercises.md): a case file with an `exercise` block that holds a
// brief, the inputs the student must not see and tasks, each asking for one quantity of the
// case's analysis. The expected answer is never typed: grading analyses the case as the
// student must, with the hidden inputs left to the case's fit or solve, and reads the asked
// quantity from that analysis. A measured truth, when given, is what the crash test measured,
// so that the student sees both the model's answer and how far it lies from the truth.

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "casefile/jsonreader.h"
#include "diagnostics/diagnostic.h"
#include "units/quantity.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::core {

/// Topics of the gallery (`exercise.topic`), in the order docs/exercises.md lists them.
const std::vector<std::string>& exerciseTopics();
/// A topic's name for people ("Impact speed from throw distance"), in English, marked for
/// translation in the context "ExerciseTopic"; nullptr for a topic exerciseTopics() lacks.
const char* exerciseTopicLabel(std::string_view topic);
/// Levels (`exercise.level`): "introductory", "intermediate", "advanced".
const std::vector<std::string>& exerciseLevels();
/// A level's name for people ("introductory"), in English, marked for translation in the
/// context "ExerciseLevel"; nullptr for a level exerciseLevels() lacks (and for none, "").
const char* exerciseLevelLabel(std::string_view level);

/// What a task asks for: one quantity of the case's analysis.
struct ExerciseAsk {
    enum class Kind {
        Input,       ///< {"input": "vc0"}: the value the analysis used (the fit's or solve's)
        Output,      ///< {"output": "sp"}: a forward output at those inputs
        TypeOne,     ///< {"type_one": "wood_mean"}: a Type I speed at the throw distance
        Skid,        ///< {"skid": "speed"}: the speed at the start of the skid
        Uncertainty, ///< {"uncertainty": "p95"}: a percentile of the pedestrian Monte Carlo
        Edr,         ///< {"edr": "closing_speed", "recorder": "EDR C"[, "percentile": "p95"]}
    };
    Kind kind = Kind::Input;
    /// Input or output name, Type I key, "speed", "p05"/"p50"/"p95", or the EDR result
    /// ("dv_cg_x", "dv_cg_y", "dv_cg", "pdof", "closing_speed", "pulse_end").
    std::string name;
    std::string recorder;   ///< Edr: the recorder's name
    std::string percentile; ///< Edr: "" for the best estimate, else "p05", "p50" or "p95"
    Dimension dimension = Dimension::None;
    SpeedStyle style = SpeedStyle::Kinematic;

    /// Short text for show ("input vc0", "edr closing_speed of EDR C, p95").
    std::string describe() const;
};

/// Sets the dimension and speed style of `a` (kind and name set) as readExercise does for
/// case `c`: an input's or output's own, speed for Type I and skid, the solve's unknown's
/// (else length) for uncertainty; angle for an EDR pdof, time for pulse_end, else speed.
void setExerciseAskDimension(const Case& c, ExerciseAsk& a);

/// How far an answer may lie from the expected one.
struct ExerciseTolerance {
    bool relative = false;
    double value = 0.0; ///< SI (absolute) or a fraction of |expected| (relative)
    Quantity absolute;  ///< as written, when absolute

    /// The tolerance in SI for an expected value.
    double at(double expectedSI) const;
};

/// A measured truth and where it comes from.
struct ExerciseTruth {
    Quantity value;
    std::string source;
};

struct ExerciseTask {
    std::string id;
    std::string question;
    ExerciseAsk ask;
    std::string unit; ///< the unit answers are shown in; "" for the case's display unit
    ExerciseTolerance tolerance;
    std::vector<std::string> hints;
    std::string explanation;            ///< shown after the answer (not in a student's copy)
    std::optional<ExerciseTruth> truth; ///< not in a student's copy
};

/// The `exercise` block.
struct ExerciseSpec {
    std::string title; ///< the case's title
    std::string brief, topic, level;
    std::vector<std::string> hidden; ///< pedestrian input names
    std::vector<ExerciseTask> tasks;
    /// A student's copy (`strip`): no hidden values, no truths, no explanations.
    bool stripped = false;
    /// The block as written, for writing it back with the trainer's wording.
    nlohmann::ordered_json block;

    const ExerciseTask* task(std::string_view id) const;
    bool isHidden(std::string_view input) const;
};

/// An exercise file: the case and its exercise block.
struct Exercise {
    Case c;
    ExerciseSpec spec;
};

/// True when the JSON text has a top-level `exercise` key (cheap enough to call before
/// choosing between readCase and readExercise; false for text that is not JSON).
bool hasExerciseBlock(const std::string& text);

/// Reads an exercise file. Throws CaseFileError listing every problem, the case's and the
/// exercise block's, with JSON locations ("/exercise/tasks/0/tolerance").
Exercise readExercise(const std::string& text, const std::string& fileName,
                      const std::filesystem::path& baseDir = {});
Exercise readExerciseFile(const std::filesystem::path& path);

/// Reads a case file that may be an exercise, as `run`, `check` and the desktop application
/// do: a file with an exercise block is read by readExercise, so that its block gets every
/// check grading makes (`check` refuses what `exercise grade` would refuse); the case keeps
/// the block (Case::exercise). A file without one is read by readCase.
Case readCaseOrExercise(const std::string& text, const std::string& fileName,
                        const std::filesystem::path& baseDir = {});
Case readCaseOrExerciseFile(const std::filesystem::path& path);

/// The inputs a student's case does not show: those its exercise block hides that the case
/// holds no value for (a student's copy, studentCase()), in the block's order. Empty for a
/// case without an exercise block, and for a trainer's copy, whose values the trainer sees.
std::vector<std::string> studentHiddenInputs(const Case& c);
/// True for a student's case: its exercise block is a student's copy's (`stripped`), as
/// stripExercise() and studentCase() write it.
bool isStudentCase(const Case& c);

/// An exercise block as the text a Case keeps (Case::exercise): two spaces a level,
/// indented for the top level of the file.
std::string exerciseBlockText(const nlohmann::ordered_json& block);

/// The file text: the case as writeCase writes it (its layout kept), then the `exercise`
/// block: as read (Case::exercise) when spec.block is still that block, else spec.block.
std::string writeExercise(const Exercise& e);
/// Writes atomically (temporary file, then rename).
void writeExerciseFile(const Exercise& e, const std::filesystem::path& path);

/// The block of `spec` written from its typed values, in the format's key order (brief,
/// topic, level, hidden, tasks; a task's id, question, ask, unit, tolerance, hints,
/// explanation, truth), as the desktop application's Save as Exercise writes it.
nlohmann::ordered_json exerciseBlockJson(const ExerciseSpec& spec);

/// A new exercise from a case and a spec made in code: the block is written from the spec
/// and the whole file read back, so that it gets every check of a file. Throws
/// CaseFileError listing the problems (a hidden input the case cannot find, a tolerance of
/// the wrong dimension...).
Exercise makeExercise(const Case& c, const ExerciseSpec& spec);

/// The student's copy: the hidden inputs removed from the case, the truths and explanations
/// removed from the tasks, pulse tables from files written inline (the copy is one file that
/// can be handed out), and `stripped` set. With `keepRequests` false the pedestrian `solve`
/// and `fit` are removed too, so that the student must set them up (the brief then gives
/// what they need, such as the fit's bounds).
Exercise stripExercise(const Exercise& e, bool keepRequests = true);

/// Free text a student's copy keeps (exerciseSecretsInText).
enum class ExerciseTextField {
    Title,    ///< the case's title
    Notes,    ///< the case's notes
    Brief,    ///< exercise.brief
    Question, ///< a task's question
    Hint,     ///< one of a task's hints
};

/// A secret the student's copy removes.
enum class ExerciseSecretKind {
    HiddenInput, ///< a hidden input's value
    Truth,       ///< a task's measured truth
    KnownValue,  ///< an EDR known true value (edr.known)
};

/// A secret that text the student reads would give away. `note` says it: a warning of the
/// diagnostic catalogue, "exercise.leak.<field>.<secret>" ("exercise.leak.hint.truth": "task
/// {task}, hint {hint}: "{printed}" gives away the measured truth of task {truthTask} (the
/// student's copy keeps this text)"), located at the text's JSON pointer
/// ("/exercise/tasks/0/hints/1"), which each front end words in its language
/// (core::diagnosticEnglish, the desktop's translation of the catalogue).
struct ExerciseLeak {
    ExerciseTextField field = ExerciseTextField::Notes;
    std::string task;     ///< Question, Hint: the id of the task the text belongs to
    std::size_t hint = 0; ///< Hint: its number, from 1
    std::string printed;  ///< the text found ("27 mph")
    ExerciseSecretKind secret = ExerciseSecretKind::HiddenInput;
    /// The secret's name: the hidden input ("vc0"), the task of the truth ("closing"), the
    /// known value's key ("closing_speed").
    std::string name;
    /// Arguments "printed", "task" and "hint" (Question, Hint), and "input", "truthTask" or
    /// "known" by the secret (text arguments; the hint a count).
    Diagnostic note;
};

/// Where a student's copy would still give a secret away (docs/exercises.md, "Secrets in
/// the text"): the free text stripExercise keeps (the case's title and notes, the brief, the
/// questions and hints) printing a hidden input's value, a task's measured truth or an EDR
/// known true value, in a unit of its dimension to the digits printed ("27 mph", "12.1 m/s";
/// a plain number with two decimals or more). Empty when the text gives nothing away.
std::vector<ExerciseLeak> exerciseSecretsInText(const Exercise& e);

/// The case as the student works it: the hidden inputs removed, so that the fit or the
/// solve finds them, and the exercise block of a student's copy (no truths, no
/// explanations), so that a save or a report of it reveals nothing. Grading analyses it.
Case studentCase(const Exercise& e);

/// An exercise that cannot be graded, or an answer that cannot be read. `field` names what
/// is wrong: the answer ("speed"), or the JSON location in the file ("/exercise/stripped").
class ExerciseError : public std::runtime_error {
public:
    ExerciseError(std::string field, const std::string& message, bool badInput = true)
        : std::runtime_error(message), m_field(std::move(field)), m_badInput(badInput)
    {
    }
    const std::string& field() const { return m_field; }
    /// True for bad input (exit 2); false when the analysis cannot give an answer (exit 3).
    bool badInput() const { return m_badInput; }

private:
    std::string m_field;
    bool m_badInput;
};

/// Reads the answer to `task` ("34 mph", "0.7"); throws ExerciseError naming the task when
/// it is not a quantity of the asked dimension.
double parseExerciseAnswer(const ExerciseTask& task, std::string_view text);

/// The grade of one task.
struct ExerciseTaskGrade {
    const ExerciseTask* task = nullptr;
    std::optional<double> answer; ///< SI; absent: not answered
    double expected = 0.0;        ///< SI, from the analysis
    double tolerance = 0.0;       ///< SI, at the expected value
    std::optional<double> error;  ///< answer - expected, SI
    bool correct = false;
};

struct ExerciseGrade {
    std::vector<ExerciseTaskGrade> tasks; ///< in the order of the exercise's tasks
    std::size_t correct = 0;
};

/// The expected answer of every task, in task order, from the analysis of studentCase().
/// Throws ExerciseError for a student's copy (it has no hidden values: it needs the
/// trainer's copy) and when the analysis cannot give a task's quantity (badInput false).
std::vector<double> expectedAnswers(const Exercise& e, const AnalysisOptions& options = {});
/// The same from an analysis of studentCase(e) made by the caller (the GUI's).
std::vector<double> expectedAnswers(const Exercise& e, const CaseAnalysis& analysis);

/// Grades `answers` (task id -> SI value); a task without an answer is incorrect. Throws
/// ExerciseError for an unknown task id and as expectedAnswers.
ExerciseGrade gradeExercise(const Exercise& e, const std::map<std::string, double>& answers,
                            const AnalysisOptions& options = {});
ExerciseGrade gradeExercise(const Exercise& e, const std::map<std::string, double>& answers,
                            const std::vector<double>& expected);

/// The unit a task's answers are shown in: its `unit`, else the display unit of the asked
/// dimension in `units`.
std::string exerciseTaskUnit(const ExerciseTask& task, UnitSystem units);

/// A student's work on one task as a report prints it, worded here so that every front end
/// says the same. Empty `expected` and `truth` unless the task was revealed, and no error
/// of a checked answer (the answer and its error would give the expected answer away).
/// The lines are notes of the diagnostic catalogue ("exercise.work.*"), which each front end
/// words in its language and units (output/diagnostictext.h, the desktop's translation).
struct ExerciseTaskReport {
    std::string id, question;
    Diagnostic answer; ///< "31.00 mph", or "not answered"
    Diagnostic grade;  ///< "correct, within the tolerance of 3 %", "incorrect: ...", "not checked"
    std::optional<Diagnostic> expected; ///< "31.50 mph (the model's answer)", when revealed
    std::optional<Diagnostic> truth;    ///< "31.50 mph, measured: <source>", revealed and given
};

/// The work on an exercise: its brief, each task, and the score of the checked tasks.
struct ExerciseReport {
    std::string title, brief;
    std::vector<ExerciseTaskReport> tasks;
    Diagnostic score; ///< "2 of 3 correct (2 checked)"
};

/// The student's state of a task for exerciseReport().
struct ExerciseTaskWork {
    std::optional<double> answer;   ///< SI, as typed (absent: not answered)
    bool checked = false;           ///< the answer was checked (graded)
    std::optional<double> expected; ///< SI, when the task was revealed (or checked)
    bool revealed = false;
};

/// The report of a student's work, in task order (`work` one per task, missing ones
/// unanswered), values in the tasks' units for `units`. A checked task is graded against
/// its `expected`.
ExerciseReport exerciseReport(const Exercise& e, const std::vector<ExerciseTaskWork>& work,
                              UnitSystem units);

} // namespace trajecta::core
