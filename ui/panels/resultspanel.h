// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The document's analysis (the core's, as `trajecta-cli run` computes it): every forward
// output beside the measured value and the residual, and every diagnostic in the GUI's
// words: errors, warnings (inputs outside the validated ranges, assumptions the case
// breaks, the lower-bound nature of a vaulted rider's speed) and method notes.

#include <QWidget>

class QLabel;
class QListWidget;
class QTableWidget;

namespace trajecta::ui {

class CaseDocument;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(CaseDocument* doc, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }
    QListWidget* warnings() const { return m_warnings; }
    /// Says whether the numbers are the live forward stage or a full analysis.
    QLabel* stageLabel() const { return m_stage; }

private:
    void refresh();
    void refreshTable();
    void refreshDiagnostics();

    CaseDocument* m_doc;
    QTableWidget* m_table;
    QLabel* m_stage;
    QListWidget* m_warnings;
};

} // namespace trajecta::ui
