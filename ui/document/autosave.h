// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Autosave and crash recovery of the open case. While the case has unsaved changes, its
// state is written every N seconds (settings::autosaveIntervalSeconds, 0 = off) to
// QStandardPaths::AppDataLocation/autosave/: the case as JSON, the file it belongs to, that
// file's stamp, the modified flag and the display unit system (which the case text holds).
// Each running window holds a lock beside its recovery file; a recovery file whose lock no
// running process holds is the work of a session that crashed or was killed, and is
// offered at the next start. A clean save, a discard (New, Open, Revert, or closing without
// saving) or a clean quit removes the window's recovery file.

#include "document/filesafety.h"

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>

#include <memory>

class QLockFile;
class QTimer;

namespace trajecta::ui {

class CaseDocument;

/// Work left behind by a session that did not end cleanly.
struct RecoveryFile {
    QString path;     ///< the recovery file itself
    QString casePath; ///< the case file the work belongs to; empty for an untitled case
    QString name;     ///< the case's display name at the time
    QDateTime saved;  ///< when it was autosaved (local time)
};

class Autosave : public QObject {
    Q_OBJECT
public:
    /// Watches `doc`; the interval comes from the settings.
    explicit Autosave(CaseDocument* doc, QObject* parent = nullptr);
    /// A clean end: the recovery file and its lock are removed.
    ~Autosave() override;

    /// Seconds between autosaves; 0 switches autosave off (and removes the recovery file).
    void setIntervalSeconds(int seconds);
    int intervalSeconds() const { return m_seconds; }

    /// Writes the recovery file now when the case has unsaved changes not yet written, and
    /// removes it when there are none. False (and `error`) when it could not be written.
    bool autosaveNow(QString* error = nullptr);
    /// This window's recovery file (it exists only while there is unsaved work).
    QString recoveryPath() const { return m_file; }

    /// The folder of the recovery files.
    static QString directory();
    /// The recovery files of sessions that are no longer running, newest first.
    static QList<RecoveryFile> orphans();
    /// Puts the work of `file` into `doc` exactly as it was (case, file, modified flag,
    /// units); the recovery file stays until the work is saved again or discarded.
    static bool restore(const RecoveryFile& file, CaseDocument* doc, QString* error);
    /// Deletes a recovery file and its lock.
    static void discard(const RecoveryFile& file);

signals:
    /// A recovery file was written (path) — for the status bar and the tests.
    void autosaved(const QString& path);
    /// A recovery file could not be written.
    void autosaveFailed(const QString& error);

private:
    void onTimer();
    void removeRecovery();
    bool ensureLock(QString* error);

    CaseDocument* m_doc;
    QTimer* m_timer;
    int m_seconds = 0;
    QString m_file;
    std::unique_ptr<QLockFile> m_lock;
    /// Revision and unit system last written, so that an unchanged case is not rewritten.
    quint64 m_writtenRevision = 0;
    int m_writtenUnits = -1;
};

} // namespace trajecta::ui
