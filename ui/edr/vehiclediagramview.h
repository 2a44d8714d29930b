// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The vehicle diagram of the EDR workspace (render::VehicleDiagramFigure) over the open
// case: one vehicle to scale with its recorders, impulse centroid, PDOF, R0 line, R0 point
// and zero boxes. A recorder or the impulse centroid is dragged with the mouse: every move
// is an edit through the document (the results and maps follow at once) and the whole drag
// is one undo step.

#include "render/vehiclediagramfigure.h"
#include "views/figureview.h"

#include <optional>
#include <vector>

namespace trajecta::ui {

class CaseDocument;

class VehicleDiagramView : public FigureView {
    Q_OBJECT
public:
    explicit VehicleDiagramView(CaseDocument* doc, QWidget* parent = nullptr);

    /// The vehicle shown: 0 (vehicle 1) or 1.
    void setVehicle(int index);
    int vehicle() const { return m_vehicle; }
    /// The recorder (index into the case's recorders) drawn highlighted; -1 for none.
    void setSelectedRecorder(int caseIndex);
    int selectedRecorder() const { return m_selected; }
    const render::VehicleDiagramFigure* diagramFigure() const { return m_figure; }
    /// The figure pixel of a case recorder on this view (for tests), if it is shown.
    std::optional<QPointF> recorderPixel(int caseIndex);
    /// The figure pixel of the impulse centroid.
    QPointF impulseCentroidPixel();
    QSize sizeHint() const override { return QSize(720, 360); }

    /// Recomputes the figure's data from the document.
    void refresh();

signals:
    void recorderSelected(int caseIndex);

protected:
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    void dragTo(const QPointF& px);

    CaseDocument* m_doc;
    render::VehicleDiagramFigure* m_figure;
    int m_vehicle = 0;
    int m_selected = -1;
    std::vector<int> m_caseIndex; ///< diagram recorder -> case recorder
    std::optional<render::VehicleDiagramFigure::Handle> m_drag;
};

} // namespace trajecta::ui
