// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/tornadoview.h"

#include "render/displayunits.h"

#include <QMouseEvent>

namespace trajecta::ui {

TornadoView::TornadoView(QWidget* parent)
    : FigureView(std::make_unique<render::TornadoFigure>(), parent)
{
    setObjectName(QStringLiteral("TornadoView"));
    setAccessibleName(tr("Tornado diagram"));
    m_figure = static_cast<render::TornadoFigure*>(mutableFigure());
}

void TornadoView::setData(const render::TornadoFigureData& data, core::UnitSystem units)
{
    m_figure->setData(data, units);
    update();
}

void TornadoView::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    layoutFigure();
    const auto row = m_figure->rowAt(e->position().y());
    if (!row)
        return;
    const render::TornadoFigureData& d = m_figure->data();
    const core::TornadoRow& r = d.result.rows[*row];
    const core::UnitSystem u = m_figure->units();
    const QString q = d.quantityLabel.isEmpty()
                          ? render::symbolText(QString::fromStdString(d.result.quantity))
                          : d.quantityLabel;
    auto value = [&](double si) {
        return render::formatDisplay(si, d.result.dimension, u, 2, d.speedStyle);
    };
    emit readout(
        tr("%1 at %2: %3 = %4; at %5: %3 = %6")
            .arg(render::symbolText(QString::fromStdString(r.input)),
                 render::formatDisplay(r.inputLow, r.inputDimension, u, 2), q, value(r.atLow),
                 render::formatDisplay(r.inputHigh, r.inputDimension, u, 2), value(r.atHigh)));
}

} // namespace trajecta::ui
