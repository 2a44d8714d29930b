// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/heatmapview.h"

#include "render/displayunits.h"

#include <QMouseEvent>

#include <cmath>

namespace trajecta::ui {

HeatMapView::HeatMapView(QWidget* parent)
    : FigureView(std::make_unique<render::EdrHeatMapFigure>(), parent)
{
    setObjectName(QStringLiteral("HeatMapView"));
    setAccessibleName(tr("Map of the off-axis correction over recorder positions"));
    setCursor(Qt::CrossCursor);
    m_figure = static_cast<render::EdrHeatMapFigure*>(mutableFigure());
}

void HeatMapView::setData(const render::EdrHeatMapData& data, core::UnitSystem units)
{
    m_figure->setData(data, units);
    update();
}

void HeatMapView::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    layoutFigure();
    const auto cell = m_figure->cellAt(e->position());
    if (!cell) {
        emit readout(QString());
        return;
    }
    const core::UnitSystem u = m_figure->units();
    const core::Dimension L = core::Dimension::Length, V = core::Dimension::Speed;
    const bool lateral = m_figure->data().component == render::EdrHeatMapData::Component::Lateral;
    const QString where = tr("recorder at x = %1, y = %2")
                              .arg(render::formatDisplay(cell->position.x, L, u, 2),
                                   render::formatDisplay(cell->position.y, L, u, 2));
    if (!std::isfinite(cell->value)) {
        emit readout(tr("%1: on the R0 line, no estimate").arg(where));
        return;
    }
    emit readout(tr("%1: |\u0394v_%2^CG| estimated %3")
                     .arg(where, lateral ? QStringLiteral("y") : QStringLiteral("x"),
                          render::formatDisplay(cell->value, V, u, 2, core::SpeedStyle::Road)));
}

} // namespace trajecta::ui
