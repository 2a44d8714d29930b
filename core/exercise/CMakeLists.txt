# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Training exercises (docs/exercises.md): the `exercise` block of a case file, the student's
# copy and grading against the analysis of the case, and the JSON of show and grade.
trajecta_core_library(trajecta_exercise
  exercise.h exercise.cpp
  grade.cpp
  leaks.cpp
  exercisejson.h exercisejson.cpp)
target_link_libraries(trajecta_exercise
  PUBLIC trajecta_casefile trajecta_analysis trajecta_output nlohmann_json::nlohmann_json)
