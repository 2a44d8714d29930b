// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/autosave.h"

#include "casefile/casefile.h"
#include "document/casedocument.h"
#include "document/settings.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUuid>

#include <algorithm>

namespace trajecta::ui {

namespace {

constexpr auto kFormat = "trajecta-recovery";
constexpr int kVersion = 1;

QString lockPathOf(const QString& recoveryPath)
{
    QString p = recoveryPath;
    p.chop(int(qstrlen(".json")));
    return p + QStringLiteral(".lock");
}

QJsonObject stampToJson(const DiskStamp& s)
{
    QJsonObject o;
    o[QStringLiteral("exists")] = s.exists;
    o[QStringLiteral("size")] = QString::number(s.size);
    o[QStringLiteral("modified")] = QString::number(s.modified.toMSecsSinceEpoch());
    o[QStringLiteral("sha256")] = QString::fromLatin1(s.sha256.toHex());
    return o;
}

DiskStamp stampFromJson(const QJsonObject& o)
{
    DiskStamp s;
    s.exists = o.value(QStringLiteral("exists")).toBool();
    s.size = o.value(QStringLiteral("size")).toString().toLongLong();
    s.modified =
        QDateTime::fromMSecsSinceEpoch(o.value(QStringLiteral("modified")).toString().toLongLong());
    s.sha256 = QByteArray::fromHex(o.value(QStringLiteral("sha256")).toString().toLatin1());
    return s;
}

/// The recovery file's object, or an empty one when it is not a recovery file of ours.
QJsonObject readRecovery(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(kFormat) ||
        o.value(QStringLiteral("version")).toInt() != kVersion ||
        !o.value(QStringLiteral("case")).isString())
        return {};
    return o;
}

} // namespace

Autosave::Autosave(CaseDocument* doc, QObject* parent)
    : QObject(parent), m_doc(doc), m_timer(new QTimer(this))
{
    m_file = QDir(directory())
                 .filePath(QStringLiteral("session-%1.json")
                               .arg(QUuid::createUuid().toString(QUuid::WithoutBraces)));
    connect(m_timer, &QTimer::timeout, this, &Autosave::onTimer);
    // Saved, reverted, a new or another case opened, or every edit undone: nothing to
    // recover any more.
    connect(m_doc, &CaseDocument::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            removeRecovery();
    });
    setIntervalSeconds(settings::autosaveIntervalSeconds.get());
}

Autosave::~Autosave()
{
    removeRecovery();
    m_lock.reset();
}

void Autosave::setIntervalSeconds(int seconds)
{
    m_seconds = std::max(0, seconds);
    m_timer->stop();
    if (m_seconds == 0) {
        removeRecovery();
        return;
    }
    m_timer->start(m_seconds * 1000);
}

QString Autosave::directory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/autosave");
}

void Autosave::onTimer()
{
    QString error;
    if (!autosaveNow(&error))
        emit autosaveFailed(error);
}

bool Autosave::ensureLock(QString* error)
{
    if (m_lock)
        return true;
    if (!QDir().mkpath(directory())) {
        if (error)
            *error = tr("Could not create the autosave folder %1.").arg(directory());
        return false;
    }
    auto lock = std::make_unique<QLockFile>(lockPathOf(m_file));
    // Only a lock whose process is gone is stale, however long this window stays open.
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0)) {
        if (error)
            *error = tr("Could not lock the autosave file %1.").arg(lockPathOf(m_file));
        return false;
    }
    m_lock = std::move(lock);
    return true;
}

bool Autosave::autosaveNow(QString* error)
{
    if (!m_doc->isModified()) {
        removeRecovery();
        return true;
    }
    const int units = static_cast<int>(m_doc->unitSystem());
    if (m_writtenRevision == m_doc->revision() && m_writtenUnits == units &&
        QFileInfo::exists(m_file))
        return true;
    QJsonObject o;
    try {
        o[QStringLiteral("case")] = QString::fromStdString(core::writeCase(m_doc->caseData()));
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    o[QStringLiteral("format")] = QLatin1String(kFormat);
    o[QStringLiteral("version")] = kVersion;
    o[QStringLiteral("path")] = m_doc->filePath();
    // The folder the case's pulse tables are read from: for an untitled case (a bundled
    // example's copy) it is not the folder of `path`.
    o[QStringLiteral("folder")] = QString::fromStdString(m_doc->caseData().baseDir.string());
    o[QStringLiteral("name")] = m_doc->displayName();
    o[QStringLiteral("modified")] = m_doc->isModified();
    o[QStringLiteral("units")] = QString::fromStdString(core::unitSystemName(m_doc->unitSystem()));
    o[QStringLiteral("saved")] = QDateTime::currentDateTime().toString(Qt::ISODateWithMs);
    o[QStringLiteral("stamp")] = stampToJson(m_doc->diskStampAtLoad());
    if (!ensureLock(error) ||
        !writeFileAtomically(m_file, QJsonDocument(o).toJson(QJsonDocument::Indented), error))
        return false;
    m_writtenRevision = m_doc->revision();
    m_writtenUnits = units;
    emit autosaved(m_file);
    return true;
}

void Autosave::removeRecovery()
{
    m_writtenRevision = 0;
    m_writtenUnits = -1;
    QFile::remove(m_file);
}

QList<RecoveryFile> Autosave::orphans()
{
    QList<RecoveryFile> out;
    const QDir dir(directory());
    for (const QFileInfo& info :
         dir.entryInfoList({QStringLiteral("session-*.json")}, QDir::Files)) {
        // A lock that nobody holds any more (its process is gone) can be taken: the
        // session crashed or was killed. A running window keeps its lock.
        QLockFile lock(lockPathOf(info.absoluteFilePath()));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;
        const QJsonObject o = readRecovery(info.absoluteFilePath());
        if (o.isEmpty())
            continue;
        RecoveryFile r;
        r.path = info.absoluteFilePath();
        r.casePath = o.value(QStringLiteral("path")).toString();
        r.name = o.value(QStringLiteral("name")).toString();
        r.saved =
            QDateTime::fromString(o.value(QStringLiteral("saved")).toString(), Qt::ISODateWithMs);
        out << r;
    }
    std::sort(out.begin(), out.end(),
              [](const RecoveryFile& a, const RecoveryFile& b) { return a.saved > b.saved; });
    return out;
}

bool Autosave::restore(const RecoveryFile& file, CaseDocument* doc, QString* error)
{
    const QJsonObject o = readRecovery(file.path);
    if (o.isEmpty()) {
        if (error)
            *error = tr("%1 is not a readable recovery file.").arg(file.path);
        return false;
    }
    if (!doc->restoreRecovered(o.value(QStringLiteral("case")).toString().toUtf8(),
                               o.value(QStringLiteral("path")).toString(),
                               o.value(QStringLiteral("folder")).toString(),
                               stampFromJson(o.value(QStringLiteral("stamp")).toObject()),
                               o.value(QStringLiteral("modified")).toBool(), error))
        return false;
    try {
        doc->setUnitSystem(
            core::parseUnitSystem(o.value(QStringLiteral("units")).toString().toStdString()));
    } catch (const std::exception&) {
        // The case text holds the unit system too; an unknown name here changes nothing.
    }
    return true;
}

void Autosave::discard(const RecoveryFile& file)
{
    QFile::remove(file.path);
    QFile::remove(lockPathOf(file.path));
}

} // namespace trajecta::ui
