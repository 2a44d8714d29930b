# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Diagnostics: codes, severities, JSON locations and quantity arguments; the catalogue of
# English templates. Words and units are chosen by output/ and ui/.
trajecta_core_library(trajecta_diagnostics
  diagnostic.h diagnostic.cpp
  catalogue.cpp plural.h
  text.h text.cpp)
target_link_libraries(trajecta_diagnostics PUBLIC trajecta_units)
