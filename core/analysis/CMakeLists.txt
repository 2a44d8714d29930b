# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The analysis of a whole case: the pedestrian and EDR analyses and their diagnostics, the
# one computation behind `run`, `check`, the GUI and the report.
trajecta_core_library(trajecta_analysis
  caseanalysis.h caseanalysis.cpp)
target_link_libraries(trajecta_analysis
  PUBLIC trajecta_diagnostics trajecta_pedestrian trajecta_edr trajecta_casefile)
