# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The main()s: trajecta-cli (headless), trajecta-report (its report command) and trajecta (GUI).

include(GNUInstallDirs)

# Installs the program `target` in install component `component` (one Debian package each,
# packaging/README.md: `cli` for trajecta-cli, `gui` for what needs the GUI libraries, so
# that trajecta-cli installs without the desktop stack). Stripped installs (cpack,
# `cmake --install --strip`) also drop the compilers' .comment section, as dh_strip does.
function(trajecta_install_program target component)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${component})
  set(installed "\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/")
  string(APPEND installed "$<TARGET_FILE_NAME:${target}>")
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
    execute_process(COMMAND \"${CMAKE_OBJCOPY}\" --remove-section=.comment \"${installed}\"
                    COMMAND_ERROR_IS_FATAL ANY)
  endif()" COMPONENT ${component})
endfunction()

# trajecta-cli: headless, the core only (no Qt linked or started), so that it runs on servers
# and in CI and starts in milliseconds. `report` hands over to trajecta-report, looked for
# next to trajecta-cli and then in the install bin folder.
add_executable(trajecta-cli cli/main.cpp cli/arguments.h cli/usage.h
               cli/reporthandover.h cli/reporthandover.cpp
               cli/exercisecommand.h cli/exercisecommand.cpp)
target_link_libraries(trajecta-cli PRIVATE Trajecta::Core)
set_target_properties(trajecta-cli PROPERTIES AUTOMOC OFF)
target_compile_definitions(trajecta-cli PRIVATE
  TRAJECTA_INSTALL_BINDIR="${CMAKE_INSTALL_FULL_BINDIR}")
trajecta_install_program(trajecta-cli cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/examples/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/trajecta/examples COMPONENT cli
        FILES_MATCHING PATTERN "*.trajecta.json" PATTERN "*.csv")

# trajecta (GUI): the desktop application, when TRAJECTA_BUILD_GUI is ON.
if(TRAJECTA_BUILD_GUI)
  # trajecta-report: `trajecta-cli report`, the GUI's report rendered offscreen; it needs the
  # GUI libraries, so it is in the gui package (packaging/README.md).
  add_executable(trajecta-report report/main.cpp)
  target_include_directories(trajecta-report PRIVATE cli)
  target_link_libraries(trajecta-report PRIVATE Trajecta::Ui)
  trajecta_install_program(trajecta-report gui)

  add_executable(trajecta gui/main.cpp)
  target_link_libraries(trajecta PRIVATE Trajecta::Ui)
  # The desktop entry's name and the window icon, the same SVG as the desktop icon
  # (packaging/CMakeLists.txt).
  target_compile_definitions(trajecta PRIVATE TRAJECTA_APP_ID="${TRAJECTA_APP_ID}")
  qt_add_resources(trajecta "icons"
    PREFIX "/icons"
    BASE "${PROJECT_SOURCE_DIR}/resources/icons"
    FILES "${PROJECT_SOURCE_DIR}/resources/icons/${TRAJECTA_APP_ID}.svg")
  trajecta_install_program(trajecta gui)
endif()
