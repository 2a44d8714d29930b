// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/edrworkspace.h"

#include "document/casedocument.h"
#include "edr/edreditorpanel.h"
#include "edr/edrmapspanel.h"
#include "edr/edrmontecarlopanel.h"
#include "edr/edrresultspanel.h"
#include "edr/pulseimportdialog.h"
#include "edr/vehiclediagramview.h"
#include "panels/panelscrollarea.h"

#include <QComboBox>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QUndoStack>
#include <QVBoxLayout>

namespace trajecta::ui {

EdrWorkspace::EdrWorkspace(CaseDocument* doc, QWidget* parent) : QMainWindow(parent), m_doc(doc)
{
    setObjectName(QStringLiteral("EdrWorkspace"));
    setWindowFlags(Qt::Widget);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    auto* top = new QWidget;
    m_vehicle = new QComboBox;
    m_vehicle->setObjectName(QStringLiteral("EdrVehicleSelector"));
    m_vehicle->setAccessibleName(tr("Vehicle shown"));
    m_vehicle->addItems({tr("Vehicle 1"), tr("Vehicle 2")});
    auto* readout = new QLabel;
    m_diagram = new VehicleDiagramView(doc);
    m_diagram->setMinimumHeight(170);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Show")));
    bar->addWidget(m_vehicle);
    bar->addWidget(readout, 1);
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(4, 4, 4, 0);
    topLayout->addLayout(bar);
    topLayout->addWidget(m_diagram, 1);
    m_maps = new EdrMapsPanel(doc);
    auto* centre = new QSplitter(Qt::Vertical);
    centre->setObjectName(QStringLiteral("EdrCentreSplitter"));
    centre->addWidget(top);
    centre->addWidget(m_maps);
    centre->setStretchFactor(0, 2);
    centre->setStretchFactor(1, 3);
    setCentralWidget(centre);
    connect(m_diagram, &VehicleDiagramView::readout, readout, &QLabel::setText);

    // Each editor in a scroll area as wide as the editor needs (in German the vehicles'
    // rows are wider than in English), so that no field is cut off at the dock's edge.
    const auto scrolled = [](QWidget* w, const char* name) {
        return panelScrollArea(w, QLatin1String(name));
    };
    m_vehicles = new EdrEditorPanel(doc, EdrEditorPanel::Part::Vehicles);
    m_recorders = new EdrEditorPanel(doc, EdrEditorPanel::Part::Recorders);
    m_settings = new EdrEditorPanel(doc, EdrEditorPanel::Part::Settings);
    auto* v = dock(tr("Vehicles"), QStringLiteral("EdrVehiclesDock"),
                   scrolled(m_vehicles, "EdrVehiclesScroll"), Qt::LeftDockWidgetArea);
    auto* r = dock(tr("Recorders"), QStringLiteral("EdrRecordersDock"),
                   scrolled(m_recorders, "EdrRecordersScroll"), Qt::LeftDockWidgetArea);
    auto* s = dock(tr("EDR Settings"), QStringLiteral("EdrSettingsDock"),
                   scrolled(m_settings, "EdrSettingsScroll"), Qt::LeftDockWidgetArea);
    tabifyDockWidget(v, r);
    tabifyDockWidget(r, s);
    r->raise();
    m_results = new EdrResultsPanel(doc);
    m_montecarlo = new EdrMonteCarloPanel(doc);
    auto* res = dock(tr("EDR Results"), QStringLiteral("EdrResultsDock"), m_results,
                     Qt::RightDockWidgetArea);
    auto* mc = dock(tr("Monte Carlo"), QStringLiteral("EdrMonteCarloDock"), m_montecarlo,
                    Qt::RightDockWidgetArea);
    tabifyDockWidget(res, mc);
    res->raise();
    resizeDocks({v, res}, {420, 460}, Qt::Horizontal);

    connect(m_vehicle, &QComboBox::activated, this, &EdrWorkspace::setVehicle);
    connect(m_diagram, &VehicleDiagramView::recorderSelected, this, &EdrWorkspace::selectRecorder);
    connect(m_recorders, &EdrEditorPanel::currentChanged, this, &EdrWorkspace::selectRecorder);
    connect(m_vehicles, &EdrEditorPanel::currentChanged, this, &EdrWorkspace::setVehicle);
    connect(m_recorders, &EdrEditorPanel::importPulseRequested, this, &EdrWorkspace::importPulse);
    connect(m_montecarlo, &EdrMonteCarloPanel::finished, m_results,
            &EdrResultsPanel::setMonteCarlo);
    connect(m_doc, &CaseDocument::caseReset, this, [this] {
        setVehicle(0);
        selectRecorder(0);
        // A case opened (its undo stack empty) is concealed anew in student mode; an undo of
        // many changes (also a reset) leaves the student's computed results shown.
        if (m_doc->undoStack()->count() == 0 || !m_doc->isStudentMode())
            setConcealed(m_doc->isStudentMode());
    });
    connect(m_results, &EdrResultsPanel::computeRequested, this, &EdrWorkspace::computeResults);
    // The student ran the analysis: its results are theirs to see.
    connect(m_montecarlo, &EdrMonteCarloPanel::finished, this, [this] {
        if (m_montecarlo->result())
            computeResults();
    });
    selectRecorder(0);
    setConcealed(m_doc->isStudentMode());
}

void EdrWorkspace::setConcealed(bool concealed)
{
    m_concealed = concealed;
    m_results->setConcealed(concealed);
    m_montecarlo->setConcealed(concealed);
}

void EdrWorkspace::computeResults()
{
    if (m_concealed)
        setConcealed(false);
}

QDockWidget* EdrWorkspace::dock(const QString& title, const QString& name, QWidget* w,
                                Qt::DockWidgetArea a)
{
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(a, d);
    return d;
}

void EdrWorkspace::setVehicle(int index)
{
    m_vehicle->setCurrentIndex(index);
    m_diagram->setVehicle(index);
    m_maps->setVehicle(index);
    if (m_vehicles->current() != index)
        m_vehicles->setCurrent(index);
}

void EdrWorkspace::selectRecorder(int index)
{
    m_diagram->setSelectedRecorder(index);
    if (m_recorders->current() != index)
        m_recorders->setCurrent(index);
}

void EdrWorkspace::importPulse(int recorder)
{
    const core::EdrCase* edr = m_doc->edr();
    if (!edr || recorder < 0 || recorder >= static_cast<int>(edr->recorders.size()))
        return;
    PulseImportDialog dialog(edr->recorders[static_cast<size_t>(recorder)].recorder,
                             m_doc->unitSystem(), this);
    dialog.setConcealAutomaticEnd(m_concealed);
    if (dialog.exec() != QDialog::Accepted || !dialog.pulse())
        return;
    core::EdrCase c = *m_doc->edr();
    dialog.applyTo(c.recorders[static_cast<size_t>(recorder)]);
    m_doc->setEdr(c, tr("Import pulse for %1")
                         .arg(QString::fromStdString(
                             c.recorders[static_cast<size_t>(recorder)].recorder.name)));
}

bool EdrWorkspace::raisePanel(const QString& name)
{
    static const std::pair<const char*, const char*> names[] = {
        {"vehicles", "EdrVehiclesDock"},
        {"recorders", "EdrRecordersDock"},
        {"settings", "EdrSettingsDock"},
        {"results", "EdrResultsDock"},
        {"montecarlo", "EdrMonteCarloDock"}};
    for (const auto& [key, object] : names)
        if (name.compare(QLatin1String(key), Qt::CaseInsensitive) == 0)
            if (auto* d = findChild<QDockWidget*>(QLatin1String(object))) {
                d->show();
                d->raise();
                return true;
            }
    return false;
}

} // namespace trajecta::ui
