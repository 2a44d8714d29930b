// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Student mode in the desktop application (docs/exercises.md): Help > Training Gallery lists
// the bundled exercises; opening one gives the document the student's case, so that no
// widget of the window shows a hidden value or a truth before Reveal; the task panel checks,
// hints, reveals and exports the score.
#include "exercise/secretsearch.h"

#include "document/casedocument.h"
#include "mainwindow.h"
#include "panels/parameterpanel.h"
#include "panels/quantityrow.h"
#include "training/taskpanel.h"
#include "training/traininggallery.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

namespace core = trajecta::core;
namespace ui = trajecta::ui;
using trajecta::testing::foundForm;
using trajecta::testing::Secret;
using trajecta::testing::secretsOf;

namespace {

/// Every text the window shows: labels, fields, buttons, window titles, and each cell of
/// every item view (display text and tooltip).
QByteArray windowTexts(QWidget* window)
{
    QStringList texts{window->windowTitle()};
    for (QWidget* w : window->findChildren<QWidget*>()) {
        if (!w->isVisible())
            continue;
        if (auto* l = qobject_cast<QLabel*>(w))
            texts << l->text();
        else if (auto* e = qobject_cast<QLineEdit*>(w))
            texts << e->text();
        else if (auto* b = qobject_cast<QAbstractButton*>(w))
            texts << b->text();
        texts << w->toolTip() << w->windowTitle();
        if (auto* v = qobject_cast<QAbstractItemView*>(w); v && v->model()) {
            const QAbstractItemModel* m = v->model();
            for (int r = 0; r < m->rowCount(); ++r)
                for (int c = 0; c < m->columnCount(); ++c)
                    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
                        texts << m->data(m->index(r, c), role).toString();
        }
    }
    return texts.join('\n').toUtf8();
}

const core::Exercise& exerciseNamed(const std::vector<core::Exercise>& all, const char* title)
{
    for (const auto& e : all)
        if (e.spec.title.find(title) != std::string::npos)
            return e;
    qFatal("no exercise titled %s", title);
}

} // namespace

class TestTraining : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void galleryListsTheBundledExercises();
    void studentModeHidesTheSecrets();
    void taskPanelChecksHintsRevealsAndExports();
    void trainerSaveKeepsTheBlock();
};

void TestTraining::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestTraining::galleryListsTheBundledExercises()
{
    QString error;
    const std::vector<core::Exercise> all = ui::bundledExercises(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(all.size() >= 10);
    ui::TrainingGallery gallery(all);
    QCOMPARE(gallery.cards()->count(), int(all.size()));
    const QString card = gallery.cards()->item(0)->text();
    QVERIFY(card.contains(QString::fromStdString(all[0].spec.title)));
    QVERIFY(card.contains(QString::fromStdString(all[0].spec.topic)));
    QVERIFY(gallery.chosen() && gallery.chosen()->spec.title == all[0].spec.title);
}

void TestTraining::studentModeHidesTheSecrets()
{
    const std::vector<core::Exercise> all = ui::bundledExercises();
    // Every exercise: the hidden inputs show "?" and are locked, their published ranges
    // (whose ends are the ARC-CSI tests' own fitted values) are not shown, and the document
    // does not run the solve or fit that would find them.
    for (const core::Exercise& e : all) {
        ui::MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QString error;
        QVERIFY2(ui::startStudentMode(&window, window.document(), e, &error), qPrintable(error));
        QCoreApplication::processEvents();
        for (const auto& name : e.spec.hidden)
            QVERIFY(!window.document()->caseData().pedestrian->inputs.count(name));
        QVERIFY(window.findChild<ui::TaskPanel*>());
        QVERIFY(window.document()->isStudentMode());
        QVERIFY(!window.document()->isAnalysing() && !window.document()->hasFullAnalysis());
        QCOMPARE(window.document()->hiddenInputs(), e.spec.hidden);
        for (const auto& name : e.spec.hidden) {
            const ui::QuantityRow* row = window.findChild<ui::ParameterPanel*>()->inputRow(name);
            QVERIFY(row && row->isConcealed());
            QCOMPARE(row->spinBox()->text(), QStringLiteral("?"));
            QVERIFY(!row->spinBox()->isEnabled());
        }
        const QByteArray texts = windowTexts(&window);
        for (const Secret& s : secretsOf(e)) {
            const QString found = foundForm(texts, s.si, s.dimension);
            if (!found.isEmpty())
                for (const QByteArray& line : texts.split('\n'))
                    if (line.contains(found.toUtf8()))
                        qWarning("%s", line.constData());
            QVERIFY2(found.isEmpty(),
                     qPrintable(QString::fromStdString(e.spec.title + ": " + s.what) +
                                " shown as " + found));
        }
        // Discard without the close prompt.
        while (window.document()->undoStack()->canUndo())
            window.document()->undoStack()->undo();
    }
}

void TestTraining::taskPanelChecksHintsRevealsAndExports()
{
    const std::vector<core::Exercise> all = ui::bundledExercises();
    const core::Exercise& e = exerciseNamed(all, "test M6 from the throw distance");
    ui::TaskPanel panel(e);
    panel.show();
    const double expected = core::expectedAnswers(e).at(0);
    panel.answerField(0)->setText("fast");
    panel.check(0);
    QVERIFY(panel.feedback(0)->text().contains("answer 'speed'"));
    panel.answerField(0)->setText(QString::number(core::fromSI(1.5 * expected, "mph")) + " mph");
    panel.check(0);
    QVERIFY(!panel.feedback(0)->text().contains("Correct"));
    panel.answerField(0)->setText(QString::number(core::fromSI(expected, "km/h")) + " km/h");
    panel.check(0);
    QCOMPARE(panel.feedback(0)->text(), QStringLiteral("Correct."));
    panel.hint(0);
    QVERIFY(windowTexts(&panel).contains(QByteArray::fromStdString(e.spec.tasks[0].hints[0])));
    // Before Reveal the truth is nowhere; after it, the truth and its source are shown.
    const Secret truth = secretsOf(e).back();
    QVERIFY(foundForm(windowTexts(&panel), truth.si, truth.dimension).isEmpty());
    QSignalSpy revealed(&panel, &ui::TaskPanel::revealed);
    panel.reveal(0);
    QCOMPARE(revealed.count(), 1);
    QVERIFY(!foundForm(windowTexts(&panel), truth.si, truth.dimension).isEmpty());
    QVERIFY(panel.feedback(0)->text().contains("ARC-CSI"));

    QTemporaryDir dir;
    const QString path = dir.filePath("score.json");
    QString error;
    QVERIFY2(panel.exportScore(path, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto doc = nlohmann::json::parse(f.readAll().toStdString());
    QCOMPARE(doc["score"]["correct"].get<int>(), 1);
    QVERIFY(doc["tasks"][0]["correct"].get<bool>());

    // A student's copy cannot be graded here either.
    ui::TaskPanel student(core::stripExercise(e));
    student.answerField(0)->setText("31 mph");
    student.check(0);
    QVERIFY(student.feedback(0)->text().contains("trainer's copy"));
}

void TestTraining::trainerSaveKeepsTheBlock()
{
    // A trainer opens an exercise file as a case, edits it and saves: the exercise block
    // is written back byte for byte, and the file is still the exercise, graded as before.
    QTemporaryDir dir;
    for (const char* name : {"m6-throw-distance", "iptm-pulse-end"}) {
        const QString source =
            QStringLiteral(TRAJECTA_SOURCE_DIR "/resources/exercises/%1.trajecta.json").arg(name);
        QFile in(source);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray original = in.readAll();
        const QByteArray block = original.mid(original.indexOf("\n  \"exercise\": {"));
        ui::CaseDocument doc;
        QString error;
        QVERIFY2(doc.open(source, &error), qPrintable(error));
        QVERIFY(!doc.isStudentMode() && doc.hiddenInputs().empty());
        doc.setDetails({QStringLiteral("Edited exercise"), QStringLiteral("A. Trainer"),
                        QStringLiteral("2026-12-16"), QString()});
        const QString saved = dir.filePath(QStringLiteral("%1.trajecta.json").arg(name));
        QVERIFY2(doc.save(saved, &error), qPrintable(error));
        QFile out(saved);
        QVERIFY(out.open(QIODevice::ReadOnly));
        const QByteArray bytes = out.readAll();
        QVERIFY(bytes.contains("A. Trainer"));
        QVERIFY2(bytes.endsWith(block), bytes.right(200).constData());
        const core::Exercise before = core::readExerciseFile(source.toStdString());
        const core::Exercise after = core::readExerciseFile(saved.toStdString());
        QCOMPARE(after.c.title, std::string("Edited exercise"));
        QCOMPARE(core::expectedAnswers(after), core::expectedAnswers(before));
    }
}

QTEST_MAIN(TestTraining)
#include "test_training.moc"
