// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/solvepanel.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/unitformat.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace trajecta::ui {

namespace {
constexpr core::Dimension kL = core::Dimension::Length;
constexpr core::Dimension kV = core::Dimension::Speed;
constexpr int kDecimals = 2;

QDoubleSpinBox* spin(QWidget* parent)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(-1e5, 1e5);
    s->setDecimals(kDecimals);
    s->setKeyboardTracking(false);
    return s;
}

/// The symbol and dimension of an input or output name ("v_c0", Speed).
std::pair<QString, core::Dimension> describe(const std::string& name)
{
    if (const auto* i = core::findPedestrianInputRule(name))
        return {QString::fromLatin1(i->symbol), i->dimension};
    if (const auto* o = core::findPedestrianOutputRule(name))
        return {QString::fromLatin1(o->symbol), o->dimension};
    return {QString::fromStdString(name), core::Dimension::None};
}

/// "49.87 ft/s (34.0 mph)": a speed also as a road speed.
QString speedText(double si, core::UnitSystem units)
{
    return QStringLiteral("%1 (%2)").arg(
        formatDisplay(si, kV, units, 2),
        QString::fromStdString(
            core::formatQuantity(si, core::displayUnit(kV, units, core::SpeedStyle::Road), 1)));
}

/// The value shown in a box stands for `si` (the box rounds to its decimals).
bool showsValue(double boxValue, double si, core::Dimension d, core::UnitSystem units)
{
    return std::abs(toDisplay(si, d, units) - boxValue) < 0.5 * std::pow(10.0, -kDecimals);
}

} // namespace

SolvePanel::SolvePanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("SolvePanel"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    // Long labels go above their field, and the mode list does not size the dock by its
    // longest entry, so that the panel fits a laptop's screen beside the others.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_mode = new QComboBox(this);
    m_mode->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_mode->setMinimumContentsLength(16);
    m_mode->addItem(tr("Impact speed from the throw distance s_p"));
    m_mode->addItem(tr("Impact speed from the rest separation d"));
    m_mode->addItem(tr("Point of impact from an EDR speed"));
    m_mode->setAccessibleName(tr("Solve for"));
    auto* modeLabel = new QLabel(tr("&Solve:"), this);
    modeLabel->setBuddy(m_mode);
    form->addRow(modeLabel, m_mode);
    m_target = spin(this);
    m_targetLabel = new QLabel(this);
    m_targetLabel->setBuddy(m_target);
    form->addRow(m_targetLabel, m_target);
    m_edr = spin(this);
    m_edrLabel = new QLabel(tr("&EDR speed at impact (v_c0):"), this);
    m_edrLabel->setBuddy(m_edr);
    m_edr->setAccessibleName(tr("EDR speed at impact"));
    m_edr->setToolTip(tr("The case's impact speed v_c0: the point of impact is computed from it."));
    form->addRow(m_edrLabel, m_edr);
    m_rest = spin(this);
    m_restLabel = new QLabel(tr("Pedestrian &rest position along the road:"), this);
    m_restLabel->setBuddy(m_rest);
    m_rest->setAccessibleName(tr("Pedestrian rest position"));
    form->addRow(m_restLabel, m_rest);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("S&olve"), this);
    m_stop = new QPushButton(tr("Cance&l"), this);
    m_apply = new QPushButton(tr("Use this &speed"), this);
    m_stop->setEnabled(false);
    m_apply->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setAccessibleName(tr("Solve progress"));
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
    m_result = new QLabel(this);
    m_result->setWordWrap(true);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    layout->addWidget(m_result, 1);

    connect(m_mode, &QComboBox::currentIndexChanged, this, &SolvePanel::modeChanged);
    connect(m_run, &QPushButton::clicked, this, [this] { runSolve(); });
    connect(m_stop, &QPushButton::clicked, this, &SolvePanel::cancelSolve);
    connect(m_apply, &QPushButton::clicked, this, &SolvePanel::applySpeed);
    connect(m_edr, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        m_doc->setInputValue("vc0", fromDisplay(v, kV, m_doc->unitSystem()));
    });
    connect(m_rest, &QDoubleSpinBox::valueChanged, this, &SolvePanel::writeImpactPoint);
    connect(doc, &CaseDocument::unitSystemChanged, this, &SolvePanel::refreshUnits);
    connect(doc, &CaseDocument::caseReset, this, &SolvePanel::modeChanged);
    connect(doc, &CaseDocument::measuredChanged, this, &SolvePanel::modeChanged);
    connect(doc, &CaseDocument::solveSpecChanged, this, &SolvePanel::modeChanged);
    connect(doc, &CaseDocument::impactPointSpecChanged, this, &SolvePanel::modeChanged);
    connect(doc, &CaseDocument::inputChanged, this, [this](const QString& name) {
        if (name == QLatin1String("vc0")) {
            const QSignalBlocker b(m_edr);
            m_edr->setValue(toDisplay(m_doc->inputSI("vc0"), kV, m_doc->unitSystem()));
        }
    });
    // A result is shown while it is the analysis of the case as it is.
    connect(doc, &CaseDocument::evaluated, this, [this] {
        if (!m_doc->hasFullAnalysis() && !m_running)
            clearResult();
    });
    connect(doc, &CaseDocument::fullAnalysisStarted, this, &SolvePanel::analysisStarted);
    connect(doc, &CaseDocument::fullAnalysisProgress, this,
            [this](double f) { m_progress->setValue(static_cast<int>(f * 1000)); });
    connect(doc, &CaseDocument::fullAnalysisFinished, this, &SolvePanel::analysisFinished);
    modeChanged();
}

void SolvePanel::setMode(Mode m)
{
    m_mode->setCurrentIndex(static_cast<int>(m));
}

SolvePanel::Mode SolvePanel::mode() const
{
    return static_cast<Mode>(m_mode->currentIndex());
}

void SolvePanel::refreshUnits()
{
    // A typed target may differ from the case's (it is written at the next solve): the box
    // keeps its physical value and shows it in the new unit.
    // A box that still shows the case's target is refilled from the case at full precision.
    const bool typed = !showsValue(m_target->value(), m_targetPrefill, kL, m_boxUnits);
    const double targetSI = fromDisplay(m_target->value(), kL, m_boxUnits);
    modeChanged();
    if (typed) {
        const QSignalBlocker b(m_target);
        m_target->setValue(toDisplay(targetSI, kL, m_boxUnits));
    }
    if (m_doc->hasFullAnalysis())
        analysisFinished();
}

void SolvePanel::clearResult()
{
    m_apply->setEnabled(false);
    m_speed = std::nan("");
    m_result->clear();
}

void SolvePanel::modeChanged()
{
    const Mode mode = this->mode();
    const core::UnitSystem units = m_doc->unitSystem();
    const QString lu = QStringLiteral(" ") + unitLabel(kL, units);
    m_target->setSuffix(lu);
    m_rest->setSuffix(lu);
    m_edr->setSuffix(QStringLiteral(" ") + unitLabel(kV, units));
    const bool poi = mode == Mode::PointOfImpact;
    m_target->setVisible(!poi);
    m_targetLabel->setVisible(!poi);
    m_edr->setVisible(poi);
    m_edrLabel->setVisible(poi);
    m_rest->setVisible(poi);
    m_restLabel->setVisible(poi);
    const std::string output = mode == Mode::SpeedFromSeparation ? "d" : "sp";
    m_targetLabel->setText(mode == Mode::SpeedFromSeparation ? tr("Measured rest separation &d:")
                                                             : tr("Measured throw distance s_&p:"));
    m_target->setAccessibleName(m_targetLabel->text().remove(QLatin1Char('&')));
    // Prefill from the case's solve, else the evidence, else the model at the current inputs.
    const auto& solve = m_doc->pedestrian().solve;
    const auto measured = m_doc->measured(output);
    double si = m_doc->outputs().*(core::findPedestrianOutputRule(output)->member);
    if (solve && solve->unknown == "vc0" && solve->target == output)
        si = solve->targetValue.si;
    else if (measured)
        si = measured->si();
    const QSignalBlocker b(m_target), b2(m_edr), b3(m_rest);
    m_boxUnits = units;
    m_targetPrefill = si;
    m_target->setValue(toDisplay(si, kL, units));
    m_edr->setValue(toDisplay(m_doc->inputSI("vc0"), kV, units));
    const auto& poiSpec = m_doc->pedestrian().impactPoint;
    m_rest->setValue(poiSpec ? toDisplay(poiSpec->restPosition.si, kL, units) : 0.0);
    clearResult();
}

void SolvePanel::writeImpactPoint()
{
    const core::UnitSystem units = m_doc->unitSystem();
    core::PedestrianImpactPointSpec spec;
    const auto& old = m_doc->pedestrian().impactPoint;
    if (old)
        spec = *old; // keeps a recorded delta-V and the unit the file uses
    const double rest = fromDisplay(m_rest->value(), kL, units);
    if (old && showsValue(m_rest->value(), old->restPosition.si, kL, units))
        return;
    const std::string unit = old && !old->restPosition.unit.empty() ? old->restPosition.unit
                                                                    : core::displayUnit(kL, units);
    spec.restPosition = core::Quantity::fromSI(rest, kL, unit);
    m_doc->setImpactPointSpec(spec);
}

bool SolvePanel::runSolve()
{
    if (m_running || m_doc->isAnalysing())
        return false;
    const core::UnitSystem units = m_doc->unitSystem();
    const core::PedestrianAnalysis& forward = m_doc->forwardAnalysis();
    std::optional<core::Diagnostic> error;
    if (mode() == Mode::PointOfImpact) {
        if (!m_doc->pedestrian().impactPoint)
            writeImpactPoint();
        if (forward.impactPoint && forward.impactPoint->error)
            error = forward.impactPoint->error;
    } else {
        const std::string target = mode() == Mode::SpeedFromSeparation ? "d" : "sp";
        const auto& old = m_doc->pedestrian().solve;
        core::PedestrianSolveSpec spec;
        if (old && old->unknown == "vc0")
            spec = *old; // keeps the case's bracket
        spec.unknown = "vc0";
        spec.target = target;
        const auto measured = m_doc->measured(target);
        if (measured && showsValue(m_target->value(), measured->si(), kL, units)) {
            spec.targetValue = measured->value; // the evidence as written, with its unit
        } else if (!(old && old->target == target &&
                     showsValue(m_target->value(), old->targetValue.si, kL, units))) {
            spec.targetValue = core::Quantity::fromSI(fromDisplay(m_target->value(), kL, units), kL,
                                                      core::displayUnit(kL, units));
        }
        const bool same = old && old->unknown == spec.unknown && old->target == spec.target &&
                          old->targetValue.si == spec.targetValue.si;
        if (!same)
            m_doc->setSolveSpec(spec);
        const auto& stage = m_doc->forwardAnalysis().solve;
        if (stage && stage->error)
            error = stage->error;
    }
    if (error) {
        m_result->setText(tr("Cannot solve: %1").arg(diagnosticMessage(*error, units)));
        return false;
    }
    m_running = true;
    if (!m_doc->startFullAnalysis()) {
        m_running = false;
        return false;
    }
    return true;
}

void SolvePanel::cancelSolve()
{
    if (m_running)
        m_doc->cancelFullAnalysis();
}

void SolvePanel::analysisStarted()
{
    m_run->setEnabled(false);
    m_stop->setEnabled(m_running);
    m_apply->setEnabled(false);
    m_progress->setValue(0);
    if (m_running) {
        m_result->setText(tr("Solving\u2026"));
        emit solveStarted();
    }
}

void SolvePanel::analysisFinished()
{
    const bool mine = m_running;
    m_running = false;
    m_run->setEnabled(true);
    m_stop->setEnabled(false);
    m_progress->setValue(1000);
    const core::PedestrianAnalysis* a = m_doc->lastFullAnalysis();
    if (!a || (!mine && !m_doc->hasFullAnalysis()))
        return;
    m_speed = std::nan("");
    bool ok = false;
    if (mode() == Mode::PointOfImpact) {
        m_result->setText(impactPointText(*a));
        ok = a->impactPoint && a->impactPoint->result;
        m_apply->setEnabled(false); // the speed is the case's v_c0 already
    } else {
        m_result->setText(solveText(*a));
        const auto& stage = a->solve;
        ok = stage && stage->result &&
             stage->result->status == core::PedestrianSolveResult::Status::Ok;
        if (ok && stage->problem && stage->problem->unknown == "vc0")
            m_speed = stage->result->value;
        m_apply->setEnabled(std::isfinite(m_speed) && m_doc->hasFullAnalysis());
    }
    if (mine)
        emit solveFinished(ok);
}

QString SolvePanel::solveText(const core::PedestrianAnalysis& a) const
{
    const core::UnitSystem units = m_doc->unitSystem();
    if (!a.solve)
        return tr("The case asks for no solve.");
    if (a.solve->error)
        return tr("Cannot solve: %1").arg(diagnosticMessage(*a.solve->error, units));
    if (!a.solve->result)
        return a.cancelled ? tr("Cancelled.") : tr("The solve did not run.");
    const core::PedestrianSolveResult& r = *a.solve->result;
    const auto [symbol, dimension] = describe(a.solve->problem ? a.solve->problem->unknown : "vc0");
    QString text;
    if (r.status == core::PedestrianSolveResult::Status::Ok) {
        text = tr("%1 = %2\nwith s_p = %3, d = %4, s_c = %5.")
                   .arg(symbol,
                        dimension == kV ? speedText(r.value, units)
                                        : formatDisplay(r.value, dimension, units, 3),
                        formatDisplay(r.outputs.sp, kL, units, 2),
                        formatDisplay(r.outputs.d, kL, units, 2),
                        formatDisplay(r.outputs.sc, kL, units, 2));
        text += uncertaintyText(a);
    } else {
        if (r.statusDiagnostic)
            text = diagnosticMessage(*r.statusDiagnostic, units);
        if (!r.roots.empty()) {
            QStringList roots;
            for (double v : r.roots)
                roots << formatDisplay(v, dimension, units, 2);
            text += tr("\nRoots: %1").arg(roots.join(QStringLiteral(", ")));
        }
    }
    for (const core::Diagnostic& d : r.diagnostics)
        text += QStringLiteral("\n\u2022 ") + diagnosticMessage(d, units);
    return text;
}

QString SolvePanel::uncertaintyText(const core::PedestrianAnalysis& a) const
{
    // The case's uncertainty stage: through the solve, from every uncertain input and an
    // uncertain measured target, by the core's seeded Monte Carlo.
    if (!a.uncertainty)
        return tr("\nNo input is uncertain: give inputs an uncertainty for an interval.");
    const core::UnitSystem units = m_doc->unitSystem();
    if (a.uncertainty->error)
        return tr("\nNo interval: %1").arg(diagnosticMessage(*a.uncertainty->error, units));
    if (!a.uncertainty->montecarlo)
        return {};
    const core::MonteCarloResult& mc = *a.uncertainty->montecarlo;
    if (mc.status != core::MonteCarloResult::Status::Ok) {
        QString text;
        for (const core::Diagnostic& d : a.uncertainty->diagnostics)
            text += QStringLiteral("\n") + diagnosticMessage(d, units);
        return text;
    }
    return tr("\nFrom the uncertain inputs (%n Monte Carlo samples, seed %1, %2 outside "
              "the model's domain): 5 % %3, median %4, 95 % %5.",
              nullptr, static_cast<int>(mc.requested))
        .arg(mc.seed)
        .arg(mc.outsideDomain)
        .arg(formatDisplay(mc.p05.value, mc.dimension, units, 2),
             formatDisplay(mc.p50.value, mc.dimension, units, 2),
             formatDisplay(mc.p95.value, mc.dimension, units, 2));
}

QString SolvePanel::impactPointText(const core::PedestrianAnalysis& a) const
{
    const core::UnitSystem units = m_doc->unitSystem();
    if (!a.impactPoint)
        return tr("The case asks for no point of impact.");
    const core::PedestrianImpactPointStage& s = *a.impactPoint;
    if (s.error)
        return tr("Cannot place the impact: %1").arg(diagnosticMessage(*s.error, units));
    if (!s.result || !s.inputs)
        return a.cancelled ? tr("Cancelled.") : tr("The point of impact was not computed.");
    const core::PointOfImpactResult& r = *s.result;
    const QString source = s.source == core::ImpactSpeedSource::Fit     ? tr("the fit")
                           : s.source == core::ImpactSpeedSource::Solve ? tr("the solve")
                                                                        : tr("the inputs");
    QString text =
        tr("At %1 (from %2) the throw distance is s_p = %3 and the vehicle travels s_c = %4.\n"
           "Point of impact: %5 along the road (the pedestrian rests at %6); the vehicle comes "
           "to rest at %7.")
            .arg(speedText(s.inputs->vc0, units), source, formatDisplay(r.sp, kL, units, 2),
                 formatDisplay(r.sc, kL, units, 2), formatDisplay(r.impact, kL, units, 2),
                 formatDisplay(r.pedestrianRest, kL, units, 2),
                 formatDisplay(r.vehicleRest, kL, units, 2));
    const auto road = [units](double si) {
        return QString::fromStdString(
            core::formatQuantity(si, core::displayUnit(kV, units, core::SpeedStyle::Road), 2));
    };
    if (s.deltaV)
        text +=
            tr("\nMomentum gives a vehicle delta-V of %1; the EDR recorded %2 (difference "
               "%3).")
                .arg(road(s.deltaV->implied), road(s.deltaV->recorded), road(s.deltaV->difference));
    else if (s.momentumDeltaV)
        text += tr("\nMomentum gives a vehicle delta-V of %1; compare it with the recorded "
                   "delta-V.")
                    .arg(road(*s.momentumDeltaV));
    return text;
}

void SolvePanel::applySpeed()
{
    if (std::isfinite(m_speed))
        m_doc->setInputValues({{"vc0", m_speed}}, tr("Use solved speed"));
}

} // namespace trajecta::ui
