# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Benchmarks (Google Benchmark): run by hand, or with `ctest -L benchmark` from the build.
# They are not part of the default test run; figures go into the README.
find_package(benchmark REQUIRED)

function(trajecta_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${B_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TRAJECTA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
    TRAJECTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.2)
  set_tests_properties(${name} PROPERTIES LABELS benchmark)
endfunction()

trajecta_add_benchmark(bench_pedestrian SOURCES bench_pedestrian.cpp LIBS Trajecta::Core)
trajecta_add_benchmark(bench_pedestrianreconstruction SOURCES bench_pedestrianreconstruction.cpp
  LIBS Trajecta::Core)
trajecta_add_benchmark(bench_edr SOURCES bench_edr.cpp LIBS Trajecta::Core)
if(TRAJECTA_BUILD_GUI)
  # Edit-to-repaint and start-up of the desktop application, offscreen.
  trajecta_add_benchmark(bench_gui SOURCES bench_gui.cpp LIBS Trajecta::Ui Qt6::Test)
  target_compile_definitions(bench_gui PRIVATE TRAJECTA_GUI_EXE="$<TARGET_FILE:trajecta>")
  add_dependencies(bench_gui trajecta)
  set_property(TEST bench_gui APPEND PROPERTY ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  # The PDF report of S8 and of the IPTM test, offscreen.
  trajecta_add_benchmark(bench_report SOURCES bench_report.cpp LIBS Trajecta::Ui)
  set_property(TEST bench_report APPEND PROPERTY ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
