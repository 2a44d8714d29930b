# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The figure layer: every picture Trajecta shows or prints (scene diagram, throw plot, time
# plot, tornado, EDR heat map, Monte Carlo histogram), built from typed core results, a unit
# system and a size, and painted onto any QPainter (a widget, an image, a PDF page). It knows
# nothing of the case document, the windows or the report: ui/views show these figures
# interactively and ui/report prints the same ones. Includes are written from the project
# root: `#include "render/throwplotfigure.h"`.
#
# Qt Charts draws the charts (a QChart is a QGraphicsWidget, hence Qt Widgets for the
# QGraphicsScene each chart figure owns); the scene, the tornado and the heat map are painted.
add_library(trajecta_render STATIC
  displayunits.h displayunits.cpp
  figurestyle.h figurestyle.cpp
  textfit.h textfit.cpp
  viridis.h viridis.cpp
  figure.h figure.cpp
  referencemark.h referencemark.cpp
  chartfigure.h chartfigure.cpp
  pedestrianfiguredata.h pedestrianfiguredata.cpp
  scenefigure.h scenefigure.cpp
  evidencescenefigure.h evidencescenefigure.cpp
  throwplotfigure.h throwplotfigure.cpp
  timeplotfigure.h timeplotfigure.cpp
  tornadofigure.h tornadofigure.cpp
  histogramfigure.h histogramfigure.cpp
  edrheatmapfigure.h edrheatmapfigure.cpp
  vehiclediagramfigure.h vehiclediagramfigure.cpp
  edrsummaryfigure.h edrsummaryfigure.cpp)
add_library(Trajecta::Render ALIAS trajecta_render)
target_include_directories(trajecta_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trajecta_render PUBLIC Trajecta::Core Qt6::Gui Qt6::Widgets Qt6::Charts)
