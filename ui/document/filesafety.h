// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Writing files so that no work is ever lost: every file the desktop application writes
// goes to a temporary file in the same folder that replaces the target only once it is
// complete and on disk (QSaveFile), so a full disk, a crash or a power cut leaves the
// previous file as it was. Before a case is overwritten its previous version is kept
// beside it as NAME.trajecta.json~. The stamp of a file (size, time, content hash) tells
// whether someone else changed it since it was opened or last saved.

#include <QByteArray>
#include <QDateTime>
#include <QString>

namespace trajecta::ui {

/// What a file looked like when it was read or written.
struct DiskStamp {
    bool exists = false;
    qint64 size = 0;
    QDateTime modified;
    QByteArray sha256;
};

/// The stamp of the file at `path` now (exists false when there is no regular file there).
DiskStamp diskStamp(const QString& path);
/// The stamp of `contents` as just written to `path` (no second read of a large file).
DiskStamp diskStamp(const QString& path, const QByteArray& contents);
/// True when the file at `path` is no longer what `known` describes: it was deleted, or its
/// contents differ. A new modification time with the same contents (a `touch`, a copy of
/// the same bytes) is no change.
bool changedSince(const QString& path, const DiskStamp& known);

/// Replaces `path` with `contents` atomically. On failure the previous file is untouched
/// and `error` names the file and the reason (for example "No space left on device").
bool writeFileAtomically(const QString& path, const QByteArray& contents, QString* error);

/// The backup name of a case file: `path` + "~".
QString backupPath(const QString& path);
/// Copies the file at `path`, when there is one, to backupPath(path) (atomically, so an
/// earlier backup survives a failure). True when there was nothing to keep.
bool keepBackup(const QString& path, QString* error);

} // namespace trajecta::ui
