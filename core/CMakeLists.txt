# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The core: plain C++20 with no Qt include and no Qt link, so that it can be tested,
# benchmarked and reused headless. One static library per domain folder, each linking only
# what it uses; includes are written with the folder ("pedestrian/model.h").
#
#   units/       SI quantities, the one place with conversion factors, parsing and formatting
#   diagnostics/ warnings and notes as data: code, severity, JSON location, quantity arguments
#   stats/       the one random-number generator, the sampled distributions, the percentile rule
#   pedestrian/  the Han-Brach model, its fit, solve, Type I checks and uncertainty
#   edr/         the off-axis EDR correction, its Monte Carlo and position maps
#   casefile/    reading and writing `.trajecta.json` files into the typed cases
#   analysis/    the analysis of a whole case (pedestrian and EDR) and its diagnostics
#   output/      the `run` document (JSON) and the map CSV, written from the typed results
#   exercise/    training exercises: the exercise block, the student's copy, grading
set(TRAJECTA_CORE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(trajecta_core_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${TRAJECTA_CORE_INCLUDE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
endfunction()

add_subdirectory(units)
add_subdirectory(diagnostics)
add_subdirectory(stats)
add_subdirectory(pedestrian)
add_subdirectory(edr)
add_subdirectory(casefile)
add_subdirectory(output)
add_subdirectory(analysis)
add_subdirectory(exercise)

# Everything the command line and the GUI need, as one target.
add_library(trajecta_core INTERFACE)
target_link_libraries(trajecta_core INTERFACE
  trajecta_units trajecta_diagnostics trajecta_stats trajecta_pedestrian trajecta_edr trajecta_casefile trajecta_analysis trajecta_output trajecta_exercise)
add_library(Trajecta::Core ALIAS trajecta_core)
