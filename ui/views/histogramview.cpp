// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/histogramview.h"

#include "render/displayunits.h"

#include <QMouseEvent>

namespace trajecta::ui {

HistogramView::HistogramView(QWidget* parent)
    : FigureView(std::make_unique<render::HistogramFigure>(), parent)
{
    setObjectName(QStringLiteral("HistogramView"));
    setAccessibleName(tr("Monte Carlo histogram"));
    m_figure = static_cast<render::HistogramFigure*>(mutableFigure());
}

void HistogramView::setData(const render::HistogramFigureData& data, core::UnitSystem units)
{
    m_figure->setData(data, units);
    update();
}

void HistogramView::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    layoutFigure();
    const auto bin = m_figure->binAt(e->position());
    if (!bin)
        return;
    const render::HistogramFigureData& d = m_figure->data();
    const core::UnitSystem u = m_figure->units();
    auto value = [&](double si) {
        return render::formatDisplay(si, d.dimension, u, 2, d.speedStyle);
    };
    emit readout(tr("%1 from %2 to %3: %4 of %n samples", nullptr, static_cast<int>(d.samples))
                     .arg(d.quantity, value(d.edges[*bin]), value(d.edges[*bin + 1]))
                     .arg(d.counts[*bin]));
}

} // namespace trajecta::ui
