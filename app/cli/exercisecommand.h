// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// `trajecta-cli exercise show|grade|strip` (docs/exercises.md): a trainer's tools for
// exercise files. show prints what a student may see, grade grades answers against the
// analysis of the exercise's case, strip writes the student's copy.

#include <string>
#include <string_view>
#include <vector>

namespace trajecta::cli {

/// The usage text of the exercise command, as `trajecta-cli --help` lists it.
inline constexpr std::string_view kExerciseUsage =
    R"(  trajecta-cli exercise show FILE [--units imperial|metric|si]
      Print the brief and the tasks of the exercise FILE as JSON, without its hidden
      inputs, expected answers, truths or explanations.
  trajecta-cli exercise grade FILE --answer ID=QUANTITY ... [--units U] [--samples N]
                              [--seed S]
      Grade answers (--answer speed="34 mph") against the answers Trajecta computes from
      the exercise's case; a task left unanswered is incorrect. Prints {"tasks": [{"id",
      "answer", "expected", "truth", "error", "tolerance", "correct"}]}. Needs the
      trainer's copy: a student's copy exits 2. A wrong dimension or an unknown task id
      exits 2 naming the answer; an exercise whose case gives no answer exits 3.
  trajecta-cli exercise grade FILE --class ANSWERS.csv [--units U] [--samples N] [--seed S]
      Grade a class: a CSV with a header "student,ID,ID,..." and one row per student
      (an empty cell is unanswered). Prints {"students": [{"student", "score", "tasks"}]}.
  trajecta-cli exercise strip FILE -o STUDENT.trajecta.json [--no-requests]
      Write the student's copy: no hidden input values, truths or explanations, pulse
      tables inline (docs/exercises.md); --no-requests also leaves out the pedestrian
      solve and fit, for the student to set up.
)";

} // namespace trajecta::cli

/// Runs the exercise command on the arguments after "exercise"; returns the exit status.
int exerciseCommand(const std::vector<std::string>& args);
