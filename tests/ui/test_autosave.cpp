// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The desktop application never loses work: atomic saves with a backup, a write error that
// leaves the old file, the changed-on-disk prompt, autosave and recovery, and the kill tests
// (SIGKILL during a save; SIGKILL after an autosave, then a restart).

#include "document/autosave.h"
#include "document/casedocument.h"
#include "document/filesafety.h"
#include "mainwindow.h"
#include "panels/tableactions.h"
#include "report/reportwriter.h"

#include "testfiles.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <csignal>
#include <sys/resource.h>

using namespace trajecta;

using trajecta::testing::example;

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeRaw(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

/// Clicks the button `button` of the first visible top-level widget named `box`, as soon as
/// it shows; records that it showed.
struct BoxAnswer {
    QString box, button;
    bool seen = false;
    QTimer timer;
    BoxAnswer(const QString& b, const QString& which) : box(b), button(which)
    {
        QObject::connect(&timer, &QTimer::timeout, [this] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (w->objectName() == box && w->isVisible())
                    if (auto* btn = w->findChild<QAbstractButton*>(button)) {
                        seen = true;
                        btn->click();
                    }
        });
        timer.start(20);
    }
};

QAction* findAction(QWidget* window, const QKeySequence& key)
{
    for (QAction* a : window->findChildren<QAction*>())
        if (a->shortcut() == key)
            return a;
    return nullptr;
}

} // namespace

class TestAutosave : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void saveKeepsThePreviousVersion();
    void writeErrorLeavesTheOldFile();
    void exportsOnAFullDiskLeaveTheOldFile();
    void changedOnDiskIsNoticed();
    void changedOnDiskPromptAppears();
    void autosaveRoundTrip();
    void untitledExampleCopyRecovers();
    void recoveryFilesGoAfterSaveAndDiscard();
    void killDuringSave();
    void killAfterAutosaveRecovers();

private:
    QTemporaryDir m_home;
    QString m_dir; ///< a fresh folder per test
    QString m_helper;
};

void TestAutosave::initTestCase()
{
    QVERIFY(m_home.isValid());
    // Settings and recovery files of this test only (also for the helper processes).
    qputenv("XDG_DATA_HOME", m_home.filePath(QStringLiteral("data")).toLocal8Bit());
    qputenv("XDG_CONFIG_HOME", m_home.filePath(QStringLiteral("config")).toLocal8Bit());
    QApplication::setApplicationName(QStringLiteral("Trajecta"));
    QApplication::setOrganizationName(QStringLiteral("Trajecta"));
    QVERIFY(ui::Autosave::directory().startsWith(m_home.path()));
    m_helper = QStringLiteral(TRAJECTA_AUTOSAVE_HELPER);
    QVERIFY(QFileInfo(m_helper).isExecutable());
}

void TestAutosave::init()
{
    static int n = 0;
    m_dir = m_home.filePath(QStringLiteral("case%1").arg(++n));
    QVERIFY(QDir().mkpath(m_dir));
    QDir(ui::Autosave::directory()).removeRecursively();
}

void TestAutosave::saveKeepsThePreviousVersion()
{
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.open(example("arc-csi-2017-s8.trajecta.json"), &error), qPrintable(error));
    const QString path = QDir(m_dir).filePath(QStringLiteral("s8.trajecta.json"));
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QVERIFY(!QFileInfo::exists(ui::backupPath(path))); // nothing to keep the first time
    const QByteArray first = readAll(path);
    doc.setInputValue("mu", 0.77);
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QCOMPARE(readAll(path + QLatin1Char('~')), first);
    const QByteArray second = readAll(path);
    QVERIFY(second != first);
    QCOMPARE(second, QByteArray::fromStdString(core::writeCase(doc.caseData())));
    // Only the case and its backup: no temporary file is left behind.
    QCOMPARE(QDir(m_dir).entryList(QDir::Files | QDir::Hidden).size(), 2);
}

void TestAutosave::writeErrorLeavesTheOldFile()
{
    ui::CaseDocument doc;
    QString error;
    QVERIFY(doc.open(example("arc-csi-2017-s8.trajecta.json"), &error));
    const QString path = QDir(m_dir).filePath(QStringLiteral("full.trajecta.json"));
    QVERIFY(doc.save(path, &error));
    const QByteArray before = readAll(path);
    QVERIFY(before.size() > 1000);

    // A full disk, as the kernel reports a file-size limit: every write past 512 bytes fails
    // (EFBIG; SIGXFSZ ignored so that the write returns the error).
    struct rlimit old {};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 512;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    doc.setInputValue("mu", 0.66);
    error.clear();
    const bool saved = doc.save(path, &error);
    QString direct;
    const bool written = ui::writeFileAtomically(path, QByteArray(4096, 'x'), &direct);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);

    QVERIFY(!saved);
    QVERIFY(doc.isModified());
    QVERIFY2(error.contains(path), qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("too large"), Qt::CaseInsensitive), qPrintable(error));
    QVERIFY(!written);
    QVERIFY2(direct.contains(path) && direct.contains(QLatin1String("unchanged")),
             qPrintable(direct));
    QCOMPARE(readAll(path), before);
    QStringList files = QDir(m_dir).entryList(QDir::Files | QDir::Hidden);
    files.removeAll(QStringLiteral("full.trajecta.json"));
    files.removeAll(QStringLiteral("full.trajecta.json~"));
    QVERIFY2(files.isEmpty(), qPrintable(files.join(QLatin1Char(' '))));
    // Once there is room again, the save goes through.
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QVERIFY(!doc.isModified());
}

void TestAutosave::exportsOnAFullDiskLeaveTheOldFile()
{
    // The GUI's other written files (the report PDF, a results table's CSV) go through the
    // same atomic writer: on a full disk the previous file stays as it was.
    ui::CaseDocument doc;
    QString error;
    QVERIFY(doc.open(example("arc-csi-2017-s8.trajecta.json"), &error));
    ui::ReportOptions options;
    options.caseFileName = QStringLiteral("arc-csi-2017-s8.trajecta.json");
    options.run.samples = 200;
    const QString pdf = QDir(m_dir).filePath(QStringLiteral("report.pdf"));
    QVERIFY2(ui::ReportWriter(doc.caseData(), options).writePdf(pdf, &error), qPrintable(error));
    const QByteArray pdfBefore = readAll(pdf);
    QVERIFY(pdfBefore.startsWith("%PDF"));

    QTableWidget table(40, 3);
    for (int r = 0; r < table.rowCount(); ++r)
        for (int c = 0; c < table.columnCount(); ++c)
            table.setItem(r, c, new QTableWidgetItem(QStringLiteral("cell %1,%2").arg(r).arg(c)));
    const QString csv = QDir(m_dir).filePath(QStringLiteral("table.csv"));
    QVERIFY2(ui::exportTableCsv(&table, csv, &error), qPrintable(error));
    const QByteArray csvBefore = readAll(csv);
    QVERIFY(csvBefore.size() > 512);
    table.item(0, 0)->setText(QStringLiteral("changed"));

    struct rlimit old {};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 512;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    QString pdfError;
    const bool pdfWritten = ui::ReportWriter(doc.caseData(), options).writePdf(pdf, &pdfError);
    QString csvError;
    const bool csvWritten = ui::exportTableCsv(&table, csv, &csvError);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);

    QVERIFY(!pdfWritten);
    QVERIFY2(pdfError.contains(pdf), qPrintable(pdfError));
    QCOMPARE(readAll(pdf), pdfBefore);
    QVERIFY(!csvWritten);
    QVERIFY2(csvError.contains(csv), qPrintable(csvError));
    QCOMPARE(readAll(csv), csvBefore);
    QStringList files = QDir(m_dir).entryList(QDir::Files | QDir::Hidden);
    files.removeAll(QStringLiteral("report.pdf"));
    files.removeAll(QStringLiteral("table.csv"));
    QVERIFY2(files.isEmpty(), qPrintable(files.join(QLatin1Char(' '))));
}

void TestAutosave::changedOnDiskIsNoticed()
{
    ui::CaseDocument doc;
    QString error;
    const QString path = QDir(m_dir).filePath(QStringLiteral("c.trajecta.json"));
    QVERIFY(QFile::copy(example("arc-csi-2017-s8.trajecta.json"), path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QVERIFY(doc.open(path, &error));
    QVERIFY(!doc.changedOnDisk());
    // A new time with the same bytes is no change.
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QVERIFY(
        f.setFileTime(QDateTime::currentDateTime().addSecs(5), QFileDevice::FileModificationTime));
    f.close();
    QVERIFY(!doc.changedOnDisk());
    const QByteArray original = readAll(path);
    writeRaw(path, QByteArray(original).replace("\"title\"", "\"title\" "));
    QVERIFY(doc.changedOnDisk());
    QVERIFY(doc.save(path, &error));
    QVERIFY(!doc.changedOnDisk());
    QFile::remove(path);
    QVERIFY(doc.changedOnDisk());
}

void TestAutosave::changedOnDiskPromptAppears()
{
    const QString path = QDir(m_dir).filePath(QStringLiteral("p.trajecta.json"));
    QVERIFY(QFile::copy(example("arc-csi-2017-s8.trajecta.json"), path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    ui::MainWindow window;
    QVERIFY(window.openFile(path, true));
    window.document()->setInputValue("mu", 0.71);
    const QByteArray theirs =
        readAll(path).replace("\"title\": \"", "\"title\": \"changed by someone else: ");
    writeRaw(path, theirs);
    QAction* save = findAction(&window, QKeySequence::Save);
    QVERIFY(save);

    {
        BoxAnswer cancel(QStringLiteral("ChangedOnDiskBox"), QStringLiteral("cancel"));
        save->trigger();
        QVERIFY(cancel.seen);
    }
    QCOMPARE(readAll(path), theirs);
    QVERIFY(window.document()->isModified());

    BoxAnswer overwrite(QStringLiteral("ChangedOnDiskBox"), QStringLiteral("overwrite"));
    save->trigger();
    QVERIFY(overwrite.seen);
    QVERIFY(!window.document()->isModified());
    QCOMPARE(readAll(path + QLatin1Char('~')), theirs);
    QCOMPARE(readAll(path),
             QByteArray::fromStdString(core::writeCase(window.document()->caseData())));
}

void TestAutosave::autosaveRoundTrip()
{
    ui::CaseDocument doc;
    QString error;
    const QString path = QDir(m_dir).filePath(QStringLiteral("r.trajecta.json"));
    QVERIFY(QFile::copy(example("arc-csi-2017-m6.trajecta.json"), path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QVERIFY(doc.open(path, &error));
    ui::Autosave autosave(&doc);
    QVERIFY(autosave.autosaveNow(&error));
    QVERIFY(!QFileInfo::exists(autosave.recoveryPath())); // nothing unsaved yet
    doc.setInputValue("fp", 0.58);
    doc.setUnitSystem(core::UnitSystem::Metric);
    QSignalSpy written(&autosave, &ui::Autosave::autosaved);
    QVERIFY2(autosave.autosaveNow(&error), qPrintable(error));
    QCOMPARE(written.size(), 1);
    QVERIFY(QFileInfo::exists(autosave.recoveryPath()));
    // A running session's file is not offered.
    QVERIFY(ui::Autosave::orphans().isEmpty());

    // The same file without a live lock is what a killed session leaves.
    const QString orphanPath =
        QDir(ui::Autosave::directory()).filePath(QStringLiteral("session-orphan.json"));
    QVERIFY(QFile::copy(autosave.recoveryPath(), orphanPath));
    const QList<ui::RecoveryFile> orphans = ui::Autosave::orphans();
    QCOMPARE(orphans.size(), 1);
    QCOMPARE(orphans[0].path, orphanPath);
    QCOMPARE(orphans[0].casePath, doc.filePath());

    ui::CaseDocument other;
    QVERIFY2(ui::Autosave::restore(orphans[0], &other, &error), qPrintable(error));
    QCOMPARE(core::writeCase(other.caseData()), core::writeCase(doc.caseData()));
    QCOMPARE(other.filePath(), doc.filePath());
    QVERIFY(other.isModified());
    QCOMPARE(other.unitSystem(), core::UnitSystem::Metric);
    QVERIFY(!other.changedOnDisk());
    // The recovered work still knows the file as it was opened: a later change is noticed.
    writeRaw(path, readAll(path) + "\n");
    QVERIFY(other.changedOnDisk());
    ui::Autosave::discard(orphans[0]);
    QVERIFY(ui::Autosave::orphans().isEmpty());
}

// An untitled copy of a bundled example with pulse tables (IPTM) reads them from the folder it
// was copied to, not from the folder of a case file it does not have: recovering it after a
// crash reads them from there too.
void TestAutosave::untitledExampleCopyRecovers()
{
    const QString folder = QDir(m_dir).filePath(QStringLiteral("examples"));
    QVERIFY(QDir().mkpath(folder));
    for (const char* name : {"iptm2018-test3.trajecta.json", "iptm2018-test3-edr-A.csv",
                             "iptm2018-test3-edr-C.csv"})
        QVERIFY(QFile::copy(example(name), QDir(folder).filePath(QLatin1String(name))));
    ui::CaseDocument doc;
    QString error;
    QVERIFY2(doc.openText(readAll(QDir(folder).filePath(
                              QStringLiteral("iptm2018-test3.trajecta.json"))),
                          QStringLiteral("iptm2018-test3.trajecta.json"), &error, folder),
             qPrintable(error));
    QVERIFY(doc.filePath().isEmpty());
    ui::CaseDocument::Details details = doc.details();
    details.notes = QStringLiteral("recovered after a crash");
    doc.setDetails(details);
    QVERIFY(doc.isModified());
    ui::Autosave autosave(&doc);
    QVERIFY2(autosave.autosaveNow(&error), qPrintable(error));
    const QString orphanPath =
        QDir(ui::Autosave::directory()).filePath(QStringLiteral("session-orphan.json"));
    QVERIFY(QFile::copy(autosave.recoveryPath(), orphanPath));
    const QList<ui::RecoveryFile> orphans = ui::Autosave::orphans();
    QCOMPARE(orphans.size(), 1);

    ui::CaseDocument other;
    QVERIFY2(ui::Autosave::restore(orphans[0], &other, &error), qPrintable(error));
    QCOMPARE(core::writeCase(other.caseData()), core::writeCase(doc.caseData()));
    QVERIFY(other.filePath().isEmpty());
    QVERIFY(other.isModified());
    QCOMPARE(other.details().notes, details.notes);
    ui::Autosave::discard(orphans[0]);
}

void TestAutosave::recoveryFilesGoAfterSaveAndDiscard()
{
    ui::CaseDocument doc;
    QString error;
    const QString path = QDir(m_dir).filePath(QStringLiteral("g.trajecta.json"));
    QVERIFY(doc.open(example("arc-csi-2017-s8.trajecta.json"), &error));
    ui::Autosave autosave(&doc);
    doc.setInputValue("mu", 0.72);
    QVERIFY(autosave.autosaveNow(&error));
    QVERIFY(QFileInfo::exists(autosave.recoveryPath()));
    QVERIFY(doc.save(path, &error)); // a clean save
    QVERIFY(!QFileInfo::exists(autosave.recoveryPath()));

    doc.setInputValue("mu", 0.73);
    QVERIFY(autosave.autosaveNow(&error));
    QVERIFY(QFileInfo::exists(autosave.recoveryPath()));
    doc.undoStack()->undo(); // back to the saved state
    QVERIFY(!QFileInfo::exists(autosave.recoveryPath()));

    doc.setInputValue("mu", 0.74);
    QVERIFY(autosave.autosaveNow(&error));
    doc.newCase(); // the edits discarded
    QVERIFY(!QFileInfo::exists(autosave.recoveryPath()));

    doc.setInputValue("mu", 0.75);
    QVERIFY(autosave.autosaveNow(&error));
    autosave.setIntervalSeconds(0); // autosave switched off
    QVERIFY(!QFileInfo::exists(autosave.recoveryPath()));

    // The timer writes on its own.
    autosave.setIntervalSeconds(1);
    QSignalSpy written(&autosave, &ui::Autosave::autosaved);
    QVERIFY(written.wait(3000));
    QVERIFY(QFileInfo::exists(autosave.recoveryPath()));
    const QString recovery = autosave.recoveryPath();
    {
        ui::Autosave* second = new ui::Autosave(&doc);
        delete second; // a clean end removes only its own file
    }
    QVERIFY(QFileInfo::exists(recovery));
}

void TestAutosave::killDuringSave()
{
    const QString path = QDir(m_dir).filePath(QStringLiteral("k.trajecta.json"));
    QVERIFY(QFile::copy(example("arc-csi-2017-s8.trajecta.json"), path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    auto* rng = QRandomGenerator::global();
    const int kills = 25;
    for (int i = 0; i < kills; ++i) {
        QProcess p;
        p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p.start(m_helper, {QStringLiteral("save-loop"), path});
        QVERIFY(p.waitForStarted());
        QVERIFY2(p.waitForReadyRead(30000), "the helper did not save");
        QVERIFY(p.readAll().startsWith("ready"));
        // At a random moment of the loop (each save takes a few milliseconds).
        QTest::qSleep(int(rng->bounded(1, 60)));
        p.kill(); // SIGKILL
        QVERIFY(p.waitForFinished());
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        for (const QString& f : {path, ui::backupPath(path)}) {
            try {
                const core::Case c = core::readCaseFile(f.toStdString());
                QVERIFY(c.pedestrian.has_value());
            } catch (const std::exception& e) {
                QFAIL(qPrintable(QStringLiteral("after kill %1, %2 is broken: %3")
                                     .arg(i)
                                     .arg(f, QString::fromUtf8(e.what()))));
            }
        }
    }
}

void TestAutosave::killAfterAutosaveRecovers()
{
    const QString path = QDir(m_dir).filePath(QStringLiteral("crash.trajecta.json"));
    QVERIFY(QFile::copy(example("arc-csi-2017-s8.trajecta.json"), path));
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    const QByteArray onDisk = readAll(path);
    const QString expected = QDir(m_dir).filePath(QStringLiteral("expected.json"));
    const QString recovered = QDir(m_dir).filePath(QStringLiteral("recovered.json"));

    QProcess session;
    session.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    session.start(m_helper, {QStringLiteral("edit"), path, expected});
    QVERIFY(session.waitForStarted());
    QByteArray out;
    while (!out.contains("autosaved") && session.waitForReadyRead(30000))
        out += session.readAll();
    QVERIFY2(out.contains("autosaved"), out.constData());
    session.kill(); // SIGKILL with unsaved edits
    QVERIFY(session.waitForFinished());
    QCOMPARE(readAll(path), onDisk); // the edits were never saved

    QProcess restart;
    restart.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    restart.start(m_helper, {QStringLiteral("recover"), recovered});
    QVERIFY(restart.waitForFinished(60000));
    QCOMPARE(restart.exitCode(), 0);

    QJsonObject want = QJsonDocument::fromJson(readAll(expected)).object();
    QJsonObject got = QJsonDocument::fromJson(readAll(recovered)).object();
    QVERIFY(!want.isEmpty() && !got.isEmpty());
    QVERIFY(got.value(QStringLiteral("recovered")).toBool());
    QVERIFY(want.value(QStringLiteral("modified")).toBool());
    for (const char* key : {"case", "path", "modified", "units"})
        QCOMPARE(got.value(QLatin1String(key)), want.value(QLatin1String(key)));
    QCOMPARE(got.value(QStringLiteral("units")).toString(), QStringLiteral("metric"));
    QVERIFY(got.value(QStringLiteral("case")).toString().contains(QLatin1String("0.615")));
    // After the recovery only the new session's file holds the work; a clean save removes it.
    QCOMPARE(got.value(QStringLiteral("filesAfterRecovery")).toInt(), 1);
    QVERIFY(got.value(QStringLiteral("saved")).toBool());
    QCOMPARE(got.value(QStringLiteral("filesAfterSave")).toInt(), 0);
    QCOMPARE(readAll(path).toStdString(),
             want.value(QStringLiteral("case")).toString().toStdString());
    QCOMPARE(readAll(path + QLatin1Char('~')), onDisk);
}

QTEST_MAIN(TestAutosave)
#include "test_autosave.moc"
