# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# One Qt Test executable per area (the folders mirror core/ and ui/), each registered with CTest and run offscreen in the C
# locale. Reference data (examples, published pulse tables) come in as compile definitions.
set(TRAJECTA_EXAMPLES_DIR "${PROJECT_SOURCE_DIR}/resources/examples")

function(trajecta_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TRAJECTA_EXAMPLES_DIR="${TRAJECTA_EXAMPLES_DIR}"
    TRAJECTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C"
    TIMEOUT 300)
endfunction()

trajecta_add_test(test_units SOURCES units/test_units.cpp LIBS Trajecta::Core)
# The shared sampler of every Monte Carlo: generator, distributions, percentile rule, ties.
trajecta_add_test(test_stats SOURCES stats/test_stats.cpp LIBS Trajecta::Core)
trajecta_add_test(test_pedestrianmodel SOURCES pedestrian/test_pedestrianmodel.cpp LIBS Trajecta::Core)
trajecta_add_test(test_pedestrianfit SOURCES pedestrian/test_pedestrianfit.cpp LIBS Trajecta::Core)
trajecta_add_test(test_pedestriansolve SOURCES pedestrian/test_pedestriansolve.cpp LIBS Trajecta::Core)
trajecta_add_test(test_typeone SOURCES pedestrian/test_typeone.cpp LIBS Trajecta::Core)
trajecta_add_test(test_pedestrianuncertainty SOURCES pedestrian/test_pedestrianuncertainty.cpp LIBS Trajecta::Core)
trajecta_add_test(test_pedestrianreconstruction SOURCES pedestrian/test_pedestrianreconstruction.cpp
  LIBS Trajecta::Core)
trajecta_add_test(test_casefile SOURCES casefile/test_casefile.cpp LIBS Trajecta::Core)
# The CLI test runs the built trajecta-cli as a user would.
trajecta_add_test(test_cli SOURCES output/test_cli.cpp LIBS Trajecta::Core)
target_compile_definitions(test_cli PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_cli trajecta-cli)
# The reconstruction sections of `run` (fit, solve, typeI, uncertainty) through the CLI.
trajecta_add_test(test_clireconstruction SOURCES output/test_clireconstruction.cpp LIBS Trajecta::Core)
target_compile_definitions(test_clireconstruction PRIVATE
  TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_clireconstruction trajecta-cli)
# Solved unknowns in the forward outputs, impact_point and skid through the CLI.
trajecta_add_test(test_clipedestrianevidence SOURCES output/test_clipedestrianevidence.cpp
  LIBS Trajecta::Core)
target_compile_definitions(test_clipedestrianevidence PRIVATE
  TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_clipedestrianevidence trajecta-cli)
trajecta_add_test(test_edrcorrection SOURCES edr/test_edrcorrection.cpp LIBS Trajecta::Core)
# Pulse tables as users have them: separators, decimal comma, BOM, headers, column mapping.
trajecta_add_test(test_pulseimport SOURCES edr/test_pulseimport.cpp LIBS Trajecta::Core)
trajecta_add_test(test_edrcase SOURCES casefile/test_edrcase.cpp LIBS Trajecta::Core)
# Hostile case files: input limits, linear-time parsing, pulse paths; partly through the CLI.
trajecta_add_test(test_hostile SOURCES casefile/test_hostile.cpp LIBS Trajecta::Core)
target_compile_definitions(test_hostile PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_hostile trajecta-cli)
trajecta_add_test(test_pedestriantrajectory SOURCES pedestrian/test_pedestriantrajectory.cpp
  LIBS Trajecta::Core)
if(TRAJECTA_BUILD_GUI)
  # The desktop application, offscreen.
  trajecta_add_test(test_casedocument SOURCES ui/test_casedocument.cpp LIBS Trajecta::Ui)
  trajecta_add_test(test_mainwindow SOURCES ui/test_mainwindow.cpp LIBS Trajecta::Ui)
  # Fit and finish: window size, typed units, stale state, legibility, files, export.
  trajecta_add_test(test_finish SOURCES ui/test_finish.cpp LIBS Trajecta::Ui)
  # The EDR workspace: diagram drags, live maps, Monte Carlo, pulse import; every bundled
  # example from File > Open Example against `trajecta-cli run` on the file.
  trajecta_add_test(test_edrworkspace SOURCES ui/test_edrworkspace.cpp LIBS Trajecta::Ui)
  target_compile_definitions(test_edrworkspace PRIVATE
    TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
  add_dependencies(test_edrworkspace trajecta-cli)
  # The figure layer (render/) offscreen, and the interactive views over its figures.
  trajecta_add_test(test_figures SOURCES render/test_figures.cpp LIBS Trajecta::Render)
  trajecta_add_test(test_figureviews SOURCES render/test_figureviews.cpp LIBS Trajecta::Ui)
  # Reports: the PDF read back with poppler-utils; the CLI run as users run it.
  trajecta_add_test(test_report SOURCES ui/test_report.cpp LIBS Trajecta::Ui Qt6::PrintSupport)
  target_compile_definitions(test_report PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
  add_dependencies(test_report trajecta-cli trajecta-report)
  # One case, one answer: the document, `trajecta-cli run` and the report agree.
  trajecta_add_test(test_sameanswer SOURCES ui/test_sameanswer.cpp LIBS Trajecta::Ui)
  target_compile_definitions(test_sameanswer PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
  add_dependencies(test_sameanswer trajecta-cli trajecta-report)
  # No lost work: atomic saves, backup, changed-on-disk prompt, autosave and recovery; the kill
  # tests SIGKILL a helper process that runs the real main window (ui/autosavehelper.cpp).
  add_executable(autosavehelper ui/autosavehelper.cpp)
  target_link_libraries(autosavehelper PRIVATE Trajecta::Ui)
  trajecta_add_test(test_autosave SOURCES ui/test_autosave.cpp LIBS Trajecta::Ui)
  target_compile_definitions(test_autosave PRIVATE
    TRAJECTA_AUTOSAVE_HELPER="$<TARGET_FILE:autosavehelper>")
  add_dependencies(test_autosave autosavehelper)
  # Edit > Settings and Help > About.
  trajecta_add_test(test_settingsdialog SOURCES ui/test_settingsdialog.cpp LIBS Trajecta::Ui)
  # German and Spanish: the catalogues load, are finished and complete, and keep mnemonics
  # and placeholders.
  trajecta_add_test(test_translations SOURCES ui/test_translations.cpp LIBS Trajecta::Ui)
endif()
trajecta_add_test(test_edrcli SOURCES output/test_edrcli.cpp LIBS Trajecta::Core)
target_compile_definitions(test_edrcli PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_edrcli trajecta-cli)
# The rule table of the pedestrian inputs and outputs and every list derived from it.
trajecta_add_test(test_pedestrianrules SOURCES pedestrian/test_pedestrianrules.cpp
  LIBS Trajecta::Core)
# The typed analyses and their diagnostics; check and run agree (through the CLI).
trajecta_add_test(test_caseanalysis SOURCES analysis/test_caseanalysis.cpp LIBS Trajecta::Core)
target_compile_definitions(test_caseanalysis PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_caseanalysis trajecta-cli)
# `run` on every bundled example against tests/golden/ (TRAJECTA_UPDATE_GOLDEN=1 rewrites it).
trajecta_add_test(test_golden SOURCES output/test_golden.cpp LIBS Trajecta::Core nlohmann_json::nlohmann_json)
target_compile_definitions(test_golden PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_golden trajecta-cli)
# Training exercises: the gallery grades its own answers, show and strip hide the secrets.
trajecta_add_test(test_exercise SOURCES exercise/test_exercise.cpp
  LIBS Trajecta::Core nlohmann_json::nlohmann_json)
target_compile_definitions(test_exercise PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
add_dependencies(test_exercise trajecta-cli)
if(TRAJECTA_BUILD_GUI)
  # Student mode: Help > Training Gallery, the task panel, no hidden value in any widget.
  trajecta_add_test(test_training SOURCES exercise/test_training.cpp exercise/secretsearch.h
    LIBS Trajecta::Ui nlohmann_json::nlohmann_json)
  # Trainer mode: File > Save as Exercise, then grade and strip what it wrote.
  trajecta_add_test(test_saveexercise SOURCES ui/test_saveexercise.cpp exercise/secretsearch.h
    LIBS Trajecta::Ui nlohmann_json::nlohmann_json)
  target_compile_definitions(test_saveexercise PRIVATE TRAJECTA_CLI_PATH="$<TARGET_FILE:trajecta-cli>")
  add_dependencies(test_saveexercise trajecta-cli)
endif()
# The Debian packages (cpack, lintian, the unpacked programs); label `package`.
add_subdirectory(packaging)
