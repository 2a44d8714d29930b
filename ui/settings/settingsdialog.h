// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Edit > Settings: the user's defaults, each stored under its one key of
// document/settings.h. Nothing is written before OK; Cancel leaves every setting as it was.

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace trajecta::ui {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    /// What changed when OK was pressed, for the window to apply it.
    struct Changes {
        bool unitSystem = false;
        bool language = false;
        bool recentFilesLength = false;
        bool autosaveInterval = false;
    };

    explicit SettingsDialog(QWidget* parent = nullptr);

    /// Writes the values shown to the settings; what changed.
    Changes apply();
    /// The changes of the last OK (none before it).
    const Changes& changes() const { return m_changes; }

    /// Shows the stored settings again (dropping unapplied edits).
    void load();

    /// Upper bounds of the fields (also the tests' reference).
    static constexpr int kMaxRecentFilesLength = 30;
    static constexpr int kMaxAutosaveSeconds = 3600;
    static constexpr int kMinSamples = 100;
    static constexpr int kMaxSamples = 1000000;

signals:
    /// The recent-files list was cleared (at once, by the Clear button).
    void recentFilesCleared();

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    static QString seedToolTip();
    void restoreDefaults();
    void updateSeedState();
    void accept() override;

    QComboBox* m_units;
    QComboBox* m_language;
    QComboBox* m_paper;
    QSpinBox* m_samples;
    QLineEdit* m_seed;
    QSpinBox* m_recentLength;
    QPushButton* m_clearRecent;
    QSpinBox* m_autosave;
    QDialogButtonBox* m_buttons;
    QLabel* m_labels[7] = {};
    Changes m_changes;
};

} // namespace trajecta::ui
