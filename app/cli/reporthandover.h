// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// `trajecta-cli report ...` is the program trajecta-report (app/report/main.cpp), which links
// Qt to render the GUI's report; trajecta-cli itself links only the core, so that run, check
// and map start without loading the GUI libraries. The hand-over replaces this process
// (execv), so the arguments, messages and exit status are trajecta-report's own.

#include <string>
#include <vector>

namespace trajecta::cli {

/// Replaces this process with trajecta-report `args` (the arguments after "report"): the one
/// next to this trajecta-cli (a build tree, or the same bin folder of an installation), else
/// the one in the install prefix's bin folder. Returns only when there is none or it cannot
/// be started, with a message on stderr and exit status 1.
int handOverToReport(const std::vector<std::string>& args);

} // namespace trajecta::cli
