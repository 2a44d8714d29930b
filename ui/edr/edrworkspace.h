// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR workspace of the main window (docs/edr-offaxis.md): the vehicle diagram with its
// draggable recorders and impulse centroid above the live maps of the correction in the
// centre; the vehicles, recorders and settings editors docked on the left; the results with
// the core's warnings and the Monte Carlo panel docked on the right. It has its own docks
// (it is a QMainWindow inside the main window's workspace tabs) and knows only the document.

#include <QMainWindow>

class QComboBox;
class QDockWidget;

namespace trajecta::ui {

class CaseDocument;
class EdrEditorPanel;
class EdrMapsPanel;
class EdrMonteCarloPanel;
class EdrResultsPanel;
class VehicleDiagramView;

class EdrWorkspace : public QMainWindow {
    Q_OBJECT
public:
    explicit EdrWorkspace(CaseDocument* doc, QWidget* parent = nullptr);

    VehicleDiagramView* diagram() const { return m_diagram; }
    EdrMapsPanel* maps() const { return m_maps; }
    EdrResultsPanel* results() const { return m_results; }
    EdrMonteCarloPanel* monteCarlo() const { return m_montecarlo; }
    EdrEditorPanel* vehicles() const { return m_vehicles; }
    EdrEditorPanel* recorders() const { return m_recorders; }
    EdrEditorPanel* settings() const { return m_settings; }
    /// Shows vehicle 1 (0) or 2 (1) in the diagram, the maps and the vehicle editor.
    void setVehicle(int index);
    /// Selects a recorder (index into the case) in the diagram, the editor and the histograms.
    void selectRecorder(int index);
    /// Opens the pulse import for a recorder and applies it as one undo step when accepted.
    void importPulse(int recorder);
    /// Brings a dock to the front: "vehicles", "recorders", "settings", "results", "montecarlo".
    bool raisePanel(const QString& name);
    /// Student mode (docs/exercises.md): an exercise's EDR results are the answers its tasks
    /// ask for, so in a student's case the results, warnings and summary chart stay concealed
    /// until the student computes them (Compute Results, or Run Monte Carlo). A new case
    /// conceals them again.
    bool isConcealed() const { return m_concealed; }
    /// Shows the results (what Compute Results does).
    void computeResults();

private:
    QDockWidget* dock(const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea a);

    CaseDocument* m_doc;
    QComboBox* m_vehicle;
    VehicleDiagramView* m_diagram;
    EdrMapsPanel* m_maps;
    EdrResultsPanel* m_results;
    EdrMonteCarloPanel* m_montecarlo;
    EdrEditorPanel* m_vehicles;
    EdrEditorPanel* m_recorders;
    EdrEditorPanel* m_settings;
    bool m_concealed = false;
    void setConcealed(bool concealed);
};

} // namespace trajecta::ui
