// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Edit > Settings (each key of document/settings.h, applied on OK, kept across a restart)
// and Help > About (licence, components, citations, About Qt), offscreen.

#include "about/aboutdialog.h"
#include "casefile/casefile.h"
#include "document/analysisrunner.h"
#include "document/casedocument.h"
#include "document/settings.h"
#include "i18n/i18n.h"
#include "mainwindow.h"
#include "report/reportwriter.h"
#include "settings/settingsdialog.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>

using namespace trajecta;

namespace {

template <typename W> W* field(QWidget* dialog, const char* name)
{
    return dialog->findChild<W*>(QLatin1String(name));
}

void choose(QComboBox* box, const QString& data)
{
    const int i = box->findData(data);
    QVERIFY2(i >= 0, qPrintable(data));
    box->setCurrentIndex(i);
}

QPushButton* okButton(QWidget* dialog)
{
    return dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

QString plain(const QTextBrowser* b)
{
    return b ? b->toPlainText() : QString();
}

} // namespace

class TestSettingsDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void showsTheDefaults();
    void settingsSurviveARestart();
    void cancelChangesNothing();
    void clearEmptiesTheRecentList();
    void seedMustBeAWholeNumber();
    void languageListIsTheProgramsOwn();
    void languageAppliesAtOnce();
    void okAppliesToTheWindow();
    void paperSizeDrivesTheReport_data();
    void paperSizeDrivesTheReport();
    void monteCarloDefaultsDriveTheAnalysis();
    void aboutShowsLicenceAndCitations();

private:
    QTemporaryDir m_config;
};

void TestSettingsDialog::initTestCase()
{
    QVERIFY(m_config.isValid());
    qputenv("XDG_CONFIG_HOME", m_config.path().toLocal8Bit());
    qputenv("XDG_DATA_HOME", m_config.filePath(QStringLiteral("data")).toLocal8Bit());
    QApplication::setApplicationName(QStringLiteral("Trajecta"));
    QApplication::setOrganizationName(QStringLiteral("Trajecta"));
    QVERIFY(QSettings().fileName().startsWith(m_config.path()));
}

void TestSettingsDialog::init()
{
    QSettings().clear();
}

void TestSettingsDialog::showsTheDefaults()
{
    ui::SettingsDialog d;
    QCOMPARE(field<QComboBox>(&d, "unitSystem")->currentData().toString(),
             ui::settings::unitSystem.defaultValue());
    QCOMPARE(field<QComboBox>(&d, "language")->currentData().toString(), QString());
    // The paper by the locale until the user chooses one.
    QCOMPARE(field<QComboBox>(&d, "paperSize")->currentData().toString(), QString());
    QCOMPARE(field<QSpinBox>(&d, "monteCarloSamples")->value(), 10000);
    QCOMPARE(field<QLineEdit>(&d, "monteCarloSeed")->text(), QStringLiteral("1"));
    QCOMPARE(field<QSpinBox>(&d, "recentFilesLength")->value(), ui::settings::kMaxRecentFiles);
    QCOMPARE(field<QSpinBox>(&d, "autosaveInterval")->value(), 60);
    // The system's language, then English, German and Spanish.
    QComboBox* language = field<QComboBox>(&d, "language");
    QCOMPARE(language->count(), 4);
    QCOMPARE(language->itemText(2), QStringLiteral("Deutsch"));
    QCOMPARE(language->itemText(3), QStringLiteral("Espa\u00f1ol"));
}

void TestSettingsDialog::settingsSurviveARestart()
{
    {
        ui::SettingsDialog d;
        choose(field<QComboBox>(&d, "unitSystem"), QStringLiteral("metric"));
        choose(field<QComboBox>(&d, "language"), QStringLiteral("es"));
        choose(field<QComboBox>(&d, "paperSize"), QStringLiteral("Letter"));
        field<QSpinBox>(&d, "monteCarloSamples")->setValue(25000);
        field<QLineEdit>(&d, "monteCarloSeed")->setText(QStringLiteral("18446744073709551615"));
        field<QSpinBox>(&d, "recentFilesLength")->setValue(12);
        field<QSpinBox>(&d, "autosaveInterval")->setValue(0);
        okButton(&d)->click();
        QCOMPARE(d.result(), int(QDialog::Accepted));
        QVERIFY(d.changes().unitSystem && d.changes().language && d.changes().autosaveInterval);
    }
    // On disk, as the next start reads it.
    QSettings file(QSettings().fileName(), QSettings::IniFormat);
    QCOMPARE(file.value(QLatin1String(ui::settings::unitSystem.key())).toString(),
             QStringLiteral("metric"));
    QCOMPARE(file.value(QLatin1String(ui::settings::autosaveIntervalSeconds.key())).toInt(), 0);
    QCOMPARE(file.value(QLatin1String(ui::settings::monteCarloSeed.key())).toULongLong(),
             18446744073709551615ULL);

    ui::SettingsDialog again;
    QCOMPARE(field<QComboBox>(&again, "unitSystem")->currentData().toString(),
             QStringLiteral("metric"));
    QCOMPARE(field<QComboBox>(&again, "language")->currentData().toString(), QStringLiteral("es"));
    QCOMPARE(field<QComboBox>(&again, "paperSize")->currentData().toString(),
             QStringLiteral("Letter"));
    QCOMPARE(field<QSpinBox>(&again, "monteCarloSamples")->value(), 25000);
    QCOMPARE(field<QLineEdit>(&again, "monteCarloSeed")->text(),
             QStringLiteral("18446744073709551615"));
    QCOMPARE(field<QSpinBox>(&again, "recentFilesLength")->value(), 12);
    QCOMPARE(field<QSpinBox>(&again, "autosaveInterval")->value(), 0);
    QCOMPARE(field<QSpinBox>(&again, "autosaveInterval")->text(), QStringLiteral("Off"));
    QCOMPARE(ui::settings::language.get(), QStringLiteral("es"));
}

void TestSettingsDialog::cancelChangesNothing()
{
    ui::SettingsDialog d;
    choose(field<QComboBox>(&d, "unitSystem"), QStringLiteral("metric"));
    field<QSpinBox>(&d, "autosaveInterval")->setValue(300);
    d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Cancel)->click();
    QCOMPARE(d.result(), int(QDialog::Rejected));
    QCOMPARE(ui::settings::unitSystem.get(), QStringLiteral("imperial"));
    QCOMPARE(ui::settings::autosaveIntervalSeconds.get(), 60);
    QVERIFY(!QSettings().contains(QLatin1String(ui::settings::unitSystem.key())));
}

void TestSettingsDialog::clearEmptiesTheRecentList()
{
    ui::settings::recentFiles.set(
        {QStringLiteral("/tmp/a.trajecta.json"), QStringLiteral("/tmp/b.trajecta.json")});
    ui::SettingsDialog d;
    auto* clear = field<QPushButton>(&d, "clearRecentFiles");
    QVERIFY(clear->isEnabled());
    QSignalSpy cleared(&d, &ui::SettingsDialog::recentFilesCleared);
    clear->click();
    QCOMPARE(cleared.size(), 1);
    QVERIFY(ui::settings::recentFiles.get().isEmpty());
    QVERIFY(!clear->isEnabled());
}

void TestSettingsDialog::seedMustBeAWholeNumber()
{
    ui::SettingsDialog d;
    auto* seed = field<QLineEdit>(&d, "monteCarloSeed");
    seed->setText(QStringLiteral("99999999999999999999")); // above 2^64 - 1
    QVERIFY(!okButton(&d)->isEnabled());
    seed->setText(QStringLiteral("42"));
    QVERIFY(okButton(&d)->isEnabled());
    seed->clear();
    QVERIFY(!okButton(&d)->isEnabled());
}

void TestSettingsDialog::languageListIsTheProgramsOwn()
{
    // The choices are i18n's list (a language compiled in is offered without an edit here),
    // each code once, named by i18n; no note asks for a restart.
    ui::SettingsDialog d;
    QComboBox* language = field<QComboBox>(&d, "language");
    const QStringList codes = ui::availableLanguages();
    QCOMPARE(codes.size(), QSet<QString>(codes.begin(), codes.end()).size());
    QCOMPARE(language->count(), codes.size() + 1);
    QCOMPARE(language->itemData(0).toString(), QString());
    for (int i = 0; i < codes.size(); ++i) {
        QCOMPARE(language->itemData(i + 1).toString(), codes.at(i));
        QCOMPARE(language->itemText(i + 1), ui::languageDisplayName(codes.at(i)));
    }
    QVERIFY(!field<QLabel>(&d, "languageNote"));
    for (const QLabel* l : d.findChildren<QLabel*>())
        QVERIFY2(!l->text().contains(QLatin1String("restart")), qPrintable(l->text()));
}

void TestSettingsDialog::languageAppliesAtOnce()
{
    // Choosing German and pressing OK switches the open window's menus without a restart;
    // English again switches them back.
    ui::MainWindow window;
    window.show();
    for (const QString& code : {QStringLiteral("de"), QStringLiteral("en")}) {
        bool shown = false;
        QTimer::singleShot(100, [&] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (w->objectName() == QLatin1String("SettingsDialog") && w->isVisible()) {
                    shown = true;
                    choose(field<QComboBox>(w, "language"), code);
                    okButton(w)->click();
                }
        });
        window.showSettings();
        QVERIFY(shown);
        QCOMPARE(ui::settings::language.get(), code);
        const QString file =
            code == QLatin1String("de") ? QStringLiteral("&Datei") : QStringLiteral("&File");
        QTRY_COMPARE(window.menuBar()->actions().value(0)->text(), file);
    }
}

void TestSettingsDialog::okAppliesToTheWindow()
{
    ui::settings::recentFiles.set({QStringLiteral("/tmp/1.trajecta.json"),
                                   QStringLiteral("/tmp/2.trajecta.json"),
                                   QStringLiteral("/tmp/3.trajecta.json")});
    ui::MainWindow window;
    QCOMPARE(window.document()->unitSystem(), core::UnitSystem::Imperial);
    QMenu* recent = nullptr;
    for (QMenu* m : window.findChildren<QMenu*>())
        if (m->title().contains(QLatin1String("Recent")))
            recent = m;
    QVERIFY(recent);
    QCOMPARE(recent->actions().size(), 3);

    bool shown = false;
    QTimer::singleShot(100, [&] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (w->objectName() == QLatin1String("SettingsDialog") && w->isVisible()) {
                shown = true;
                choose(field<QComboBox>(w, "unitSystem"), QStringLiteral("metric"));
                field<QSpinBox>(w, "recentFilesLength")->setValue(2);
                field<QSpinBox>(w, "autosaveInterval")->setValue(5);
                okButton(w)->click();
            }
    });
    QAction* settingsAction = nullptr;
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text().contains(QLatin1String("Settings")))
            settingsAction = a;
    QVERIFY(settingsAction);
    settingsAction->trigger();
    QVERIFY(shown);
    QCOMPARE(window.document()->unitSystem(), core::UnitSystem::Metric);
    QCOMPARE(recent->actions().size(), 2);
    QCOMPARE(ui::settings::autosaveIntervalSeconds.get(), 5);
    // A new window starts in the chosen units.
    ui::MainWindow second;
    QCOMPARE(second.document()->unitSystem(), core::UnitSystem::Metric);
}

void TestSettingsDialog::paperSizeDrivesTheReport_data()
{
    QTest::addColumn<QString>("paper");
    QTest::addColumn<QString>("mediaBox"); ///< the PDF page in points
    QTest::newRow("Letter") << QStringLiteral("Letter") << QStringLiteral("0 0 612 792");
    QTest::newRow("A4") << QStringLiteral("A4") << QStringLiteral("0 0 595 842");
    const bool letter = ui::defaultReportPageSize() == QPageSize::Letter;
    QTest::newRow("locale") << QString()
                            << (letter ? QStringLiteral("0 0 612 792")
                                       : QStringLiteral("0 0 595 842"));
}

void TestSettingsDialog::paperSizeDrivesTheReport()
{
    // The Settings dialog's paper is the page of File > Export Report (and of Print).
    QFETCH(QString, paper);
    QFETCH(QString, mediaBox);
    ui::settings::paperSize.set(paper);
    ui::settings::monteCarloSamples.set(200); // a short report
    ui::MainWindow window;
    QVERIFY(window.openFile(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json"),
                            true));
    const QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    QString error;
    QVERIFY2(window.exportReport(pdf, &error), qPrintable(error));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    const QRegularExpression box(QStringLiteral("/MediaBox \\[([0-9. ]+)\\]"));
    QStringList boxes;
    for (auto it = box.globalMatch(QString::fromLatin1(bytes)); it.hasNext();) {
        QStringList numbers; // "0 0 612.000000 792.000000" -> "0 0 612 792"
        for (const QString& n : it.next().captured(1).simplified().split(QLatin1Char(' ')))
            numbers << QString::number(qRound(n.toDouble()));
        boxes << numbers.join(QLatin1Char(' '));
    }
    QVERIFY(!boxes.isEmpty());
    boxes.removeDuplicates();
    QCOMPARE(boxes, QStringList{mediaBox});
}

void TestSettingsDialog::monteCarloDefaultsDriveTheAnalysis()
{
    // The samples and seed of the Settings dialog are the desktop's Monte Carlo where the
    // case sets none; the case's own (its EDR section's montecarlo) win.
    ui::settings::monteCarloSamples.set(300);
    ui::settings::monteCarloSeed.set(42);
    ui::MainWindow window;
    QVERIFY(window.openFile(QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json"),
                            true));
    ui::CaseDocument* doc = window.document();
    QSignalSpy finished(doc, &ui::CaseDocument::fullAnalysisFinished);
    QVERIFY(doc->startFullAnalysis());
    QVERIFY(finished.wait(120000));
    const core::PedestrianAnalysis* a = doc->lastFullAnalysis();
    QVERIFY(a && a->uncertainty && a->uncertainty->montecarlo);
    QCOMPARE(a->uncertainty->montecarlo->requested, std::size_t(300));
    QCOMPARE(a->uncertainty->montecarlo->seed, std::uint64_t(42));

    const core::RunOptions pedestrian = ui::desktopRunOptions(doc->caseData());
    QCOMPARE(pedestrian.samples, std::optional<std::size_t>(300));
    QCOMPARE(pedestrian.seed, std::optional<std::uint64_t>(42));
    // IPTM's case file sets samples 100000 and seed 2018: nothing is passed, they stand.
    const core::Case iptm =
        core::readCaseFile(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");
    QVERIFY(iptm.edr && iptm.edr->montecarlo && iptm.edr->montecarlo->samples);
    const core::RunOptions edr = ui::desktopRunOptions(iptm);
    QVERIFY(!edr.samples);
    QVERIFY(!edr.seed);
    QCOMPARE(edr.samplesOr(*iptm.edr->montecarlo->samples), std::size_t(100000));
}

void TestSettingsDialog::aboutShowsLicenceAndCitations()
{
    ui::AboutDialog about;
    about.show();
    QVERIFY(QTest::qWaitForWindowExposed(&about));
    const QString text = plain(about.findChild<QTextBrowser*>(QStringLiteral("aboutText")));
    QVERIFY2(text.contains(QLatin1String("GPL-3.0-or-later")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral(TRAJECTA_VERSION)));
    QVERIFY(text.contains(QLatin1String("https://")));

    const QString build = plain(about.findChild<QTextBrowser*>(QStringLiteral("buildText")));
    for (const char* part : {"Compiler:", "Qt:", "NLopt: 2.", "Eigen: 3.", "nlohmann-json: 3."})
        QVERIFY2(build.contains(QLatin1String(part)), qPrintable(build));
    QVERIFY(build.contains(QString::fromLatin1(qVersion())));

    const QString components =
        plain(about.findChild<QTextBrowser*>(QStringLiteral("componentsText")));
    for (const char* part : {"Qt 6", "LGPL-3.0", "Qt Charts", "GPL-3.0-only", "Eigen", "MPL-2.0",
                             "NLopt", "LGPL-2.1-or-later", "MIT", "nlohmann-json"})
        QVERIFY2(components.contains(QLatin1String(part)), part);

    const QString citations =
        plain(about.findChild<QTextBrowser*>(QStringLiteral("citationsText")));
    for (const char* part :
         {"Han and R. M. Brach", "SAE technical paper 2001-01-0898", "Wood", "Simms", "Searle",
          "SAE 831622", "SAE 930659", "Scurlock", "hal-02319921", "SAE 970951"})
        QVERIFY2(citations.contains(QLatin1String(part)), part);

    // The licence text itself, compiled in.
    QVERIFY(ui::AboutDialog::licenceText().contains(QLatin1String("GNU GENERAL PUBLIC LICENSE")));
    QVERIFY(ui::AboutDialog::licenceText().contains(QLatin1String("Version 3, 29 June 2007")));
    about.findChild<QPushButton*>(QStringLiteral("showLicence"))->click();
    auto* licence = about.findChild<QDialog*>(QStringLiteral("LicenceDialog"));
    QVERIFY(licence && licence->isVisible());
    QVERIFY(licence->findChild<QPlainTextEdit*>()->toPlainText().contains(
        QLatin1String("TERMS AND CONDITIONS")));
    licence->close();

    QVERIFY(about.findChild<QPushButton*>(QStringLiteral("aboutQt")));
    QCOMPARE(about.tabs()->count(), 4);
}

QTEST_MAIN(TestSettingsDialog)
#include "test_settingsdialog.moc"
