// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Runs the full pedestrian analysis of a case (core/pedestrian/analysis.h: forward outputs,
// fit, solve, Type I, impact point, skid, uncertainty; the computation `trajecta-cli run`
// does) on a worker thread, with progress and cancel. The desktop application never poses
// a fit or a solve of its own: the fit and solve panels ask for this analysis and show its
// stages.

#include "casefile/casefile.h"
#include "output/runoptions.h"
#include "pedestrian/analysis.h"

#include <QObject>

#include <atomic>
#include <memory>

class QThread;

namespace trajecta::ui {

/// The Monte Carlo samples and seed of the desktop's analyses and reports of `c`: the user's
/// defaults (Edit > Settings), except where the case sets its own (its EDR section's
/// `montecarlo.samples` or `seed`), which win. The pedestrian section has no setting of its
/// own, so its Monte Carlo always takes the defaults (settings::monteCarloSamples, Seed).
core::RunOptions desktopRunOptions(const core::Case& c);

class AnalysisRunner : public QObject {
    Q_OBJECT
public:
    explicit AnalysisRunner(QObject* parent = nullptr);
    ~AnalysisRunner() override;

    bool isRunning() const { return m_running; }
    /// Starts the analysis of a copy of `pc`; `tag` comes back with the result (the
    /// document's revision). Monte Carlo samples and seed are the user's defaults
    /// (desktopRunOptions()), read when it starts.
    /// False when an analysis is already running.
    bool start(const core::PedestrianCase& pc, quint64 tag);
    /// Asks the running analysis to stop; it finishes with `cancelled` set.
    void cancel();

signals:
    void started();
    /// Overall progress in [0, 1], at most once per permille.
    void progress(double fraction);
    void finished(const trajecta::core::PedestrianAnalysis& analysis, quint64 tag);

private:
    void deliver(const core::PedestrianAnalysis& analysis, quint64 tag);

    QThread* m_thread;
    QObject* m_worker;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_running = false;
};

} // namespace trajecta::ui
