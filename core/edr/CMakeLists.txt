# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# EDR delta-V: the off-axis correction of recorder readings to the centre of gravity
# (docs/edr-offaxis.md), the recorder-accuracy corridor, Monte Carlo and position maps; the
# rule table of the inputs, the typed case and its analysis with diagnostics. No JSON: the
# case file is casefile/'s business, the run output output/'s.
trajecta_core_library(trajecta_edr
  rules.h rules.cpp
  vec2.h
  vehicle.h vehicle.cpp
  corridor.h corridor.cpp
  pulse.h pulse.cpp
  pulseimport.h pulseimport.cpp
  recorder.h recorder.cpp
  correction.h correction.cpp
  montecarlo.h montecarlo.cpp
  montecarlobatch.h montecarlobatch.cpp
  montecarlosummary.h montecarlosummary.cpp
  map.h map.cpp
  case.h case.cpp
  analysis.h analysis.cpp
  casemap.h casemap.cpp)
# The Monte Carlo's block loop: sqrt without errno vectorises (montecarlobatch.cpp calls no
# other libm function, and sqrt stays correctly rounded); no fused multiply-add where a
# version is compiled for AVX-512 (it rounds once where the reference rounds twice).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(montecarlobatch.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-math-errno;-ffp-contract=off")
endif()
target_link_libraries(trajecta_edr
  PUBLIC trajecta_units trajecta_diagnostics trajecta_stats Threads::Threads)
