# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The Qt Widgets front end, one target per folder. Everything physical comes from
# Trajecta::Core; these libraries only show it and turn user actions into document edits.
#
#   document/  the open case, its undo stack and its analysis; display units
#   views/     interactive views (scene, throw and time plots) over the render/ figures
#   panels/    the docks: parameters, results, fit, solve, plots
#   report/    the printed report (File > Print, Export Report, trajecta-cli report)
set(TRAJECTA_UI_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_library(trajecta_ui_document STATIC
  document/settings.h
  document/unitformat.h document/unitformat.cpp
  document/inputdescription.h document/inputdescription.cpp
  document/diagnostictext.h document/diagnostictext.cpp
  document/analysisrunner.h document/analysisrunner.cpp
  document/casedocument.h document/casedocument.cpp
  document/filesafety.h document/filesafety.cpp
  document/pulsefiles.h document/pulsefiles.cpp
  document/autosave.h document/autosave.cpp
  document/pedestrianeditcommand.h document/pedestrianeditcommand.cpp
  document/edreditcommand.h document/edreditcommand.cpp)
target_include_directories(trajecta_ui_document PUBLIC ${TRAJECTA_UI_INCLUDE_DIR})
target_link_libraries(trajecta_ui_document PUBLIC Trajecta::Core Qt6::Gui)

add_library(trajecta_ui_views STATIC
  views/figureview.h views/figureview.cpp
  views/liveplot.h views/liveplot.cpp
  views/sceneview.h views/sceneview.cpp
  views/throwplot.h views/throwplot.cpp
  views/timeplot.h views/timeplot.cpp
  views/tornadoview.h views/tornadoview.cpp
  views/heatmapview.h views/heatmapview.cpp
  views/histogramview.h views/histogramview.cpp)
target_link_libraries(trajecta_ui_views PUBLIC trajecta_ui_document Trajecta::Render Qt6::Widgets
  PRIVATE Qt6::Svg)

add_library(trajecta_ui_panels STATIC
  panels/quantityrow.h panels/quantityrow.cpp
  panels/tableactions.h panels/tableactions.cpp
  panels/parameterpanel.h panels/parameterpanel.cpp
  panels/panelscrollarea.h panels/panelscrollarea.cpp
  panels/resultspanel.h panels/resultspanel.cpp
  panels/plotspanel.h panels/plotspanel.cpp
  panels/fitpanel.h panels/fitpanel.cpp
  panels/solvepanel.h panels/solvepanel.cpp)
target_link_libraries(trajecta_ui_panels PUBLIC trajecta_ui_views Qt6::Widgets)

# The EDR workspace: vehicle diagram with draggable recorders, live maps, editors, results,
# Monte Carlo and pulse import.
add_library(trajecta_ui_edr STATIC
  edr/vehiclediagramview.h edr/vehiclediagramview.cpp
  edr/edrmapspanel.h edr/edrmapspanel.cpp
  edr/edrresultspanel.h edr/edrresultspanel.cpp
  edr/edrmontecarlopanel.h edr/edrmontecarlopanel.cpp
  edr/edreditorpanel.h edr/edreditorpanel.cpp
  edr/pulseimportdialog.h edr/pulseimportdialog.cpp
  edr/edrworkspace.h edr/edrworkspace.cpp)
target_link_libraries(trajecta_ui_edr PUBLIC trajecta_ui_panels Qt6::Widgets)

# The report: a layout engine (pages, text, tables, figures, footer), the sections of the
# analyses, and the writer that frames them. Its figures are the render layer's.
add_library(trajecta_report STATIC
  report/reportlayout.h report/reportlayout.cpp
  report/reporttext.h report/reporttext.cpp
  report/pedestriansection.h report/pedestriansection.cpp
  report/edrsection.h report/edrsection.cpp
  report/appendix.h report/appendix.cpp
  report/reportwriter.h report/reportwriter.cpp)
target_link_libraries(trajecta_report
  PUBLIC trajecta_ui_document trajecta_exercise Trajecta::Render Qt6::Gui
  PRIVATE Qt6::PrintSupport)
# The build the reproducibility appendix states.
target_compile_definitions(trajecta_report PRIVATE
  TRAJECTA_NLOPT_VERSION="${NLopt_VERSION}" TRAJECTA_EIGEN_VERSION="${Eigen3_VERSION}"
  TRAJECTA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Edit > Settings (settings/) and Help > About (about/: version, build, licence with the
# LICENSE text compiled in, components and their licences, the methods' citations).
add_library(trajecta_ui_settings STATIC settings/settingsdialog.h settings/settingsdialog.cpp)
target_link_libraries(trajecta_ui_settings PUBLIC trajecta_ui_document Qt6::Widgets
  PRIVATE trajecta_ui_i18n)
add_library(trajecta_ui_about STATIC about/aboutdialog.h about/aboutdialog.cpp)
target_include_directories(trajecta_ui_about PUBLIC ${TRAJECTA_UI_INCLUDE_DIR})
target_link_libraries(trajecta_ui_about
  PUBLIC Qt6::Widgets
  PRIVATE trajecta_casefile Eigen3::Eigen NLopt::nlopt_cxx nlohmann_json::nlohmann_json)
# The same address as the package's (packaging/CMakeLists.txt).
target_compile_definitions(trajecta_ui_about PRIVATE TRAJECTA_HOMEPAGE="${TRAJECTA_HOMEPAGE}")
qt_add_resources(trajecta_ui_about "licence"
  PREFIX "/about"
  BASE "${PROJECT_SOURCE_DIR}"
  FILES "${PROJECT_SOURCE_DIR}/LICENSE")

add_library(trajecta_ui STATIC
  mainwindow.h mainwindow.cpp)
add_library(Trajecta::Ui ALIAS trajecta_ui)
target_link_libraries(trajecta_ui PUBLIC trajecta_ui_settings trajecta_ui_about)
target_link_libraries(trajecta_ui
  PUBLIC trajecta_ui_panels trajecta_ui_edr trajecta_report Qt6::Widgets
  PRIVATE Qt6::PrintSupport)

# The bundled examples, embedded so that the program opens S8 with no file given; File > Open
# Example copies one with the pulse tables to disk (document/pulsefiles.h).
set(TRAJECTA_EXAMPLE_FILES
  arc-csi-2017-s8.trajecta.json
  arc-csi-2017-m6.trajecta.json
  arc-csi-2017-s2a.trajecta.json
  rider-vault-2017.trajecta.json
  iptm2018-test3.trajecta.json
  iptm2018-test3-edr-A.csv
  iptm2018-test3-edr-C.csv)
list(TRANSFORM TRAJECTA_EXAMPLE_FILES PREPEND "${PROJECT_SOURCE_DIR}/resources/examples/"
     OUTPUT_VARIABLE TRAJECTA_EXAMPLE_FILES_ABS)
qt_add_resources(trajecta_ui "examples"
  PREFIX "/examples"
  BASE "${PROJECT_SOURCE_DIR}/resources/examples"
  FILES ${TRAJECTA_EXAMPLE_FILES_ABS})

# The manual of Help > Manual: the docs/ pages (Markdown), read in a QTextBrowser.
file(GLOB TRAJECTA_MANUAL_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
qt_add_resources(trajecta_ui "manual"
  PREFIX "/manual"
  BASE "${PROJECT_SOURCE_DIR}/docs"
  FILES ${TRAJECTA_MANUAL_FILES})

# The interface language (i18n/): installs Trajecta's translations and Qt's own, and
# switches them while the program runs.
add_library(trajecta_ui_i18n STATIC i18n/i18n.h i18n/i18n.cpp)
target_include_directories(trajecta_ui_i18n PUBLIC ${TRAJECTA_UI_INCLUDE_DIR})
target_link_libraries(trajecta_ui_i18n PUBLIC Qt6::Core PRIVATE trajecta_ui_document)
target_link_libraries(trajecta_ui PUBLIC trajecta_ui_i18n)

# Training (training/): Help > Training Gallery and student mode's task panel, over the
# exercises of resources/exercises/, embedded (docs/exercises.md).
add_library(trajecta_ui_training STATIC
  training/taskpanel.h training/taskpanel.cpp
  training/traininggallery.h training/traininggallery.cpp
  training/saveexercisedialog.h training/saveexercisedialog.cpp)
target_include_directories(trajecta_ui_training PUBLIC ${TRAJECTA_UI_INCLUDE_DIR})
target_link_libraries(trajecta_ui_training
  PUBLIC trajecta_ui_document trajecta_ui_edr trajecta_exercise Trajecta::Render Qt6::Widgets)
file(GLOB TRAJECTA_EXERCISE_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/exercises/*")
qt_add_resources(trajecta_ui_training "exercises"
  PREFIX "/exercises"
  BASE "${PROJECT_SOURCE_DIR}/resources/exercises"
  FILES ${TRAJECTA_EXERCISE_FILES})
target_link_libraries(trajecta_ui PUBLIC trajecta_ui_training)

# German and Spanish (translations/, Qt Linguist's workflow). Refresh the sources with
# `cmake --build BUILD --target update_translations` (vanished strings are dropped).
# lupdate reads every source of the front end, found by folder so that a new file or
# target is never left out: ui/, the figure layer render/, the program's main() in
# app/gui/, and the core's diagnostic catalogue, whose English templates are marked with
# TRAJECTA_TRANSLATE_NOOP (context "Diagnostic", translated by document/diagnostictext.cpp),
# the labels of the pedestrian and EDR rule tables (context "Quantity") and the exercise
# topics and levels (contexts "ExerciseTopic", "ExerciseLevel").
file(GLOB_RECURSE TRAJECTA_TRANSLATED_SOURCES CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/ui/*.cpp" "${PROJECT_SOURCE_DIR}/ui/*.h"
  "${PROJECT_SOURCE_DIR}/render/*.cpp" "${PROJECT_SOURCE_DIR}/render/*.h"
  "${PROJECT_SOURCE_DIR}/app/gui/*.cpp" "${PROJECT_SOURCE_DIR}/app/gui/*.h")
list(APPEND TRAJECTA_TRANSLATED_SOURCES "${PROJECT_SOURCE_DIR}/core/diagnostics/catalogue.cpp"
     "${PROJECT_SOURCE_DIR}/core/pedestrian/rules.cpp" "${PROJECT_SOURCE_DIR}/core/edr/rules.cpp"
     "${PROJECT_SOURCE_DIR}/core/exercise/exercise.cpp")
qt_add_translations(trajecta_ui
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/trajecta_de.ts"
           "${PROJECT_SOURCE_DIR}/translations/trajecta_es.ts"
  SOURCES ${TRAJECTA_TRANSLATED_SOURCES}
  LUPDATE_OPTIONS -no-obsolete -tr-function-alias QT_TRANSLATE_NOOP+=TRAJECTA_TRANSLATE_NOOP
    -tr-function-alias QT_TRANSLATE_N_NOOP+=TRAJECTA_TRANSLATE_N_NOOP
  RESOURCE_PREFIX "/i18n")
# English needs only its plural forms ("1 sample", "2 samples"): trajecta_en.ts holds the
# messages with %n and nothing else (refresh it with `lupdate -pluralonly`), so it is not
# among the files above that update_translations refreshes whole.
qt_add_lrelease(trajecta_ui_i18n TS_FILES "${PROJECT_SOURCE_DIR}/translations/trajecta_en.ts"
  QM_FILES_OUTPUT_VARIABLE TRAJECTA_EN_QM)
qt_add_resources(trajecta_ui_i18n "i18n_en" PREFIX "/i18n" BASE "${CMAKE_CURRENT_BINARY_DIR}"
  FILES ${TRAJECTA_EN_QM})
