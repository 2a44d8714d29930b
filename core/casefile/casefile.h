// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The case file (`.trajecta.json`, docs/case-file-and-cli.md): what an investigator keeps and
// shares. Reading then writing a file keeps the user's units and text; unknown keys are
// errors; every problem names the file and the JSON location.

#include "casefile/jsonreader.h"
#include "edr/case.h"
#include "pedestrian/case.h"
#include "units/quantity.h"
#include "units/units.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trajecta::core {

/// Current major format version ("trajecta": 1).
inline constexpr int kCaseFormatVersion = 1;

/// A whole case file.
struct Case {
    int version = kCaseFormatVersion;
    std::string title, notes, investigator, agency, date;
    UnitSystem units = UnitSystem::Imperial;
    std::optional<PedestrianCase> pedestrian;
    /// The `edr` section, read once by the case reader (casefile/edrsection.h) and written
    /// back from these values.
    std::optional<EdrCase> edr;
    /// Folder of the file, for relative paths inside it (recorder pulse CSVs).
    std::filesystem::path baseDir;
    /// How the file laid out each object and array: JSON pointer -> written on one line.
    /// Read from the file's text, so that a save keeps the user's compact layout; a
    /// container the file did not have follows the writer's rule (writeCase).
    std::map<std::string, bool> layout;
    /// The `exercise` block of a training exercise (docs/exercises.md), as JSON text byte
    /// for byte as the file has it, or empty. The case reader checks only that it is an
    /// object: its content is the exercise module's (core/exercise, readCaseOrExercise),
    /// which `run`, `check` and the desktop application read a file through. writeCase
    /// writes it back unchanged, after the case's own keys, so that a trainer's save keeps
    /// the block with the trainer's wording and layout.
    std::string exercise;
};

/// Parses case JSON text. `fileName` is used in messages. Throws CaseFileError listing
/// every problem found (not JSON, with line and column; a newer version, alone, since its
/// keys cannot be judged; bad values, unknown keys...).
Case readCase(const std::string& text, const std::string& fileName,
              const std::filesystem::path& baseDir = {});
/// Reads a case file from disk; an unreadable file is a CaseFileError too.
Case readCaseFile(const std::filesystem::path& path);
/// Every problem in a case (the same checks as readCase), empty when the file is good.
/// A file that cannot be parsed as JSON yields that one problem.
std::vector<CaseProblem> checkCase(const std::string& text, const std::string& fileName,
                                   const std::filesystem::path& baseDir = {});

/// The case as JSON (user's units and text kept where values are unchanged), without the
/// exercise block (Case::exercise, which only writeCase writes).
nlohmann::json caseToJson(const Case& c);
/// The same document with keys in the format's order (trajecta, title, ..., pedestrian,
/// edr; inputs in the model's symbol order), as writeCase prints it.
nlohmann::ordered_json caseToOrderedJson(const Case& c);
/// Pretty-printed JSON text with a final newline, stable key order. Each object and array
/// keeps the layout the file had (`Case::layout`: on one line or one member a line); a new
/// one goes on one line when it holds only numbers and strings and fits in 80 columns, else
/// one member a line, indented by two spaces. A value that changed is written with the
/// decimals it was entered with, or six significant digits when that keeps more: never the
/// 17 digits of a unit conversion. An exercise block (Case::exercise) follows as it was read.
std::string writeCase(const Case& c);
/// Writes atomically (temporary file, then rename), so a failed save loses nothing.
void writeCaseFile(const Case& c, const std::filesystem::path& path);

} // namespace trajecta::core
