// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/throwplot.h"

#include "document/casedocument.h"
#include "document/unitformat.h"
#include "render/throwplotfigure.h"

#include <QMouseEvent>

#include <cmath>

namespace trajecta::ui {

ThrowPlot::ThrowPlot(CaseDocument* doc, QWidget* parent)
    : LivePlot(doc, std::make_unique<render::ThrowPlotFigure>(), parent)
{
    setObjectName(QStringLiteral("ThrowPlot"));
    setAccessibleName(tr("Throw distance against impact speed"));
    m_figure = static_cast<render::ThrowPlotFigure*>(mutableFigure());
    followDocument();
}

QList<QPointF> ThrowPlot::hanBrachPoints() const
{
    return m_figure->hanBrachPoints();
}

double ThrowPlot::solvedSpeed() const
{
    return m_figure->solvedSpeed();
}

void ThrowPlot::refresh()
{
    ++m_refreshes;
    m_figure->setData(pedestrianFigureData(*m_doc), m_doc->unitSystem());
    update();
}

void ThrowPlot::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    showReadout(e->position());
}

QString ThrowPlot::readoutText(const QPointF& pos)
{
    const QPointF v = m_figure->toData(pos);
    const core::UnitSystem units = m_doc->unitSystem();
    const core::Dimension V = core::Dimension::Speed, L = core::Dimension::Length;
    QString text = tr("v_c0 = %1, s_p = %2")
                       .arg(formatDisplay(v.x(), V, units, 1), formatDisplay(v.y(), L, units, 1));
    // The Han-Brach curve at the cursor's speed, read off the plotted curve.
    if (const auto sp = m_figure->hanBrachAt(v.x()))
        text += tr("  |  Han-Brach: s_p = %1").arg(formatDisplay(*sp, L, units, 1));
    if (std::isfinite(m_figure->solvedSpeed()))
        text +=
            tr("  |  solved v_c0 = %1").arg(formatDisplay(m_figure->solvedSpeed(), V, units, 1));
    return text;
}

} // namespace trajecta::ui
