// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "edr/vehiclediagramview.h"

#include "document/casedocument.h"
#include "render/displayunits.h"

#include <QMouseEvent>

#include <cmath>

namespace trajecta::ui {

VehicleDiagramView::VehicleDiagramView(CaseDocument* doc, QWidget* parent)
    : FigureView(std::make_unique<render::VehicleDiagramFigure>(), parent), m_doc(doc)
{
    setObjectName(QStringLiteral("VehicleDiagramView"));
    setAccessibleName(tr("Vehicle diagram with the recorders and the impulse centroid"));
    setMouseTracking(true);
    m_figure = static_cast<render::VehicleDiagramFigure*>(mutableFigure());
    connect(m_doc, &CaseDocument::edrChanged, this, &VehicleDiagramView::refresh);
    connect(m_doc, &CaseDocument::caseReset, this, &VehicleDiagramView::refresh);
    connect(m_doc, &CaseDocument::unitSystemChanged, this, &VehicleDiagramView::refresh);
    refresh();
}

void VehicleDiagramView::setVehicle(int index)
{
    m_vehicle = index == 1 ? 1 : 0;
    refresh();
}

void VehicleDiagramView::setSelectedRecorder(int caseIndex)
{
    m_selected = caseIndex;
    refresh();
}

void VehicleDiagramView::refresh()
{
    render::VehicleDiagramData d;
    const core::EdrCase* edr = m_doc->edr();
    m_caseIndex.clear();
    if (!edr) {
        m_figure->setData(d, m_doc->unitSystem());
        update();
        return;
    }
    d = render::VehicleDiagramData::fromAnalysis(*edr, m_doc->edrAnalysis(), m_vehicle, m_selected);
    for (const render::VehicleDiagramData::Recorder& r : d.recorders)
        m_caseIndex.push_back(r.caseIndex);
    m_figure->setData(d, m_doc->unitSystem());
    update();
}

std::optional<QPointF> VehicleDiagramView::recorderPixel(int caseIndex)
{
    layoutFigure();
    for (size_t i = 0; i < m_caseIndex.size(); ++i)
        if (m_caseIndex[i] == caseIndex)
            return m_figure->toPixel(m_figure->data().recorders[i].position);
    return std::nullopt;
}

QPointF VehicleDiagramView::impulseCentroidPixel()
{
    layoutFigure();
    return m_figure->toPixel(m_figure->data().impulseCentroid);
}

void VehicleDiagramView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() != Qt::LeftButton || !m_doc->edr())
        return FigureView::mousePressEvent(e);
    layoutFigure();
    m_drag = m_figure->handleAt(e->position());
    if (!m_drag)
        return;
    if (m_drag->kind == render::VehicleDiagramFigure::Handle::Recorder) {
        const int k = m_caseIndex[static_cast<size_t>(m_drag->index)];
        if (k != m_selected) {
            m_selected = k;
            emit recorderSelected(k);
        }
    }
    // Every move of this drag merges into one undo step.
    m_doc->beginInteractiveEdit();
    e->accept();
}

void VehicleDiagramView::mouseMoveEvent(QMouseEvent* e)
{
    if (m_drag && (e->buttons() & Qt::LeftButton)) {
        dragTo(e->position());
        e->accept();
        return;
    }
    layoutFigure();
    const auto over = m_figure->handleAt(e->position());
    setCursor(over ? Qt::OpenHandCursor : Qt::ArrowCursor);
    const core::Vec2 v = m_figure->toVehicle(e->position());
    const core::UnitSystem u = m_doc->unitSystem();
    emit readout(tr("x = %1, y = %2 from the CG")
                     .arg(render::formatDisplay(v.x, core::Dimension::Length, u, 2),
                          render::formatDisplay(v.y, core::Dimension::Length, u, 2)));
}

void VehicleDiagramView::mouseReleaseEvent(QMouseEvent* e)
{
    if (m_drag && e->button() == Qt::LeftButton) {
        dragTo(e->position());
        m_drag.reset();
        m_doc->endInteractiveEdit();
        e->accept();
        return;
    }
    FigureView::mouseReleaseEvent(e);
}

void VehicleDiagramView::dragTo(const QPointF& px)
{
    const core::EdrCase* edr = m_doc->edr();
    if (!edr || !m_drag)
        return;
    layoutFigure();
    const core::Vec2 v = m_figure->toVehicle(px);
    core::EdrCase c = *edr;
    QString text;
    if (m_drag->kind == render::VehicleDiagramFigure::Handle::Recorder) {
        const int k = m_caseIndex[static_cast<size_t>(m_drag->index)];
        core::EdrRecorder& rec = c.recorders[static_cast<size_t>(k)].recorder;
        if (rec.positionX.value.si == v.x && rec.positionY.value.si == v.y)
            return;
        rec.positionX.value.setSI(v.x);
        rec.positionY.value.setSI(v.y);
        text = tr("Move %1").arg(QString::fromStdString(rec.name));
    } else {
        core::EdrVehicle& veh = c.vehicles[static_cast<size_t>(m_vehicle)];
        if (veh.impulseX.value.si == v.x && veh.impulseY.value.si == v.y)
            return;
        veh.impulseX.value.setSI(v.x);
        veh.impulseY.value.setSI(v.y);
        text = tr("Move the impulse centroid of vehicle %1").arg(m_vehicle + 1);
    }
    m_doc->setEdr(c, text);
}

} // namespace trajecta::ui
