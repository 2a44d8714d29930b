# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The output module: the `run` document and the map CSV, written from the analyses.
trajecta_core_library(trajecta_output
  runoptions.h
  json.h json.cpp
  finiteguard.h finiteguard.cpp
  diagnostictext.h diagnostictext.cpp
  pedestrianjson.h pedestrianjson.cpp
  pedestrianreconstruction.h pedestrianreconstruction.cpp
  edrjson.h edrjson.cpp
  edrmapcsv.h edrmapcsv.cpp
  caserunner.h caserunner.cpp)
target_link_libraries(trajecta_output
  PUBLIC trajecta_casefile trajecta_pedestrian trajecta_edr trajecta_analysis
         nlohmann_json::nlohmann_json)
