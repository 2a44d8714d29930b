// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The JSON that `trajecta-cli exercise show` and `grade` print (docs/exercises.md), with the
// quantities as `run` writes them ({"value", "unit"}, output/json.h). The desktop
// application's score export writes the same grade document.

#include "exercise/exercise.h"

#include <nlohmann/json.hpp>

namespace trajecta::core {

/// {"title", "brief", "topic", "level", "hidden": [names], "tasks": [{"id", "ask",
/// "quantity", "unit", "tolerance", "hints"}]}: nothing a student may not see (no hidden
/// value, expected answer, truth or explanation).
nlohmann::ordered_json exerciseShowJson(const Exercise& e, UnitSystem units);

/// {"title", "score": {"correct", "tasks"}, "tasks": [{"id", "answer", "expected", "truth",
/// "error", "tolerance", "correct"}]}, every quantity of a task in the task's unit; an
/// unanswered task has null answer and error.
nlohmann::ordered_json exerciseGradeJson(const Exercise& e, const ExerciseGrade& g,
                                         UnitSystem units);

} // namespace trajecta::core
