# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

cmake_minimum_required(VERSION 3.25)
project(Trajecta VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Traffic-crash reconstruction: pedestrian throw and EDR delta-V")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TRAJECTA_BUILD_GUI "Build the Qt Widgets application" ON)
option(TRAJECTA_BUILD_TESTS "Build the Qt Test suites" ON)
option(TRAJECTA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TRAJECTA_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# Hardening as Debian builds its packages (dpkg-buildflags): stack protector, fortified libc
# calls where optimised, PIE, full RELRO; and no library linked that is not used.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  include(CheckPIESupported)
  check_pie_supported()
  add_compile_options(-fstack-protector-strong
    "$<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-U_FORTIFY_SOURCE;-D_FORTIFY_SOURCE=2>")
  add_link_options(-Wl,-z,relro -Wl,-z,now -Wl,--as-needed)
endif()

# The project's public addresses and its reverse-DNS application id, defined once here for
# the About dialog (ui/), the desktop file name and icon (app/gui) and the packages, manual
# pages, copyright file and AppStream metadata (packaging/).
set(TRAJECTA_HOMEPAGE "https://trajecta.org/")
set(TRAJECTA_MAINTAINER_EMAIL "maintainers@trajecta.org")
set(TRAJECTA_MAINTAINER "The Trajecta developers <${TRAJECTA_MAINTAINER_EMAIL}>")
set(TRAJECTA_APP_ID "org.trajecta.Trajecta")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
# Debian ships two NLopt configs; the C++ one (nlopt_cxx) is the one with StoGO.
find_package(NLopt CONFIG REQUIRED
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(Threads REQUIRED)

set(TRAJECTA_QT_COMPONENTS Core)
if(TRAJECTA_BUILD_GUI)
  list(APPEND TRAJECTA_QT_COMPONENTS Gui Widgets Charts PrintSupport Svg LinguistTools)
endif()
if(TRAJECTA_BUILD_TESTS)
  list(APPEND TRAJECTA_QT_COMPONENTS Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${TRAJECTA_QT_COMPONENTS})

add_subdirectory(core)
if(TRAJECTA_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(TRAJECTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRAJECTA_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
if(TRAJECTA_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Install rules of the data files and the Debian packages (packaging/README.md).
add_subdirectory(packaging)
