// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Command-line parsing shared by the trajecta-cli commands and trajecta-report: one walk over
// the arguments ("--name value", "--name=value", "--" ending the options), whole numbers, and
// the --units, --samples and --seed options that run and report share.

#include "casefile/jsonreader.h"
#include "output/caserunner.h"
#include "output/runoptions.h"
#include "units/units.h"

#include <charconv>
#include <cstddef>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace trajecta::cli {

/// A bad command line: message on stderr, exit 2.
struct UsageError {
    std::string message;
};

/// The name the messages start with ("trajecta-cli: ..."), and the command whose usage they
/// point to ("see trajecta-cli help report"). trajecta-report sets both when it runs as
/// `trajecta-cli report`, so that the hand-over prints the messages the command always did.
struct ProgramName {
    std::string name = "trajecta-cli";
    std::string helpHint = "trajecta-cli --help";
};
inline ProgramName& programName()
{
    static ProgramName p;
    return p;
}

template <typename T> T parseWholeNumber(std::string_view text, const std::string& option)
{
    T value{};
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
        throw UsageError{option + ": '" + std::string(text) + "' is not a whole number >= 0"};
    return value;
}

/// Walks the arguments from index `first`; an option's value is the text after '=' or the
/// next argument. "--" ends the options: every argument after it is a plain argument (a case
/// file named "-x.trajecta.json"), and "-" alone is never an option (it means stdout for -o).
class ArgumentCursor {
public:
    ArgumentCursor(const std::vector<std::string>& args, std::size_t first)
        : m_args(args), m_next(first)
    {
    }

    /// Moves to the next argument; false when there is none.
    bool next()
    {
        if (m_next >= m_args.size())
            return false;
        m_arg = m_args[m_next++];
        m_inline.reset();
        if (!m_optionsEnded && m_arg == "--") {
            m_optionsEnded = true;
            return next();
        }
        if (!m_optionsEnded && m_arg.rfind("--", 0) == 0) {
            if (const std::size_t eq = m_arg.find('='); eq != std::string::npos) {
                m_inline = m_arg.substr(eq + 1);
                m_arg = m_arg.substr(0, eq);
            }
        }
        return true;
    }
    /// The current argument (an option without its "=value").
    const std::string& arg() const { return m_arg; }
    bool isOption() const { return !m_optionsEnded && m_arg.size() > 1 && m_arg[0] == '-'; }
    /// Whether the current argument is the option `name` (never after "--").
    bool is(std::string_view name) const { return isOption() && m_arg == name; }
    /// The current option's value; a UsageError when it has none.
    std::string value()
    {
        if (m_inline)
            return *m_inline;
        if (m_next >= m_args.size())
            throw UsageError{m_arg + " needs a value"};
        return m_args[m_next++];
    }

private:
    const std::vector<std::string>& m_args;
    std::size_t m_next;
    bool m_optionsEnded = false;
    std::string m_arg;
    std::optional<std::string> m_inline;
};

/// A UsageError for an unknown option of `command`, naming the nearest of `known` or, when
/// none is near, adding `otherwise` (e.g. "; expected --units or --seed").
[[noreturn]] inline void throwUnknownOption(const std::string& arg, const std::string& command,
                                            const std::vector<std::string>& known,
                                            const std::string& otherwise)
{
    std::string msg = "unknown option '" + arg + "' for " + command;
    if (!known.empty()) {
        const std::string near = core::nearestName(arg, known);
        msg += near.empty() ? otherwise : "; did you mean '" + near + "'?";
    }
    throw UsageError{msg};
}

/// Takes `arg` as the one case file; a second one is a UsageError.
inline void takeCasePath(std::string& casePath, const std::string& arg)
{
    if (!casePath.empty())
        throw UsageError{"more than one case file given ('" + casePath + "' and '" + arg +
                         "'); expected one"};
    casePath = arg;
}

/// Whether `args` from index `first` ask for help (--help or -h before any "--").
inline bool asksForHelp(const std::vector<std::string>& args, std::size_t first)
{
    for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i)
        if (args[i] == "--help" || args[i] == "-h")
            return true;
    return false;
}

/// Prints a bad command line or a bad case file on stderr; returns the exit status (2).
inline int reportBadInput(const UsageError& e)
{
    std::cerr << programName().name << ": " << e.message << "\n(see " << programName().helpHint
              << ")\n";
    return core::kExitBadInput;
}
inline int reportBadInput(const core::CaseFileError& e)
{
    std::cerr << core::formatProblems(e.file(), e.problems()) << '\n';
    return core::kExitBadInput;
}

/// The value of --units.
inline core::UnitSystem parseUnitsOption(const std::string& v)
{
    try {
        return core::parseUnitSystem(v);
    } catch (const core::UnitError&) {
        throw UsageError{"--units: unknown unit system '" + v +
                         "'; expected imperial, metric or si"};
    }
}

/// Takes --units, --samples, --seed or --threads at the cursor into `options`; false for any other
/// argument.
inline bool parseRunOption(ArgumentCursor& c, core::RunOptions& options)
{
    if (c.is("--units")) {
        options.units = parseUnitsOption(c.value());
    } else if (c.is("--samples")) {
        options.samples = parseWholeNumber<std::size_t>(c.value(), "--samples");
        if (*options.samples == 0)
            throw UsageError{"--samples: expected at least 1"};
    } else if (c.is("--seed")) {
        options.seed = parseWholeNumber<std::uint64_t>(c.value(), "--seed");
    } else if (c.is("--threads")) {
        options.threads = parseWholeNumber<unsigned>(c.value(), "--threads");
        if (options.threads == 0 || options.threads > 1024)
            throw UsageError{"--threads: expected 1 to 1024"};
    } else {
        return false;
    }
    return true;
}

} // namespace trajecta::cli
