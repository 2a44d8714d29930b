// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The Monte Carlo of the EDR analysis (docs/edr-offaxis.md, "Uncertainty: Monte Carlo") on
// a worker thread, with progress and cancel: the analysis `trajecta-cli run` computes, with
// the case's samples and seed. Per recorder, histograms of Δv_x^CG, Δv_y^CG and the closing
// speed (render::HistogramFigure: best estimate, min/max, p05/p95 and an optional known true
// value marked), and a summary of every recorder's estimate with its range, its raw reading
// and the reference value (render::EdrSummaryFigure). An edit makes the results stale.

#include "edr/analysis.h"
#include "render/edrsummaryfigure.h"
#include "views/figureview.h"

#include <QWidget>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QThread;

namespace trajecta::ui {

class CaseDocument;
class HistogramView;

/// The summary chart on screen.
class EdrSummaryView : public FigureView {
    Q_OBJECT
public:
    explicit EdrSummaryView(QWidget* parent = nullptr);
    void setData(const render::EdrSummaryData& data, core::UnitSystem units);
    const render::EdrSummaryFigure* summaryFigure() const { return m_figure; }
    QSize sizeHint() const override { return QSize(520, 220); }

private:
    render::EdrSummaryFigure* m_figure;
};

class EdrMonteCarloPanel : public QWidget {
    Q_OBJECT
public:
    explicit EdrMonteCarloPanel(CaseDocument* doc, QWidget* parent = nullptr);
    ~EdrMonteCarloPanel() override;

    /// Starts the Monte Carlo of the case as it is; false when one is running or there is
    /// no EDR section.
    bool start();
    void cancel();
    bool isRunning() const { return m_running; }
    /// The last finished analysis, of the case as it is (nullptr when stale or none).
    std::shared_ptr<const core::EdrAnalysis> result() const { return m_result; }
    /// True when the last run was cancelled.
    bool wasCancelled() const { return m_cancelled; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancelButton; }
    QComboBox* recorderBox() const { return m_recorder; }
    HistogramView* histogram(int k) const { return m_histograms[static_cast<size_t>(k)]; }
    EdrSummaryView* summaryView() const { return m_summary; }
    /// Student mode (docs/exercises.md): concealed, the summary chart does not show the
    /// recorders' estimates until the student computes them or runs the Monte Carlo.
    void setConcealed(bool concealed);
    bool isConcealed() const { return m_concealed; }
    /// A value marked on a chart (a revealed exercise task, render/referencemark.h): on the
    /// histogram `chart` (0 Δv_x^CG, 1 Δv_y^CG, 2 closing speed) while `recorder`'s are
    /// shown, or (chart 3) on the summary chart.
    struct Reference {
        std::string recorder;
        int chart = 0;
        render::ReferenceMark mark;
    };
    void setReferenceMarks(std::vector<Reference> marks);
    const std::vector<Reference>& referenceMarks() const { return m_marks; }

signals:
    void finished(std::shared_ptr<const trajecta::core::EdrAnalysis> analysis);
    void progress(double fraction);

private:
    void arrived(std::shared_ptr<const core::EdrAnalysis> analysis, quint64 edit);
    void showRecorder();
    void showSummary();
    void rebuildRecorders();
    /// The case's known true values (edr/case.h) into the fields, and an edit of a field
    /// into the case as one undo step.
    void showKnown();
    void editKnown();

    CaseDocument* m_doc;
    QPushButton* m_run;
    QPushButton* m_cancelButton;
    QProgressBar* m_bar;
    QLabel* m_status;
    QComboBox* m_recorder;
    std::array<HistogramView*, 3> m_histograms{};
    std::array<QCheckBox*, 3> m_knownBoxes{};
    std::array<QDoubleSpinBox*, 3> m_known{};
    QCheckBox* m_referenceBox;
    QDoubleSpinBox* m_reference;
    EdrSummaryView* m_summary;
    QThread* m_thread;
    QObject* m_worker;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<const core::EdrAnalysis> m_result;
    bool m_running = false;
    bool m_cancelled = false;
    quint64 m_edit = 0;          ///< counts the EDR edits, to tell a stale result
    std::string m_runInputs;     ///< the case the last run sampled, known values left out
    bool m_showingKnown = false; ///< showKnown() is filling the fields
    bool m_concealed = false;
    std::vector<Reference> m_marks;
};

} // namespace trajecta::ui
