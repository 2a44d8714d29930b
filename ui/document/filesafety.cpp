// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/filesafety.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <cerrno>
#include <cstring>

namespace trajecta::ui {

namespace {

/// The translation context of this file's messages: lupdate files FileSafety::tr() under
/// "FileSafety", the context looked up (a free tr() would go under the namespace).
struct FileSafety {
    Q_DECLARE_TR_FUNCTIONS(FileSafety)
};

} // namespace

DiskStamp diskStamp(const QString& path)
{
    DiskStamp s;
    const QFileInfo info(path);
    if (!info.isFile())
        return s;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return s;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&f))
        return s;
    s.exists = true;
    s.size = info.size();
    s.modified = info.lastModified();
    s.sha256 = hash.result();
    return s;
}

DiskStamp diskStamp(const QString& path, const QByteArray& contents)
{
    DiskStamp s;
    const QFileInfo info(path);
    s.exists = info.isFile();
    s.size = contents.size();
    s.modified = info.lastModified();
    s.sha256 = QCryptographicHash::hash(contents, QCryptographicHash::Sha256);
    return s;
}

bool changedSince(const QString& path, const DiskStamp& known)
{
    if (!known.exists)
        return false;
    const QFileInfo info(path);
    if (!info.isFile())
        return true;
    // Size and time first, so that an unchanged file is not read again.
    if (info.size() == known.size && info.lastModified() == known.modified)
        return false;
    return diskStamp(path).sha256 != known.sha256;
}

bool writeFileAtomically(const QString& path, const QByteArray& contents, QString* error)
{
    QSaveFile f(path);
    auto fail = [&](const QString& reason) {
        f.cancelWriting();
        if (error)
            *error =
                FileSafety::tr("Could not write %1: %2. The previous file, if any, is unchanged.")
                    .arg(path, reason);
        return false;
    };
    // Unbuffered, so that a short write (a full disk) is seen here: with Qt's write buffer a
    // short write at flush time is not reported, and commit() would put a truncated file in
    // place of the previous one (seen with Qt 6.4 and a file-size limit).
    if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return fail(f.errorString());
    errno = 0;
    const qint64 written = f.write(contents);
    const int writeErrno = errno;
    if (written != contents.size())
        return fail(writeErrno != 0 ? QString::fromLocal8Bit(std::strerror(writeErrno))
                                    : f.errorString());
    // commit() syncs to disk and renames; an error there leaves the previous file too.
    if (!f.commit()) {
        if (error)
            *error =
                FileSafety::tr("Could not write %1: %2. The previous file, if any, is unchanged.")
                    .arg(path, f.errorString());
        return false;
    }
    return true;
}

QString backupPath(const QString& path)
{
    return path + QLatin1Char('~');
}

bool keepBackup(const QString& path, QString* error)
{
    if (!QFileInfo(path).isFile())
        return true;
    QFile old(path);
    if (!old.open(QIODevice::ReadOnly)) {
        if (error)
            *error = FileSafety::tr("Could not read %1 to keep it as %2: %3")
                         .arg(path, backupPath(path), old.errorString());
        return false;
    }
    const QByteArray contents = old.readAll();
    QString reason;
    if (!writeFileAtomically(backupPath(path), contents, &reason)) {
        if (error)
            *error =
                FileSafety::tr("Could not keep the previous version of %1: %2").arg(path, reason);
        return false;
    }
    return true;
}

} // namespace trajecta::ui
