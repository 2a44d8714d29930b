#include "exercisecommand.h"

#include "analysis/caseanalysis.h"
#include "arguments.h"
#include "exercise/exercise.h"
#include "exercise/exercisejson.h"
#include "output/json.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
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
        a.sub == "show"    ? std::vector<std::string>{"--units"}
        : a.sub == "strip" ? std::vector<std::string>{"-o", "--output"}
                           : std::vector<std::string>{"--answer", "--units", "--samples", "--seed"};
    for (ArgumentCursor c(args, 1); c.next();) {
        const std::string& arg = c.arg();
        if (!c.isOption()) {
            trajecta::cli::takeCasePath(a.file, arg);
        } else if (a.sub == "grade" && arg == "--answer") {
            a.answers.push_back(c.value());
        } else if (a.sub == "grade" && trajecta::cli::parseRunOption(c, a.options)) {
            continue;
        } else if (a.sub == "show" && arg == "--units") {
            a.units = trajecta::cli::parseUnitsOption(c.value());
        } else if (a.sub == "strip" && (arg == "-o" || arg == "--output")) {
            a.output = c.value();
        } else {
            trajecta::cli::throwUnknownOption(arg, "exercise " + a.sub, known,
                                              "; see trajecta-cli help exercise");
        }
    }
    if (a.file.empty())
        throw UsageError{"exercise " + a.sub + ": no exercise file given; expected exercise " +
                         a.sub + " FILE.trajecta.json"};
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

int showCommand(const ExerciseArguments& a)
{
    const core::Exercise e = core::readExerciseFile(a.file);
    std::cout << core::exerciseShowJson(e, a.units.value_or(e.c.units)).dump(2) << '\n';
    return core::kExitOk;
}

int gradeCommand(const ExerciseArguments& a)
{
    const core::Exercise e = core::readExerciseFile(a.file);
    const std::map<std::string, double> answers = parseAnswers(e, a.answers);
    core::AnalysisOptions options;
    options.samples = a.options.samples;
    options.seed = a.options.seed;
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
    try {
        core::writeExerciseFile(core::stripExercise(e), a.output);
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
