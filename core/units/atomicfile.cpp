// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "units/atomicfile.h"

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace trajecta::core {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int error)
{
    throw FileWriteError(path.string() + ": cannot write: " + std::strerror(error));
}

std::filesystem::path folderOf(const std::filesystem::path& path)
{
    const std::filesystem::path folder = path.parent_path();
    return folder.empty() ? std::filesystem::path(".") : folder;
}

// The permissions a new file gets from open(2) with mode 0666.
mode_t newFileMode()
{
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

void writeAllOrFail(int fd, std::string_view data, const std::filesystem::path& path)
{
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail(path, errno);
        }
        if (n == 0)
            fail(path, ENOSPC);
        data.remove_prefix(static_cast<std::size_t>(n));
    }
}

// A device or FIFO at `path` (not a regular file, not a folder): written in place.
void writeInPlace(const std::filesystem::path& path, std::string_view data)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
        fail(path, errno);
    try {
        writeAllOrFail(fd, data, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0)
        fail(path, errno);
}

// Removes the temporary file on every path out, unless it was renamed.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::filesystem::path& target)
    {
        std::string name = (folderOf(target) / ("." + target.filename().string())).string();
        name += ".XXXXXX";
        m_name.assign(name.begin(), name.end());
        m_name.push_back('\0');
        m_fd = ::mkostemp(m_name.data(), O_CLOEXEC);
        if (m_fd < 0)
            fail(target, errno);
    }
    ~TemporaryFile()
    {
        if (m_fd >= 0)
            ::close(m_fd);
        if (!m_renamed)
            ::unlink(m_name.data());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    int fd() const { return m_fd; }
    const char* name() const { return m_name.data(); }
    /// Closes the descriptor; false (errno set) when the close reports a write error.
    bool close()
    {
        const int fd = m_fd;
        m_fd = -1;
        return ::close(fd) == 0;
    }
    void renamed() { m_renamed = true; }

private:
    std::vector<char> m_name;
    int m_fd = -1;
    bool m_renamed = false;
};

} // namespace

void checkWritableFolder(const std::filesystem::path& path)
{
    const std::filesystem::path folder = folderOf(path);
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0)
        fail(path, errno);
    if (!S_ISDIR(st.st_mode))
        fail(path, ENOTDIR);
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        fail(path, errno);
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view data)
{
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode))
        fail(path, EISDIR);
    if (exists && !S_ISREG(st.st_mode)) {
        writeInPlace(path, data);
        return;
    }
    TemporaryFile tmp(path);
    writeAllOrFail(tmp.fd(), data, path);
    // fsync before the rename: otherwise a power cut can leave the new name on an empty file.
    if (::fchmod(tmp.fd(), exists ? (st.st_mode & 07777) : newFileMode()) != 0 ||
        ::fsync(tmp.fd()) != 0 || !tmp.close())
        fail(path, errno);
    if (::rename(tmp.name(), path.c_str()) != 0)
        fail(path, errno);
    tmp.renamed();
    // The rename itself is durable once the folder is synced; a folder that cannot be opened
    // for that (unusual permissions) still has the complete new file.
    const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void writeAll(int fd, std::string_view data, std::string_view what)
{
    writeAllOrFail(fd, data, std::filesystem::path(std::string(what)));
}

} // namespace trajecta::core
