// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "i18n/i18n.h"

#include "document/settings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QTranslator>

#include <vector>

namespace trajecta::ui {

namespace {

// Where qt_add_translations (ui/CMakeLists.txt) puts the compiled catalogues.
const QString kAppDirectory = QStringLiteral(":/i18n");
const QString kAppPrefix = QStringLiteral("trajecta_");

/// The translators of the last installTranslators() call. Parented to the application, so
/// they go with it; QPointer notices that.
std::vector<QPointer<QTranslator>>& installed()
{
    static std::vector<QPointer<QTranslator>> translators;
    return translators;
}

void removeInstalled()
{
    for (const QPointer<QTranslator>& t : installed()) {
        if (t) {
            QCoreApplication::removeTranslator(t);
            delete t;
        }
    }
    installed().clear();
}

/// "de-DE" (QLocale::uiLanguages) -> "de_DE" (the .qm file names).
QString fileLanguage(const QString& uiLanguage)
{
    QString name = uiLanguage;
    name.replace(QLatin1Char('-'), QLatin1Char('_'));
    return name;
}

bool isEnglish(const QString& language)
{
    return language == QLatin1String("en") || language.startsWith(QLatin1String("en_")) ||
           language.startsWith(QLatin1String("en-")) || language == QLatin1String("C");
}

/// Loads `prefix + language` from `directory`; QTranslator drops the "_DE" of "de_DE" when
/// only "de" exists. Returns nullptr when there is none.
QTranslator* load(const QString& prefix, const QString& language, const QString& directory)
{
    auto* translator = new QTranslator(QCoreApplication::instance());
    if (translator->load(prefix + language, directory))
        return translator;
    delete translator;
    return nullptr;
}

/// The languages to try, most preferred first: the one asked for, or the system's.
QStringList candidates(const QString& language)
{
    if (!language.isEmpty())
        return {fileLanguage(language)};
    QStringList out;
    for (const QString& l : QLocale::system().uiLanguages())
        out << fileLanguage(l);
    return out;
}

} // namespace

QStringList availableLanguages()
{
    QStringList codes;
    const QStringList files =
        QDir(kAppDirectory).entryList({kAppPrefix + QStringLiteral("*.qm")}, QDir::Files);
    for (const QString& f : files)
        codes << QFileInfo(f).completeBaseName().mid(kAppPrefix.size());
    // English, the source language, first; its catalogue holds only plural forms.
    codes.removeAll(QStringLiteral("en"));
    codes.sort();
    codes.prepend(QStringLiteral("en"));
    return codes;
}

QString languageDisplayName(const QString& language)
{
    // Qt names a language with its main country ("español de España"); a language choice
    // lists the language alone, as its speakers write it at the start of a list item.
    const QString code = fileLanguage(language).section(QLatin1Char('_'), 0, 0);
    if (isEnglish(code))
        return QStringLiteral("English");
    if (code == QLatin1String("de"))
        return QStringLiteral("Deutsch");
    if (code == QLatin1String("es"))
        return QStringLiteral("Espa\u00f1ol");
    const QLocale locale(code);
    const QString name = locale.nativeLanguageName();
    if (locale.language() == QLocale::C || name.isEmpty())
        return language;
    return locale.toUpper(name.left(1)) + name.mid(1);
}

InstalledTranslations installTranslators(const QString& language)
{
    removeInstalled();
    InstalledTranslations result{QStringLiteral("en"), {}};
    bool translated = false;
    for (const QString& candidate : candidates(language)) {
        // English is the source language: the user prefers it over any translation after it.
        if (isEnglish(candidate))
            break;
        QTranslator* app = load(kAppPrefix, candidate, kAppDirectory);
        if (!app)
            continue;
        const QString loaded = QFileInfo(app->filePath()).completeBaseName().mid(kAppPrefix.size());
        result.language = loaded;
        result.files << app->filePath();
        // Qt's own strings (standard buttons, the file and print dialogs). Installed first,
        // so that Trajecta's catalogue, searched first, wins for any shared context.
        const QString qtDirectory = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
        if (QTranslator* qt = load(QStringLiteral("qtbase_"), loaded, qtDirectory)) {
            QCoreApplication::installTranslator(qt);
            installed().push_back(qt);
            result.files << qt->filePath();
        }
        QCoreApplication::installTranslator(app);
        installed().push_back(app);
        translated = true;
        break;
    }
    // English: the source strings, and the plural forms of the messages with a count
    // ("1 sample", "2 samples"), which the source writes once.
    if (!translated) {
        if (QTranslator* en = load(kAppPrefix, QStringLiteral("en"), kAppDirectory)) {
            QCoreApplication::installTranslator(en);
            installed().push_back(en);
            result.files << en->filePath();
        }
    }
    // Interface numbers (tables, axes, labels, spin boxes) follow QLocale(): the system's
    // when the language is the system's, else the chosen language's, in the system's country
    // where that pair exists ("12,5 m" once German is chosen). Files always keep '.'.
    if (language.isEmpty())
        QLocale::setDefault(QLocale::system());
    else
        QLocale::setDefault(
            QLocale(QLocale(result.language).language(), QLocale::system().territory()));
    return result;
}

InstalledTranslations installTranslatorsFromSettings()
{
    return installTranslators(settings::language.get());
}

} // namespace trajecta::ui
