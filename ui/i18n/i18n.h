// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The interface language: installs Trajecta's translations (translations/trajecta_*.ts,
// compiled into the program under :/i18n) together with Qt's own (qtbase_*.qm from
// QLibraryInfo::TranslationsPath, for the buttons and dialogs Qt draws), and switches them
// while the program runs.

#include <QString>
#include <QStringList>

namespace trajecta::ui {

/// What installTranslators() put in place.
struct InstalledTranslations {
    /// The language in effect, a BCP 47 name: "de", "es", or "en" when no translation of
    /// Trajecta matched (the source strings are English).
    QString language;
    /// The .qm files loaded, Trajecta's first (":/i18n/trajecta_de.qm", then Qt's, e.g.
    /// "/usr/share/qt6/translations/qtbase_de.qm"). For English only ":/i18n/trajecta_en.qm",
    /// the plural forms.
    QStringList files;
};

/// The interface languages Trajecta ships, as BCP 47 names: "en" first, then every
/// translation compiled into the program ("de", "es").
QStringList availableLanguages();

/// The language's name in that language, for a language choice ("Deutsch", "Español",
/// "English"); the code itself when Qt does not know it.
QString languageDisplayName(const QString& language);

/// Installs the translators for `language` ("de", "es", "de_AT"; "en" for the English
/// source strings). An empty `language` follows the system locale (its UI languages in order
/// of preference, e.g. from LANGUAGE or LANG). Translators installed by an earlier call are
/// removed first, so calling it again switches the language while the program runs: Qt then
/// sends QEvent::LanguageChange to every widget. Needs a QCoreApplication. Numbers keep
/// the system's format (QLocale), which is the user's, whatever the interface language.
InstalledTranslations installTranslators(const QString& language);

/// installTranslators(settings::language.get()): the user's choice, or the system's when the
/// setting is empty.
InstalledTranslations installTranslatorsFromSettings();

} // namespace trajecta::ui
