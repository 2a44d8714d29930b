# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Units and quantities: SI inside, units only at the edges.
trajecta_core_library(trajecta_units
  units.h units.cpp
  quantity.h quantity.cpp
  regularfile.h regularfile.cpp
  atomicfile.h atomicfile.cpp)
