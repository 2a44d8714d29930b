// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "reporthandover.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#ifndef TRAJECTA_INSTALL_BINDIR
#error "TRAJECTA_INSTALL_BINDIR: the install bin folder, set in app/CMakeLists.txt"
#endif

namespace trajecta::cli {

namespace {

constexpr const char* kReportProgram = "trajecta-report";

std::vector<std::filesystem::path> reportCandidates()
{
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec)
        paths.push_back(self.parent_path() / kReportProgram);
    const std::filesystem::path installed =
        std::filesystem::path(TRAJECTA_INSTALL_BINDIR) / kReportProgram;
    if (paths.empty() || paths.front() != installed)
        paths.push_back(installed);
    return paths;
}

} // namespace

int handOverToReport(const std::vector<std::string>& args)
{
    // argv[0] "trajecta-cli" tells trajecta-report to speak as this command does
    // ("trajecta-cli: ...", "see trajecta-cli help report").
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>("trajecta-cli"));
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::string looked;
    for (const std::filesystem::path& p : reportCandidates()) {
        if (::access(p.c_str(), X_OK) != 0) {
            looked += (looked.empty() ? "" : ", ") + p.parent_path().string();
            continue;
        }
        ::execv(p.c_str(), argv.data());
        std::cerr << "trajecta-cli: cannot start " << p.string() << ": " << std::strerror(errno)
                  << '\n';
        return 1;
    }
    std::cerr << "trajecta-cli report needs the trajecta package (the desktop application), "
                 "which installs trajecta-report; it is not in "
              << looked << '\n';
    return 1;
}

} // namespace trajecta::cli
