// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Deprecated: the EDR analysis of a case is split into edr/analysis.h (the typed analysis),
// edr/casemap.h (the typed map), output/edrjson.h (the run JSON) and output/edrmapcsv.h (the
// map CSV). This header includes them for the callers not yet moved; include those instead.

#include "edr/analysis.h"
#include "edr/casemap.h"
#include "output/edrjson.h"
#include "output/edrmapcsv.h"
