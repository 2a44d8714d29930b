// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The German and Spanish interface (translations/, ui/i18n/): the compiled catalogues load
// with Qt's own; the main window's menus speak the language and keep one mnemonic per
// letter in every menu; the catalogues are finished (at most 5 % unfinished, nothing
// obsolete) and every translation keeps its source's placeholders; and every string the
// program looks up while it builds its window and writes its reports is in the catalogue
// under the context the program uses (what lupdate extracted is what tr() asks for).

#include "casefile/casefile.h"
#include "diagnostics/diagnostic.h"
#include "diagnostics/plural.h"
#include "diagnostics/text.h"
#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/unitformat.h"
#include "edr/edrworkspace.h"
#include "edr/rules.h"
#include "i18n/i18n.h"
#include "mainwindow.h"
#include "panels/parameterpanel.h"
#include "render/displayunits.h"
#include "report/reporttext.h"
#include "report/reportwriter.h"
#include "training/saveexercisedialog.h"
#include "training/traininggallery.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QHash>
#include <QLabel>
#include <QLayout>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <QTranslator>
#include <QUndoStack>
#include <QXmlStreamReader>
#include <QtTest>

#include <algorithm>
#include <map>
#include <set>

namespace core = trajecta::core;
using trajecta::ui::installTranslators;

namespace {

const QString kS8 = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json");
const QString kIptm = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");
const QStringList kLanguages = {QStringLiteral("de"), QStringLiteral("es")};

/// One <message> of a .ts file.
struct TsMessage {
    QString context;
    QString source;
    QString comment;
    QString type;             ///< "" (finished), "unfinished", "vanished" or "obsolete"
    QStringList translations; ///< one, or the plural forms
};

QList<TsMessage> readTs(const QString& path, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = f.errorString();
        return {};
    }
    QList<TsMessage> out;
    QXmlStreamReader xml(&f);
    QString context;
    TsMessage m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            m = TsMessage{context, {}, {}, {}, {}};
        } else if (name == QLatin1String("source")) {
            m.source = xml.readElementText();
        } else if (name == QLatin1String("comment")) {
            m.comment = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value(QLatin1String("type")).toString();
            // Either text or <numerusform> children.
            QString text;
            while (!xml.atEnd()) {
                xml.readNext();
                if (xml.isCharacters())
                    text += xml.text();
                else if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
                    m.translations << xml.readElementText();
                else if (xml.isEndElement() && xml.name() == QLatin1String("translation"))
                    break;
            }
            if (m.translations.isEmpty())
                m.translations << text;
            out << m;
        }
    }
    if (xml.hasError())
        *error = xml.errorString();
    return out;
}

QString tsPath(const QString& language)
{
    return QStringLiteral(TRAJECTA_SOURCE_DIR "/translations/trajecta_%1.ts").arg(language);
}

/// The %1..%9 (and %n) markers of `text`, sorted, each once.
QStringList percentMarkers(const QString& text)
{
    QStringList found;
    static const QRegularExpression marker(QStringLiteral("%(L?[1-9n])"));
    for (auto it = marker.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.sort();
    found.removeDuplicates();
    return found;
}

/// The {name} placeholders of a diagnostic template and the HTML tags of rich text.
QStringList otherMarkers(const QString& text)
{
    QStringList found;
    static const QRegularExpression marker(QStringLiteral("\\{[A-Za-z]+\\}|</?[a-z]+>"));
    for (auto it = marker.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.sort();
    return found;
}

/// The mnemonic letter of a menu text ("Ö&ffnen…" -> "f"), or "" when it has none.
QString mnemonic(const QString& text)
{
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        if (text[i] != QLatin1Char('&'))
            continue;
        if (text[i + 1] == QLatin1Char('&')) {
            ++i; // "&&" is a literal ampersand
            continue;
        }
        return text.mid(i + 1, 1).toLower();
    }
    return {};
}

/// Clashing mnemonics among `actions` (a menu bar's menus, or one menu's items), as
/// "letter: text, text" lines; the submenus are checked in turn.
QStringList mnemonicClashes(const QString& where, const QList<QAction*>& actions)
{
    QStringList clashes;
    std::map<QString, QStringList> byLetter;
    for (QAction* a : actions) {
        if (a->isSeparator() || !a->isVisible() || a->text().isEmpty())
            continue;
        const QString m = mnemonic(a->text());
        if (!m.isEmpty())
            byLetter[m] << a->text();
        if (QMenu* sub = a->menu())
            clashes << mnemonicClashes(a->text(), sub->actions());
    }
    for (const auto& [letter, texts] : byLetter)
        if (texts.size() > 1)
            clashes
                << QStringLiteral("%1 %2: %3").arg(where, letter, texts.join(QStringLiteral(", ")));
    return clashes;
}

/// Records every lookup of the program's strings; translates nothing, so the translators
/// installed before it still answer.
class RecordingTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char* context, const char* sourceText, const char* disambiguation,
                      int) const override
    {
        m_lookups.insert({QString::fromUtf8(context), QString::fromUtf8(sourceText),
                          QString::fromUtf8(disambiguation)});
        return {};
    }
    std::set<std::tuple<QString, QString, QString>> lookups() const { return m_lookups; }

private:
    mutable std::set<std::tuple<QString, QString, QString>> m_lookups;
};

/// Qt's own contexts (QDialogButtonBox, QFileDialog, ...), which qtbase_*.qm translates.
bool isQtContext(const QString& context)
{
    return context.size() > 1 && context[0] == QLatin1Char('Q') && context[1].isUpper() &&
           !context.contains(QLatin1String("::"));
}

} // namespace

class TestTranslations : public QObject {
    Q_OBJECT
private slots:
    void cleanup();
    void catalogueLoads_data();
    void catalogueLoads();
    void numbersFollowTheChosenLanguage();
    void exerciseWorkIsTranslated();
    void secretsInTextAreTranslated();
    void exerciseLevelsAreTranslated();
    void mainWindowSpeaksTheLanguage_data();
    void mainWindowSpeaksTheLanguage();
    void languageSwitchesLive();
    void windowRetranslatesLive();
    void englishPlurals();
    void diagnosticPlurals_data();
    void diagnosticPlurals();
    void edrRuleLabelsTranslated_data();
    void edrRuleLabelsTranslated();
    void mnemonicsUniquePerMenu_data();
    void mnemonicsUniquePerMenu();
    void catalogueFinished_data();
    void catalogueFinished();
    void placeholdersKept_data();
    void placeholdersKept();
    void everyLookupIsExtracted();
};

// Interface numbers follow the language chosen in Settings (the system's when none is
// chosen): tables, spin boxes and the figures' labels and ticks; the page size of a report
// stays the system country's.
void TestTranslations::numbersFollowTheChosenLanguage()
{
    const QPageSize::PageSizeId paper = trajecta::ui::defaultReportPageSize();
    installTranslators(QStringLiteral("de"));
    QCOMPARE(QLocale().language(), QLocale::German);
    QCOMPARE(trajecta::render::numberText(1234.5, 2), QStringLiteral("1234,50"));
    QCOMPARE(trajecta::render::tickText(12.5, 0.5), QStringLiteral("12,5"));
    QCOMPARE(trajecta::render::formatDisplay(10.0, trajecta::core::Dimension::Length,
                                             trajecta::core::UnitSystem::Metric, 1),
             QStringLiteral("10,0 m"));
    QCOMPARE(trajecta::ui::numberLocale().toString(0.5), QStringLiteral("0,5"));
    // A report made in German prints its text's numbers as its figures do.
    QCOMPARE(trajecta::ui::ReportText::quantity(10.0, trajecta::core::Dimension::Length,
                                                trajecta::core::UnitSystem::Metric,
                                                trajecta::core::SpeedStyle::Kinematic, 1),
             QStringLiteral("10,0 m"));
    QCOMPARE(trajecta::ui::ReportText::number(-0.0001), QStringLiteral("0,000"));
    QCOMPARE(trajecta::ui::defaultReportPageSize(), paper);
    installTranslators(QStringLiteral("es"));
    QCOMPARE(trajecta::render::numberText(-0.001, 2), QStringLiteral("0,00"));
    installTranslators(QStringLiteral("en"));
    QCOMPARE(trajecta::render::numberText(1234.5, 2), QStringLiteral("1234.50"));
    installTranslators(QString());
    QCOMPARE(QLocale().name(), QLocale::system().name());
}

// The report's Exercise section is worded by the core as catalogue notes, so that a report
// made in German grades in German.
void TestTranslations::exerciseWorkIsTranslated()
{
    const std::vector<core::Exercise> all = trajecta::ui::bundledExercises();
    QVERIFY(!all.empty());
    const core::Exercise& e = all.front();
    std::vector<core::ExerciseTaskWork> work(e.spec.tasks.size());
    work[0].answer = 10.0;
    work[0].checked = true;
    work[0].expected = 10.0;
    const core::ExerciseReport r = core::exerciseReport(e, work, core::UnitSystem::Metric);
    installTranslators(QStringLiteral("de"));
    const QString grade = trajecta::ui::diagnosticMessage(r.tasks[0].grade, core::UnitSystem::Metric);
    QVERIFY2(grade.startsWith(QStringLiteral("richtig, innerhalb der Toleranz von")),
             qPrintable(grade));
    QVERIFY(trajecta::ui::diagnosticMessage(r.score, core::UnitSystem::Metric)
                .startsWith(QStringLiteral("1 von ")));
    if (r.tasks.size() > 1)
        QCOMPARE(trajecta::ui::diagnosticMessage(r.tasks[1].answer, core::UnitSystem::Metric),
                 QStringLiteral("nicht beantwortet"));
    installTranslators(QStringLiteral("en"));
    const QString answer =
        trajecta::ui::diagnosticMessage(r.tasks[0].answer, core::UnitSystem::Metric);
    QVERIFY2(!answer.isEmpty() && !answer.contains(QLatin1Char('{')) &&
                 answer.contains(QRegularExpression(QStringLiteral("^[0-9.]+ \\S+$"))),
             qPrintable(answer));
}

// What a student's copy's text would give away is worded by the core as catalogue notes
// (exercise.leak.*), so that Save as Exercise lists it in the interface's language, the
// text's place ("task closing, hint 1") included; the CLI prints the core's English.
void TestTranslations::secretsInTextAreTranslated()
{
    installTranslators(QStringLiteral("de"));
    // The IPTM example's notes print the true closing speed, 27 mph; so does a hint.
    trajecta::ui::SaveExerciseDialog dialog(core::readCaseFile(kIptm.toStdString()));
    trajecta::ui::ExerciseTaskEditor* t = dialog.addTask();
    const auto choose = [](QComboBox* box, const char* data) {
        box->setCurrentIndex(box->findData(QString::fromLatin1(data)));
        return box->currentIndex() >= 0;
    };
    t->id()->setText(QStringLiteral("closing"));
    t->question()->setPlainText(QStringLiteral("What closing speed does recorder B give?"));
    QVERIFY(choose(t->kind(), "edr"));
    QVERIFY(choose(t->name(), "closing_speed"));
    QVERIFY(choose(t->recorder(), "EDR B"));
    t->toleranceValue()->setValue(5.0);
    t->hints()->setPlainText(QStringLiteral("About 27 mph."));
    t->truth()->setChecked(true);
    t->truthValue()->setValue(27.0);
    QVERIFY(choose(t->truthUnit(), "mph"));
    t->truthSource()->setText(QStringLiteral("IPTM 2018 crash test 3"));
    dialog.brief()->setPlainText(QStringLiteral("IPTM 2018 test 3: the closing speed."));
    QString error;
    QVERIFY2(dialog.exercise(&error), qPrintable(error));
    const QStringList de = dialog.secretsInText();
    QVERIFY2(de.contains(QStringLiteral("Notizen: „27 mph“ verrät den gemessenen wahren Wert "
                                        "der Aufgabe closing (die Kopie für Lernende behält "
                                        "diesen Text)")),
             qPrintable(de.join('\n')));
    QVERIFY2(de.contains(QStringLiteral("Aufgabe closing, Hinweis 1: „27 mph“ verrät den "
                                        "gemessenen wahren Wert der Aufgabe closing (die Kopie "
                                        "für Lernende behält diesen Text)")),
             qPrintable(de.join('\n')));
    installTranslators(QStringLiteral("en"));
    QVERIFY2(dialog.secretsInText().contains(
                 QStringLiteral("task closing, hint 1: \"27 mph\" gives away the measured truth "
                                "of task closing (the student's copy keeps this text)")),
             qPrintable(dialog.secretsInText().join('\n')));

    // Every leak note of the catalogue, in both languages: translated, its place worded.
    std::vector<core::Diagnostic> notes;
    for (const core::DiagnosticTemplate& x : core::diagnosticCatalogue())
        if (std::string_view(x.code).rfind("exercise.leak.", 0) == 0)
            notes.push_back(
                core::Diagnostic{x.code,
                                 core::Severity::Warning,
                                 {},
                                 {core::DiagnosticArg::textArg("printed", "27 mph"),
                                  core::DiagnosticArg::textArg("task", "closing"),
                                  core::DiagnosticArg::count("hint", 2),
                                  core::DiagnosticArg::textArg("input", "vc0"),
                                  core::DiagnosticArg::textArg("truthTask", "closing"),
                                  core::DiagnosticArg::textArg("known", "closing_speed")}});
    QCOMPARE(notes.size(), std::size_t(15)); // 5 texts, 3 secrets
    const std::map<QString, QStringList> places{
        {QStringLiteral("de"),
         {QStringLiteral("Titel: "), QStringLiteral("Notizen: "),
          QStringLiteral("Aufgabenstellung: "), QStringLiteral("Aufgabe closing, Frage: "),
          QStringLiteral("Aufgabe closing, Hinweis 2: ")}},
        {QStringLiteral("es"),
         {QStringLiteral("título: "), QStringLiteral("notas: "), QStringLiteral("enunciado: "),
          QStringLiteral("tarea closing, pregunta: "),
          QStringLiteral("tarea closing, pista 2: ")}}};
    for (const auto& [language, starts] : places) {
        installTranslators(language);
        for (std::size_t i = 0; i < notes.size(); ++i) {
            const QString text =
                trajecta::ui::diagnosticMessage(notes[i], core::UnitSystem::Metric);
            const QString english =
                QString::fromStdString(core::diagnosticEnglish(notes[i], core::UnitSystem::Metric));
            QVERIFY2(text != english && text.startsWith(starts[int(i / 3)]) &&
                         text.contains(QStringLiteral("27 mph")) &&
                         !text.contains(QLatin1Char('{')),
                     qPrintable(language + QStringLiteral(": ") + text));
        }
    }
}

// An exercise's level is named by the core (core::exerciseLevelLabel, context
// "ExerciseLevel"), as its topic is: the gallery's cards and Save as Exercise's level list
// say it in the interface's language.
void TestTranslations::exerciseLevelsAreTranslated()
{
    const std::map<QString, QStringList> words{
        {QStringLiteral("de"),
         {QStringLiteral("Einstieg"), QStringLiteral("Fortgeschritten"),
          QStringLiteral("Experte")}},
        {QStringLiteral("es"),
         {QStringLiteral("inicial"), QStringLiteral("intermedio"), QStringLiteral("avanzado")}}};
    const std::vector<std::string>& levels = core::exerciseLevels();
    QCOMPARE(levels.size(), std::size_t(3));
    const std::vector<core::Exercise> all = trajecta::ui::bundledExercises();
    QVERIFY(!all.empty());
    for (const auto& [language, expected] : words) {
        installTranslators(language);
        for (std::size_t i = 0; i < levels.size(); ++i)
            QCOMPARE(trajecta::ui::levelText(levels[i]), expected[int(i)]);
        // Every card of the gallery ends with its exercise's level in the language.
        trajecta::ui::TrainingGallery gallery(all);
        QCOMPARE(gallery.cards()->count(), int(all.size()));
        for (int c = 0; c < gallery.cards()->count(); ++c) {
            const std::string& level = all[std::size_t(c)].spec.level;
            const auto at = std::find(levels.begin(), levels.end(), level);
            QVERIFY2(at != levels.end(), level.c_str());
            const QString card = gallery.cards()->item(c)->text();
            QVERIFY2(card.endsWith(QStringLiteral(" - ") + expected[int(at - levels.begin())]),
                     qPrintable(card));
        }
        trajecta::ui::SaveExerciseDialog dialog(core::readCaseFile(kS8.toStdString()));
        QCOMPARE(dialog.level()->count(), int(levels.size()));
        for (int l = 0; l < dialog.level()->count(); ++l) {
            QCOMPARE(dialog.level()->itemText(l), expected[l]);
            QCOMPARE(dialog.level()->itemData(l).toString(),
                     QString::fromStdString(levels[std::size_t(l)]));
        }
    }
    installTranslators(QStringLiteral("en"));
    for (const std::string& l : levels)
        QCOMPARE(trajecta::ui::levelText(l), QString::fromStdString(l));
}

void TestTranslations::cleanup()
{
    installTranslators(QStringLiteral("en"));
}

void TestTranslations::catalogueLoads_data()
{
    QTest::addColumn<QString>("language");
    for (const QString& l : kLanguages)
        QTest::newRow(qPrintable(l)) << l;
}

void TestTranslations::catalogueLoads()
{
    QFETCH(QString, language);
    QVERIFY(trajecta::ui::availableLanguages().contains(language));
    const auto installed = installTranslators(language);
    QCOMPARE(installed.language, language);
    QVERIFY(!installed.files.isEmpty());
    QCOMPARE(installed.files.first(), QStringLiteral(":/i18n/trajecta_%1.qm").arg(language));
    // Qt's own catalogue beside the program's, where the system has it.
    const QString qtbase = QLibraryInfo::path(QLibraryInfo::TranslationsPath) +
                           QStringLiteral("/qtbase_%1.qm").arg(language);
    if (QFile::exists(qtbase)) {
        QCOMPARE(installed.files.size(), 2);
        QCOMPARE(installed.files.at(1), qtbase);
        QVERIFY(QCoreApplication::translate("QPlatformTheme", "Cancel") != QLatin1String("Cancel"));
    }
    // A regional variant finds the language's catalogue; English loads none.
    QCOMPARE(installTranslators(language + QStringLiteral("_XX")).language, language);
    const auto english = installTranslators(QStringLiteral("en"));
    QCOMPARE(english.language, QStringLiteral("en"));
    QCOMPARE(english.files, QStringList{QStringLiteral(":/i18n/trajecta_en.qm")});
    QCOMPARE(QCoreApplication::translate("trajecta::ui::MainWindow", "&File"),
             QStringLiteral("&File"));
    QCOMPARE(trajecta::ui::languageDisplayName(QStringLiteral("de")), QStringLiteral("Deutsch"));
    QCOMPARE(trajecta::ui::languageDisplayName(QStringLiteral("es")), QStringLiteral("Español"));
}

void TestTranslations::mainWindowSpeaksTheLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("help");
    QTest::newRow("de") << QStringLiteral("de") << QStringLiteral("&Datei")
                        << QStringLiteral("&Hilfe");
    QTest::newRow("es") << QStringLiteral("es") << QStringLiteral("&Archivo")
                        << QStringLiteral("A&yuda");
}

void TestTranslations::mainWindowSpeaksTheLanguage()
{
    QFETCH(QString, language);
    QFETCH(QString, file);
    QFETCH(QString, help);
    installTranslators(language);
    trajecta::ui::MainWindow w;
    QStringList titles;
    for (QAction* a : w.menuBar()->actions())
        titles << a->text();
    QVERIFY2(titles.contains(file), qPrintable(titles.join(QLatin1Char('|'))));
    QVERIFY2(titles.contains(help), qPrintable(titles.join(QLatin1Char('|'))));
    QVERIFY(!titles.contains(QStringLiteral("&File")));
}

void TestTranslations::languageSwitchesLive()
{
    // Installing another language tells every widget (QEvent::LanguageChange), which is what
    // the settings dialog's choice relies on; the translations answer at once.
    trajecta::ui::MainWindow w;
    int changes = 0;
    struct Counter : QObject {
        int* n;
        explicit Counter(int* count) : n(count) {}
        bool eventFilter(QObject*, QEvent* e) override
        {
            if (e->type() == QEvent::LanguageChange)
                ++*n;
            return false;
        }
    } counter(&changes);
    w.installEventFilter(&counter);
    installTranslators(QStringLiteral("de"));
    QCoreApplication::processEvents();
    QVERIFY(changes > 0);
    QCOMPARE(QCoreApplication::translate("trajecta::ui::MainWindow", "&File"),
             QStringLiteral("&Datei"));
    changes = 0;
    installTranslators(QStringLiteral("es"));
    QCoreApplication::processEvents();
    QVERIFY(changes > 0);
    QCOMPARE(QCoreApplication::translate("trajecta::ui::MainWindow", "&File"),
             QStringLiteral("&Archivo"));
    // Only the new language's translators are in place: no German is left behind.
    QCOMPARE(QCoreApplication::translate("trajecta::ui::MainWindow", "&Help"),
             QStringLiteral("A&yuda"));
}

void TestTranslations::windowRetranslatesLive()
{
    // en -> de -> es -> en while a case is open with an edit on its undo stack: the menus,
    // a dock's title and a panel's label follow each switch; the case, the undo stack, the
    // unit system, the current tab and the layout stay; no window is left behind.
    installTranslators(QStringLiteral("en"));
    trajecta::ui::MainWindow w;
    QVERIFY(w.openFile(kS8, true));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    trajecta::ui::CaseDocument* doc = w.document();
    doc->setInputValue("mu", doc->inputSI("mu") * 1.1);
    doc->setUnitSystem(core::UnitSystem::Metric);
    const double mu = doc->inputSI("mu");
    const int undoCount = doc->undoStack()->count(), undoIndex = doc->undoStack()->index();
    auto* fitDock = w.findChild<QDockWidget*>(QStringLiteral("FitDock"));
    QVERIFY(fitDock);
    fitDock->raise();
    QCoreApplication::processEvents();
    QSize size = w.size();
    QHash<QString, std::pair<bool, Qt::DockWidgetArea>> docks;
    for (QDockWidget* d : w.findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly))
        docks.insert(d->objectName(), {d->isVisible(), w.dockWidgetArea(d)});
    const int windows = static_cast<int>(QApplication::topLevelWidgets().size());
    auto labels = [&w] {
        QStringList texts;
        for (const QLabel* l : w.parameterPanel()->findChildren<QLabel*>())
            texts << l->text();
        return texts;
    };
    for (const QString& language :
         {QStringLiteral("de"), QStringLiteral("es"), QStringLiteral("en")}) {
        installTranslators(language);
        const QString file = QCoreApplication::translate("trajecta::ui::MainWindow", "&File");
        const QString impact =
            QCoreApplication::translate("trajecta::ui::ParameterPanel", "Impact &type:");
        const QString parameters =
            QCoreApplication::translate("trajecta::ui::MainWindow", "Parameters");
        QCOMPARE(file != QLatin1String("&File"), language != QLatin1String("en"));
        QTRY_COMPARE(w.menuBar()->actions().value(0)->text(), file);
        QVERIFY2(labels().contains(impact), qPrintable(labels().join(QLatin1Char('|'))));
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("ParametersDock"));
        QVERIFY(dock);
        QCOMPARE(dock->windowTitle(), parameters);
        // One menu bar with one set of menus, one tool bar.
        QCOMPARE(w.findChildren<QMenuBar*>().size(), 1);
        QCOMPARE(w.menuBar()->actions().size(), 4);
        QCOMPARE(w.findChildren<QToolBar*>(Qt::FindDirectChildrenOnly).size(), 1);
        // The state is the document's and stays.
        QCOMPARE(w.document(), doc);
        QCOMPARE(doc->inputSI("mu"), mu);
        QCOMPARE(doc->undoStack()->count(), undoCount);
        QCOMPARE(doc->undoStack()->index(), undoIndex);
        QCOMPARE(doc->unitSystem(), core::UnitSystem::Metric);
        // The size stays, unless the language's longer words need more (its minimum).
        QCOMPARE(w.size(), size.expandedTo(w.layout()->minimumSize()));
        size = w.size(); // no further growth at the next switch
        for (const QDockWidget* d : w.findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
            QCOMPARE(d->isVisible(), docks.value(d->objectName()).first);
            QCOMPARE(w.dockWidgetArea(const_cast<QDockWidget*>(d)),
                     docks.value(d->objectName()).second);
        }
        QVERIFY(!fitDock->visibleRegion().isEmpty());
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        // No widget left behind (menus are top-level widgets too; none may be added).
        const int now = static_cast<int>(QApplication::topLevelWidgets().size());
        QVERIFY2(now <= windows, qPrintable(QStringLiteral("%1 > %2").arg(now).arg(windows)));
    }
    // Undo still works through the new Edit menu's action.
    QAction* undo = nullptr;
    for (QAction* a : w.menuBar()->actions().value(1)->menu()->actions())
        if (a->shortcut() == QKeySequence(QKeySequence::Undo))
            undo = a;
    QVERIFY(undo);
    undo->trigger();
    QCOMPARE(doc->undoStack()->index(), undoIndex - 1);
}

void TestTranslations::englishPlurals()
{
    // trajecta_en.ts has the English singular and plural of every message with a count that
    // German has, finished, and nothing else; English is loaded with it ("1 sample").
    QString error;
    const QList<TsMessage> english = readTs(tsPath(QStringLiteral("en")), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QList<TsMessage> german = readTs(tsPath(QStringLiteral("de")), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QSet<QString> counted, covered;
    for (const TsMessage& m : german)
        if (m.translations.size() > 1)
            counted.insert(m.context + QChar(0) + m.source);
    QVERIFY(counted.size() >= 5);
    for (const TsMessage& m : english) {
        QVERIFY2(m.type.isEmpty(), qPrintable(m.source));
        QCOMPARE(m.translations.size(), 2);
        // A count shown with %n, or a diagnostic template's {count} argument.
        QVERIFY2(m.source.contains(QLatin1String("%n")) || m.context == QLatin1String("Diagnostic"),
                 qPrintable(m.source));
        QVERIFY2(m.translations.at(0) != m.translations.at(1), qPrintable(m.source));
        for (const QString& t : m.translations) {
            QCOMPARE(percentMarkers(t), percentMarkers(m.source));
            QCOMPARE(otherMarkers(t), otherMarkers(m.source));
        }
        covered.insert(m.context + QChar(0) + m.source);
    }
    QCOMPARE(covered, counted);

    QCOMPARE(installTranslators(QStringLiteral("en")).language, QStringLiteral("en"));
    const char* context = "trajecta::ui::PedestrianSection";
    QCOMPARE(QCoreApplication::translate(context, "%n samples, seed %1", nullptr, 1).arg(7),
             QStringLiteral("1 sample, seed 7"));
    QCOMPARE(QCoreApplication::translate(context, "%n samples, seed %1", nullptr, 2).arg(7),
             QStringLiteral("2 samples, seed 7"));
    QCOMPARE(QCoreApplication::translate("trajecta::ui::TaskPanel", "%n task(s)", nullptr, 1),
             QStringLiteral("1 task"));
    QCOMPARE(QCoreApplication::translate("trajecta::ui::TaskPanel", "%n task(s)", nullptr, 3),
             QStringLiteral("3 tasks"));
    // An English system (no setting) loads the same plural forms.
    QCOMPARE(installTranslators(QStringLiteral("en_GB")).files,
             QStringList{QStringLiteral(":/i18n/trajecta_en.qm")});
}

void TestTranslations::diagnosticPlurals_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<int>("count");
    QTest::addColumn<QString>("expected"); ///< what the count's words read
    QTest::newRow("en 1") << QStringLiteral("en") << 1 << QStringLiteral("1 feasible part ");
    QTest::newRow("en 2") << QStringLiteral("en") << 2 << QStringLiteral("2 feasible parts ");
    QTest::newRow("en 0") << QStringLiteral("en") << 0 << QStringLiteral("0 feasible parts ");
    QTest::newRow("de 1") << QStringLiteral("de") << 1 << QStringLiteral("1 zulässigen Teil ");
    QTest::newRow("de 2") << QStringLiteral("de") << 2 << QStringLiteral("2 zulässige Teile ");
    QTest::newRow("es 1") << QStringLiteral("es") << 1 << QStringLiteral("1 parte factible ");
    QTest::newRow("es 2") << QStringLiteral("es") << 2 << QStringLiteral("2 partes factibles ");
}

void TestTranslations::diagnosticPlurals()
{
    // A template whose words follow a count: the core's English (the command line's text)
    // picks its singular or plural from the catalogue's data, the desktop the language's
    // plural form by the same count; in English both read the same.
    QFETCH(QString, language);
    QFETCH(int, count);
    QFETCH(QString, expected);
    core::Diagnostic d{
        "pedestrian.solve.feasible_parts", core::Severity::Note, "/pedestrian/solve", {}};
    d.args.push_back(core::DiagnosticArg::count("count", static_cast<std::size_t>(count)));
    d.args.push_back(core::DiagnosticArg::quantity("lo", 10.0, core::Dimension::Speed));
    d.args.push_back(core::DiagnosticArg::quantity("hi", 20.0, core::Dimension::Speed));
    d.args.push_back(core::DiagnosticArg::textArg("reason", "no launch"));
    installTranslators(language);
    const QString gui = trajecta::ui::diagnosticMessage(d, core::UnitSystem::Metric);
    QVERIFY2(gui.contains(expected), qPrintable(gui));
    if (language == QLatin1String("en")) {
        const QString cli =
            QString::fromStdString(core::diagnosticEnglish(d, core::UnitSystem::Metric));
        QVERIFY2(cli.contains(expected), qPrintable(cli));
        QCOMPARE(gui.section(QLatin1Char('('), 0, 0), cli.section(QLatin1Char('('), 0, 0));
    }
    // The fit's measurements too: the form follows {measured}, not {count}.
    core::Diagnostic few{
        "pedestrian.fit.few_measurements", core::Severity::Error, "/pedestrian/fit", {}};
    few.args.push_back(core::DiagnosticArg::count("measured", static_cast<std::size_t>(count)));
    few.args.push_back(core::DiagnosticArg::count("count", 3));
    if (language == QLatin1String("en"))
        QCOMPARE(QString::fromStdString(core::diagnosticEnglish(few, core::UnitSystem::Metric))
                     .section(QLatin1Char(':'), 0, 0),
                 count == 1 ? QStringLiteral("1 measurement for 3 free inputs")
                            : QStringLiteral("%1 measurements for 3 free inputs").arg(count));
    // Every template with a plural: in the catalogue, with its count argument, and an
    // English singular that differs from the plural in words only, not in placeholders.
    for (const core::DiagnosticPlural& p : core::diagnosticPlurals()) {
        const QString plural =
            QString::fromUtf8(core::diagnosticTemplate(std::string_view(p.code)));
        QVERIFY2(plural != QLatin1String(p.code), p.code);
        QVERIFY2(plural.contains(QLatin1Char('{') + QLatin1String(p.countArg) + QLatin1Char('}')),
                 p.code);
        QCOMPARE(otherMarkers(QString::fromUtf8(p.singular)), otherMarkers(plural));
        QVERIFY2(QString::fromUtf8(p.singular) != plural, p.code);
    }
}

void TestTranslations::edrRuleLabelsTranslated_data()
{
    catalogueLoads_data();
}

void TestTranslations::edrRuleLabelsTranslated()
{
    // Every label of the EDR rule table (the editors' definitions, the refusals and the
    // diagnostics' quantities) in the language, as the pedestrian ones (context Quantity).
    QFETCH(QString, language);
    installTranslators(language);
    QStringList english;
    for (const core::EdrInputRule& rule : core::edrInputRules()) {
        const QString translated = QCoreApplication::translate("Quantity", rule.label);
        if (translated == QLatin1String(rule.label))
            english << QLatin1String(rule.label);
    }
    QVERIFY2(english.isEmpty(), qPrintable(english.join(QStringLiteral(" | "))));
    // The EDR vehicle editor's row explains its weight with the translated label.
    trajecta::ui::MainWindow w;
    QVERIFY(w.openFile(kIptm, true));
    const QString weight =
        QCoreApplication::translate("Quantity", core::edrInputRule(core::EdrInput::Mass).label);
    QStringList tips;
    for (const QWidget* child : w.edrWorkspace()->findChildren<QWidget*>())
        if (child->objectName().startsWith(QLatin1String("EdrRow_")))
            for (const QWidget* part : child->findChildren<QWidget*>())
                tips << part->toolTip();
    QVERIFY(!tips.isEmpty());
    QVERIFY2(tips.join(QLatin1Char('\n')).contains(weight.toHtmlEscaped()),
             qPrintable(tips.join(QLatin1Char('\n'))));
}

void TestTranslations::mnemonicsUniquePerMenu_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    for (const QString& l : kLanguages)
        QTest::newRow(qPrintable(l)) << l;
}

void TestTranslations::mnemonicsUniquePerMenu()
{
    QFETCH(QString, language);
    installTranslators(language);
    trajecta::ui::MainWindow w;
    w.openFile(kS8, true);
    const QList<QAction*> menus = w.menuBar()->actions();
    QVERIFY(menus.size() >= 4);
    const QStringList clashes = mnemonicClashes(QStringLiteral("menu bar"), menus);
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QStringLiteral("; "))));
}

void TestTranslations::catalogueFinished_data()
{
    QTest::addColumn<QString>("language");
    for (const QString& l : kLanguages)
        QTest::newRow(qPrintable(l)) << l;
}

void TestTranslations::catalogueFinished()
{
    QFETCH(QString, language);
    QString error;
    const QList<TsMessage> messages = readTs(tsPath(language), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(messages.size() > 500);
    int unfinished = 0;
    QStringList stale;
    for (const TsMessage& m : messages) {
        if (m.type == QLatin1String("unfinished"))
            ++unfinished;
        else if (m.type == QLatin1String("vanished") || m.type == QLatin1String("obsolete"))
            stale << m.source;
    }
    qInfo("%s: %lld of %lld finished", qPrintable(language),
          static_cast<long long>(messages.size() - unfinished),
          static_cast<long long>(messages.size()));
    QVERIFY2(stale.isEmpty(), qPrintable(stale.join(QStringLiteral(" | "))));
    QVERIFY2(
        unfinished * 20 <= messages.size(),
        qPrintable(QStringLiteral("%1 of %2 unfinished").arg(unfinished).arg(messages.size())));
}

void TestTranslations::placeholdersKept_data()
{
    catalogueFinished_data();
}

void TestTranslations::placeholdersKept()
{
    QFETCH(QString, language);
    QString error;
    const QList<TsMessage> messages = readTs(tsPath(language), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QStringList wrong;
    for (const TsMessage& m : messages) {
        if (m.type == QLatin1String("unfinished"))
            continue;
        for (const QString& t : m.translations) {
            if (t.isEmpty())
                wrong << QStringLiteral("empty: %1").arg(m.source);
            else if (percentMarkers(t) != percentMarkers(m.source) ||
                     otherMarkers(t) != otherMarkers(m.source))
                wrong << QStringLiteral("%1 -> %2").arg(m.source, t);
        }
    }
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("\n"))));
}

void TestTranslations::everyLookupIsExtracted()
{
    // The program's strings as the running program asks for them: a string that tr() looks
    // up under a context lupdate did not write (tr() in a class without Q_OBJECT, a nested
    // class, a hand-written context) would never be translated.
    QString error;
    const QList<TsMessage> messages = readTs(tsPath(QStringLiteral("de")), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QSet<QString> known;
    for (const TsMessage& m : messages)
        known.insert(m.context + QChar(0) + m.source + QChar(0) + m.comment);

    auto* recorder = new RecordingTranslator;
    QCoreApplication::installTranslator(recorder);
    {
        trajecta::ui::MainWindow w;
        w.openFile(kS8, true);
        w.show();
        QCoreApplication::processEvents();
        const QTemporaryDir dir;
        for (const QString& c : {kS8, kIptm}) {
            trajecta::ui::ReportOptions o;
            o.run.samples = 500;
            o.caseFileName = QFileInfo(c).fileName();
            trajecta::ui::ReportWriter writer(core::readCaseFile(c.toStdString()), o);
            QVERIFY(writer.writePdf(dir.filePath(QFileInfo(c).baseName() + QStringLiteral(".pdf")),
                                    &error));
        }
        for (const core::DiagnosticTemplate& t : core::diagnosticCatalogue())
            trajecta::ui::diagnosticMessage(
                core::Diagnostic{t.code, core::Severity::Warning, {}, {}},
                core::UnitSystem::Imperial);
    }
    QCoreApplication::removeTranslator(recorder);
    const auto lookups = recorder->lookups();
    delete recorder;

    QStringList missing;
    int ours = 0;
    for (const auto& [context, source, comment] : lookups) {
        if (isQtContext(context))
            continue;
        ++ours;
        if (!known.contains(context + QChar(0) + source + QChar(0) + comment))
            missing << QStringLiteral("%1: %2").arg(context, source);
    }
    QVERIFY(ours > 300);
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QStringLiteral("\n"))));
}

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"
