// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/analysisrunner.h"

#include "document/settings.h"

#include <QThread>

#include <algorithm>
#include <exception>

namespace trajecta::ui {

AnalysisRunner::AnalysisRunner(QObject* parent)
    : QObject(parent), m_thread(new QThread(this)), m_worker(new QObject),
      m_cancel(std::make_shared<std::atomic<bool>>(false))
{
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread->start();
}

AnalysisRunner::~AnalysisRunner()
{
    // The worker sees the flag at its next progress report; wait for it, so that nothing
    // is delivered to a destroyed runner.
    m_cancel->store(true);
    m_thread->quit();
    m_thread->wait();
}

core::RunOptions desktopRunOptions(const core::Case& c)
{
    core::RunOptions run;
    const core::EdrMonteCarloSpec* spec =
        c.edr && c.edr->montecarlo ? &*c.edr->montecarlo : nullptr;
    if (!spec || !spec->samples)
        run.samples = static_cast<std::size_t>(std::max(settings::monteCarloSamples.get(), 1));
    if (!spec || !spec->seed)
        run.seed = settings::monteCarloSeed.get();
    return run;
}

bool AnalysisRunner::start(const core::PedestrianCase& pc, quint64 tag)
{
    if (m_running)
        return false;
    m_running = true;
    m_cancel->store(false);
    emit started();

    // The worker gets a copy of the case and reports back by queued calls.
    auto cancel = m_cancel;
    AnalysisRunner* self = this;
    const auto samples = static_cast<std::size_t>(std::max(settings::monteCarloSamples.get(), 1));
    const std::uint64_t seed = settings::monteCarloSeed.get();
    QMetaObject::invokeMethod(m_worker, [self, pc, tag, cancel, samples, seed] {
        core::AnalysisOptions options;
        options.stages = core::AnalysisStages::Full;
        options.samples = samples;
        options.seed = seed;
        options.cancel = cancel.get();
        int lastPermille = -1;
        options.progress = [self, &lastPermille, cancel](double f) {
            const int permille = static_cast<int>(f * 1000);
            if (permille != lastPermille) {
                lastPermille = permille;
                QMetaObject::invokeMethod(
                    self, [self, f] { emit self->progress(f); }, Qt::QueuedConnection);
            }
            return !cancel->load();
        };
        core::PedestrianAnalysis analysis;
        try {
            analysis = core::analysePedestrian(pc, options);
        } catch (const std::exception& e) {
            // analysePedestrian does not throw for case content; anything else (out of
            // memory) is still shown, never lost.
            core::Diagnostic d{"pedestrian.error", core::Severity::Error, "/pedestrian", {}};
            d.args.push_back(core::DiagnosticArg::textArg("text", e.what()));
            analysis.diagnostics.push_back(std::move(d));
        }
        QMetaObject::invokeMethod(
            self, [self, analysis = std::move(analysis), tag] { self->deliver(analysis, tag); },
            Qt::QueuedConnection);
    });
    return true;
}

void AnalysisRunner::cancel()
{
    m_cancel->store(true);
}

void AnalysisRunner::deliver(const core::PedestrianAnalysis& analysis, quint64 tag)
{
    m_running = false;
    emit finished(analysis, tag);
}

} // namespace trajecta::ui
