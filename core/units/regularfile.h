// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Reading a file that a case names (a pulse table) or that the user opens (a case file)
// without trusting it: only a regular file is read, never a device such as /dev/zero (an
// endless read), /dev/stdin or a FIFO (an open or read that blocks), and never more than a
// stated number of bytes, so a hostile or mistaken path cannot hang or exhaust the program.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trajecta::core {

/// Largest case file read: 16 MiB. The bundled examples are 2 to 4 kB; the largest
/// sensible case (inline pulse tables of several recorders) stays well under 1 MiB.
inline constexpr std::size_t kMaxCaseFileBytes = std::size_t{16} * 1024 * 1024;
/// Largest pulse table read: 16 MiB (a CDR table is a few hundred rows, a few kB).
inline constexpr std::size_t kMaxPulseFileBytes = std::size_t{16} * 1024 * 1024;

/// A file that cannot be read; the message says why ("cannot open the file: No such file or
/// directory", "not a regular file (a character device)", "larger than 16 MiB ..."), without
/// the path, which the caller names in its own way.
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The whole content of the regular file at `path` (symbolic links followed). Throws
/// FileReadError when the path does not exist or cannot be opened, names a device, FIFO,
/// socket or folder, or holds more than `maxBytes` bytes; `what` names the kind of file in
/// the size message ("case file"). The file is opened without blocking and checked again
/// after opening (it may have been replaced in between), then read once, at most
/// `maxBytes` + 1 bytes.
std::string readRegularFile(const std::filesystem::path& path, std::size_t maxBytes,
                            std::string_view what);

/// "16 MiB", "512 KiB", "100 bytes": a limit as the messages print it.
std::string byteSizeText(std::size_t bytes);

} // namespace trajecta::core
