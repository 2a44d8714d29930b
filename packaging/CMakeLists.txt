# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta developers
#
# What the packages install besides the programs (those are in app/CMakeLists.txt): the
# Debian copyright and changelog, manual pages, bash completion and, with the GUI, the desktop
# entry, icons, case file type and AppStream metadata. Two install components, one Debian
# package each (packaging/README.md):
#   cli  trajecta-cli, the examples, trajecta-cli(1), bash completion
#   gui  trajecta, desktop integration, trajecta(1)

include(GNUInstallDirs)

# TRAJECTA_HOMEPAGE, TRAJECTA_MAINTAINER and TRAJECTA_APP_ID come from the top-level
# CMakeLists.txt.

set(gen "${CMAKE_CURRENT_BINARY_DIR}")

# Debian changelog and manual pages, gzipped as Debian wants them (-9, no name or time
# stamp, so that two builds give the same bytes).
find_program(TRAJECTA_GZIP gzip REQUIRED)
function(trajecta_gzip input output)
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${TRAJECTA_GZIP}" -9nkf "${input}"
    DEPENDS "${input}"
    COMMENT "Compressing ${input}"
    VERBATIM)
endfunction()

configure_file(debian/copyright "${gen}/copyright" @ONLY)
configure_file(debian/changelog "${gen}/changelog" @ONLY)
trajecta_gzip("${gen}/changelog" "${gen}/changelog.gz")
set(outputs "${gen}/changelog.gz")

set(pages trajecta-cli)
if(TRAJECTA_BUILD_GUI)
  list(APPEND pages trajecta trajecta-report)
endif()
foreach(page IN LISTS pages)
  configure_file("man/${page}.1.in" "${gen}/${page}.1" @ONLY)
  trajecta_gzip("${gen}/${page}.1" "${gen}/${page}.1.gz")
  list(APPEND outputs "${gen}/${page}.1.gz")
endforeach()

# The command-line package.
install(FILES "${gen}/copyright" "${gen}/changelog.gz"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/trajecta-cli" COMPONENT cli)
install(FILES "${gen}/trajecta-cli.1.gz"
        DESTINATION "${CMAKE_INSTALL_MANDIR}/man1" COMPONENT cli)
install(FILES completion/trajecta-cli.bash RENAME trajecta-cli
        DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions" COMPONENT cli)

# The desktop package.
if(TRAJECTA_BUILD_GUI)
  # Icons: the SVG as drawn, and PNGs rendered from it for desktops without SVG icons.
  find_program(TRAJECTA_RSVG_CONVERT rsvg-convert)
  if(NOT TRAJECTA_RSVG_CONVERT)
    message(FATAL_ERROR "rsvg-convert not found: it renders the application icon's PNG "
                        "sizes (Debian package librsvg2-bin; packaging/bootstrap.sh installs it)")
  endif()
  set(svg "${PROJECT_SOURCE_DIR}/resources/icons/${TRAJECTA_APP_ID}.svg")
  set(TRAJECTA_ICON_SIZES 16 22 24 32 48 64 128 256)
  foreach(size IN LISTS TRAJECTA_ICON_SIZES)
    set(png "${gen}/icons/${size}x${size}/${TRAJECTA_APP_ID}.png")
    add_custom_command(
      OUTPUT "${png}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${gen}/icons/${size}x${size}"
      COMMAND "${TRAJECTA_RSVG_CONVERT}" -w ${size} -h ${size} -o "${png}" "${svg}"
      DEPENDS "${svg}"
      COMMENT "Rendering the ${size}x${size} icon"
      VERBATIM)
    list(APPEND outputs "${png}")
    install(FILES "${png}"
            DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps"
            COMPONENT gui)
  endforeach()
  install(FILES "${svg}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps"
          COMPONENT gui)

  configure_file("desktop/${TRAJECTA_APP_ID}.metainfo.xml.in"
                 "${gen}/${TRAJECTA_APP_ID}.metainfo.xml" @ONLY)
  install(FILES "desktop/${TRAJECTA_APP_ID}.desktop"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/applications" COMPONENT gui)
  install(FILES "desktop/${TRAJECTA_APP_ID}.mime.xml" RENAME "${TRAJECTA_APP_ID}.xml"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" COMPONENT gui)
  install(FILES "${gen}/${TRAJECTA_APP_ID}.metainfo.xml"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo" COMPONENT gui)
  install(FILES "${gen}/trajecta.1.gz" "${gen}/trajecta-report.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1"
          COMPONENT gui)
  install(FILES "${gen}/copyright" "${gen}/changelog.gz"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/trajecta" COMPONENT gui)
endif()

add_custom_target(trajecta_package_files ALL DEPENDS ${outputs})

include(TrajectaCPack.cmake)
