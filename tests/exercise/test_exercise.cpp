// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Training exercises (docs/exercises.md): the bundled gallery grades its own expected answers
// as correct and answers 50 % off as incorrect; neither `show` nor a student's copy holds a
// hidden value or a truth in any unit it could be printed in; bad answers and student's
// copies are refused with exit 2; the exercise block's problems are named by JSON location.
#include "clirunner.h"
#include "testfiles.h"
#include "exercise/secretsearch.h"

#include "casefile/casefile.h"
#include "diagnostics/text.h"
#include "exercise/exercise.h"
#include "exercise/exercisejson.h"
#include "units/units.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <set>

namespace core = trajecta::core;
using trajecta::testing::foundForm;
using trajecta::testing::runCli;
using trajecta::testing::Secret;
using trajecta::testing::secretsOf;

namespace {

const QString kGallery = QStringLiteral(TRAJECTA_SOURCE_DIR "/resources/exercises");

QStringList galleryFiles()
{
    QStringList files;
    for (const QString& name :
         QDir(kGallery).entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name))
        files << kGallery + '/' + name;
    return files;
}

core::Exercise readGallery(const QString& path)
{
    return core::readExerciseFile(path.toStdString());
}

QString answerArg(const core::ExerciseTask& t, double si)
{
    const std::string unit = core::exerciseTaskUnit(t, core::UnitSystem::SI);
    return QString::fromStdString(t.id + "=" + core::formatNumber(core::fromSI(si, unit)) +
                                  (unit.empty() ? "" : " " + unit));
}

core::Exercise readText(const std::string& text)
{
    return core::readExercise(text, "test.trajecta.json",
                              TRAJECTA_SOURCE_DIR "/resources/exercises");
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestExercise : public QObject {
    Q_OBJECT

private slots:
    void galleryCoversEveryTopic();
    void galleryGradesItsOwnAnswers_data();
    void galleryGradesItsOwnAnswers();
    void studentCopyReachesTheSameAnswers_data();
    void studentCopyReachesTheSameAnswers();
    void showAndStripHideTheSecrets_data();
    void showAndStripHideTheSecrets();
    void cliGrades();
    void cliRefusesBadAnswers();
    void cliRefusesStudentCopy();
    void readerNamesProblems();
    void madeInCodeRoundTrip();
    void cliGradesAClass();
    void runAndCheckReadExercises();
    void writerKeepsTheBlock();
    void stripDropsKnownTrueValues();
    void secretsInTheTextAreFound();
};

void TestExercise::galleryCoversEveryTopic()
{
    const QStringList files = galleryFiles();
    QVERIFY2(files.size() >= 10, qPrintable(QString::number(files.size())));
    std::set<std::string> topics;
    for (const QString& f : files) {
        const core::Exercise e = readGallery(f);
        topics.insert(e.spec.topic);
        // Each brief says where its data come from.
        const QString brief = QString::fromStdString(e.spec.brief);
        QVERIFY2(brief.contains("ARC-CSI") || brief.contains("IPTM"), qPrintable(f));
        QVERIFY(!e.spec.stripped);
    }
    // Every topic has a name for people, each its own; none for a topic there is not.
    std::set<std::string> labels;
    for (const auto& t : core::exerciseTopics()) {
        QVERIFY2(topics.count(t), t.c_str());
        const char* label = core::exerciseTopicLabel(t);
        QVERIFY2(label && *label, t.c_str());
        QVERIFY2(labels.insert(label).second, label);
    }
    QCOMPARE(core::exerciseTopicLabel("no-such-topic"), static_cast<const char*>(nullptr));
    // Every level has a name for people too, each its own.
    std::set<std::string> levelLabels;
    for (const auto& l : core::exerciseLevels()) {
        const char* label = core::exerciseLevelLabel(l);
        QVERIFY2(label && *label, l.c_str());
        QVERIFY2(levelLabels.insert(label).second, label);
    }
    QCOMPARE(core::exerciseLevelLabel("expert"), static_cast<const char*>(nullptr));
    QCOMPARE(core::exerciseLevelLabel(""), static_cast<const char*>(nullptr));
}

void TestExercise::galleryGradesItsOwnAnswers_data()
{
    QTest::addColumn<QString>("path");
    for (const QString& f : galleryFiles())
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

void TestExercise::galleryGradesItsOwnAnswers()
{
    QFETCH(QString, path);
    const core::Exercise e = readGallery(path);
    const std::vector<double> expected = core::expectedAnswers(e);
    QCOMPARE(expected.size(), e.spec.tasks.size());
    std::map<std::string, double> exact, low, high;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        exact[e.spec.tasks[i].id] = expected[i];
        low[e.spec.tasks[i].id] = 0.5 * expected[i];
        high[e.spec.tasks[i].id] = 1.5 * expected[i];
    }
    const core::ExerciseGrade right = core::gradeExercise(e, exact, expected);
    QCOMPARE(right.correct, e.spec.tasks.size());
    for (const auto& off : {low, high}) {
        const core::ExerciseGrade wrong = core::gradeExercise(e, off, expected);
        QCOMPARE(wrong.correct, std::size_t{0});
        for (const auto& tg : wrong.tasks)
            QVERIFY(tg.error && std::abs(*tg.error) > tg.tolerance);
    }
    // Unanswered is incorrect.
    const core::ExerciseGrade none = core::gradeExercise(e, {}, expected);
    QCOMPARE(none.correct, std::size_t{0});
    for (const auto& tg : none.tasks)
        QVERIFY(!tg.answer && !tg.error);

    // Through the command line, with the answers in the task's own unit and in SI.
    QStringList args{"exercise", "grade", path};
    for (std::size_t i = 0; i < expected.size(); ++i)
        args << "--answer" << answerArg(e.spec.tasks[i], expected[i]);
    const auto run = runCli(args);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const auto doc = nlohmann::json::parse(run.out.toStdString());
    QCOMPARE(doc["tasks"].size(), e.spec.tasks.size());
    for (const auto& t : doc["tasks"]) {
        QVERIFY2(t["correct"].get<bool>(), t.dump().c_str());
        for (const char* key : {"id", "answer", "expected", "truth", "error", "tolerance"})
            QVERIFY2(t.contains(key), key);
        QVERIFY(t["expected"].contains("value") && t["expected"].contains("unit"));
    }
}

void TestExercise::studentCopyReachesTheSameAnswers_data()
{
    galleryGradesItsOwnAnswers_data();
}

void TestExercise::studentCopyReachesTheSameAnswers()
{
    // What the student's copy holds is enough to reach the expected answers: with the
    // stripped mark taken off, its own analysis gives the trainer's answers.
    QFETCH(QString, path);
    const core::Exercise e = readGallery(path);
    const core::Exercise s = core::stripExercise(e);
    core::Exercise back = readText(core::writeExercise(s));
    QVERIFY(back.spec.stripped);
    for (const auto& name : e.spec.hidden)
        QVERIFY(!back.c.pedestrian->inputs.count(name));
    for (const auto& t : back.spec.tasks)
        QVERIFY(!t.truth && t.explanation.empty());
    QVERIFY_THROWS_EXCEPTION(core::ExerciseError, core::expectedAnswers(back));
    back.spec.stripped = false;
    const std::vector<double> trainer = core::expectedAnswers(e);
    const std::vector<double> student = core::expectedAnswers(back);
    QCOMPARE(student.size(), trainer.size());
    for (std::size_t i = 0; i < trainer.size(); ++i)
        QVERIFY2(std::abs(student[i] - trainer[i]) <= 1e-6 * std::abs(trainer[i]) + 1e-12,
                 e.spec.tasks[i].id.c_str());
}

void TestExercise::showAndStripHideTheSecrets_data()
{
    galleryGradesItsOwnAnswers_data();
}

void TestExercise::showAndStripHideTheSecrets()
{
    QFETCH(QString, path);
    const core::Exercise e = readGallery(path);
    const QByteArray trainer = readAll(path);
    QTemporaryDir dir;
    const QString student = dir.filePath("student.trajecta.json");
    const auto strip = runCli({"exercise", "strip", path, "-o", student});
    QVERIFY2(strip.exitCode == 0, strip.err.constData());
    // The gallery's own text gives nothing away: strip warns of nothing.
    QVERIFY2(!strip.err.contains("gives away"), strip.err.constData());
    QVERIFY(core::exerciseSecretsInText(e).empty());
    const QByteArray stripped = readAll(student);
    QVERIFY(!stripped.isEmpty());
    const auto show = runCli({"exercise", "show", path});
    QVERIFY2(show.exitCode == 0, show.err.constData());
    const auto showMetric = runCli({"exercise", "show", path, "--units", "metric"});
    QCOMPARE(showMetric.exitCode, 0);
    const auto showStudent = runCli({"exercise", "show", student});
    QCOMPARE(showStudent.exitCode, 0);
    QCOMPARE(showStudent.out, show.out);

    for (const Secret& s : secretsOf(e)) {
        // The search finds the value where it is written: the trainer's copy.
        QVERIFY2(!foundForm(trainer, s.si, s.dimension).isEmpty(), s.what.c_str());
        for (const auto& [name, bytes] :
             {std::pair{"show", show.out}, std::pair{"show --units metric", showMetric.out},
              std::pair{"stripped copy", stripped}}) {
            const QString found = foundForm(bytes, s.si, s.dimension);
            QVERIFY2(found.isEmpty(),
                     qPrintable(QString("%1 shows %2 as '%3'")
                                    .arg(name, QString::fromStdString(s.what), found)));
        }
    }
    // show never holds an expected answer either.
    const std::vector<double> expected = core::expectedAnswers(e);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const QString found = foundForm(show.out, expected[i], e.spec.tasks[i].ask.dimension);
        QVERIFY2(found.isEmpty(), qPrintable(QString::fromStdString(e.spec.tasks[i].id) +
                                             " expected answer shown as " + found));
    }
}

void TestExercise::cliGrades()
{
    const QString path = kGallery + "/m6-throw-distance.trajecta.json";
    const core::Exercise e = readGallery(path);
    const double expected = core::expectedAnswers(e).at(0);
    // "34 mph"-style text with a space, as a shell passes --answer speed="31.5 mph".
    const QString answer =
        "speed=" + QString::number(core::fromSI(expected, "mph"), 'f', 2) + " mph";
    const auto good = runCli({"exercise", "grade", path, "--answer", answer});
    QVERIFY2(good.exitCode == 0, good.err.constData());
    const auto doc = nlohmann::json::parse(good.out.toStdString());
    const auto& t = doc["tasks"][0];
    QCOMPARE(t["id"].get<std::string>(), std::string("speed"));
    QVERIFY(t["correct"].get<bool>());
    QCOMPARE(t["expected"]["unit"].get<std::string>(), std::string("mph"));
    QCOMPARE(t["truth"]["unit"].get<std::string>(), std::string("mph"));
    QVERIFY(std::abs(t["truth"]["value"].get<double>() - 31.5) < 0.01);
    QVERIFY(t["truth"]["source"].get<std::string>().find("ARC-CSI") != std::string::npos);
    QCOMPARE(doc["score"]["correct"].get<int>(), 1);

    // --answer=ID=QUANTITY works too; unanswered: incorrect with null answer, exit 0.
    const auto eq = runCli({"exercise", "grade", path, "--answer=" + answer});
    QCOMPARE(eq.exitCode, 0);
    const auto none = runCli({"exercise", "grade", path});
    QCOMPARE(none.exitCode, 0);
    const auto nd = nlohmann::json::parse(none.out.toStdString());
    QVERIFY(nd["tasks"][0]["answer"].is_null());
    QVERIFY(nd["tasks"][0]["error"].is_null());
    QVERIFY(!nd["tasks"][0]["correct"].get<bool>());
    // 50 % off in another unit: graded, incorrect.
    const auto off =
        runCli({"exercise", "grade", path, "--answer",
                "speed=" + QString::number(core::fromSI(1.5 * expected, "km/h")) + " km/h"});
    QCOMPARE(off.exitCode, 0);
    QVERIFY(!nlohmann::json::parse(off.out.toStdString())["tasks"][0]["correct"].get<bool>());
}

void TestExercise::cliRefusesBadAnswers()
{
    const QString path = kGallery + "/m6-throw-distance.trajecta.json";
    const QList<QPair<QString, QString>> bad{
        {"speed=31 kg", "answer 'speed'"}, // wrong dimension
        {"speed=31", "answer 'speed'"},    // no unit for a speed
        {"speed=fast", "answer 'speed'"},  // not a quantity
        {"sped=31 mph", "answer 'sped'"},  // unknown task id, with a suggestion
        {"31 mph", "--answer '31 mph'"},   // no id
    };
    for (const auto& [arg, named] : bad) {
        const auto r = runCli({"exercise", "grade", path, "--answer", arg});
        QVERIFY2(r.exitCode == 2, qPrintable(arg));
        QVERIFY2(r.out.isEmpty(), qPrintable(arg));
        QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    }
    const auto twice =
        runCli({"exercise", "grade", path, "--answer", "speed=31 mph", "--answer", "speed=30 mph"});
    QCOMPARE(twice.exitCode, 2);
    QVERIFY(twice.err.contains("speed"));
    const auto suggestion = runCli({"exercise", "grade", path, "--answer", "sped=31 mph"});
    QVERIFY(suggestion.err.contains("did you mean 'speed'"));
    QCOMPARE(runCli({"exercise", "grade"}).exitCode, 2);
    QCOMPARE(runCli({"exercise", "grde", path}).exitCode, 2);
    QCOMPARE(runCli({"exercise", "strip", path}).exitCode, 2); // no -o
    QCOMPARE(runCli({"exercise", "strip", path, "-o", path}).exitCode, 2);
    QCOMPARE(runCli({"exercise", "show", path, "--answer", "speed=3 mph"}).exitCode, 2);
    // An ordinary case is not an exercise.
    const auto plain =
        runCli({"exercise", "show",
                QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-m6.trajecta.json")});
    QCOMPARE(plain.exitCode, 2);
    QVERIFY(plain.err.contains("/exercise"));
}

void TestExercise::cliRefusesStudentCopy()
{
    QTemporaryDir dir;
    const QString student = dir.filePath("s.trajecta.json");
    const QString path = kGallery + "/iptm-pulse-end.trajecta.json";
    QCOMPARE(runCli({"exercise", "strip", path, "-o", student}).exitCode, 0);
    const auto r = runCli({"exercise", "grade", student, "--answer", "end_a=100 ms"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.contains("trainer's copy"), r.err.constData());
    // The student's copy is one file: its pulse tables are inline, so it works anywhere.
    const QByteArray bytes = readAll(student);
    QVERIFY(!bytes.contains(".csv"));
    QVERIFY(bytes.contains("\"time_unit\""));
    const core::Exercise s = core::readExerciseFile(student.toStdString());
    QVERIFY(s.spec.stripped);
    QVERIFY(s.c.edr && s.c.edr->recorders.at(0).recorder.pulse);

    // --no-requests: the student sets up the solve; the copy is still an exercise.
    const QString bare = dir.filePath("bare.trajecta.json");
    const QString m6 = kGallery + "/m6-throw-distance.trajecta.json";
    QCOMPARE(runCli({"exercise", "strip", m6, "-o", bare, "--no-requests"}).exitCode, 0);
    const core::Exercise b = core::readExerciseFile(bare.toStdString());
    QVERIFY(b.spec.stripped && !b.c.pedestrian->solve && !b.c.pedestrian->inputs.count("vc0"));
    QVERIFY(!readAll(bare).contains("\"solve\""));
    QCOMPARE(runCli({"exercise", "show", bare}).exitCode, 0);
    QCOMPARE(runCli({"exercise", "grade", bare}).exitCode, 2);
}

void TestExercise::readerNamesProblems()
{
    const QByteArray m6 = readAll(kGallery + "/m6-throw-distance.trajecta.json");
    auto problemsOf = [&](const std::function<void(nlohmann::json&)>& edit) {
        nlohmann::json doc = nlohmann::json::parse(m6.toStdString());
        edit(doc);
        try {
            readText(doc.dump());
        } catch (const core::CaseFileError& err) {
            return core::formatProblems(err.file(), err.problems());
        }
        return std::string();
    };
    auto task = [](nlohmann::json& d) -> nlohmann::json& { return d["exercise"]["tasks"][0]; };
    const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> cases{
        {[](nlohmann::json& d) { d["exercise"]["topic"] = "throw-distanse"; },
         "/exercise/topic: unknown topic 'throw-distanse'; did you mean 'throw-distance'?"},
        {[](nlohmann::json& d) { d["exercise"]["hidden"] = {"m"}; },
         "/exercise/hidden/0: 'm' is neither the solve's unknown nor free in the fit"},
        {[](nlohmann::json& d) { d["pedestrian"]["inputs"].erase("vc0"); },
         "/exercise/hidden/0: 'vc0' has no value"},
        {[&](nlohmann::json& d) {
             task(d)["tolerance"] = {{"relative", 0.7}};
         },
         "/exercise/tasks/0/tolerance/relative: found 0.7"},
        {[&](nlohmann::json& d) {
             task(d)["tolerance"] = {{"absolute", "2 ft"}};
         },
         "/exercise/tasks/0/tolerance/absolute"},
        {[&](nlohmann::json& d) {
             task(d)["ask"] = {{"inputs", "vc0"}};
         },
         "/exercise/tasks/0/ask"},
        {[&](nlohmann::json& d) {
             task(d)["ask"] = {{"edr", "closing_speed"}};
         },
         "the case has no edr section"},
        {[&](nlohmann::json& d) { task(d)["unit"] = "kg"; }, "/exercise/tasks/0/unit"},
        {[&](nlohmann::json& d) { task(d)["truth"]["value"] = "31 kg"; },
         "/exercise/tasks/0/truth/value"},
        {[&](nlohmann::json& d) { task(d)["id"] = "a=b"; }, "/exercise/tasks/0/id"},
        {[&](nlohmann::json& d) { d["exercise"]["tasks"].push_back(task(d)); },
         "/exercise/tasks/1/id: task id 'speed' is used twice"},
        {[](nlohmann::json& d) { d["exercise"]["stripped"] = true; },
         "has a value in /pedestrian/inputs of a student's copy"},
        {[](nlohmann::json& d) { d["pedestrian"]["inputs"]["vc0"] = "fast"; },
         "/pedestrian/inputs/vc0"},
    };
    for (const auto& [edit, message] : cases) {
        const std::string problems = problemsOf(edit);
        QVERIFY2(problems.find(message) != std::string::npos,
                 (message + "\n got: " + problems).c_str());
    }
    QVERIFY(problemsOf([](nlohmann::json&) {}).empty());
}

void TestExercise::madeInCodeRoundTrip()
{
    // Save as Exercise: any case, the hidden inputs and tasks picked in code, written, read
    // back and graded; the file made is an exercise like the gallery's.
    core::Case c = core::readCaseFile(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json");
    c.pedestrian->fit.reset();
    core::PedestrianSolveSpec solve;
    solve.unknown = "vc0";
    solve.target = "sp";
    solve.targetValue = c.pedestrian->measured.at("sp").value;
    c.pedestrian->solve = solve;
    core::ExerciseSpec spec;
    spec.brief = "ARC-CSI 2017 test S8: find the speed from the throw distance.";
    spec.topic = "throw-distance";
    spec.level = "introductory";
    spec.hidden = {"vc0"};
    core::ExerciseTask t;
    t.id = "speed";
    t.question = "What was the speed at first contact?";
    t.ask.kind = core::ExerciseAsk::Kind::Input;
    t.ask.name = "vc0";
    t.ask.dimension = core::Dimension::Speed;
    t.unit = "mph";
    t.tolerance.absolute =
        core::Quantity::fromSI(core::toSI(1.0, "mph"), core::Dimension::Speed, "mph");
    t.tolerance.value = t.tolerance.absolute.si;
    t.truth = core::ExerciseTruth{core::Quantity::fromText("34 mph", core::Dimension::Speed),
                                  "ARC-CSI 2017 test S8"};
    spec.tasks.push_back(t);
    const core::Exercise e = core::makeExercise(c, spec);
    QTemporaryDir dir;
    const QString path = dir.filePath("s8.trajecta.json");
    core::writeExerciseFile(e, path.toStdString());
    const core::Exercise back = core::readExerciseFile(path.toStdString());
    QCOMPARE(back.spec.tasks.size(), std::size_t{1});
    QCOMPARE(back.spec.tasks[0].tolerance.value, t.tolerance.value);
    QCOMPARE(core::writeExercise(back), core::writeExercise(e));
    const double expected = core::expectedAnswers(back).at(0);
    QVERIFY(std::abs(core::fromSI(expected, "mph") - 34.0) < 0.5);
    const auto run =
        runCli({"exercise", "grade", path, "--answer", answerArg(back.spec.tasks[0], expected)});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QVERIFY(nlohmann::json::parse(run.out.toStdString())["tasks"][0]["correct"].get<bool>());
    // A spec the case cannot support is refused with the file's checks.
    core::ExerciseSpec bad = spec;
    bad.hidden = {"m"};
    QVERIFY_THROWS_EXCEPTION(core::CaseFileError, core::makeExercise(c, bad));
    bad = spec;
    bad.tasks[0].tolerance.relative = true;
    bad.tasks[0].tolerance.value = 0.9;
    QVERIFY_THROWS_EXCEPTION(core::CaseFileError, core::makeExercise(c, bad));
}

void TestExercise::cliGradesAClass()
{
    const QString path = kGallery + "/m6-fitting.trajecta.json";
    const core::Exercise e = readGallery(path);
    const std::vector<double> expected = core::expectedAnswers(e);
    QTemporaryDir dir;
    const QString csv = dir.filePath("class.csv");
    {
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# answers of the M6 fitting exercise\n");
        f.write("student,a0,fp,flight\n");
        f.write(QString("Ada,%1,%2,\"%3 ft\"\n")
                    .arg(expected[0])
                    .arg(expected[1])
                    .arg(core::fromSI(expected[2], "ft"))
                    .toUtf8());
        f.write(QString("Ben,%1,,%2 m\n").arg(1.5 * expected[0]).arg(expected[2]).toUtf8());
    }
    const auto run = runCli({"exercise", "grade", path, "--class", csv});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const auto doc = nlohmann::json::parse(run.out.toStdString());
    QCOMPARE(doc["students"].size(), std::size_t{2});
    QCOMPARE(doc["students"][0]["student"].get<std::string>(), std::string("Ada"));
    QCOMPARE(doc["students"][0]["score"]["correct"].get<int>(), 3);
    const auto& ben = doc["students"][1];
    QCOMPARE(ben["score"]["correct"].get<int>(), 1);
    QVERIFY(!ben["tasks"][0]["correct"].get<bool>());
    QVERIFY(ben["tasks"][1]["answer"].is_null());
    QVERIFY(ben["tasks"][2]["correct"].get<bool>());
    // A bad cell names the file, the line, the student and the answer; a bad column its id.
    {
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("student,a0\nAda,0.6\nBen,3 ft\n");
    }
    const auto bad = runCli({"exercise", "grade", path, "--class", csv});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("class.csv:3: Ben: answer 'a0'"), bad.err.constData());
    {
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("student,a00\n");
    }
    const auto column = runCli({"exercise", "grade", path, "--class", csv});
    QCOMPARE(column.exitCode, 2);
    QVERIFY2(column.err.contains("class.csv:1: column answer 'a00'"), column.err.constData());
    QCOMPARE(runCli({"exercise", "grade", path, "--class", csv, "--answer", "a0=0.6"}).exitCode, 2);
}

void TestExercise::runAndCheckReadExercises()
{
    // A trainer's copy and a student's copy are case files: check and run read them.
    QTemporaryDir dir;
    for (const QString& path : galleryFiles()) {
        const auto r = runCli({"check", path});
        QVERIFY2(r.exitCode == 0 && r.out.contains("no problems found"),
                 qPrintable(path + ": " + r.err));
    }
    const QString m6 = kGallery + "/m6-throw-distance.trajecta.json";
    const QString student = dir.filePath("m6-student.trajecta.json");
    QCOMPARE(runCli({"exercise", "strip", m6, "-o", student}).exitCode, 0);
    QCOMPARE(runCli({"check", student}).exitCode, 0);
    // run of the student's copy finds the hidden speed with the solve, as grading does.
    const core::Exercise e = readGallery(m6);
    const auto run = runCli({"run", student, "--samples", "200"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const auto solved = nlohmann::json::parse(run.out.toStdString())["pedestrian"]["solve"]["vc0"];
    const double found =
        core::toSI(solved["value"].get<double>(), solved["unit"].get<std::string>());
    QVERIFY(std::abs(found - core::expectedAnswers(e).at(0)) < 1e-6);
    const auto closing =
        runCli({"run", kGallery + "/iptm-closing-speed.trajecta.json", "--samples", "200"});
    QVERIFY2(closing.exitCode == 0, closing.err.constData());

    // check refuses what grading refuses, naming the block's field.
    const std::string text = readAll(m6).toStdString();
    const auto refused = [&](std::string bad, const char* from, const char* to, const char* field) {
        const std::size_t at = bad.find(from);
        QVERIFY2(at != std::string::npos, from);
        bad.replace(at, std::strlen(from), to);
        const QString path = dir.filePath("bad.trajecta.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QByteArray::fromStdString(bad));
        f.close();
        for (const char* command : {"check", "run"}) {
            const auto r = runCli({command, path});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(field), r.err.constData());
        }
        QCOMPARE(runCli({"exercise", "grade", path}).exitCode, 2);
    };
    refused(text, "\"throw-distance\"", "\"trhow-distance\"", "/exercise/topic");
    refused(text, "\"tolerance\": {", "\"tolerance\": {\"kind\": 1, ",
            "/exercise/tasks/0/tolerance");
    refused(text, "\"hidden\": [", "\"hidden\": [\"mu\", ", "/exercise/hidden/0");
    refused(text, "\"exercise\": {", "\"exercise\": [], \"extra\": {", "/exercise:");
    refused(readAll(student).toStdString(), "\"stripped\": true", "\"stripped\": false",
            "/exercise/hidden/0");
}

void TestExercise::writerKeepsTheBlock()
{
    for (const QString& path : galleryFiles()) {
        const std::string text = readAll(path).toStdString();
        const std::size_t at = text.find("\n  \"exercise\": {");
        QVERIFY(at != std::string::npos);
        // The block as the file has it, byte for byte (it ends the file).
        const std::string block = text.substr(at + 3);
        core::Case c = core::readCaseOrExercise(text, path.toStdString(),
                                                QFileInfo(path).absolutePath().toStdString());
        QVERIFY(!c.exercise.empty());
        QCOMPARE(block.find(c.exercise), std::string("\"exercise\": ").size());
        // An edit elsewhere keeps it; the file is still the same exercise.
        c.title += " (edited)";
        const std::string written = core::writeCase(c);
        QVERIFY2(written.size() >= block.size() &&
                     written.compare(written.size() - block.size(), block.size(), block) == 0,
                 qPrintable(path));
        const core::Exercise again = core::readExercise(written, "again.trajecta.json", c.baseDir);
        const core::Exercise original = readGallery(path);
        QCOMPARE(again.spec.block.dump(), original.spec.block.dump());
        QCOMPARE(again.c.title, c.title);
    }
    // A case on one line keeps its block on that line.
    const std::string compact =
        R"({"trajecta": 1, "units": "si", "pedestrian": {"impact": "wrap", "inputs": {}}})";
    core::Case c = core::readCase(compact, "compact");
    c.exercise = R"({"brief": "b"})";
    const std::string written = core::writeCase(c);
    QVERIFY2(written.find(R"(}, "exercise": {"brief": "b"}})") != std::string::npos,
             written.c_str());
    QCOMPARE(core::readCase(written, "again").exercise, c.exercise);
    // The student's case carries the student's block: no truth, no explanation.
    const core::Exercise m6 = readGallery(kGallery + "/m6-throw-distance.trajecta.json");
    const QByteArray student = QByteArray::fromStdString(core::writeCase(core::studentCase(m6)));
    QVERIFY(!student.contains("\"truth\""));
    QVERIFY(!student.contains("\"explanation\""));
    QVERIFY(core::readExercise(student.toStdString(), "student", m6.c.baseDir).spec.stripped);
    QCOMPARE(core::studentHiddenInputs(core::studentCase(m6)), m6.spec.hidden);
    QVERIFY(core::studentHiddenInputs(m6.c).empty());
}

void TestExercise::stripDropsKnownTrueValues()
{
    // An EDR case's known true values (edr.known) are an EDR exercise's answers: the
    // student's copy, and its written file, hold none of them.
    const QString path = kGallery + "/iptm-cg-correction.trajecta.json";
    nlohmann::json doc = nlohmann::json::parse(readAll(path).toStdString());
    doc["edr"]["known"] = {
        {"dv1_cg_x", "1.04 mph"}, {"dv1_cg_y", "-6.30 mph"}, {"closing_speed", "27 mph"}};
    const core::Exercise e = readText(doc.dump(2));
    QVERIFY(e.c.edr && !e.c.edr->known.empty());
    const core::Exercise s = core::stripExercise(e);
    QVERIFY(s.c.edr);
    QVERIFY(s.c.edr->known.empty());
    QVERIFY(core::studentCase(e).edr->known.empty());
    const nlohmann::json written = nlohmann::json::parse(core::writeCase(s.c));
    QVERIFY(!written.at("edr").contains("known"));
}

void TestExercise::secretsInTheTextAreFound()
{
    // Notes, a brief or a hint that print a hidden value, a truth or a known true value,
    // in any unit to the digits printed, are found; other numbers are not.
    core::Exercise e = readGallery(kGallery + "/m6-throw-distance.trajecta.json");
    const double vc0 = e.c.pedestrian->inputs.at("vc0").si();
    QVERIFY(core::exerciseSecretsInText(e).empty());
    e.c.notes = "Test M6 at 3 m from the kerb; the car was at " +
                core::formatQuantity(vc0, "mph", 1) + ".";
    e.spec.tasks.front().hints.push_back("About " + core::formatQuantity(vc0, "km/h", 0) + ".");
    std::vector<core::ExerciseLeak> leaks = core::exerciseSecretsInText(e);
    // Each text gives vc0 away (and the task's measured truth, where it prints the same).
    // Every leak is a catalogue note worded by the core: its code names the text and the
    // secret, its arguments the text's task and hint and the secret's name, its location the
    // text's place in the file.
    const core::ExerciseTask& task = e.spec.tasks.front();
    std::set<std::string> codes;
    bool hidden = false, hinted = false;
    for (const core::ExerciseLeak& l : leaks) {
        codes.insert(l.note.code);
        QCOMPARE(l.note.severity, core::Severity::Warning);
        QVERIFY(l.note.arg("printed") && l.note.arg("printed")->text == l.printed);
        const std::string english = core::diagnosticEnglish(l.note, core::UnitSystem::Imperial);
        QVERIFY2(std::string_view(core::diagnosticTemplate(l.note.code)) != l.note.code,
                 l.note.code.c_str()); // in the catalogue
        QVERIFY2(english.find('{') == std::string::npos, english.c_str());
        if (l.field == core::ExerciseTextField::Notes &&
            l.secret == core::ExerciseSecretKind::HiddenInput) {
            hidden = true;
            QCOMPARE(l.note.code, std::string("exercise.leak.notes.hidden_input"));
            QCOMPARE(l.note.location, std::string("/notes"));
            QCOMPARE(l.name, std::string("vc0"));
            QCOMPARE(l.printed, core::formatQuantity(vc0, "mph", 1));
            QVERIFY(l.note.arg("input") && l.note.arg("input")->text == "vc0");
            QVERIFY(!l.note.arg("task") && !l.note.arg("hint"));
            QCOMPARE(english, "notes: \"" + l.printed +
                                  "\" gives away hidden input vc0 (the student's copy keeps "
                                  "this text)");
        }
        if (l.field == core::ExerciseTextField::Hint) {
            hinted = true;
            QCOMPARE(l.task, task.id);
            QCOMPARE(l.hint, task.hints.size());
            QCOMPARE(l.note.location,
                     "/exercise/tasks/0/hints/" + std::to_string(task.hints.size() - 1));
            QVERIFY(l.note.arg("task") && l.note.arg("task")->text == task.id);
            const core::DiagnosticArg* h = l.note.arg("hint");
            QVERIFY(h && h->kind == core::DiagnosticArg::Kind::Count &&
                    h->value == double(task.hints.size()));
            QVERIFY2(english.rfind("task " + task.id + ", hint " +
                                       std::to_string(task.hints.size()) + ": \"",
                                   0) == 0,
                     english.c_str());
        }
    }
    QVERIFY(hidden);
    QVERIFY(hinted);
    QVERIFY(codes.count("exercise.leak.hint.hidden_input"));
    for (const std::string& c : codes)
        QVERIFY2(c.rfind("exercise.leak.notes.", 0) == 0 || c.rfind("exercise.leak.hint.", 0) == 0,
                 c.c_str());
    // One digit more than the value has, and it is another number.
    e.c.notes = "the car was at " + core::formatQuantity(vc0 * 1.01, "mph", 2);
    e.spec.tasks.front().hints.pop_back();
    QVERIFY(core::exerciseSecretsInText(e).empty());

    // An EDR case's known true value in its notes; the CLI's strip warns of it.
    const QString path = kGallery + "/iptm-closing-speed.trajecta.json";
    nlohmann::json doc = nlohmann::json::parse(readAll(path).toStdString());
    doc["edr"]["known"] = {{"closing_speed", "27 mph"}};
    doc["notes"] = "IPTM 2018 test 3, true closing speed 27 mph.";
    const core::Exercise edr = readText(doc.dump(2));
    leaks = core::exerciseSecretsInText(edr);
    QVERIFY(!leaks.empty());
    bool known = false;
    for (const core::ExerciseLeak& l : leaks) {
        QCOMPARE(l.field, core::ExerciseTextField::Notes);
        QCOMPARE(l.printed, std::string("27 mph"));
        if (l.secret == core::ExerciseSecretKind::KnownValue) {
            known = true;
            QCOMPARE(l.note.code, std::string("exercise.leak.notes.known"));
            QCOMPARE(l.name, std::string("closing_speed"));
            QVERIFY(l.note.arg("known") && l.note.arg("known")->text == "closing_speed");
        }
    }
    QVERIFY(known);
    QTemporaryDir dir;
    for (const char* csv : {"iptm2018-test3-edr-A.csv", "iptm2018-test3-edr-C.csv"})
        QVERIFY(QFile::copy(kGallery + "/" + csv, dir.filePath(csv)));
    const QString trainer = trajecta::testing::writeFile(dir, "leaky.trajecta.json", doc.dump(2));
    const auto strip =
        runCli({"exercise", "strip", trainer, "-o", dir.filePath("s.trajecta.json")});
    QCOMPARE(strip.exitCode, 0);
    QVERIFY2(strip.err.contains("notes: \"27 mph\" gives away the known true value"),
             strip.err.constData());
}

QTEST_GUILESS_MAIN(TestExercise)
#include "test_exercise.moc"
