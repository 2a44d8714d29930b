# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# The case file (docs/case-file.md): JSON in, typed cases out, every problem named by its
# JSON location; and back to JSON with the user's units and text.
trajecta_core_library(trajecta_casefile
  jsonreader.h jsonreader.cpp
  jsonlimits.h jsonlimits.cpp
  casefile.h casefile.cpp
  edrsection.h edrsection.cpp)
target_link_libraries(trajecta_casefile
  PUBLIC trajecta_units trajecta_pedestrian trajecta_edr nlohmann_json::nlohmann_json)
target_compile_definitions(trajecta_casefile PUBLIC TRAJECTA_VERSION="${PROJECT_VERSION}")
