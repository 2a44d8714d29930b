// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The usage of every trajecta-cli command, one text each: `trajecta-cli --help` prints them
// all, `trajecta-cli help COMMAND` and `COMMAND --help` one, and trajecta-report its own
// (the report command's), so that the two programs never describe it differently.

#include <string_view>

namespace trajecta::cli {

inline constexpr std::string_view kRunUsage =
    R"(  trajecta-cli run CASE [-o FILE.json|-] [--units imperial|metric|si] [--samples N]
                   [--seed S] [--threads T]
      Compute every analysis in CASE (a .trajecta.json file) and print one JSON document.
      -o         write it to FILE.json instead of stdout ('-': stdout)
      --units    unit system of the output (default: the case's "units")
      --samples  Monte Carlo samples for uncertain inputs (default 10000)
      --seed     Monte Carlo seed (default 1); the same case and seed give the same output
      --threads  Monte Carlo threads (default: one per processor); the output is the same
                 byte for byte whatever the count
)";

inline constexpr std::string_view kMapUsage =
    R"(  trajecta-cli map CASE -o FILE.csv|- [--recorder NAME | --preset NAME] [--nx N] [--ny M]
                   [--modification none|threshold-offset|corridor-upper|longitudinal-only]
                   [--corrections] [--units imperial|metric|si]
      Write the EDR correction map of CASE as CSV ('-o -': on stdout): |dv_cg estimate| at
      every candidate recorder position of a grid over the vehicle's outline (default
      400 x 160), with the R0 line, R0 point and zero box in its '#' header. The scenario is
      the named recorder's corrected delta-V (default: the first recorder), or a preset:
      iptm-test3, pdof-90, pdof-135, pdof-45. The recorder model defaults to
      threshold-offset without corrections.
)";

inline constexpr std::string_view kCheckUsage = R"(  trajecta-cli check CASE
      List every problem in CASE; exit 0 when there is none.
)";

inline constexpr std::string_view kReportUsage =
    R"(  trajecta-cli report CASE -o FILE.pdf|- [--units imperial|metric|si] [--samples N]
                     [--seed S] [--threads T] [--paper a4|letter]
      Render the report the GUI prints as a vector PDF ('-o -': on stdout), without a
      display. Runs trajecta-report, which the trajecta package installs.
)";

inline constexpr std::string_view kHelpUsage =
    R"(  trajecta-cli help [COMMAND] | COMMAND --help | --help | --version
      Print the usage of COMMAND (or of every command), or the version.
)";

inline constexpr std::string_view kConventions =
    R"(Options may come in any order, as '--name value' or '--name=value'; '--' ends the
options (a case file named '-x.trajecta.json' after it). Every file written appears whole or
not at all: it is written under a temporary name in the same folder and renamed; on a write
error (a full disk) the previous file is left as it was.

Exit status: 0 ok; 1 report without trajecta-report installed, or an internal error;
2 unreadable or invalid case file, bad arguments or an output that cannot
be written (the message names the file, the JSON location and what is expected; nothing is
printed on stdout); 3 physically impossible inputs in an analysis (the reason is printed on
stderr and in the output's warnings; the other analyses are still computed), or an internal
error that would have written a non-finite number.
)";

} // namespace trajecta::cli
