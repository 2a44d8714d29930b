# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta developers
#
# The Debian packages, built with cpack from the complete build and checked as Debian and a
# user would (lintian, desktop-file-validate, appstreamcli, the unpacked programs). Label
# `package`: `ctest -L package` runs it alone, `ctest -LE package` leaves it out.
add_test(NAME test_package
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh" "${CMAKE_CPACK_COMMAND}"
          "${CMAKE_BINARY_DIR}" "${PROJECT_VERSION}" "${TRAJECTA_BUILD_GUI}")
set_tests_properties(test_package PROPERTIES
  LABELS package
  SKIP_RETURN_CODE 77
  ENVIRONMENT "LC_ALL=C.UTF-8"
  TIMEOUT 900)

# The bash completion against trajecta-cli's own help (no package needed).
add_test(NAME test_completion
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_completion.sh"
          "${PROJECT_SOURCE_DIR}/packaging/completion/trajecta-cli.bash" $<TARGET_FILE:trajecta-cli>)
