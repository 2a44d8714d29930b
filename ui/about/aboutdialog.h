// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Help > About Trajecta: what this program is and how it was built (for a report's
// appendix or a bug report), its licence with the full text, the components it is built
// from with their licences, and the published methods it implements.

#include <QDialog>

class QTabWidget;
class QTextBrowser;

namespace trajecta::ui {

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);

    /// Version, compiler, and the versions of Qt (built with and running), NLopt, Eigen and
    /// nlohmann-json, one per line.
    static QString buildInformation();
    /// The GNU General Public License, version 3 (the LICENSE file, compiled in).
    static QString licenceText();
    /// The homepage.
    static QString homepage();
    /// The sources of the methods, as HTML list items (docs/pedestrian-throw.md and
    /// docs/edr-offaxis.md cite the same).
    static QString citationsHtml();
    /// The components and their licences, as an HTML table.
    static QString componentsHtml();

    QTabWidget* tabs() const { return m_tabs; }

    /// Opens a window with the full licence text.
    void showLicence();

private:
    QTabWidget* m_tabs;
};

} // namespace trajecta::ui
