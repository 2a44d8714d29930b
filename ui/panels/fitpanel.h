// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The fit: choose the free inputs and their bounds (the case's `fit` block, edited through
// the document as undo steps), run the case's full analysis on the document's worker thread
// with progress and cancel (the fit is its fit stage: the problem the core builds from the
// case, pedestrian/problems.h, as `trajecta-cli run` fits it), then show Q, the residuals and
// how well each parameter is determined, and apply the fitted values as one undo step.

#include "pedestrian/fit.h"

#include <QWidget>

#include <map>
#include <string>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace trajecta::ui {

class CaseDocument;

class FitPanel : public QWidget {
    Q_OBJECT
public:
    explicit FitPanel(CaseDocument* doc, QWidget* parent = nullptr);
    ~FitPanel() override;

    bool isRunning() const { return m_running; }
    /// The fit problem the core poses for the case as it is now (free inputs, ties with the
    /// default a2 = a0, evidence), SI; empty when the case asks for no fit.
    core::PedestrianFitProblem problem() const;
    const core::PedestrianFitResult& lastResult() const { return m_result; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* applyButton() const { return m_apply; }

public slots:
    /// Starts the case's analysis (and so its fit) on the worker thread; false (with the
    /// reason shown) when the case's fit cannot run.
    bool runFit();
    void cancelFit();
    /// Writes the fitted inputs into the case as one undo step.
    void applyFit();

signals:
    void fitStarted();
    void fitProgress(double fraction);
    void fitFinished(bool ok);

private:
    struct Row {
        QCheckBox* free;
        QDoubleSpinBox* lo;
        QDoubleSpinBox* hi;
    };
    void connectDocument();
    void refreshSpec();
    void writeSpec();
    void analysisStarted();
    void analysisFinished();
    void showResult();
    QString summaryText() const;
    /// Fitted values that leave the uncertainty the case gives the input, in words.
    QStringList outsideUncertainty() const;
    /// True when the result is of the fit the case asks for now (the same free inputs):
    /// only then can it be applied.
    bool resultFitsCase() const;
    void refreshApply();
    void fillParameters();
    void fillResiduals();

    CaseDocument* m_doc;
    bool m_running = false; ///< this panel asked for the running analysis
    std::map<std::string, Row> m_rows;
    QCheckBox* m_tie;
    QLabel* m_evidence;
    QPushButton* m_run;
    QPushButton* m_stop;
    QPushButton* m_apply;
    QProgressBar* m_progress;
    QLabel* m_summary;
    QTableWidget* m_parameters;
    QTableWidget* m_residuals;
    core::PedestrianFitResult m_result;
    bool m_hasResult = false;
};

} // namespace trajecta::ui
