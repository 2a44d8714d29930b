// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR results of the open case, per recorder (docs/edr-offaxis.md): the reading in the
// recorder's and the vehicle's axes, R and |R|, the CG delta-V, the PDOF, the yaw-rate
// change, the lever arm, the effective-mass factor γ and the closing speed, with the Monte
// Carlo's 5-95 % ranges once one has run on the case as it is; below, every diagnostic of the
// analysis (near-singular geometry, a recorder in its zero box, pulse problems), the same
// findings `trajecta-cli run` prints, in the GUI's words.

#include "edr/analysis.h"

#include <QWidget>

#include <memory>

class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace trajecta::ui {

class CaseDocument;

class EdrResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit EdrResultsPanel(CaseDocument* doc, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }
    QListWidget* diagnosticsList() const { return m_diagnostics; }
    /// Shows the Monte Carlo ranges of `analysis` (of the case as it is); nullptr clears them.
    void setMonteCarlo(std::shared_ptr<const core::EdrAnalysis> analysis);
    /// Student mode (docs/exercises.md): concealed, the panel shows no result and no
    /// finding, only a Compute Results button, until the student computes them.
    void setConcealed(bool concealed);
    bool isConcealed() const { return m_concealed; }
    QPushButton* computeButton() const { return m_compute; }

signals:
    /// The student asked for the results (Compute Results).
    void computeRequested();

public slots:
    void refresh();

private:
    CaseDocument* m_doc;
    QTableWidget* m_table;
    QListWidget* m_diagnostics;
    std::shared_ptr<const core::EdrAnalysis> m_montecarlo;
    QWidget* m_concealedPage;
    QLabel* m_warningsLabel;
    QPushButton* m_compute;
    bool m_concealed = false;
};

} // namespace trajecta::ui
