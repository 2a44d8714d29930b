// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// trajecta-report: the report the GUI prints, rendered as a vector PDF without a display
// (docs/case-file-and-cli.md, "report"). Its own program because it needs Qt (Widgets,
// Charts, PrintSupport): trajecta-cli, which links only the core, hands `trajecta-cli report
// ARGS` over to `trajecta-report ARGS` (app/cli/reporthandover.h), and this program then
// speaks as that command, with its messages and exit statuses.
#include "analysis/caseanalysis.h"
#include "arguments.h"
#include "casefile/casefile.h"
#include "exercise/exercise.h"
#include "output/caserunner.h"
#include "report/reportwriter.h"
#include "units/atomicfile.h"
#include "usage.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QPageSize>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace core = trajecta::core;

namespace {

using trajecta::cli::ArgumentCursor;
using trajecta::cli::UsageError;

struct ReportArguments {
    std::string casePath, output;
    core::RunOptions options;
    std::optional<QPageSize::PageSizeId> paper;
};

ReportArguments parseReportArguments(const std::vector<std::string>& args)
{
    ReportArguments a;
    for (ArgumentCursor c(args, 0); c.next();) {
        const std::string& arg = c.arg();
        auto value = [&c] { return c.value(); };
        if (trajecta::cli::parseRunOption(c, a.options)) {
            continue;
        } else if (c.is("-o") || c.is("--output")) {
            a.output = value();
        } else if (c.is("--paper")) {
            const std::string v = value();
            if (v == "a4" || v == "A4")
                a.paper = QPageSize::A4;
            else if (v == "letter" || v == "Letter")
                a.paper = QPageSize::Letter;
            else
                throw UsageError{"--paper: unknown paper '" + v + "'; expected a4 or letter"};
        } else if (c.isOption()) {
            trajecta::cli::throwUnknownOption(
                arg, "report",
                {"-o", "--output", "--units", "--samples", "--seed", "--threads", "--paper"},
                "; expected -o, --units, --samples, --seed, --threads or --paper");
        } else {
            trajecta::cli::takeCasePath(a.casePath, arg);
        }
    }
    if (a.casePath.empty())
        throw UsageError{"report: no case file given; expected report CASE.trajecta.json "
                         "-o FILE.pdf"};
    if (a.output.empty())
        throw UsageError{"report: no output given; expected -o FILE.pdf (or -o - for stdout)"};
    return a;
}

// Renders the PDF in memory, then writes it to the output as the
// command line writes every file (units/atomicfile.h: the whole new file or the old one), or
// to stdout for "-o -". Throws core::FileWriteError; false with `error` when Qt cannot render.
bool writeReport(trajecta::ui::ReportWriter& writer, const std::string& output, QString* error)
{
    QByteArray pdf;
    if (!writer.renderPdf(&pdf)) {
        *error = QStringLiteral("the PDF could not be started");
        return false;
    }
    const std::string_view bytes(pdf.constData(), static_cast<std::size_t>(pdf.size()));
    if (output == "-")
        core::writeAll(STDOUT_FILENO, bytes, "standard output");
    else
        core::writeFileAtomically(output, bytes);
    return true;
}

int reportCommand(const char* argv0, const std::vector<std::string>& args)
{
    const std::string& program = trajecta::cli::programName().name;
    ReportArguments a;
    core::Case c;
    try {
        a = parseReportArguments(args);
        // Read the file before Qt starts: a bad file costs nothing and writes nothing; nor
        // does an output folder that cannot be written.
        c = core::readCaseOrExerciseFile(a.casePath);
        if (a.output != "-")
            core::checkWritableFolder(a.output);
    } catch (const UsageError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::CaseFileError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::FileWriteError& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return core::kExitBadInput;
    }
    // Without a display, render offscreen (servers, CI); an explicit choice is kept.
    if (!std::getenv("QT_QPA_PLATFORM") && !std::getenv("DISPLAY") &&
        !std::getenv("WAYLAND_DISPLAY"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    int qtArgc = 1;
    char* qtArgv[] = {const_cast<char*>(argv0), nullptr};
    QApplication app(qtArgc, qtArgv);
    trajecta::ui::ReportOptions options;
    options.run = a.options;
    options.pageSize = a.paper;
    options.caseFileName = QFileInfo(QString::fromStdString(a.casePath)).fileName();
    QString error;
    try {
        // The analysis made here, not by the writer, so that --threads reaches it too.
        const core::CaseAnalysis analysis = core::analyseCase(c, core::analysisOptions(a.options));
        trajecta::ui::ReportWriter writer(c, analysis, options);
        if (!writeReport(writer, a.output, &error)) {
            std::cerr << program << ": " << error.toStdString() << '\n';
            return core::kExitBadInput;
        }
    } catch (const core::FileWriteError& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return core::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << program << ": internal error: " << e.what() << '\n';
        return 1;
    }
    // The same analyses as `run`: an impossible one is in the report's warnings and exit 3.
    const std::vector<std::string> errors = core::caseModelErrors(c);
    for (const auto& e : errors)
        std::cerr << a.casePath << ": " << e << '\n';
    return errors.empty() ? core::kExitOk : core::kExitImpossible;
}

} // namespace

int main(int argc, char** argv)
{
    // Run as `trajecta-cli report` (the hand-over passes that name), speak as that command.
    const bool asCli = argc > 0 && std::filesystem::path(argv[0]).filename() == "trajecta-cli";
    trajecta::cli::programName() =
        asCli ? trajecta::cli::ProgramName{"trajecta-cli", "trajecta-cli help report"}
              : trajecta::cli::ProgramName{"trajecta-report", "trajecta-report --help"};
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (trajecta::cli::asksForHelp(args, 0)) {
        std::string usage = "Usage:\n" + std::string(trajecta::cli::kReportUsage);
        if (!asCli)
            usage += "  (trajecta-report takes the same arguments after its name.)\n";
        usage += "\n" + std::string(trajecta::cli::kConventions);
        try {
            core::writeAll(STDOUT_FILENO, usage, "standard output");
        } catch (const core::FileWriteError& e) {
            std::cerr << trajecta::cli::programName().name << ": " << e.what() << '\n';
            return core::kExitBadInput;
        }
        return core::kExitOk;
    }
    return reportCommand(argv[0], args);
}
