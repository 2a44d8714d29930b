// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/fitpanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/inputdescription.h"
#include "document/unitformat.h"
#include "panels/quantityrow.h"
#include "panels/tableactions.h"
#include "pedestrian/problems.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace trajecta::ui {

namespace {
/// The inputs a fit may free (gravity and the masses are known in every case).
const char* const kFitInputs[] = {"vc0",   "a0", "s0", "xL", "h", "theta",
                                  "alpha", "mu", "fp", "a2", "s1"};
} // namespace

FitPanel::FitPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("FitPanel"));

    // The panel scrolls as a whole: in a 738-px window the bounds' spin boxes were squeezed
    // below their height and each table showed one row. The tables show all their rows.
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("FitPanelScroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    outer->addWidget(scroll);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* freeBox = new QGroupBox(tr("&Free inputs and bounds"), this);
    auto* grid = new QGridLayout(freeBox);
    grid->setVerticalSpacing(1);
    int r = 0;
    for (const char* name : kFitInputs) {
        const auto* info = core::findPedestrianInputRule(name);
        auto* check = new QCheckBox(QString::fromLatin1(info->symbol), freeBox);
        check->setToolTip(QCoreApplication::translate("Quantity", info->label));
        check->setAccessibleName(tr("Fit %1 free").arg(QString::fromLatin1(info->symbol)));
        // Bounds take typed units too ("20 mph"), and a narrow hint for a narrow dock.
        auto* lo = new QuantitySpinBox(freeBox);
        auto* hi = new QuantitySpinBox(freeBox);
        for (QuantitySpinBox* s : {lo, hi}) {
            s->setQuantityKind(info->dimension, m_doc->unitSystem());
            s->setRange(-1e6, 1e6);
            s->setKeyboardTracking(false);
            s->setDecimals(displayDecimals(info->dimension));
            if (const auto* d = findInputDescription(name))
                s->setSingleStep(d->step);
        }
        lo->setAccessibleName(tr("%1 lower bound").arg(QString::fromLatin1(info->symbol)));
        hi->setAccessibleName(tr("%1 upper bound").arg(QString::fromLatin1(info->symbol)));
        grid->addWidget(check, r, 0);
        grid->addWidget(lo, r, 1);
        grid->addWidget(hi, r, 2);
        ++r;
        m_rows[name] = Row{check, lo, hi};
        connect(check, &QCheckBox::toggled, this, &FitPanel::writeSpec);
        connect(lo, &QDoubleSpinBox::valueChanged, this, &FitPanel::writeSpec);
        connect(hi, &QDoubleSpinBox::valueChanged, this, &FitPanel::writeSpec);
    }
    m_tie = new QCheckBox(tr("a2 = a0 (braking throughout)"), freeBox);
    grid->addWidget(m_tie, r, 0, 1, 3);
    connect(m_tie, &QCheckBox::toggled, this, &FitPanel::writeSpec);
    layout->addWidget(freeBox);

    m_evidence = new QLabel(this);
    m_evidence->setWordWrap(true);
    layout->addWidget(m_evidence);

    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("&Run fit"), this);
    m_stop = new QPushButton(tr("&Cancel"), this);
    m_apply = new QPushButton(tr("&Apply fitted values"), this);
    m_stop->setEnabled(false);
    m_apply->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setAccessibleName(tr("Fit progress"));
    // Run, cancel and progress on one row, the result's button under them: one row of four
    // would size the dock by its labels (in German 520 px), too wide beside the others.
    buttons->addWidget(m_run);
    buttons->addWidget(m_stop);
    buttons->addWidget(m_progress, 1);
    layout->addLayout(buttons);
    auto* applyRow = new QHBoxLayout;
    applyRow->addStretch(1);
    applyRow->addWidget(m_apply);
    layout->addLayout(applyRow);
    connect(m_run, &QPushButton::clicked, this, &FitPanel::runFit);
    connect(m_stop, &QPushButton::clicked, this, &FitPanel::cancelFit);
    connect(m_apply, &QPushButton::clicked, this, &FitPanel::applyFit);

    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_summary);
    m_parameters = new QTableWidget(0, 5, this);
    m_parameters->setHorizontalHeaderLabels(
        {tr("Input"), tr("Fitted"), tr("Profile range"), tr("Std. error"), tr("Determined")});
    m_residuals = new QTableWidget(0, 5, this);
    m_residuals->setHorizontalHeaderLabels(
        {tr("Output"), tr("Measured"), tr("Fitted"), tr("Residual"), tr("Part of Q")});
    for (QTableWidget* t : {m_parameters, m_residuals}) {
        t->verticalHeader()->hide();
        t->setEditTriggers(QAbstractItemView::NoEditTriggers);
        installTableActions(t);
        // Every column readable in a 1366-px window, in German too: words wrap, not letters.
        fitColumnsToWidth(t);
        t->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
        t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        layout->addWidget(t);
    }
    m_parameters->setAccessibleName(tr("Fitted parameters"));
    m_residuals->setAccessibleName(tr("Fit residuals"));

    connectDocument();
    refreshSpec();
}

FitPanel::~FitPanel() = default;

void FitPanel::connectDocument()
{
    connect(m_doc, &CaseDocument::caseReset, this, [this] {
        m_hasResult = false;
        m_apply->setEnabled(false);
        m_parameters->setRowCount(0);
        m_residuals->setRowCount(0);
        m_summary->clear();
        refreshSpec();
    });
    connect(m_doc, &CaseDocument::fitSpecChanged, this, [this] {
        refreshSpec();
        refreshApply(); // an undo may bring back other free inputs than the result's
    });
    connect(m_doc, &CaseDocument::measuredChanged, this, &FitPanel::refreshSpec);
    connect(m_doc, &CaseDocument::impactTypeChanged, this, &FitPanel::refreshSpec);
    connect(m_doc, &CaseDocument::inputChanged, this, [this](const QString& name) {
        if (name == QLatin1String("a2"))
            refreshSpec(); // whether a2 follows a0 by default
    });
    connect(m_doc, &CaseDocument::unitSystemChanged, this, [this] {
        refreshSpec();
        showResult();
    });
    connect(m_doc, &CaseDocument::fullAnalysisStarted, this, &FitPanel::analysisStarted);
    connect(m_doc, &CaseDocument::fullAnalysisProgress, this, [this](double f) {
        m_progress->setValue(static_cast<int>(f * 1000));
        if (m_running)
            emit fitProgress(f);
    });
    connect(m_doc, &CaseDocument::fullAnalysisFinished, this, &FitPanel::analysisFinished);
}

void FitPanel::refreshSpec()
{
    const core::UnitSystem units = m_doc->unitSystem();
    const auto& fit = m_doc->pedestrian().fit;
    for (auto& [name, row] : m_rows) {
        const auto* info = core::findPedestrianInputRule(name);
        const QSignalBlocker b0(row.free), b1(row.lo), b2(row.hi);
        const QString u = unitLabel(info->dimension, units);
        for (QDoubleSpinBox* s : {row.lo, row.hi}) {
            s->setSuffix(u.isEmpty() ? QString() : QStringLiteral(" ") + u);
            static_cast<QuantitySpinBox*>(s)->setQuantityKind(info->dimension, units);
        }
        const bool free = fit && fit->free.count(name);
        row.free->setChecked(free);
        double lo, hi;
        if (free) {
            lo = fit->free.at(name).first.si;
            hi = fit->free.at(name).second.si;
        } else if (const auto* d = findInputDescription(name);
                   d && std::isfinite(d->rangeLo) && d->rangeHi > d->rangeLo) {
            lo = d->rangeLo;
            hi = d->rangeHi;
        } else if (const auto* d = findInputDescription(name)) {
            lo = d->sliderLo; // no published range: the span the panel's slider offers
            hi = d->sliderHi;
        } else {
            lo = hi = m_doc->inputSI(name);
        }
        row.lo->setValue(toDisplay(lo, info->dimension, units));
        row.hi->setValue(toDisplay(hi, info->dimension, units));
        row.lo->setEnabled(free);
        row.hi->setEnabled(free);
    }
    {
        // Without an a2 in the inputs the core ties a2 to a0 (the rule table's default), in
        // the fit, the solve and the Monte Carlo alike: the box shows it and cannot undo it.
        const QSignalBlocker b(m_tie);
        const bool a2Given = m_doc->input("a2").has_value();
        const bool a2Used = inputApplies("a2", m_doc->impactType());
        m_tie->setEnabled(a2Given && a2Used);
        m_tie->setChecked(a2Used && (!a2Given || (fit && fit->tie.count("a2") > 0)));
        m_tie->setToolTip(a2Given ? tr("Tie a2 to a0 in the fit, the solve and the Monte Carlo.")
                                  : tr("a2 is not in the inputs: it follows a0 (the default). "
                                       "Give a2 a value to fit it on its own."));
    }
    QStringList evidence;
    for (const core::FitMeasurement& m : problem().measured) {
        const auto* o = core::findPedestrianOutputRule(m.output);
        evidence << QStringLiteral("%1 = %2 (w = %3)")
                        .arg(QString::fromLatin1(o->symbol),
                             formatDisplay(m.valueSI, o->dimension, units, 3))
                        .arg(m.weight);
    }
    if (evidence.isEmpty())
        for (const auto& [name, q] : m_doc->pedestrian().measured) {
            const auto* o = core::findPedestrianOutputRule(name);
            if (!o)
                continue;
            evidence << QStringLiteral("%1 = %2 (w = %3)")
                            .arg(QString::fromLatin1(o->symbol),
                                 formatDisplay(q.si(), o->dimension, units, 3))
                            .arg(fit && fit->weights.count(name) ? fit->weights.at(name)
                                                                 : o->fitWeight);
        }
    m_evidence->setText(evidence.isEmpty()
                            ? tr("No measured evidence: enter measured outputs in the "
                                 "parameter panel to fit to.")
                            : tr("Fits to %1. Q = \u03a3 (w \u00b7 (model \u2212 measured))\u00b2 "
                                 "with distances in ft and times in s, whatever the display "
                                 "units.")
                                  .arg(evidence.join(QStringLiteral(", "))));
}

void FitPanel::writeSpec()
{
    const core::UnitSystem units = m_doc->unitSystem();
    core::PedestrianFitSpec spec;
    if (const auto& old = m_doc->pedestrian().fit)
        spec = *old;
    spec.free.clear();
    for (auto& [name, row] : m_rows) {
        row.lo->setEnabled(row.free->isChecked());
        row.hi->setEnabled(row.free->isChecked());
        if (!row.free->isChecked())
            continue;
        const auto* info = core::findPedestrianInputRule(name);
        std::string unit = core::displayUnit(info->dimension, units);
        if (const auto q = m_doc->input(name))
            unit = q->value.unit;
        auto bound = [&](QDoubleSpinBox* s) {
            core::Quantity q = core::Quantity::fromSI(
                fromDisplay(s->value(), info->dimension, units), info->dimension, unit);
            q.jsonNumber = unit.empty();
            return q;
        };
        spec.free[name] = {bound(row.lo), bound(row.hi)};
    }
    if (m_tie->isEnabled()) {
        if (m_tie->isChecked())
            spec.tie["a2"] = "a0";
        else
            spec.tie.erase("a2");
    }
    // Nothing left to fit: the case asks for no fit rather than for an impossible one.
    const bool empty =
        spec.free.empty() && spec.tie.empty() && spec.weights.empty() && spec.limits.empty();
    if (empty && !m_doc->pedestrian().fit)
        return;
    m_doc->setFitSpec(empty ? std::nullopt : std::optional<core::PedestrianFitSpec>(spec));
}

core::PedestrianFitProblem FitPanel::problem() const
{
    const auto& fit = m_doc->forwardAnalysis().fit;
    return fit && fit->problem ? *fit->problem : core::PedestrianFitProblem{};
}

bool FitPanel::runFit()
{
    if (m_running || m_doc->isAnalysing())
        return false;
    const auto& fit = m_doc->forwardAnalysis().fit;
    if (!fit) {
        m_summary->setText(tr("The case asks for no fit: choose at least one free input."));
        return false;
    }
    if (fit->error) {
        m_summary->setText(diagnosticMessage(*fit->error, m_doc->unitSystem()));
        return false;
    }
    m_running = true;
    if (!m_doc->startFullAnalysis()) {
        m_running = false;
        return false;
    }
    return true;
}

void FitPanel::cancelFit()
{
    if (m_running)
        m_doc->cancelFullAnalysis();
}

void FitPanel::analysisStarted()
{
    m_run->setEnabled(false);
    m_stop->setEnabled(m_running);
    m_apply->setEnabled(false);
    m_progress->setValue(0);
    if (m_running) {
        m_summary->setText(tr("Fitting\u2026"));
        emit fitStarted();
    }
}

void FitPanel::analysisFinished()
{
    const bool mine = m_running;
    m_running = false;
    m_run->setEnabled(true);
    m_stop->setEnabled(false);
    m_progress->setValue(1000);
    const core::PedestrianAnalysis* a = m_doc->lastFullAnalysis();
    // Every full analysis carries the case's fit: show it, whichever panel asked.
    if (!a || !a->fit || !a->fit->result) {
        if (mine) {
            m_hasResult = false;
            QString text = tr("The case asks for no fit.");
            if (a && a->fit && a->fit->error)
                text = tr("The fit could not run: %1")
                           .arg(diagnosticMessage(*a->fit->error, m_doc->unitSystem()));
            else if (a && a->cancelled)
                text = tr("Cancelled before the fit ran.");
            m_summary->setText(text);
            emit fitFinished(false);
        }
        return;
    }
    m_result = *a->fit->result;
    m_hasResult = true;
    showResult();
    refreshApply();
    if (mine)
        emit fitFinished(m_result.status == core::PedestrianFitResult::Status::Ok);
}

void FitPanel::showResult()
{
    if (!m_hasResult)
        return;
    m_summary->setText(summaryText());
    fillParameters();
    fillResiduals();
}

QString FitPanel::summaryText() const
{
    const core::UnitSystem units = m_doc->unitSystem();
    const core::PedestrianFitResult& r = m_result;
    QString status;
    switch (r.status) {
    case core::PedestrianFitResult::Status::Ok:
        status = tr("Fit complete");
        break;
    case core::PedestrianFitResult::Status::Cancelled:
        status = tr("Cancelled");
        break;
    case core::PedestrianFitResult::Status::Infeasible:
        status = tr("No feasible point");
        break;
    }
    const QLocale locale = numberLocale();
    QString text =
        tr("%1: Q = %2 after %n evaluations; condition number %3.", nullptr, r.evaluations)
            .arg(status, locale.toString(r.Q, 'f', 4), locale.toString(r.conditionNumber, 'g', 3));
    if (r.statusDiagnostic)
        text += QLatin1Char(' ') + diagnosticMessage(*r.statusDiagnostic, units);
    for (const core::Diagnostic& d : r.diagnostics)
        text += QStringLiteral("\n\u2022 ") + diagnosticMessage(d, units);
    for (const QString& w : outsideUncertainty())
        text += QStringLiteral("\n\u2022 ") + w;
    if (!resultFitsCase())
        text += QStringLiteral("\n\u2022 ") +
                tr("This result is of other free inputs than the case now has: run the fit "
                   "again to apply it.");
    return text;
}

QStringList FitPanel::outsideUncertainty() const
{
    // The uncertainty of an input feeds the Monte Carlo and the tornado: a fitted value
    // outside it means the two disagree, and the user must choose.
    QStringList out;
    const core::UnitSystem units = m_doc->unitSystem();
    for (const core::FitParameterResult& p : m_result.parameters) {
        const auto q = m_doc->input(p.name);
        if (!q || !q->uncertain())
            continue;
        const double lo = q->lowerSI(), hi = q->upperSI();
        if (p.value >= lo && p.value <= hi)
            continue;
        const auto* info = core::findPedestrianInputRule(p.name);
        const QString symbol =
            info ? QString::fromLatin1(info->symbol) : QString::fromStdString(p.name);
        out << tr("%1 fitted at %2 lies outside its uncertainty range %3 \u2013 %4: review the "
                  "range (the Monte Carlo and the tornado use it) or the fit's bounds.")
                   .arg(symbol, formatDisplay(p.value, p.dimension, units, 3),
                        formatDisplay(lo, p.dimension, units, 3),
                        formatDisplay(hi, p.dimension, units, 3));
    }
    return out;
}

bool FitPanel::resultFitsCase() const
{
    const auto& fit = m_doc->pedestrian().fit;
    if (!m_hasResult || !fit || fit->free.size() != m_result.parameters.size())
        return false;
    for (const core::FitParameterResult& p : m_result.parameters)
        if (!fit->free.count(p.name))
            return false;
    return true;
}

void FitPanel::refreshApply()
{
    const bool can = m_hasResult && !m_running &&
                     m_result.status != core::PedestrianFitResult::Status::Infeasible &&
                     resultFitsCase();
    m_apply->setEnabled(can);
    m_apply->setToolTip(can || !m_hasResult
                            ? QString()
                            : tr("The result is of other free inputs than the case has now."));
    if (m_hasResult)
        m_summary->setText(summaryText());
}

void FitPanel::fillParameters()
{
    const core::UnitSystem units = m_doc->unitSystem();
    const auto& params = m_result.parameters;
    m_parameters->setRowCount(static_cast<int>(params.size()));
    for (int i = 0; i < static_cast<int>(params.size()); ++i) {
        const core::FitParameterResult& p = params[static_cast<size_t>(i)];
        const auto* info = core::findPedestrianInputRule(p.name);
        const QString profile = std::isfinite(p.profileLo)
                                    ? QStringLiteral("%1 \u2013 %2")
                                          .arg(formatDisplay(p.profileLo, p.dimension, units, 3),
                                               formatDisplay(p.profileHi, p.dimension, units, 3))
                                    : QStringLiteral("\u2014");
        const QString se = std::isfinite(p.stdError)
                               ? formatDisplay(p.stdError, p.dimension, units, 3)
                               : tr("singular");
        // The short words in the cell (the report's), the reason in the tooltip: a long
        // sentence in the last column would be cut by the dock.
        const QString det = fitDeterminedText(p);
        QString why = p.determination ? diagnosticMessage(*p.determination, units) : QString();
        if (why.isEmpty() && !std::isfinite(p.stdError))
            why = tr("The evidence does not fix this input (singular: no standard error).");
        const QStringList cells{info ? QString::fromLatin1(info->symbol)
                                     : QString::fromStdString(p.name),
                                formatDisplay(p.value, p.dimension, units, 3), profile, se, det};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(c == cells.size() - 1 && !why.isEmpty()
                                 ? det + QStringLiteral(": ") + why
                                 : cells[c]);
            m_parameters->setItem(i, c, item);
        }
    }
}

void FitPanel::fillResiduals()
{
    const core::UnitSystem units = m_doc->unitSystem();
    const auto& residuals = m_result.residuals;
    m_residuals->setRowCount(static_cast<int>(residuals.size()));
    for (int i = 0; i < static_cast<int>(residuals.size()); ++i) {
        const core::FitResidual& res = residuals[static_cast<size_t>(i)];
        const auto* o = core::findPedestrianOutputRule(res.output);
        const QStringList cells{o ? QString::fromLatin1(o->symbol)
                                  : QString::fromStdString(res.output),
                                formatDisplay(res.measured, res.dimension, units, 3),
                                formatDisplay(res.fitted, res.dimension, units, 3),
                                formatDisplay(res.residual, res.dimension, units, 3),
                                numberLocale().toString(res.contribution, 'f', 4)};
        for (int c = 0; c < cells.size(); ++c)
            m_residuals->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
}

void FitPanel::applyFit()
{
    if (!m_hasResult)
        return;
    std::map<std::string, double> values;
    for (const core::FitParameterResult& p : m_result.parameters)
        values[p.name] = p.value;
    // Tied inputs follow their source; write them only where the case states them (an
    // absent a2 keeps following a0 by default).
    for (const auto& [input, source] : core::caseTies(m_doc->pedestrian()))
        if (m_doc->input(input))
            if (const auto* info = core::findPedestrianInputRule(input))
                values[input] = m_result.inputs.*(info->member);
    if (!resultFitsCase())
        return;
    m_doc->setInputValues(
        values, tr("Apply fit (Q = %1)").arg(numberLocale().toString(m_result.Q, 'f', 3)));
}

} // namespace trajecta::ui
