// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/edrmontecarlopanel.h"

#include "casefile/edrsection.h"
#include "document/casedocument.h"
#include "render/displayunits.h"
#include "views/histogramview.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QThread>
#include <QVBoxLayout>

#include <cmath>
#include <exception>

namespace trajecta::ui {

namespace {
constexpr core::EdrOutput kOutputs[3] = {core::EdrOutput::DvCgX, core::EdrOutput::DvCgY,
                                         core::EdrOutput::ClosingSpeed};

/// The case as the Monte Carlo sees it: everything but the known true values, which no
/// result depends on (an edit of them keeps the results).
std::string monteCarloInputs(const core::EdrCase& edr)
{
    core::EdrCase c = edr;
    c.known = {};
    return core::edrCaseToJson(c).dump();
}

/// The known values of the case, in the order of the panel's fields: Δv_x^CG, Δv_y^CG,
/// closing speed, reference |Δv^CG|.
std::array<std::optional<core::Quantity>*, 4> knownFields(core::EdrKnownValues& k)
{
    return {&k.dvCgX, &k.dvCgY, &k.closingSpeed, &k.dvCg};
}
} // namespace

EdrSummaryView::EdrSummaryView(QWidget* parent)
    : FigureView(std::make_unique<render::EdrSummaryFigure>(), parent)
{
    setObjectName(QStringLiteral("EdrSummaryView"));
    setAccessibleName(tr("Monte Carlo summary of every recorder"));
    m_figure = static_cast<render::EdrSummaryFigure*>(mutableFigure());
}

void EdrSummaryView::setData(const render::EdrSummaryData& data, core::UnitSystem units)
{
    m_figure->setData(data, units);
    update();
}

EdrMonteCarloPanel::EdrMonteCarloPanel(CaseDocument* doc, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_thread(new QThread(this)), m_worker(new QObject),
      m_cancel(std::make_shared<std::atomic<bool>>(false))
{
    setObjectName(QStringLiteral("EdrMonteCarloPanel"));
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread->start();

    m_run = new QPushButton(tr("Run Monte Carlo"));
    m_run->setObjectName(QStringLiteral("RunEdrMonteCarlo"));
    m_cancelButton = new QPushButton(tr("Cancel"));
    m_cancelButton->setEnabled(false);
    m_bar = new QProgressBar;
    m_bar->setRange(0, 1000);
    m_bar->setTextVisible(false);
    m_status = new QLabel(tr("Not run: the ranges need the Monte Carlo."));
    m_status->setWordWrap(true);
    m_recorder = new QComboBox;
    m_recorder->setAccessibleName(tr("Recorder of the histograms"));
    auto* top = new QHBoxLayout;
    top->addWidget(m_run);
    top->addWidget(m_cancelButton);
    top->addWidget(m_bar, 1);
    auto* known = new QGridLayout;
    const QString names[3] = {tr("True \u0394v_x^CG"), tr("True \u0394v_y^CG"),
                              tr("True closing speed")};
    for (int k = 0; k < 3; ++k) {
        m_knownBoxes[k] = new QCheckBox(names[k]);
        m_known[k] = new QDoubleSpinBox;
        m_known[k]->setRange(-500, 500);
        m_known[k]->setDecimals(2);
        m_known[k]->setEnabled(false);
        m_known[k]->setKeyboardTracking(false);
        // One known value per row: the panel stays narrow enough for its dock.
        known->addWidget(m_knownBoxes[k], k, 0);
        known->addWidget(m_known[k], k, 1);
        connect(m_knownBoxes[k], &QCheckBox::toggled, m_known[k], &QWidget::setEnabled);
        connect(m_knownBoxes[k], &QCheckBox::toggled, this, &EdrMonteCarloPanel::editKnown);
        connect(m_known[k], &QDoubleSpinBox::valueChanged, this, &EdrMonteCarloPanel::editKnown);
    }
    for (int k = 0; k < 2; ++k)
        m_knownBoxes[k]->setToolTip(tr("Vehicle 1's, at its CG: marked on the histograms of "
                                       "vehicle 1's recorders. Saved in the case."));
    m_referenceBox = new QCheckBox(tr("Reference |\u0394v^CG|"));
    m_reference = new QDoubleSpinBox;
    m_reference->setRange(0, 500);
    m_reference->setDecimals(2);
    m_reference->setEnabled(false);
    m_reference->setKeyboardTracking(false);
    known->addWidget(m_referenceBox, 3, 0);
    known->addWidget(m_reference, 3, 1);
    connect(m_referenceBox, &QCheckBox::toggled, m_reference, &QWidget::setEnabled);
    connect(m_referenceBox, &QCheckBox::toggled, this, &EdrMonteCarloPanel::editKnown);
    connect(m_reference, &QDoubleSpinBox::valueChanged, this, &EdrMonteCarloPanel::editKnown);

    auto* histograms = new QGridLayout;
    for (int k = 0; k < 3; ++k) {
        m_histograms[k] = new HistogramView;
        // Two columns of 180 px keep the panel inside a 1366 px window beside the others.
        m_histograms[k]->setMinimumSize(180, 170);
        histograms->addWidget(m_histograms[k], k / 2, k % 2);
    }
    m_summary = new EdrSummaryView;
    m_summary->setMinimumSize(180, 170);
    histograms->addWidget(m_summary, 1, 1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(m_status);
    auto* pick = new QHBoxLayout;
    pick->addWidget(new QLabel(tr("Histograms of")));
    pick->addWidget(m_recorder, 1);
    layout->addLayout(pick);
    layout->addLayout(known);
    layout->addLayout(histograms, 1);

    connect(m_run, &QPushButton::clicked, this, [this] { start(); });
    connect(m_cancelButton, &QPushButton::clicked, this, &EdrMonteCarloPanel::cancel);
    connect(m_recorder, &QComboBox::currentIndexChanged, this, &EdrMonteCarloPanel::showRecorder);
    connect(this, &EdrMonteCarloPanel::progress, this,
            [this](double f) { m_bar->setValue(static_cast<int>(f * 1000)); });
    const auto edited = [this] {
        showKnown();
        // The known true values alone changed: the results still hold, only the marks move.
        const auto* current = m_doc->edr();
        if ((m_result || m_running) && current && monteCarloInputs(*current) == m_runInputs) {
            showRecorder();
            showSummary();
            return;
        }
        ++m_edit;
        if (m_result)
            m_status->setText(tr("The case changed since the last run: run the Monte Carlo "
                                 "again for its ranges."));
        const bool had = m_result != nullptr;
        m_result.reset();
        // Every move of a drag comes here: the histograms are redrawn only when they change.
        const auto* edr = m_doc->edr();
        if (!edr || m_recorder->count() != static_cast<int>(edr->recorders.size()))
            rebuildRecorders();
        else if (had)
            showRecorder();
        showSummary();
    };
    connect(m_doc, &CaseDocument::edrChanged, this, edited);
    connect(m_doc, &CaseDocument::caseReset, this, edited);
    connect(m_doc, &CaseDocument::unitSystemChanged, this, [this] {
        showKnown();
        showRecorder();
        showSummary();
    });
    showKnown();
    rebuildRecorders();
    showSummary();
}

EdrMonteCarloPanel::~EdrMonteCarloPanel()
{
    // The worker sees the flag at its next progress report; nothing is delivered after.
    m_cancel->store(true);
    m_thread->quit();
    m_thread->wait();
}

void EdrMonteCarloPanel::rebuildRecorders()
{
    const QSignalBlocker block(m_recorder);
    const int previous = m_recorder->currentIndex();
    m_recorder->clear();
    if (const core::EdrCase* edr = m_doc->edr())
        for (const auto& r : edr->recorders)
            m_recorder->addItem(QString::fromStdString(r.recorder.name));
    m_recorder->setCurrentIndex(std::clamp(previous, 0, m_recorder->count() - 1));
    showRecorder();
}

bool EdrMonteCarloPanel::start()
{
    const core::EdrCase* edr = m_doc->edr();
    if (m_running || !edr)
        return false;
    m_running = true;
    m_cancelled = false;
    m_cancel->store(false);
    m_run->setEnabled(false);
    m_cancelButton->setEnabled(true);
    m_bar->setValue(0);
    const std::size_t samples = core::edrMonteCarloSettings(*edr, {}).samples;
    m_status->setText(
        tr("Sampling %n draws per recorder\u2026", nullptr, static_cast<int>(samples)));
    auto cancel = m_cancel;
    EdrMonteCarloPanel* self = this;
    core::EdrCase c = *edr;
    m_runInputs = monteCarloInputs(c);
    // A case without a `montecarlo` block samples with the defaults (the rule table's).
    if (!c.montecarlo)
        c.montecarlo.emplace();
    const quint64 edit = m_edit;
    QMetaObject::invokeMethod(m_worker, [self, c, edit, cancel] {
        core::EdrAnalysisOptions options;
        const std::size_t n = c.recorders.size();
        // The core reports each recorder's fraction from its threads; overall progress
        // counts the recorders begun (a fraction that falls back starts the next one).
        auto state = std::make_shared<std::pair<std::atomic<int>, std::atomic<int>>>(0, 0);
        options.progress = [self, cancel, state, n](double f) {
            const int permille = static_cast<int>(f * 1000);
            const int last = state->second.exchange(permille);
            if (permille + 500 < last)
                ++state->first;
            const double overall =
                (std::min<double>(state->first, double(n) - 1) + f) / std::max<double>(1, n);
            QMetaObject::invokeMethod(
                self, [self, overall] { emit self->progress(overall); }, Qt::QueuedConnection);
            return !cancel->load();
        };
        auto analysis = std::make_shared<core::EdrAnalysis>();
        try {
            *analysis = core::analyseEdr(c, options);
        } catch (const std::exception& e) {
            core::Diagnostic d{"edr.error", core::Severity::Error, "/edr", {}};
            d.args.push_back(core::DiagnosticArg::textArg("text", e.what()));
            analysis->diagnostics.push_back(std::move(d));
        }
        QMetaObject::invokeMethod(
            self,
            [self, analysis, edit] {
                self->arrived(std::const_pointer_cast<const core::EdrAnalysis>(analysis), edit);
            },
            Qt::QueuedConnection);
    });
    return true;
}

void EdrMonteCarloPanel::cancel()
{
    m_cancel->store(true);
}

void EdrMonteCarloPanel::arrived(std::shared_ptr<const core::EdrAnalysis> analysis, quint64 edit)
{
    m_running = false;
    m_run->setEnabled(true);
    m_cancelButton->setEnabled(false);
    bool cancelled = false;
    for (const auto& r : analysis->recorders)
        cancelled = cancelled || (r.montecarlo && r.montecarlo->cancelled);
    m_cancelled = cancelled || m_cancel->load();
    if (m_cancelled) {
        m_status->setText(tr("Cancelled: no ranges."));
        m_bar->setValue(0);
    } else if (edit != m_edit) {
        m_status->setText(tr("The case changed during the run: run the Monte Carlo again."));
    } else {
        m_result = std::move(analysis);
        m_bar->setValue(1000);
        std::size_t samples = 0;
        for (const auto& r : m_result->recorders)
            if (r.montecarlo)
                samples = std::max(samples, r.montecarlo->samples);
        m_status->setText(tr("%n draws per recorder, seed as the case gives it (the command "
                             "line's numbers).",
                             nullptr, static_cast<int>(samples)));
    }
    showRecorder();
    showSummary();
    emit finished(m_result);
}

void EdrMonteCarloPanel::showRecorder()
{
    const int k = m_recorder->currentIndex();
    const core::UnitSystem u = m_doc->unitSystem();
    for (int i = 0; i < 3; ++i)
        m_known[i]->setSuffix(QLatin1Char(' ') +
                              render::unitLabel(core::Dimension::Speed, u, core::SpeedStyle::Road));
    const core::EdrMonteCarloResult* mc = nullptr;
    if (m_result && k >= 0 && k < static_cast<int>(m_result->recorders.size()) &&
        m_result->recorders[static_cast<size_t>(k)].montecarlo)
        mc = &*m_result->recorders[static_cast<size_t>(k)].montecarlo;
    // The known components are vehicle 1's: not marked on a vehicle-2 recorder's histograms.
    const bool vehicle1 = mc && m_result->recorders[static_cast<size_t>(k)].vehicle == 1;
    for (int i = 0; i < 3; ++i) {
        render::HistogramFigureData d;
        if (mc) {
            d = render::HistogramFigureData::fromEdr(*mc, kOutputs[i]);
            if (m_knownBoxes[i]->isChecked() && (i == 2 || vehicle1))
                d.trueValue = render::fromDisplay(m_known[i]->value(), core::Dimension::Speed, u,
                                                  core::SpeedStyle::Road);
        }
        m_histograms[i]->setData(d, u);
        std::vector<render::ReferenceMark> marks;
        for (const Reference& r : m_marks)
            if (r.chart == i && k >= 0 && QString::fromStdString(r.recorder) == m_recorder->itemText(k))
                marks.push_back(r.mark);
        m_histograms[i]->setReferenceMarks(std::move(marks));
    }
}

void EdrMonteCarloPanel::setReferenceMarks(std::vector<Reference> marks)
{
    m_marks = std::move(marks);
    showRecorder();
    showSummary();
}

void EdrMonteCarloPanel::setConcealed(bool concealed)
{
    m_concealed = concealed;
    if (concealed && !m_result && !m_running)
        m_status->setText(tr("Exercise: run the Monte Carlo (or compute the results) to see "
                             "the recorders' estimates."));
    showSummary();
}

void EdrMonteCarloPanel::showSummary()
{
    const core::UnitSystem u = m_doc->unitSystem();
    m_reference->setSuffix(QLatin1Char(' ') +
                           render::unitLabel(core::Dimension::Speed, u, core::SpeedStyle::Road));
    if (m_concealed) {
        m_summary->setData({}, u);
        return;
    }
    const core::EdrAnalysis& live = m_doc->edrAnalysis();
    render::EdrSummaryData data = render::EdrSummaryData::fromAnalysis(live, m_result.get());
    if (m_referenceBox->isChecked())
        data.reference = render::fromDisplay(m_reference->value(), core::Dimension::Speed, u,
                                             core::SpeedStyle::Road);
    m_summary->setData(data, u);
    std::vector<render::ReferenceMark> marks;
    for (const Reference& r : m_marks)
        if (r.chart == 3)
            marks.push_back(r.mark);
    m_summary->setReferenceMarks(std::move(marks));
}

} // namespace trajecta::ui

namespace trajecta::ui {

void EdrMonteCarloPanel::showKnown()
{
    const core::EdrCase* edr = m_doc->edr();
    core::EdrKnownValues known = edr ? edr->known : core::EdrKnownValues{};
    const core::UnitSystem u = m_doc->unitSystem();
    const auto speed = [u](double si) {
        return render::toDisplay(si, core::Dimension::Speed, u, core::SpeedStyle::Road);
    };
    // The core's limits (a delta-V within +-100 m/s), in the display unit.
    const double limit = speed(100.0);
    const std::array<QCheckBox*, 4> boxes{m_knownBoxes[0], m_knownBoxes[1], m_knownBoxes[2],
                                          m_referenceBox};
    const std::array<QDoubleSpinBox*, 4> spins{m_known[0], m_known[1], m_known[2], m_reference};
    const auto fields = knownFields(known);
    m_showingKnown = true;
    for (std::size_t i = 0; i < 4; ++i) {
        const QSignalBlocker b1(boxes[i]), b2(spins[i]);
        spins[i]->setRange(i < 2 ? -limit : 0.0, limit);
        boxes[i]->setChecked(fields[i]->has_value());
        spins[i]->setEnabled(fields[i]->has_value());
        if (*fields[i])
            spins[i]->setValue(speed((*fields[i])->si));
    }
    m_showingKnown = false;
}

void EdrMonteCarloPanel::editKnown()
{
    const core::EdrCase* edr = m_doc->edr();
    if (!edr || m_showingKnown)
        return;
    const core::UnitSystem u = m_doc->unitSystem();
    const std::string unit =
        render::unitLabel(core::Dimension::Speed, u, core::SpeedStyle::Road).toStdString();
    const std::array<QCheckBox*, 4> boxes{m_knownBoxes[0], m_knownBoxes[1], m_knownBoxes[2],
                                          m_referenceBox};
    const std::array<QDoubleSpinBox*, 4> spins{m_known[0], m_known[1], m_known[2], m_reference};
    core::EdrCase c = *edr;
    const auto fields = knownFields(c.known);
    for (std::size_t i = 0; i < 4; ++i) {
        std::optional<core::Quantity>& q = *fields[i];
        if (!boxes[i]->isChecked()) {
            q.reset();
            continue;
        }
        const double shown = spins[i]->value();
        // A value the field shows as it was written stays as written (its unit and digits).
        if (q &&
            std::abs(render::toDisplay(q->si, core::Dimension::Speed, u, core::SpeedStyle::Road) -
                     shown) < 0.5 * std::pow(10.0, -spins[i]->decimals()))
            continue;
        q = core::Quantity::fromSI(
            render::fromDisplay(shown, core::Dimension::Speed, u, core::SpeedStyle::Road),
            core::Dimension::Speed, unit);
    }
    if (core::edrCaseToJson(c).dump() == core::edrCaseToJson(*edr).dump())
        return; // nothing changed (a field refilled, a value re-entered as it was)
    m_doc->setEdr(c, tr("Edit known true values"));
}

} // namespace trajecta::ui
