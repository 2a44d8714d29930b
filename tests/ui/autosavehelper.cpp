// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// A helper of test_autosave, run as a child process so that it can be killed with SIGKILL
// like a real session: the real main window and document, offscreen.
//
//   autosavehelper save-loop CASE        saves CASE in a loop, editing it between saves;
//                                        prints "ready" after the first save
//   autosavehelper edit CASE STATE       opens CASE in the main window, edits it, waits for
//                                        the autosave, writes the expected state to STATE,
//                                        prints "autosaved" and runs on until killed
//   autosavehelper recover STATE         starts as the program does (the bundled example),
//                                        accepts the recovery offer, writes the state it
//                                        recovered to STATE, saves, and reports the
//                                        recovery files left
//
// The state is a JSON object: the case as written (the case JSON), its file, the modified
// flag and the display unit system.

#include "document/autosave.h"
#include "document/casedocument.h"
#include "mainwindow.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QTimer>

#include <cstdio>

using namespace trajecta;

namespace {

QJsonObject stateOf(const ui::CaseDocument& doc)
{
    QJsonObject o;
    o[QStringLiteral("case")] = QString::fromStdString(core::writeCase(doc.caseData()));
    o[QStringLiteral("path")] = doc.filePath();
    o[QStringLiteral("modified")] = doc.isModified();
    o[QStringLiteral("units")] = QString::fromStdString(core::unitSystemName(doc.unitSystem()));
    return o;
}

bool writeState(const QString& path, const QJsonObject& o)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(QJsonDocument(o).toJson()) > 0;
}

int saveLoop(const QString& path)
{
    ui::CaseDocument doc;
    QString error;
    if (!doc.open(path, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    for (int i = 0;; ++i) {
        doc.setInputValue("mu", 0.5 + 0.001 * (i % 300));
        if (!doc.save(path, &error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error));
            return 1;
        }
        if (i == 0) {
            std::printf("ready\n");
            std::fflush(stdout);
        }
    }
}

int edit(const QString& casePath, const QString& statePath)
{
    ui::MainWindow window;
    if (!window.openFile(casePath, true))
        return 1;
    window.show();
    ui::CaseDocument* doc = window.document();
    doc->setInputValue("mu", 0.615);
    doc->setInputValue("vc0", 15.25);
    doc->setUnitSystem(doc->unitSystem() == core::UnitSystem::Metric ? core::UnitSystem::Imperial
                                                                     : core::UnitSystem::Metric);
    QObject::connect(window.autosave(), &ui::Autosave::autosaved, &window, [&] {
        if (!writeState(statePath, stateOf(*doc)))
            QApplication::exit(1);
        std::printf("autosaved\n");
        std::fflush(stdout);
    });
    window.autosave()->setIntervalSeconds(1);
    return QApplication::exec();
}

int recover(const QString& statePath)
{
    ui::MainWindow window;
    window.openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json"));
    window.show();
    // Answers the recovery box as a user would.
    QTimer clicker;
    QObject::connect(&clicker, &QTimer::timeout, [] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (w->objectName() == QLatin1String("RecoveryBox") && w->isVisible())
                if (auto* b = w->findChild<QAbstractButton*>(QStringLiteral("recover")))
                    b->click();
    });
    clicker.start(50);
    const bool recovered = window.offerRecovery();
    clicker.stop();
    QJsonObject o = stateOf(*window.document());
    o[QStringLiteral("recovered")] = recovered;
    const QDir dir(ui::Autosave::directory());
    const QStringList pattern{QStringLiteral("session-*.json")};
    // The old session's file went; this session's holds the work until it is saved.
    o[QStringLiteral("filesAfterRecovery")] = int(dir.entryList(pattern, QDir::Files).size());
    QString error;
    o[QStringLiteral("saved")] = window.document()->save(window.document()->filePath(), &error);
    o[QStringLiteral("filesAfterSave")] = int(dir.entryList(pattern, QDir::Files).size());
    return writeState(statePath, o) ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Trajecta"));
    QApplication::setOrganizationName(QStringLiteral("Trajecta"));
    const QStringList args = QApplication::arguments();
    if (args.size() == 3 && args[1] == QLatin1String("save-loop"))
        return saveLoop(args[2]);
    if (args.size() == 4 && args[1] == QLatin1String("edit"))
        return edit(args[2], args[3]);
    if (args.size() == 3 && args[1] == QLatin1String("recover"))
        return recover(args[2]);
    std::fprintf(stderr,
                 "usage: autosavehelper save-loop CASE | edit CASE STATE | recover STATE\n");
    return 2;
}
