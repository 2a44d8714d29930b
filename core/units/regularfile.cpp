// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "units/regularfile.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace trajecta::core {

namespace {

std::string kindOf(std::filesystem::file_type type)
{
    using std::filesystem::file_type;
    switch (type) {
    case file_type::directory:
        return "a folder";
    case file_type::character:
        return "a character device";
    case file_type::block:
        return "a block device";
    case file_type::fifo:
        return "a FIFO";
    case file_type::socket:
        return "a socket";
    default:
        return "not a plain file";
    }
}

std::string kindOf(mode_t mode)
{
    using std::filesystem::file_type;
    if (S_ISDIR(mode))
        return kindOf(file_type::directory);
    if (S_ISCHR(mode))
        return kindOf(file_type::character);
    if (S_ISBLK(mode))
        return kindOf(file_type::block);
    if (S_ISFIFO(mode))
        return kindOf(file_type::fifo);
    if (S_ISSOCK(mode))
        return kindOf(file_type::socket);
    return kindOf(file_type::unknown);
}

[[noreturn]] void notRegular(const std::string& kind)
{
    throw FileReadError("not a regular file (" + kind + ")");
}

[[noreturn]] void tooLarge(std::size_t maxBytes, std::string_view what)
{
    throw FileReadError("the file is larger than " + byteSizeText(maxBytes) + ", the largest " +
                        std::string(what) + " read");
}

/// Closes the descriptor on every path out of readRegularFile.
class Descriptor {
public:
    explicit Descriptor(int fd) : m_fd(fd) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    int get() const { return m_fd; }

private:
    int m_fd;
};

} // namespace

std::string byteSizeText(std::size_t bytes)
{
    constexpr std::size_t kKiB = 1024, kMiB = 1024 * 1024;
    if (bytes >= kMiB && bytes % kMiB == 0)
        return std::to_string(bytes / kMiB) + " MiB";
    if (bytes >= kKiB && bytes % kKiB == 0)
        return std::to_string(bytes / kKiB) + " KiB";
    return std::to_string(bytes) + " bytes";
}

std::string readRegularFile(const std::filesystem::path& path, std::size_t maxBytes,
                            std::string_view what)
{
    // The type first, following symbolic links: opening a FIFO for reading would block
    // until a writer appears, and a device may never end.
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec)
        throw FileReadError("cannot open the file: " + ec.message());
    if (!std::filesystem::is_regular_file(status))
        notRegular(kindOf(status.type()));
    // O_NONBLOCK: should the path have become a FIFO since, the open returns at once, and
    // fstat below refuses it. O_NOCTTY: a terminal never becomes the controlling one.
    const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    if (fd.get() < 0)
        throw FileReadError(std::string("cannot open the file: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0)
        throw FileReadError(std::string("cannot read the file: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode))
        notRegular(kindOf(st.st_mode));
    if (st.st_size < 0 || static_cast<std::uintmax_t>(st.st_size) > maxBytes)
        tooLarge(maxBytes, what);
    // One byte more than the limit tells a file that grew since fstat from one that fits.
    std::string text(static_cast<std::size_t>(st.st_size) + 1, '\0');
    std::size_t got = 0;
    while (got < maxBytes + 1) {
        if (got == text.size())
            text.resize(std::min(maxBytes + 1, 2 * text.size()));
        const ssize_t n = ::read(fd.get(), text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw FileReadError(std::string("cannot read the file: ") + std::strerror(errno));
        if (n == 0)
            break;
        got += static_cast<std::size_t>(n);
    }
    if (got > maxBytes)
        tooLarge(maxBytes, what);
    text.resize(got);
    return text;
}

} // namespace trajecta::core
