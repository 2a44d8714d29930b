// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/pulsefiles.h"

#include "document/filesafety.h"
#include "units/regularfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace trajecta::ui {

namespace {

/// The translation context of this file's messages (see filesafety.cpp).
struct PulseFiles {
    Q_DECLARE_TR_FUNCTIONS(PulseFiles)
};

/// The bytes of a pulse table, read as the case reader reads it; false and `error` when the
/// file is gone, not a regular file or too large.
bool readTable(const QString& path, QByteArray* bytes, QString* error)
{
    try {
        *bytes = QByteArray::fromStdString(
            core::readRegularFile(path.toStdString(), core::kMaxPulseFileBytes, "pulse table"));
        return true;
    } catch (const core::FileReadError& e) {
        if (error)
            *error = PulseFiles::tr("Could not copy the pulse table %1 next to the case: %2")
                         .arg(QDir::toNativeSeparators(path), QString::fromStdString(e.what()));
        return false;
    }
}

} // namespace

QStringList relativePulseFiles(const core::Case& c)
{
    QStringList out;
    if (!c.edr)
        return out;
    for (const core::EdrCaseRecorder& r : c.edr->recorders) {
        if (!r.pulseSource || !r.pulseSource->file)
            continue;
        const QString name = QString::fromStdString(*r.pulseSource->file);
        if (QDir::isRelativePath(name) && !out.contains(name))
            out << name;
    }
    return out;
}

bool carryPulseFiles(const core::Case& c, const QString& to, QString* error)
{
    const QDir from(c.baseDir.empty() ? QDir::currentPath()
                                      : QString::fromStdString(c.baseDir.string()));
    const QDir target(to);
    if (from.canonicalPath() == target.canonicalPath())
        return true;
    for (const QString& name : relativePulseFiles(c)) {
        QByteArray bytes;
        if (!readTable(from.filePath(name), &bytes, error))
            return false;
        const QString dest = QDir::cleanPath(target.filePath(name));
        if (QFileInfo::exists(dest)) {
            QByteArray there;
            if (readTable(dest, &there, nullptr) && there == bytes)
                continue;
            if (error)
                *error =
                    PulseFiles::tr("%1 already holds a different pulse table %2: the case "
                                   "names its table %3 by that name. Save the case in "
                                   "another folder.")
                        .arg(QDir::toNativeSeparators(to), QDir::toNativeSeparators(dest), name);
            return false;
        }
        // A name that leads out of the folder would write elsewhere on the disk.
        if (!dest.startsWith(QDir::cleanPath(target.absolutePath()) + QLatin1Char('/'))) {
            if (error)
                *error = PulseFiles::tr("The pulse table %1 lies outside the case's folder: "
                                        "copy it into the new folder yourself, or name it by "
                                        "its absolute path.")
                             .arg(name);
            return false;
        }
        if (!QDir().mkpath(QFileInfo(dest).absolutePath()) ||
            !writeFileAtomically(dest, bytes, error))
            return false;
    }
    return true;
}

QString extractExample(const QString& name, QString* error)
{
    const QDir bundled(QStringLiteral(":/examples"));
    if (!bundled.exists(name)) {
        if (error)
            *error = PulseFiles::tr("There is no bundled example %1.").arg(name);
        return {};
    }
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::CacheLocation) +
                           QStringLiteral("/examples");
    if (!QDir().mkpath(folder)) {
        if (error)
            *error = PulseFiles::tr("Could not create the folder %1 for the bundled example.")
                         .arg(QDir::toNativeSeparators(folder));
        return {};
    }
    // The case and every table bundled beside it (the pulse tables; no example names a
    // table elsewhere), each written whole, so a half-written copy is never read.
    QStringList files = bundled.entryList({QStringLiteral("*.csv")}, QDir::Files, QDir::Name);
    files.prepend(name);
    for (const QString& file : files) {
        QFile f(bundled.filePath(file));
        if (!f.open(QIODevice::ReadOnly)) {
            if (error)
                *error = PulseFiles::tr("There is no bundled example %1.").arg(file);
            return {};
        }
        if (!writeFileAtomically(folder + QLatin1Char('/') + file, f.readAll(), error))
            return {};
    }
    return folder + QLatin1Char('/') + name;
}

} // namespace trajecta::ui
