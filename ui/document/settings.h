// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Every QSettings key of the program, declared once with its type and default (the way
// Tiled's SessionOption<T> does), so that a typo cannot create a second key silently.

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QVariant>

namespace trajecta::ui {

template <typename T> class SettingsOption {
public:
    SettingsOption(const char* key, T defaultValue) : m_key(key), m_default(std::move(defaultValue))
    {
    }
    T get() const
    {
        QSettings s;
        const QVariant v = s.value(QLatin1String(m_key));
        return v.isValid() && v.canConvert<T>() ? v.value<T>() : m_default;
    }
    void set(const T& value) const
    {
        QSettings s;
        s.setValue(QLatin1String(m_key), QVariant::fromValue(value));
    }
    const char* key() const { return m_key; }
    const T& defaultValue() const { return m_default; }

private:
    const char* m_key;
    T m_default;
};

namespace settings {
/// Most recently used case files, newest first.
inline const SettingsOption<QStringList> recentFiles{"files/recent", {}};
/// Folder of the last file opened or saved.
inline const SettingsOption<QString> lastDirectory{"files/lastDirectory", {}};
/// Main window geometry and dock/toolbar layout (QMainWindow::saveGeometry/saveState).
inline const SettingsOption<QByteArray> windowGeometry{"mainWindow/geometry", {}};
inline const SettingsOption<QByteArray> windowState{"mainWindow/state", {}};
/// How many recent files the File menu lists (user setting, 0..30; see recentFilesLength).
inline constexpr int kMaxRecentFiles = 8;
/// Length of the recent-files list shown in the File menu (0 hides it).
inline const SettingsOption<int> recentFilesLength{"files/recentLength", kMaxRecentFiles};
/// Display unit system of a new window: "imperial" or "metric" (case files stay SI).
inline const SettingsOption<QString> unitSystem{"display/unitSystem", QStringLiteral("imperial")};
/// Interface language as a BCP 47 name ("de", "es", "en"); empty follows the system locale.
inline const SettingsOption<QString> language{"display/language", {}};
/// Report paper size: "A4" or "Letter"; empty: by the locale (defaultReportPageSize()).
inline const SettingsOption<QString> paperSize{"report/paperSize", {}};
/// Default Monte Carlo sample count and seed for cases that do not set them.
inline const SettingsOption<int> monteCarloSamples{"analysis/monteCarloSamples", 10000};
inline const SettingsOption<qulonglong> monteCarloSeed{"analysis/monteCarloSeed", 1};
/// Autosave interval of unsaved work in seconds (0 switches autosave off).
inline const SettingsOption<int> autosaveIntervalSeconds{"files/autosaveIntervalSeconds", 60};
} // namespace settings

} // namespace trajecta::ui
