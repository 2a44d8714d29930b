// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The inverse problems: the impact speed from a measured throw distance s_p or from the
// rest separation d (the case's `solve` block), and the point of impact from an EDR speed
// (the case's `impact_point` block, with the EDR speed as v_c0). The panel edits those
// blocks through the document, as undo steps, and runs the case's full analysis on the
// document's worker thread: the solve, its Monte Carlo interval and the impact point are
// that analysis' stages, the numbers `trajecta-cli run` prints.

#include "units/units.h"

#include <QWidget>

#include <cmath>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace trajecta::core {
struct PedestrianAnalysis;
}

namespace trajecta::ui {

class CaseDocument;

class SolvePanel : public QWidget {
    Q_OBJECT
public:
    enum class Mode { SpeedFromThrow, SpeedFromSeparation, PointOfImpact };

    explicit SolvePanel(CaseDocument* doc, QWidget* parent = nullptr);

    void setMode(Mode m);
    Mode mode() const;
    bool isRunning() const { return m_running; }
    /// The speed the last solve found (SI), NaN when there is none.
    double solvedSpeed() const { return m_speed; }
    QLabel* resultLabel() const { return m_result; }
    QDoubleSpinBox* targetBox() const { return m_target; }
    QDoubleSpinBox* edrSpeedBox() const { return m_edr; }
    QDoubleSpinBox* restBox() const { return m_rest; }
    QPushButton* runButton() const { return m_run; }

public slots:
    /// Writes the mode's block into the case and starts its analysis; false (with the
    /// reason shown) when it cannot start.
    bool runSolve();
    void cancelSolve();
    /// Writes the solved speed into the inputs as one undo step.
    void applySpeed();

signals:
    void solveStarted();
    /// `ok`: the speed (or the point of impact) was found.
    void solveFinished(bool ok);

private:
    void refreshUnits();
    void modeChanged();
    void writeImpactPoint();
    void analysisStarted();
    void analysisFinished();
    QString solveText(const core::PedestrianAnalysis& a) const;
    QString uncertaintyText(const core::PedestrianAnalysis& a) const;
    QString impactPointText(const core::PedestrianAnalysis& a) const;
    void clearResult();

    CaseDocument* m_doc;
    QComboBox* m_mode;
    QLabel* m_targetLabel;
    QDoubleSpinBox* m_target;
    QLabel* m_restLabel;
    QDoubleSpinBox* m_rest;
    QLabel* m_edrLabel;
    QDoubleSpinBox* m_edr;
    QPushButton* m_run;
    QPushButton* m_stop;
    QPushButton* m_apply;
    QProgressBar* m_progress;
    QLabel* m_result;
    bool m_running = false; ///< this panel asked for the running analysis
    double m_speed = std::nan("");
    /// The unit system the boxes show their values in: a unit switch converts a typed
    /// target from it, so that the box keeps the same physical value.
    core::UnitSystem m_boxUnits = core::UnitSystem::Imperial;
    double m_targetPrefill = std::nan(""); ///< the target modeChanged() showed, SI
};

} // namespace trajecta::ui
