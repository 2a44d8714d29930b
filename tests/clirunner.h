// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Runs the built trajecta-cli as a user would, for the tests of the command line. The test
// target defines TRAJECTA_CLI_PATH (the executable, from $<TARGET_FILE:trajecta-cli>).
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

#include <functional>

namespace trajecta::testing {

/// What one run of the command line left: its exit status and both output streams.
struct CliRun {
    int exitCode = -1; ///< -1 when the process did not finish normally within a minute
    QByteArray out, err;
};

/// How to start it, beyond the arguments and the environment.
struct CliSetup {
    QString workingDirectory;   ///< empty: the test's own
    QString standardOutputFile; ///< empty: read into CliRun::out; "/dev/full" to fail writes
    /// Run in the child before exec (resource limits: a file-size limit as a full disk).
    std::function<void()> childModifier;
};

/// Runs trajecta-cli with `args` in `env` and waits for it (at most a minute).
inline CliRun runCli(const QStringList& args,
                     const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
                     const CliSetup& setup = {})
{
    QProcess p;
    p.setProcessEnvironment(env);
    if (!setup.workingDirectory.isEmpty())
        p.setWorkingDirectory(setup.workingDirectory);
    if (!setup.standardOutputFile.isEmpty())
        p.setStandardOutputFile(setup.standardOutputFile);
    if (setup.childModifier)
        p.setChildProcessModifier(setup.childModifier);
    p.start(QStringLiteral(TRAJECTA_CLI_PATH), args);
    CliRun r;
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace trajecta::testing
