// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Writing an output (the run's JSON, a map's CSV, a report's PDF) so that it is either the
// whole new content or the previous file, never a part: a court exhibit overwritten by half a
// PDF on a full disk is worse than no new exhibit. Plain POSIX, no Qt: the command line and
// trajecta-report share it.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trajecta::core {

/// An output that could not be written. The message names the path and the system's reason
/// ("out.csv: cannot write: No space left on device").
class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Writes `data` as the file at `path`, atomically: into a new temporary file in the same
/// folder (".NAME.XXXXXX"), flushed with fsync and closed with its errors checked, then
/// renamed over `path` and the folder synced. On any error (a full disk, a file-size limit,
/// a missing or read-only folder) the temporary file is removed, the previous file at
/// `path` is left untouched and FileWriteError is thrown. The new file gets the previous
/// file's permissions, or 0666 less the umask. A path that names an existing device or FIFO
/// (/dev/null, /dev/stdout) is written in place: it cannot be replaced, and is not a file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view data);

/// Throws FileWriteError, naming `path`, when the folder `path` would be written in does not
/// exist or is not writable: a check before a long computation, so that it is not wasted.
/// writeFileAtomically still reports every error itself.
void checkWritableFolder(const std::filesystem::path& path);

/// Writes all of `data` to the file descriptor `fd` (1: standard output), retrying short and
/// interrupted writes; throws FileWriteError naming `what` ("standard output") when a write
/// fails (a closed pipe, /dev/full).
void writeAll(int fd, std::string_view data, std::string_view what);

} // namespace trajecta::core
