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
  document/pedestrianeditcommand.h document/pedestrianeditcommand.cpp)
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
target_link_libraries(trajecta_ui_views PUBLIC trajecta_ui_document Trajecta::Render Qt6::Widgets)

add_library(trajecta_ui_panels STATIC
  panels/quantityrow.h panels/quantityrow.cpp
  panels/parameterpanel.h panels/parameterpanel.cpp
  panels/resultspanel.h panels/resultspanel.cpp
  panels/plotspanel.h panels/plotspanel.cpp
  panels/fitpanel.h panels/fitpanel.cpp
  panels/solvepanel.h panels/solvepanel.cpp)
target_link_libraries(trajecta_ui_panels PUBLIC trajecta_ui_views Qt6::Widgets)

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
  PUBLIC trajecta_ui_document Trajecta::Render Qt6::Gui
  PRIVATE Qt6::PrintSupport)
# The build the reproducibility appendix states.
target_compile_definitions(trajecta_report PRIVATE
  TRAJECTA_NLOPT_VERSION="${NLopt_VERSION}" TRAJECTA_EIGEN_VERSION="${Eigen3_VERSION}"
  TRAJECTA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_library(trajecta_ui STATIC
  mainwindow.h mainwindow.cpp)
add_library(Trajecta::Ui ALIAS trajecta_ui)
target_link_libraries(trajecta_ui
  PUBLIC trajecta_ui_panels trajecta_report Qt6::Widgets
  PRIVATE Qt6::PrintSupport)

# The bundled examples, embedded so that the program opens S8 with no file given.
set(TRAJECTA_EXAMPLE_FILES
  arc-csi-2017-s8.trajecta.json
  arc-csi-2017-m6.trajecta.json
  arc-csi-2017-s2a.trajecta.json)
list(TRANSFORM TRAJECTA_EXAMPLE_FILES PREPEND "${PROJECT_SOURCE_DIR}/resources/examples/"
     OUTPUT_VARIABLE TRAJECTA_EXAMPLE_FILES_ABS)
qt_add_resources(trajecta_ui "examples"
  PREFIX "/examples"
  BASE "${PROJECT_SOURCE_DIR}/resources/examples"
  FILES ${TRAJECTA_EXAMPLE_FILES_ABS})

# German user interface (a start: untranslated strings show in English). Refresh the
# sources with `cmake --build BUILD --target update_translations`. lupdate reads every
# source of the front end (the document, views, panels, report, main window and the figure
# layer) and the core's diagnostic catalogue, whose English templates are marked with
# TRAJECTA_TRANSLATE_NOOP (context "Diagnostic", translated by document/diagnostictext.cpp).
set(TRAJECTA_TRANSLATED_SOURCES "${PROJECT_SOURCE_DIR}/core/diagnostics/catalogue.cpp")
foreach(t trajecta_ui_document trajecta_ui_views trajecta_ui_panels trajecta_report trajecta_ui
          trajecta_render)
  if(NOT TARGET ${t})
    continue()
  endif()
  get_target_property(t_dir ${t} SOURCE_DIR)
  get_target_property(t_sources ${t} SOURCES)
  foreach(src IN LISTS t_sources)
    if(src MATCHES "\\.(cpp|h)$")
      get_filename_component(src_abs "${src}" ABSOLUTE BASE_DIR "${t_dir}")
      list(APPEND TRAJECTA_TRANSLATED_SOURCES "${src_abs}")
    endif()
  endforeach()
endforeach()
qt_add_translations(trajecta_ui
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/trajecta_de.ts"
  SOURCES ${TRAJECTA_TRANSLATED_SOURCES}
  LUPDATE_OPTIONS -tr-function-alias QT_TRANSLATE_NOOP+=TRAJECTA_TRANSLATE_NOOP
  RESOURCE_PREFIX "/i18n")
