# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Pedestrian throw: the Han-Brach Type II model (docs/pedestrian-throw.md), its fit to
# evidence, inverse solves, Type I empirical checks and uncertainty.
trajecta_core_library(trajecta_pedestrian
  model.h model.cpp
  rules.h rules.cpp
  case.h case.cpp
  trajectory.h trajectory.cpp
  error.h detail.h
  fit.h fit.cpp
  solve.h solve.cpp
  uncertainty.h uncertainty.cpp
  typeone.h typeone.cpp
  problems.h problems.cpp
  analysis.h analysis.cpp)
target_link_libraries(trajecta_pedestrian
  PUBLIC trajecta_units trajecta_diagnostics trajecta_stats Threads::Threads
  PRIVATE Eigen3::Eigen NLopt::nlopt_cxx)
