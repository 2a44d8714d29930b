// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The bundled examples and temporary case files, for the tests that read or write them. The
// test target defines TRAJECTA_EXAMPLES_DIR (resources/examples of the source tree).
#pragma once

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <string>

namespace trajecta::testing {

/// The path of a bundled example.
inline QString example(const char* name)
{
    return QStringLiteral(TRAJECTA_EXAMPLES_DIR "/") + QLatin1String(name);
}

/// A bundled example as JSON (an empty object when it cannot be read, so that the test's
/// own checks fail with a message instead of an exception).
inline nlohmann::json exampleJson(const char* name)
{
    QFile f(example(name));
    if (!f.open(QIODevice::ReadOnly))
        return nlohmann::json::object();
    return nlohmann::json::parse(f.readAll().toStdString());
}

/// Writes `text` as `name` into `dir` and returns its path (empty when it cannot be written).
inline QString writeFile(const QTemporaryDir& dir, const QString& name, const std::string& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) ||
        f.write(QByteArray::fromStdString(text)) != qint64(text.size()))
        return {};
    return path;
}

} // namespace trajecta::testing
