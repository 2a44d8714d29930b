// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Trainer mode: File > Save as Exercise driven offscreen. The saved trainer's copy grades
// its own expected answers as correct and answers 50 % off as incorrect (through the core
// and through `trajecta-cli exercise grade`), the student's copy written beside it holds no
// hidden value and no truth in its bytes and cannot be graded, and the dialog refuses what
// the core refuses (no task, a duplicate id, a bad tolerance, a hidden input no request
// finds), naming the dialog's field and writing nothing. And the gallery's thumbnails.

#include "exercise/secretsearch.h"

#include "document/casedocument.h"
#include "exercise/exercise.h"
#include "training/saveexercisedialog.h"
#include "training/traininggallery.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>

using namespace trajecta;

namespace {

core::Case exampleCase(const char* name)
{
    return core::readCaseFile(std::string(TRAJECTA_EXAMPLES_DIR) + "/" + name);
}

void choose(QComboBox* box, const QString& data)
{
    const int i = box->findData(data);
    QVERIFY2(i >= 0, qPrintable("no item " + data + " in " + box->objectName()));
    box->setCurrentIndex(i);
}

void check(QListWidget* list, const QString& name)
{
    for (int i = 0; i < list->count(); ++i)
        if (list->item(i)->data(Qt::UserRole).toString() == name) {
            list->item(i)->setCheckState(Qt::Checked);
            return;
        }
    QFAIL(qPrintable("no input " + name + " to hide"));
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

struct CliResult {
    int exitCode = -1;
    QByteArray out, err;
};

CliResult cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(TRAJECTA_CLI_PATH), args);
    p.waitForFinished(60000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

/// Grades every task with its expected answer times `factor` through the core.
core::ExerciseGrade gradeScaled(const core::Exercise& e, double factor)
{
    const std::vector<double> expected = core::expectedAnswers(e);
    std::map<std::string, double> answers;
    for (std::size_t i = 0; i < e.spec.tasks.size(); ++i)
        answers[e.spec.tasks[i].id] = expected[i] * factor;
    return core::gradeExercise(e, answers, expected);
}

} // namespace

class TestSaveExercise : public QObject {
    Q_OBJECT
private slots:
    void fitRoundTrip();
    void solveRoundTrip();
    void edrRoundTrip();
    void refusals_data();
    void refusals();
    void galleryThumbnails();
    void editsAnExercise_data();
    void editsAnExercise();
};

// M6 with fp and mu hidden (both free in the case's fit): a task on an input, one on an
// output with an absolute tolerance, filled in through the widgets.
void TestSaveExercise::fitRoundTrip()
{
    QTemporaryDir dir;
    ui::SaveExerciseDialog dialog(exampleCase("arc-csi-2017-m6.trajecta.json"));
    QVERIFY(dialog.notes()->toPlainText().contains("M6")); // the case's notes, to edit
    dialog.notes()->setPlainText("ARC-CSI 2017 crash test M6 (Brach, Fortenbaugh, Van Poppel).");
    dialog.brief()->setPlainText("ARC-CSI 2017 test M6: fit the model to the measurements.");
    choose(dialog.topic(), "fitting");
    choose(dialog.level(), "advanced");
    check(dialog.hiddenInputs(), "fp");
    check(dialog.hiddenInputs(), "mu");

    ui::ExerciseTaskEditor* fp = dialog.addTask();
    fp->id()->setText("fp");
    fp->question()->setPlainText("What pedestrian friction does the fit find?");
    choose(fp->kind(), "input");
    choose(fp->name(), "fp");
    choose(fp->toleranceMode(), "relative");
    fp->toleranceValue()->setValue(10.0);
    fp->hints()->setPlainText("Fit a0, theta, mu and fp.\n\nLook at the sliding distance.");
    fp->explanation()->setPlainText("The slide after landing fixes fp.");

    ui::ExerciseTaskEditor* sp = dialog.addTask();
    sp->id()->setText("throw");
    sp->question()->setPlainText("What throw distance does the fitted model give?");
    choose(sp->kind(), "output");
    choose(sp->name(), "sp");
    choose(sp->unit(), "ft");
    choose(sp->toleranceMode(), "absolute");
    sp->toleranceValue()->setValue(3.0);
    choose(sp->toleranceUnit(), "ft");
    QCOMPARE(dialog.taskCount(), 2);
    QCOMPARE(dialog.taskList()->item(1)->text(), QString("throw")); // the list follows the id

    const QString path = dir.filePath("m6-fit.trajecta.json");
    QString error;
    QVERIFY2(dialog.saveTo(path, &error), qPrintable(error));
    const QString studentPath = ui::SaveExerciseDialog::studentCopyPath(path);
    QCOMPARE(studentPath, dir.filePath("m6-fit.student.trajecta.json"));
    QVERIFY(QFile::exists(studentPath));

    // The trainer's copy: the block as entered, every secret in it.
    const core::Exercise e = core::readExerciseFile(path.toStdString());
    QCOMPARE(e.spec.hidden, (std::vector<std::string>{"mu", "fp"}));
    QCOMPARE(e.spec.topic, std::string("fitting"));
    QCOMPARE(e.spec.level, std::string("advanced"));
    QCOMPARE(e.spec.tasks.size(), std::size_t(2));
    QCOMPARE(e.spec.tasks[0].ask.describe(), std::string("input fp"));
    QVERIFY(e.spec.tasks[0].tolerance.relative);
    QCOMPARE(e.spec.tasks[0].tolerance.value, 0.10);
    QCOMPARE(e.spec.tasks[0].hints, (std::vector<std::string>{"Fit a0, theta, mu and fp.",
                                                              "Look at the sliding distance."}));
    QCOMPARE(e.spec.tasks[1].ask.describe(), std::string("output sp"));
    QCOMPARE(e.spec.tasks[1].unit, std::string("ft"));
    QVERIFY(!e.spec.tasks[1].tolerance.relative);
    QCOMPARE(e.spec.tasks[1].tolerance.absolute.toText(), std::string("3 ft"));
    QVERIFY(!e.spec.tasks[1].truth);
    QCOMPARE(e.c.notes,
             std::string("ARC-CSI 2017 crash test M6 (Brach, Fortenbaugh, Van Poppel)."));
    const QByteArray trainer = readAll(path);
    QVERIFY(trainer.contains("\"fp\": 0.664"));
    QVERIFY(trainer.contains("The slide after landing fixes fp."));

    // Graded by the core: the expected answers are correct, 50 % off is not.
    const core::ExerciseGrade right = gradeScaled(e, 1.0);
    QCOMPARE(right.correct, std::size_t(2));
    QCOMPARE(gradeScaled(e, 1.5).correct, std::size_t(0));
    QCOMPARE(gradeScaled(e, 0.5).correct, std::size_t(0));

    // ... and by trajecta-cli, with the answers in the task's units.
    const std::vector<double> expected = core::expectedAnswers(e);
    const auto answerArgs = [&](double factor) {
        QStringList args{"exercise", "grade", path};
        args << "--answer" << QStringLiteral("fp=%1").arg(expected[0] * factor, 0, 'g', 12);
        args << "--answer"
             << QStringLiteral("throw=%1 ft")
                    .arg(core::fromSI(expected[1] * factor, "ft"), 0, 'g', 12);
        return args;
    };
    for (double factor : {1.0, 1.5}) {
        const CliResult r = cli(answerArgs(factor));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray tasks = QJsonDocument::fromJson(r.out).object()["tasks"].toArray();
        QCOMPARE(tasks.size(), 2);
        for (const auto& t : tasks)
            QCOMPARE(t.toObject()["correct"].toBool(), factor == 1.0);
    }

    // The student's copy: no hidden value, no truth, no explanation in its bytes.
    const QByteArray student = readAll(studentPath);
    QVERIFY(!student.isEmpty());
    for (const testing::Secret& s : testing::secretsOf(e)) {
        QVERIFY2(!testing::foundForm(trainer, s.si, s.dimension).isEmpty(),
                 ("the search finds " + s.what + " in the trainer's copy").c_str());
        const QString found = testing::foundForm(student, s.si, s.dimension);
        QVERIFY2(found.isEmpty(), qPrintable(QString::fromStdString(s.what) + ": " + found));
    }
    QVERIFY(!student.contains("The slide after landing fixes fp."));
    const core::Exercise copy = core::readExerciseFile(studentPath.toStdString());
    QVERIFY(copy.spec.stripped);
    QVERIFY(copy.c.pedestrian->fit); // the requests kept by default
    // Grading it needs the trainer's copy.
    const CliResult r = cli({"exercise", "grade", studentPath});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("trainer"), r.err.constData());
}

// M6 as the gallery's throw-distance exercise has it (a solve for vc0), made anew: vc0
// hidden, its measured truth, a Type I task, and the student's copy without the requests.
void TestSaveExercise::solveRoundTrip()
{
    QTemporaryDir dir;
    core::Case c = core::readExerciseFile(std::string(TRAJECTA_SOURCE_DIR) +
                                          "/resources/exercises/m6-throw-distance.trajecta.json")
                       .c;
    c.exercise.clear();
    ui::SaveExerciseDialog dialog(c);
    dialog.brief()->setPlainText("ARC-CSI 2017 test M6: the speed from the throw distance.");
    choose(dialog.topic(), "throw-distance");
    check(dialog.hiddenInputs(), "vc0");
    ui::ExerciseTaskEditor* speed = dialog.addTask();
    speed->id()->setText("speed");
    speed->question()->setPlainText("What speed at first contact does the model give?");
    QCOMPARE(speed->name()->currentData().toString(), QString("vc0")); // the solve's unknown
    choose(speed->unit(), "mph");
    speed->toleranceValue()->setValue(3.0);
    speed->truth()->setChecked(true);
    speed->truthValue()->setValue(46.2);
    choose(speed->truthUnit(), "ft/s");
    speed->truthSource()->setText("ARC-CSI 2017 test M6: the vehicle's speed at impact");
    ui::ExerciseTaskEditor* wood = dialog.addTask();
    wood->id()->setText("wood");
    wood->question()->setPlainText("Wood's mean speed for the throw distance?");
    choose(wood->kind(), "type_one");
    choose(wood->name(), "wood_mean");
    choose(wood->toleranceMode(), "absolute");
    wood->toleranceValue()->setValue(2.0);
    choose(wood->toleranceUnit(), "mph");
    dialog.studentSetsUpRequests()->setChecked(true);

    const QString path = dir.filePath("m6.trajecta.json");
    QString error;
    QVERIFY2(dialog.saveTo(path, &error), qPrintable(error));
    const core::Exercise e = core::readExerciseFile(path.toStdString());
    QCOMPARE(e.spec.tasks[0].truth->value.toText(), std::string("46.2 ft/s"));
    QCOMPARE(e.spec.tasks[1].ask.describe(), std::string("type_one wood_mean"));
    QCOMPARE(gradeScaled(e, 1.0).correct, std::size_t(2));
    QCOMPARE(gradeScaled(e, 1.5).correct, std::size_t(0));

    const QByteArray trainer = readAll(path);
    const QByteArray student = readAll(ui::SaveExerciseDialog::studentCopyPath(path));
    const std::vector<testing::Secret> secrets = testing::secretsOf(e);
    QCOMPARE(secrets.size(), std::size_t(2)); // vc0, the truth
    for (const testing::Secret& s : secrets) {
        QVERIFY(!testing::foundForm(trainer, s.si, s.dimension).isEmpty());
        const QString found = testing::foundForm(student, s.si, s.dimension);
        QVERIFY2(found.isEmpty(), qPrintable(QString::fromStdString(s.what) + ": " + found));
    }
    const core::Exercise copy =
        core::readExerciseFile(ui::SaveExerciseDialog::studentCopyPath(path).toStdString());
    QVERIFY(!copy.c.pedestrian->solve); // left to the student
}

// IPTM test 3: an EDR exercise (no hidden inputs) on two recorders, one asked for a Monte
// Carlo percentile; its pulse tables go with the trainer's copy, inline in the student's.
void TestSaveExercise::edrRoundTrip()
{
    QTemporaryDir dir;
    ui::SaveExerciseDialog dialog(exampleCase("iptm2018-test3.trajecta.json"));
    QCOMPARE(dialog.hiddenInputs()->count(), 0); // no pedestrian section
    // The example's notes give the true closing speed away.
    QVERIFY(dialog.notes()->toPlainText().contains("true closing speed 27 mph"));
    dialog.notes()->setPlainText("2018 IPTM Symposium crash test 3, four recorders.");
    dialog.brief()->setPlainText("IPTM 2018 test 3: closing speed from the recorders.");
    choose(dialog.topic(), "edr-closing-speed");
    ui::ExerciseTaskEditor* b = dialog.addTask();
    QVERIFY(b->kind()->findData("input") < 0); // only what an EDR case can be asked
    choose(b->kind(), "edr");
    choose(b->name(), "closing_speed");
    choose(b->recorder(), "EDR B");
    b->question()->setPlainText("What closing speed does recorder B give?");
    choose(b->unit(), "mph");
    choose(b->toleranceMode(), "absolute");
    b->toleranceValue()->setValue(1.5);
    choose(b->toleranceUnit(), "mph");
    b->truth()->setChecked(true);
    b->truthValue()->setValue(27.0);
    choose(b->truthUnit(), "mph");
    b->truthSource()->setText("IPTM 2018 crash test 3, the test's closing speed");
    ui::ExerciseTaskEditor* c = dialog.addTask();
    c->id()->setText("c95");
    c->question()->setPlainText("The 95th percentile of recorder C's CG delta-V?");
    choose(c->kind(), "edr");
    choose(c->name(), "dv_cg");
    choose(c->recorder(), "EDR C");
    choose(c->percentile(), "p95");
    c->toleranceValue()->setValue(10.0);
    // The dialog finds what the student's text would give away: the example's notes print
    // the truth of task 1; the notes written above print nothing.
    QVERIFY2(dialog.secretsInText().isEmpty(), qPrintable(dialog.secretsInText().join('\n')));
    const QString notes = dialog.notes()->toPlainText();
    dialog.notes()->setPlainText(notes + " The true closing speed was 27 mph.");
    const QStringList leaks = dialog.secretsInText();
    QVERIFY(!leaks.isEmpty());
    QVERIFY2(leaks.first().contains("\"27 mph\" gives away the measured truth of task task1"),
             qPrintable(leaks.join('\n')));
    dialog.notes()->setPlainText(notes);

    const QString path = dir.filePath("iptm.trajecta.json");
    QString error;
    QVERIFY2(dialog.saveTo(path, &error), qPrintable(error));
    QVERIFY(QFile::exists(dir.filePath("iptm2018-test3-edr-A.csv")));
    const core::Exercise e = core::readExerciseFile(path.toStdString());
    QCOMPARE(e.spec.tasks[0].id, std::string("task1"));
    QCOMPARE(e.spec.tasks[0].ask.describe(), std::string("edr closing_speed of EDR B"));
    QCOMPARE(e.spec.tasks[1].ask.describe(), std::string("edr dv_cg of EDR C, p95"));
    QCOMPARE(gradeScaled(e, 1.0).correct, std::size_t(2));
    QCOMPARE(gradeScaled(e, 1.5).correct, std::size_t(0));

    const QByteArray student = readAll(ui::SaveExerciseDialog::studentCopyPath(path));
    for (const testing::Secret& s : testing::secretsOf(e)) {
        const QString found = testing::foundForm(student, s.si, s.dimension);
        QVERIFY2(found.isEmpty(), qPrintable(QString::fromStdString(s.what) + ": " + found));
    }
    QVERIFY(!student.contains(".csv")); // the tables inline: one file to hand out
}

void TestSaveExercise::refusals_data()
{
    QTest::addColumn<QString>("what");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no task") << "none"
                             << "Tasks: expected a non-empty array of tasks";
    QTest::newRow("duplicate id") << "duplicate"
                                  << "Task 2 (same), id: task id 'same' is used twice";
    QTest::newRow("relative 60 %") << "relative"
                                   << "Task 1 (task1), tolerance: found 0.6";
    QTest::newRow("absolute zero") << "absolute"
                                   << "Task 1 (task1), tolerance: found 0 ft/s; "
                                      "expected a tolerance above zero";
    QTest::newRow("empty question") << "question"
                                    << "Task 1 (task1), question: empty";
    QTest::newRow("empty brief") << "brief"
                                 << "Brief: empty";
    QTest::newRow("bad id") << "id"
                            << "Task 1 (a b), id: found \"a b\"";
    QTest::newRow("undetermined hidden input")
        << "hidden"
        << "Hidden input h: 'h' is neither the solve's unknown nor free in the fit";
    QTest::newRow("truth without source") << "truth"
                                          << "Task 1 (task1), truth's source: empty";
}

void TestSaveExercise::refusals()
{
    QFETCH(QString, what);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    ui::SaveExerciseDialog dialog(exampleCase("arc-csi-2017-m6.trajecta.json"));
    dialog.brief()->setPlainText(what == "brief" ? "" : "ARC-CSI 2017 test M6.");
    check(dialog.hiddenInputs(), what == "hidden" ? "h" : "fp");
    if (what != "none") {
        ui::ExerciseTaskEditor* t = dialog.addTask();
        choose(t->name(), "fp");
        t->question()->setPlainText(what == "question" ? "" : "fp?");
        if (what == "id")
            t->id()->setText("a b");
        if (what == "relative")
            t->toleranceValue()->setValue(60.0);
        if (what == "absolute") {
            choose(t->name(), "vc0");
            choose(t->toleranceMode(), "absolute");
            t->toleranceValue()->setValue(0.0);
            choose(t->toleranceUnit(), "ft/s");
        }
        if (what == "truth")
            t->truth()->setChecked(true);
        if (what == "duplicate") {
            t->id()->setText("same");
            ui::ExerciseTaskEditor* u = dialog.addTask();
            u->id()->setText("same");
            u->question()->setPlainText("again?");
        }
    }
    const QString path = dir.filePath("refused.trajecta.json");
    QString error;
    QVERIFY(!dialog.saveTo(path, &error));
    QVERIFY2(error.contains(expected), qPrintable(error));
    QVERIFY(!QFile::exists(path));
    QVERIFY(!QFile::exists(ui::SaveExerciseDialog::studentCopyPath(path)));
}

// Help > Training Gallery: every card has a picture, drawn from the student's copy, and
// neither that copy nor a text the picture shows holds a hidden value or a truth.
void TestSaveExercise::galleryThumbnails()
{
    QString error;
    const std::vector<core::Exercise> exercises = ui::bundledExercises(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(exercises.size() >= 10);
    ui::TrainingGallery gallery(exercises);
    QCOMPARE(gallery.cards()->count(), static_cast<int>(exercises.size()));
    for (int i = 0; i < gallery.cards()->count(); ++i) {
        const QIcon icon = gallery.cards()->item(i)->icon();
        QVERIFY(!icon.isNull());
        const QImage image = icon.pixmap(gallery.cards()->iconSize()).toImage();
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2)
                colours.insert(image.pixel(x, y));
        QVERIFY2(colours.size() > 8, qPrintable(gallery.cards()->item(i)->text())); // not blank
    }
    for (const core::Exercise& e : exercises) {
        const ui::ExerciseThumbnail t =
            ui::exerciseThumbnail(e, QSize(200, 100), render::FigureStyle::print());
        QVERIFY(!t.image.isNull());
        QVERIFY(core::isStudentCase(t.source));
        QVERIFY2(!t.texts.isEmpty(), e.spec.title.c_str()); // a measurement or a recorder
        const QByteArray source = QByteArray::fromStdString(core::writeCase(t.source));
        const QByteArray texts = t.texts.join('\n').toUtf8();
        const QByteArray trainer = QByteArray::fromStdString(core::writeCase(e.c));
        for (const testing::Secret& s : testing::secretsOf(e)) {
            if (s.what.rfind("hidden ", 0) == 0) // the search finds it where it is
                QVERIFY(!testing::foundForm(trainer, s.si, s.dimension).isEmpty());
            for (const QByteArray* bytes : {&source, &texts}) {
                const QString found = testing::foundForm(*bytes, s.si, s.dimension);
                QVERIFY2(found.isEmpty(),
                         qPrintable(QString::fromStdString(e.spec.title + ": " + s.what + ": ") +
                                    found));
            }
        }
    }
}

void TestSaveExercise::editsAnExercise_data()
{
    QTest::addColumn<QString>("file");
    const QDir dir(QStringLiteral(TRAJECTA_SOURCE_DIR "/resources/exercises"));
    for (const QString& name : dir.entryList({"*.trajecta.json"}, QDir::Files, QDir::Name))
        QTest::newRow(qPrintable(name)) << dir.filePath(name);
}

// A trainer's copy opened in the dialog starts with its block: saved unchanged, the core
// reads back the same exercise (every task's ask, unit, tolerance, hints, explanation and
// truth), so that a trainer can edit a gallery exercise instead of starting over.
void TestSaveExercise::editsAnExercise()
{
    QFETCH(QString, file);
    const core::Exercise original = core::readExerciseFile(file.toStdString());
    ui::SaveExerciseDialog dialog(original.c);
    QCOMPARE(dialog.taskCount(), static_cast<int>(original.spec.tasks.size()));
    QString error;
    const std::optional<core::Exercise> e = dialog.exercise(&error);
    QVERIFY2(e, qPrintable(error));
    const core::ExerciseSpec& a = e->spec;
    const core::ExerciseSpec& b = original.spec;
    QCOMPARE(a.brief, b.brief);
    QCOMPARE(a.topic, b.topic);
    QCOMPARE(a.level, b.level);
    std::vector<std::string> ha = a.hidden, hb = b.hidden;
    std::sort(ha.begin(), ha.end());
    std::sort(hb.begin(), hb.end());
    QCOMPARE(ha, hb);
    for (std::size_t i = 0; i < b.tasks.size(); ++i) {
        const core::ExerciseTask& x = a.tasks[i];
        const core::ExerciseTask& y = b.tasks[i];
        QCOMPARE(x.id, y.id);
        QCOMPARE(x.question, y.question);
        QCOMPARE(x.ask.describe(), y.ask.describe());
        QCOMPARE(core::exerciseTaskUnit(x, e->c.units),
                 core::exerciseTaskUnit(y, original.c.units));
        QCOMPARE(x.tolerance.relative, y.tolerance.relative);
        QVERIFY(std::abs(x.tolerance.value - y.tolerance.value) <=
                1e-9 * std::abs(y.tolerance.value));
        QCOMPARE(x.hints, y.hints);
        QCOMPARE(x.explanation, y.explanation);
        QCOMPARE(x.truth.has_value(), y.truth.has_value());
        if (y.truth) {
            QVERIFY(std::abs(x.truth->value.si - y.truth->value.si) <=
                    1e-9 * std::abs(y.truth->value.si));
            QCOMPARE(x.truth->source, y.truth->source);
        }
    }
}

QTEST_MAIN(TestSaveExercise)
#include "test_saveexercise.moc"
