// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The fit, solve and uncertainty problems of a case: the only place that turns a
// PedestrianCase's requests into the solvers' problems, so that the GUI, `run` and the
// report fit, solve and sample exactly the same thing. The default ties of the rule table
// (a2 = a0 when the case gives no a2) are added here, to the fit, the solve and the Monte
// Carlo alike.

#include "diagnostics/diagnostic.h"
#include "pedestrian/case.h"
#include "pedestrian/fit.h"
#include "pedestrian/solve.h"
#include "pedestrian/uncertainty.h"

#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// The ties of a case: its `fit.tie` entries, then a2 = a0 (the rule table's default) when
/// the case gives no a2 and the impact type uses it.
std::vector<std::pair<std::string, std::string>> caseTies(const PedestrianCase& pc);

/// The fit problem of a case: free inputs and bounds from `fit.free`, the case's ties, every
/// measured output with its weight (`fit.weights` or the rule table's default), limits from
/// `fit.limits`. A free input absent from `inputs` starts at the middle of its bounds.
/// Throws ReconstructionError naming the field for an unknown name, ModelError for a
/// missing required input.
PedestrianFitProblem fitProblemFromCase(const PedestrianCase& pc);

/// The solve problem of a case (`solve`), with the case's ties. The unknown, when absent
/// from `inputs`, starts at the middle of its bracket. Throws like fitProblemFromCase.
PedestrianSolveProblem solveProblemFromCase(const PedestrianCase& pc);

/// The uncertainty problem of a case: through the solve when the case has one (its measured
/// target's uncertainty included), else the forward s_p; every uncertain input; the case's
/// ties. Throws like fitProblemFromCase.
PedestrianUncertaintyProblem uncertaintyProblemFromCase(const PedestrianCase& pc);

/// True when an input of the case (or the solve's measured target) carries an uncertainty.
bool caseHasUncertainty(const PedestrianCase& pc);

// checkFitProblem (pedestrian/fit.h) and checkSolveProblem (pedestrian/solve.h) say what is
// wrong with a problem without running it: the analyses' forward stage reports them.

} // namespace trajecta::core
