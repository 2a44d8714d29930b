# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# libFuzzer harnesses (tests/fuzz/README.md): the case reader, the quantity parser and the
# pulse-table importer, each with its seed corpus (corpus/<harness>/) and dictionary, under
# AddressSanitizer and UndefinedBehaviorSanitizer. TRAJECTA_BUILD_FUZZERS=ON in a build tree of
# its own, with clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DTRAJECTA_BUILD_FUZZERS=ON \
#         -DTRAJECTA_BUILD_GUI=OFF -DTRAJECTA_BUILD_TESTS=OFF -DTRAJECTA_BUILD_BENCHMARKS=OFF
#   tests/fuzz/run.sh build-fuzz 20
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRAJECTA_BUILD_FUZZERS needs clang and its libFuzzer "
                      "(-DCMAKE_CXX_COMPILER=clang++; Debian: clang libclang-rt-14-dev)")
endif()

set(TRAJECTA_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                             -fno-omit-frame-pointer)

# The core libraries the harnesses link get the coverage instrumentation that guides
# libFuzzer, and the sanitizers. Found through the link interfaces, so that a new core
# library is instrumented without a change here.
function(trajecta_fuzz_instrument target)
  if(NOT TARGET ${target})
    return()
  endif()
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  get_property(seen GLOBAL PROPERTY TRAJECTA_FUZZ_INSTRUMENTED)
  get_target_property(imported ${target} IMPORTED)
  if(target IN_LIST seen OR imported)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY TRAJECTA_FUZZ_INSTRUMENTED ${target})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link ${TRAJECTA_FUZZ_SANITIZERS})
  endif()
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(dependencies ${target} ${property})
    if(dependencies)
      foreach(dependency IN LISTS dependencies)
        trajecta_fuzz_instrument(${dependency})
      endforeach()
    endif()
  endforeach()
endfunction()
trajecta_fuzz_instrument(trajecta_core)

function(trajecta_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Trajecta::Core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${TRAJECTA_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${TRAJECTA_FUZZ_SANITIZERS})
  target_compile_definitions(${name} PRIVATE
    TRAJECTA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
endfunction()

trajecta_add_fuzzer(fuzz_casereader)
trajecta_add_fuzzer(fuzz_quantity)
trajecta_add_fuzzer(fuzz_pulse)
