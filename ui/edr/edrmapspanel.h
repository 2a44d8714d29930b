// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The live maps of the EDR workspace (docs/edr-offaxis.md, "Maps of the correction over
// recorder positions"): |Δv_x^CG estimate| and |Δv_y^CG estimate| over the recorder
// positions of the shown vehicle (core/edr/map.h, 200 x 80 cells), drawn by the figure the
// report prints (render::EdrHeatMapFigure) with its viridis colour bar and overlays, and a
// readout under the cursor. The scenario selector picks the truth and the recorder model:
// a recorder's estimate or a published preset or a custom PDOF and magnitude; the reading
// exact, with threshold and offset, at the corridor's upper bound or longitudinal only;
// corrections on or off. The maps follow every edit, drags included.

#include "edr/map.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace trajecta::ui {

class CaseDocument;
class HeatMapView;

class EdrMapsPanel : public QWidget {
    Q_OBJECT
public:
    explicit EdrMapsPanel(CaseDocument* doc, QWidget* parent = nullptr);

    /// The vehicle mapped: 0 (vehicle 1) or 1.
    void setVehicle(int index);
    /// The grid size (cells along x and y); 200 x 80 by default.
    void setGridSize(int nx, int ny);
    HeatMapView* longitudinalView() const { return m_dvx; }
    HeatMapView* lateralView() const { return m_dvy; }
    QComboBox* scenarioBox() const { return m_scenario; }
    QComboBox* modificationBox() const { return m_modification; }
    QCheckBox* correctionsBox() const { return m_corrections; }
    /// The map shown (nullptr when none could be computed; statusText() says why).
    std::shared_ptr<const core::EdrMap> map() const { return m_map; }
    QString statusText() const;
    /// How often the maps were recomputed (tests, benchmark).
    quint64 computeCount() const { return m_computes; }

public slots:
    /// Recomputes both maps from the document and the selector.
    void refresh();

private:
    void rebuildScenarios();
    std::optional<core::EdrMapScenario> scenario(QString* why) const;

    CaseDocument* m_doc;
    int m_vehicle = 0;
    int m_nx = 200, m_ny = 80;
    QComboBox* m_scenario;
    QComboBox* m_modification;
    QCheckBox* m_corrections;
    QDoubleSpinBox* m_pdof;
    QDoubleSpinBox* m_magnitude;
    QLabel* m_magnitudeUnit;
    QLabel* m_status;
    QLabel* m_readout;
    HeatMapView* m_dvx;
    HeatMapView* m_dvy;
    std::shared_ptr<core::EdrMap> m_map;
    quint64 m_computes = 0;
};

} // namespace trajecta::ui
