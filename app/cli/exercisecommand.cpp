// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "exercisecommand.h"

#include "analysis/caseanalysis.h"
#include "arguments.h"
#include "exercise/exercise.h"
#include "exercise/exercisejson.h"
#include "output/diagnostictext.h"
#include "output/json.h"
#include "units/regularfile.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace core = trajecta::core;

namespace {

using trajecta::cli::ArgumentCursor;
using trajecta::cli::UsageError;

struct ExerciseArguments {
    std::string sub, file, output;
    std::optional<core::UnitSystem> units;
    core::RunOptions options;
    std::vector<std::string> answers; ///< "ID=QUANTITY" as given
    std::string classFile;            ///< --class: a CSV of the class's answers
    bool keepRequests = true;         ///< strip: false with --no-requests
};

const char* const kSubcommands = "show, grade or strip";

ExerciseArguments parseExerciseArguments(const std::vector<std::string>& args)
{
    ExerciseArguments a;
    if (args.empty())
        throw UsageError{std::string("exercise: no subcommand given; expected ") + kSubcommands};
    a.sub = args[0];
    const std::vector<std::string> subs{"show", "grade", "strip"};
    if (a.sub != "show" && a.sub != "grade" && a.sub != "strip") {
        const std::string near = core::nearestName(a.sub, subs);
        throw UsageError{"exercise: unknown subcommand '" + a.sub + "'; " +
                         (near.empty() ? std::string("expected ") + kSubcommands
                                       : "did you mean '" + near + "'?")};
    }
    const std::vector<std::string> known =
        a.sub == "show" ? std::vector<std::string>{"--units"}
        : a.sub == "strip"
            ? std::vector<std::string>{"-o", "--output", "--no-requests"}
            : std::vector<std::string>{"--answer", "--class", "--units", "--samples", "--seed"};
    for (ArgumentCursor c(args, 1); c.next();) {
        const std::string& arg = c.arg();
        if (!c.isOption()) {
            trajecta::cli::takeCasePath(a.file, arg);
        } else if (a.sub == "grade" && arg == "--answer") {
            a.answers.push_back(c.value());
        } else if (a.sub == "grade" && arg == "--class") {
            a.classFile = c.value();
        } else if (a.sub == "grade" && trajecta::cli::parseRunOption(c, a.options)) {
            continue;
        } else if (a.sub == "show" && arg == "--units") {
            a.units = trajecta::cli::parseUnitsOption(c.value());
        } else if (a.sub == "strip" && (arg == "-o" || arg == "--output")) {
            a.output = c.value();
        } else if (a.sub == "strip" && arg == "--no-requests") {
            a.keepRequests = false;
        } else {
            trajecta::cli::throwUnknownOption(arg, "exercise " + a.sub, known,
                                              "; see trajecta-cli help exercise");
        }
    }
    if (a.file.empty())
        throw UsageError{"exercise " + a.sub + ": no exercise file given; expected exercise " +
                         a.sub + " FILE.trajecta.json"};
    if (!a.classFile.empty() && !a.answers.empty())
        throw UsageError{"exercise grade: --class and --answer given; expected the answers of "
                         "one student (--answer) or of a class (--class FILE.csv)"};
    if (a.sub == "strip" && a.output.empty())
        throw UsageError{"exercise strip: no output file given; expected -o "
                         "STUDENT.trajecta.json"};
    return a;
}

/// "speed=34 mph" -> task id and SI value; bad answers name the answer.
std::map<std::string, double> parseAnswers(const core::Exercise& e,
                                           const std::vector<std::string>& given)
{
    std::map<std::string, double> answers;
    for (const std::string& text : given) {
        const std::size_t eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError{"--answer '" + text +
                             "': expected ID=QUANTITY, such as --answer speed=\"34 mph\""};
        const std::string id = text.substr(0, eq);
        const core::ExerciseTask* task = e.spec.task(id);
        if (!task) {
            // The same message as grading gives for an unknown id.
            core::gradeExercise(e, {{id, 0.0}}, std::vector<double>{});
        }
        if (answers.count(id))
            throw UsageError{"answer '" + id + "' is given twice; expected one answer a task"};
        answers[id] = core::parseExerciseAnswer(*task, text.substr(eq + 1));
    }
    return answers;
}

std::string trimmed(std::string_view text)
{
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string_view::npos)
        return {};
    text = text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
        text = text.substr(1, text.size() - 2);
    return std::string(text);
}

std::vector<std::string> csvCells(const std::string& line)
{
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
        cells.push_back(trimmed(std::string_view(line).substr(start, comma - start)));
    cells.push_back(trimmed(std::string_view(line).substr(start)));
    return cells;
}

/// One student's answers of a class CSV.
struct StudentAnswers {
    std::string student;
    std::map<std::string, double> answers;
};

/// The class CSV: a header "student,ID,ID,...", then one row per student with a quantity
/// (or nothing: unanswered) under each task id. Problems name the file and the line.
std::vector<StudentAnswers> readClass(const core::Exercise& e, const std::string& file)
{
    std::string text;
    try {
        text = core::readRegularFile(file, core::kMaxCaseFileBytes, "class file");
    } catch (const core::FileReadError& err) {
        throw UsageError{"--class '" + file + "': " + err.what()};
    }
    std::istringstream in(text);
    std::vector<std::string> header;
    std::vector<StudentAnswers> students;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string where = file + ":" + std::to_string(number) + ": ";
        if (trimmed(line).empty() || trimmed(line)[0] == '#')
            continue;
        std::vector<std::string> cells = csvCells(line);
        if (header.empty()) {
            header = cells;
            for (std::size_t i = 1; i < header.size(); ++i)
                if (!e.spec.task(header[i]))
                    try {
                        core::gradeExercise(e, {{header[i], 0.0}}, std::vector<double>{});
                    } catch (const core::ExerciseError& err) {
                        throw UsageError{where + "column " + err.what()};
                    }
            continue;
        }
        if (cells.size() > header.size())
            throw UsageError{where + "found " + std::to_string(cells.size()) +
                             " cells; expected at most " + std::to_string(header.size()) +
                             ", as in the header"};
        StudentAnswers s{cells[0], {}};
        for (std::size_t i = 1; i < cells.size(); ++i) {
            if (cells[i].empty())
                continue;
            try {
                s.answers[header[i]] = core::parseExerciseAnswer(*e.spec.task(header[i]), cells[i]);
            } catch (const core::ExerciseError& err) {
                throw UsageError{where + s.student + ": " + err.what()};
            }
        }
        students.push_back(std::move(s));
    }
    if (header.empty())
        throw UsageError{"--class '" + file +
                         "': empty; expected a header such as "
                         "\"student,speed\" and one row per student"};
    return students;
}

int gradeClass(const ExerciseArguments& a, const core::Exercise& e,
               const core::AnalysisOptions& options)
{
    const std::vector<StudentAnswers> students = readClass(e, a.classFile);
    // One analysis for the whole class.
    const std::vector<double> expected = core::expectedAnswers(e, options);
    const core::UnitSystem units = a.options.units.value_or(e.c.units);
    nlohmann::ordered_json doc = nlohmann::ordered_json::object();
    doc["title"] = e.spec.title;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const StudentAnswers& s : students) {
        nlohmann::ordered_json g =
            core::exerciseGradeJson(e, core::gradeExercise(e, s.answers, expected), units);
        nlohmann::ordered_json entry = nlohmann::ordered_json::object();
        entry["student"] = s.student;
        entry["score"] = g["score"];
        entry["tasks"] = g["tasks"];
        list.push_back(entry);
    }
    doc["students"] = list;
    std::cout << doc.dump(2) << '\n';
    return core::kExitOk;
}

int showCommand(const ExerciseArguments& a)
{
    const core::Exercise e = core::readExerciseFile(a.file);
    std::cout << core::exerciseShowJson(e, a.units.value_or(e.c.units)).dump(2) << '\n';
    return core::kExitOk;
}

int gradeCommand(const ExerciseArguments& a)
{
    const core::Exercise e = core::readExerciseFile(a.file);
    core::AnalysisOptions options;
    options.samples = a.options.samples;
    options.seed = a.options.seed;
    if (!a.classFile.empty())
        return gradeClass(a, e, options);
    const std::map<std::string, double> answers = parseAnswers(e, a.answers);
    const core::ExerciseGrade g = core::gradeExercise(e, answers, options);
    const core::UnitSystem units = a.options.units.value_or(e.c.units);
    std::cout << core::exerciseGradeJson(e, g, units).dump(2) << '\n';
    return core::kExitOk;
}

int stripCommand(const ExerciseArguments& a)
{
    std::error_code ec;
    if (std::filesystem::equivalent(a.file, a.output, ec))
        throw UsageError{"exercise strip: -o '" + a.output +
                         "' is the trainer's copy itself; expected another file"};
    const core::Exercise e = core::readExerciseFile(a.file);
    // The free text the copy keeps may still print a secret: written, with a warning each,
    // in the core's English wording of its catalogue note.
    for (const core::ExerciseLeak& leak : core::exerciseSecretsInText(e))
        std::cerr << "trajecta-cli: warning: " << core::diagnosticText(leak.note, e.c.units)
                  << '\n';
    try {
        core::writeExerciseFile(core::stripExercise(e, a.keepRequests), a.output);
    } catch (const std::runtime_error& err) {
        std::cerr << "trajecta-cli: " << err.what() << '\n';
        return core::kExitBadInput;
    }
    return core::kExitOk;
}

} // namespace

int exerciseCommand(const std::vector<std::string>& args)
{
    std::string file; // named in the messages of an exercise that cannot be graded
    try {
        const ExerciseArguments a = parseExerciseArguments(args);
        file = a.file;
        if (a.sub == "show")
            return showCommand(a);
        if (a.sub == "grade")
            return gradeCommand(a);
        return stripCommand(a);
    } catch (const UsageError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::CaseFileError& e) {
        return trajecta::cli::reportBadInput(e);
    } catch (const core::ExerciseError& e) {
        std::cerr << file << ": " << e.what() << '\n';
        return e.badInput() ? core::kExitBadInput : core::kExitImpossible;
    }
}
