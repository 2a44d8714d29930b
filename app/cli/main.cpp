// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// trajecta-cli: runs and checks case files without a display (docs/case-file-and-cli.md).
// Only argument parsing lives here; the computation is trajecta::core::analyseCase (run:
// every stage, through runCase; check: the forward stage). The program links the core only,
// never Qt, so that it starts in a few milliseconds (a batch of 10,000 cases spends its time
// computing, not loading libraries); `report`, which needs Qt, is the separate program
// trajecta-report, to which this one hands over (reporthandover.h).
#include "analysis/caseanalysis.h"
#include "arguments.h"
#include "casefile/casefile.h"
#include "exercise/exercise.h"
#include "exercisecommand.h"
#include "output/caserunner.h"
#include "output/diagnostictext.h"
#include "output/edrmapcsv.h"
#include "output/finiteguard.h"
#include "reporthandover.h"
#include "units/atomicfile.h"
#include "usage.h"

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace core = trajecta::core;

namespace {

using trajecta::cli::ArgumentCursor;
using trajecta::cli::parseRunOption;
using trajecta::cli::parseWholeNumber;
using trajecta::cli::UsageError;

// The commands with their usage, in the order `--help` lists them.
struct Command {
    std::string_view name, usage;
};
constexpr Command kCommands[] = {
    {"run", trajecta::cli::kRunUsage},           {"map", trajecta::cli::kMapUsage},
    {"check", trajecta::cli::kCheckUsage},       {"report", trajecta::cli::kReportUsage},
    {"exercise", trajecta::cli::kExerciseUsage}, {"help", trajecta::cli::kHelpUsage}};

const Command* findCommand(std::string_view name)
{
    for (const Command& c : kCommands)
        if (c.name == name)
            return &c;
    return nullptr;
}

// Everything on stdout goes through here: a write error (a full disk behind a redirection,
// /dev/full, a closed pipe) is an error of the command, not a silent exit 0.
void printOut(std::string_view text)
{
    core::writeAll(STDOUT_FILENO, text, "standard output");
}

// `output` is "-" (or not given, for run): stdout; otherwise the file, written atomically.
void writeOutput(const std::string& output, std::string_view text)
{
    if (output.empty() || output == "-")
        printOut(text);
    else
        core::writeFileAtomically(output, text);
}

[[noreturn]] void throwUnknownCommand(const std::string& name)
{
    std::vector<std::string> names;
    for (const Command& c : kCommands)
        names.emplace_back(c.name);
    names.insert(names.end(), {"--help", "--version"});
    std::string msg = "unknown command '" + name + "'";
    const std::string near = core::nearestName(name, names);
    msg += near.empty() ? "; expected run, check, map, report, exercise, help, --help or --version"
                        : "; did you mean '" + near + "'?";
    throw UsageError{msg};
}

std::string allUsage()
{
    std::string text = "Usage:\n";
    for (const Command& c : kCommands)
        text += c.usage;
    text += "  trajecta-cli --help | --version\n\n";
    text += trajecta::cli::kConventions;
    return text;
}

std::string commandUsage(const Command& c)
{
    return "Usage:\n" + std::string(c.usage) + "\n" + std::string(trajecta::cli::kConventions);
}

// `help [COMMAND]`.
int helpCommand(const std::vector<std::string>& args)
{
    if (args.size() > 2)
        throw UsageError{"help: expected at most one command, got " +
                         std::to_string(args.size() - 1)};
    if (args.size() == 1) {
        printOut(allUsage());
        return core::kExitOk;
    }
    const Command* c = findCommand(args[1] == "--help" || args[1] == "-h" ? "help" : args[1]);
    if (!c)
        throwUnknownCommand(args[1]);
    printOut(commandUsage(*c));
    return core::kExitOk;
}

struct Arguments {
    std::string command;
    std::string casePath;
    std::string output; ///< run's -o; empty or "-": stdout
    core::RunOptions options;
};

Arguments parseArguments(const std::vector<std::string>& args)
{
    Arguments a;
    a.command = args[0];
    const bool isRun = a.command == "run";
    for (ArgumentCursor c(args, 1); c.next();) {
        const std::string& arg = c.arg();
        if (isRun && parseRunOption(c, a.options)) {
            continue;
        } else if (isRun && (c.is("-o") || c.is("--output"))) {
            a.output = c.value();
        } else if (c.isOption()) {
            trajecta::cli::throwUnknownOption(
                arg, a.command,
                isRun ? std::vector<std::string>{"-o", "--output", "--units", "--samples", "--seed",
                                                 "--threads"}
                      : std::vector<std::string>{},
                isRun ? "; expected -o, --units, --samples, --seed or --threads"
                      : "; check takes only the case file");
        } else {
            trajecta::cli::takeCasePath(a.casePath, arg);
        }
    }
    if (a.casePath.empty())
        throw UsageError{a.command + ": no case file given; expected " + a.command +
                         " CASE.trajecta.json"};
    return a;
}

struct MapArguments {
    std::string casePath;
    std::string output;
    std::optional<core::UnitSystem> units;
    core::EdrMapRequest request;
};

MapArguments parseMapArguments(const std::vector<std::string>& args)
{
    MapArguments a;
    const std::vector<std::string> options{"-o",     "--output", "--recorder",     "--preset",
                                           "--nx",   "--ny",     "--modification", "--corrections",
                                           "--units"};
    for (ArgumentCursor c(args, 1); c.next();) {
        const std::string& arg = c.arg();
        auto value = [&c] { return c.value(); };
        if (c.is("-o") || c.is("--output")) {
            a.output = value();
        } else if (c.is("--recorder")) {
            a.request.recorder = value();
        } else if (c.is("--preset")) {
            a.request.preset = value();
        } else if (c.is("--nx")) {
            a.request.nx = parseWholeNumber<int>(value(), "--nx");
        } else if (c.is("--ny")) {
            a.request.ny = parseWholeNumber<int>(value(), "--ny");
        } else if (c.is("--modification")) {
            const std::string v = value();
            a.request.modification = core::parseEdrMapModification(v);
            if (!a.request.modification)
                throw UsageError{"--modification: unknown '" + v +
                                 "'; expected none, threshold-offset, corridor-upper or "
                                 "longitudinal-only"};
        } else if (c.is("--corrections")) {
            a.request.corrections = true;
        } else if (c.is("--units")) {
            a.units = trajecta::cli::parseUnitsOption(value());
        } else if (c.isOption()) {
            trajecta::cli::throwUnknownOption(arg, "map", options, "; see trajecta-cli help map");
        } else {
            trajecta::cli::takeCasePath(a.casePath, arg);
        }
    }
    if (a.casePath.empty())
        throw UsageError{"map: no case file given; expected map CASE.trajecta.json -o FILE.csv"};
    if (a.output.empty())
        throw UsageError{"map: no output file given; expected -o FILE.csv (or -o - for stdout)"};
    return a;
}

int mapCommand(const MapArguments& a)
{
    const core::Case c = core::readCaseOrExerciseFile(a.casePath);
    if (!c.edr) {
        std::cerr << a.casePath << ": /edr: missing; a map needs an EDR analysis\n";
        return core::kExitBadInput;
    }
    if (a.output != "-")
        core::checkWritableFolder(a.output);
    std::string csv;
    try {
        csv = core::edrCaseMapCsv(*c.edr, a.request, a.units.value_or(c.units));
    } catch (const core::EdrMapError& err) {
        std::cerr << a.casePath << ": " << err.what() << '\n';
        return err.impossible() ? core::kExitImpossible : core::kExitBadInput;
    }
    core::requireFiniteCsv(csv);
    writeOutput(a.output, csv);
    return core::kExitOk;
}

int runCommand(const Arguments& a)
{
    const core::Case c = core::readCaseOrExerciseFile(a.casePath);
    if (!a.output.empty() && a.output != "-")
        core::checkWritableFolder(a.output);
    const core::RunResult r = core::runCase(c, a.options);
    for (const auto& e : r.errors)
        std::cerr << a.casePath << ": " << e << '\n';
    // Formatted (and guarded) before anything is written: an error cannot leave part of it.
    const std::string text = core::formatRunDocument(r.document);
    writeOutput(a.output, text);
    return r.exitStatus;
}

int checkCommand(const Arguments& a)
{
    const core::Case c = core::readCaseOrExerciseFile(a.casePath);
    // The file is good; the analyses must also be computable: the same forward stage that
    // `run` starts with (inputs, evidence, fit and solve requests), without the fit, the
    // solve or the Monte Carlo.
    const core::CaseAnalysis analysis =
        core::analyseCase(c, core::analysisOptions({}, core::AnalysisStages::Forward));
    const std::vector<std::string> errors = core::errorLines(analysis.diagnostics, c.units);
    for (const auto& e : errors)
        std::cerr << a.casePath << ": " << e << '\n';
    if (!errors.empty())
        return core::kExitImpossible;
    printOut(a.casePath + ": no problems found\n");
    return core::kExitOk;
}

int dispatch(const std::vector<std::string>& args)
{
    if (args.empty())
        throw UsageError{"no command given; expected run, check, map, report, help, --help or "
                         "--version"};
    const std::string& name = args[0];
    if (name == "--help" || name == "-h") {
        printOut(allUsage());
        return core::kExitOk;
    }
    if (name == "--version") {
        printOut("trajecta-cli " TRAJECTA_VERSION " (case format " +
                 std::to_string(core::kCaseFormatVersion) + ")\n");
        return core::kExitOk;
    }
    if (name == "help")
        return helpCommand(args);
    const Command* command = findCommand(name);
    if (!command)
        throwUnknownCommand(name);
    if (trajecta::cli::asksForHelp(args, 1)) {
        printOut(commandUsage(*command));
        return core::kExitOk;
    }
    if (name == "report")
        return trajecta::cli::handOverToReport(
            std::vector<std::string>(args.begin() + 1, args.end()));
    if (name == "map")
        return mapCommand(parseMapArguments(args));
    if (name == "exercise")
        return exerciseCommand(std::vector<std::string>(args.begin() + 1, args.end()));
    const Arguments a = parseArguments(args);
    return a.command == "run" ? runCommand(a) : checkCommand(a);
}

} // namespace

int main(int argc, char** argv)
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return dispatch(args);
    } catch (const UsageError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::CaseFileError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::FileWriteError& e) {
        std::cerr << "trajecta-cli: " << e.what() << '\n';
        return core::kExitBadInput;
    } catch (const core::NonFiniteOutputError& e) {
        std::cerr << "trajecta-cli: internal error: " << e.what() << '\n';
        return core::kExitImpossible;
    } catch (const std::exception& e) {
        std::cerr << "trajecta-cli: internal error: " << e.what() << '\n';
        return 1;
    }
}
