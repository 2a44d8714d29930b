// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/edrmapspanel.h"

#include "document/casedocument.h"
#include "render/displayunits.h"
#include "views/heatmapview.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace trajecta::ui {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Item data of the scenario box: a recorder index (>= 0), a preset, or custom.
constexpr int kCustom = -1;
constexpr int kPreset = -2;
} // namespace

EdrMapsPanel::EdrMapsPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("EdrMapsPanel"));
    m_scenario = new QComboBox;
    m_scenario->setObjectName(QStringLiteral("MapScenario"));
    m_scenario->setAccessibleName(tr("Map scenario"));
    m_modification = new QComboBox;
    m_modification->setObjectName(QStringLiteral("MapModification"));
    m_modification->setAccessibleName(tr("Recorder model"));
    // Sized by a few words, not by their longest entry (a German preset name made the
    // workspace wider than a 1366 px screen); the list shows every entry whole.
    for (QComboBox* box : {m_scenario, m_modification}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(14);
    }
    m_modification->addItem(tr("Reading exact"), int(core::EdrMapModification::None));
    m_modification->addItem(tr("Threshold and offset"),
                            int(core::EdrMapModification::ThresholdOffset));
    m_modification->addItem(tr("Corridor upper bound"),
                            int(core::EdrMapModification::CorridorUpper));
    m_modification->addItem(tr("Longitudinal only"),
                            int(core::EdrMapModification::LongitudinalOnly));
    m_modification->setCurrentIndex(1);
    m_corrections = new QCheckBox(tr("Corrections"));
    m_corrections->setToolTip(tr("Undo the modelled offset or corridor before the correction"));
    m_pdof = new QDoubleSpinBox;
    m_pdof->setRange(-180, 180);
    m_pdof->setDecimals(1);
    m_pdof->setValue(90);
    m_pdof->setSuffix(QStringLiteral(" \u00b0"));
    m_pdof->setAccessibleName(tr("Custom PDOF"));
    m_magnitude = new QDoubleSpinBox;
    m_magnitude->setRange(0.1, 200);
    m_magnitude->setDecimals(2);
    m_magnitude->setValue(5);
    m_magnitude->setAccessibleName(tr("Custom |\u0394v^CG|"));
    m_magnitudeUnit = new QLabel;
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_readout = new QLabel;
    m_readout->setObjectName(QStringLiteral("MapReadout"));
    m_dvx = new HeatMapView;
    m_dvx->setObjectName(QStringLiteral("DvxMap"));
    m_dvy = new HeatMapView;
    m_dvy->setObjectName(QStringLiteral("DvyMap"));
    for (HeatMapView* v : {m_dvx, m_dvy}) {
        v->setMouseTracking(true);
        v->setMinimumHeight(145);
        connect(v, &HeatMapView::readout, m_readout, &QLabel::setText);
    }

    // The truth, its PDOF and |dv|, and the reading each on a row of their own, so that the
    // maps fit a 1366-px laptop beside the docks in every language.
    auto* choices = new QGridLayout;
    choices->addWidget(new QLabel(tr("Truth:")), 0, 0);
    choices->addWidget(m_scenario, 0, 1);
    auto* truth = new QHBoxLayout;
    truth->addWidget(new QLabel(tr("PDOF")));
    truth->addWidget(m_pdof);
    truth->addWidget(new QLabel(tr("|\u0394v^CG|")));
    truth->addWidget(m_magnitude);
    truth->addWidget(m_magnitudeUnit);
    truth->addStretch(1);
    choices->addLayout(truth, 1, 1);
    auto* reading = new QHBoxLayout;
    reading->addWidget(m_modification, 1);
    reading->addWidget(m_corrections);
    choices->addWidget(new QLabel(tr("Reading:")), 2, 0);
    choices->addLayout(reading, 2, 1);
    choices->setColumnStretch(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(choices);
    layout->addWidget(m_status);
    layout->addWidget(m_dvx, 1);
    layout->addWidget(m_dvy, 1);
    layout->addWidget(m_readout);

    const auto changed = [this] { refresh(); };
    connect(m_scenario, &QComboBox::currentIndexChanged, this, changed);
    connect(m_modification, &QComboBox::currentIndexChanged, this, changed);
    connect(m_corrections, &QCheckBox::toggled, this, changed);
    connect(m_pdof, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_magnitude, &QDoubleSpinBox::valueChanged, this, changed);
    // Recorders added, removed or renamed change the list; the choice stays where it can.
    connect(m_doc, &CaseDocument::edrChanged, this, [this] {
        if (const core::EdrCase* edr = m_doc->edr()) {
            int recorders = 0;
            for (int i = 0; i < m_scenario->count(); ++i)
                recorders += m_scenario->itemData(i).toInt() >= 0 ? 1 : 0;
            if (recorders != static_cast<int>(edr->recorders.size()))
                rebuildScenarios();
        }
        refresh();
    });
    connect(m_doc, &CaseDocument::caseReset, this, [this] {
        // A new case maps its first recorder's estimate, not the last case's choice.
        m_scenario->clear();
        rebuildScenarios();
        refresh();
    });
    connect(m_doc, &CaseDocument::unitSystemChanged, this, &EdrMapsPanel::refresh);
    rebuildScenarios();
    refresh();
}

void EdrMapsPanel::setVehicle(int index)
{
    m_vehicle = index == 1 ? 1 : 0;
    rebuildScenarios();
    refresh();
}

void EdrMapsPanel::setGridSize(int nx, int ny)
{
    m_nx = std::clamp(nx, 2, 4000);
    m_ny = std::clamp(ny, 2, 4000);
    refresh();
}

void EdrMapsPanel::rebuildScenarios()
{
    const QSignalBlocker block(m_scenario);
    const QString previous = m_scenario->currentText();
    m_scenario->clear();
    if (const core::EdrCase* edr = m_doc->edr())
        for (int k = 0; k < static_cast<int>(edr->recorders.size()); ++k)
            m_scenario->addItem(tr("%1's estimate")
                                    .arg(QString::fromStdString(
                                        edr->recorders[static_cast<size_t>(k)].recorder.name)),
                                k);
    for (const std::string& p : core::edrMapPresetNames())
        m_scenario->addItem(tr("Preset %1").arg(QString::fromStdString(p)), kPreset);
    m_scenario->addItem(tr("Custom PDOF and magnitude"), kCustom);
    const int again = m_scenario->findText(previous);
    m_scenario->setCurrentIndex(again >= 0 ? again : 0);
}

std::optional<core::EdrMapScenario> EdrMapsPanel::scenario(QString* why) const
{
    const core::EdrCase& c = *m_doc->edr();
    const core::EdrVehicle& v = c.vehicles[static_cast<size_t>(m_vehicle)];
    const int data = m_scenario->currentData().toInt();
    core::EdrMapScenario s;
    std::size_t corridorOf = 0;
    if (data >= 0) {
        const auto& a = m_doc->edrAnalysis();
        if (data >= static_cast<int>(a.recorders.size()))
            return std::nullopt;
        const core::EdrRecorderAnalysis& r = a.recorders[static_cast<size_t>(data)];
        if (r.status == core::EdrStatus::OnR0Line || r.status == core::EdrStatus::ZeroDeltaV) {
            *why = tr("%1 has no estimate to map (%2): pick another truth.")
                       .arg(QString::fromStdString(r.name),
                            QString::fromStdString(core::edrStatusMessage(r.status)));
            return std::nullopt;
        }
        s.dvCg = r.chain.dvCg[static_cast<size_t>(m_vehicle)];
        s.impulseCentroid = v.impulseCentroid();
        corridorOf = static_cast<std::size_t>(data);
    } else if (data == kPreset) {
        const QString name = m_scenario->currentText().section(QLatin1Char(' '), 1);
        auto p = core::edrMapPreset(name.toStdString(), v.impulseCentroid());
        if (!p)
            return std::nullopt;
        s = *p;
    } else {
        const double mag = render::fromDisplay(m_magnitude->value(), core::Dimension::Speed,
                                               m_doc->unitSystem(), core::SpeedStyle::Road);
        const double a = m_pdof->value() * kDeg;
        s.dvCg = {mag * std::cos(a), mag * std::sin(a)};
        s.impulseCentroid = v.impulseCentroid();
    }
    s.corridor = c.recorders.empty() ? c.corridorFor(0) : c.corridorFor(corridorOf);
    s.modification = static_cast<core::EdrMapModification>(m_modification->currentData().toInt());
    s.corrections = m_corrections->isChecked();
    return s;
}

void EdrMapsPanel::refresh()
{
    const core::UnitSystem u = m_doc->unitSystem();
    m_magnitudeUnit->setText(render::unitLabel(core::Dimension::Speed, u, core::SpeedStyle::Road));
    const bool custom = m_scenario->currentData().toInt() == kCustom;
    m_pdof->setEnabled(custom);
    m_magnitude->setEnabled(custom);
    const core::EdrCase* edr = m_doc->edr();
    QString why;
    std::optional<core::EdrMapScenario> s;
    if (edr)
        s = scenario(&why);
    if (!s) {
        m_status->setText(edr ? why : tr("The case has no EDR section."));
        m_status->setVisible(!m_status->text().isEmpty());
        return; // the last map stays, marked stale by the message
    }
    const core::EdrVehicle& v = edr->vehicles[static_cast<size_t>(m_vehicle)];
    const core::EdrOutline o = v.outline();
    const double half = o.halfWidth > 0 ? o.halfWidth : 0.25 * (o.front + o.rear);
    core::EdrMapGrid g;
    g.xMin = -o.rear;
    g.xMax = o.front;
    g.yMin = -half;
    g.yMax = half;
    g.nx = m_nx;
    g.ny = m_ny;
    // A new map object each time: the figures share it, and a view may still hold the last.
    auto map = std::make_shared<core::EdrMap>();
    map->compute(g, v.radiusOfGyrationSquared(), *s);
    m_map = map;
    ++m_computes;
    m_status->setText(o.halfWidth > 0 ? QString()
                                      : tr("Vehicle %1 has no width: the map assumes half its "
                                           "length.")
                                            .arg(m_vehicle + 1));
    m_status->setVisible(!m_status->text().isEmpty());
    render::EdrHeatMapData data;
    data.map = map;
    data.outline = o;
    for (const auto& r : edr->recorders)
        if (r.recorder.vehicle == m_vehicle + 1)
            data.recorders.push_back({r.recorder.name, r.recorder.position()});
    data.component = render::EdrHeatMapData::Component::Longitudinal;
    m_dvx->setData(data, u);
    data.component = render::EdrHeatMapData::Component::Lateral;
    m_dvy->setData(data, u);
}

QString EdrMapsPanel::statusText() const
{
    return m_status->text();
}

} // namespace trajecta::ui
