// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/timeplot.h"

#include "document/casedocument.h"
#include "document/unitformat.h"
#include "pedestrian/trajectory.h"
#include "render/timeplotfigure.h"

#include <QMouseEvent>

namespace trajecta::ui {

TimePlot::TimePlot(CaseDocument* doc, QWidget* parent)
    : LivePlot(doc, std::make_unique<render::TimePlotFigure>(), parent)
{
    setObjectName(QStringLiteral("TimePlot"));
    setAccessibleName(tr("Pedestrian height and distance against time"));
    m_figure = static_cast<render::TimePlotFigure*>(mutableFigure());
    followDocument();
}

QList<QPointF> TimePlot::heightPoints() const
{
    return m_figure->heightPoints();
}

void TimePlot::refresh()
{
    ++m_refreshes;
    m_figure->setData(pedestrianFigureData(*m_doc), m_doc->unitSystem());
    update();
}

void TimePlot::mouseMoveEvent(QMouseEvent* e)
{
    FigureView::mouseMoveEvent(e);
    showReadout(e->position());
}

QString TimePlot::readoutText(const QPointF& pos)
{
    const double t = m_figure->timeAt(pos);
    const render::PedestrianFigureData& d = m_figure->data();
    if (!d.valid || !(t >= 0.0))
        return QString();
    const core::TrajectoryPoint p = core::pedestrianAt(d.appliedInputs(), d.outputs, d.type, t);
    static const char* const phases[] = {QT_TR_NOOP("contact"), QT_TR_NOOP("flight"),
                                         QT_TR_NOOP("slide"), QT_TR_NOOP("rest")};
    const core::UnitSystem units = m_doc->unitSystem();
    return tr("t = %1 s: pedestrian at %2, CG height %3 (%4)")
        .arg(numberLocale().toString(t, 'f', 3),
             formatDisplay(p.x, core::Dimension::Length, units, 2),
             formatDisplay(p.y, core::Dimension::Length, units, 2),
             tr(phases[static_cast<int>(p.phase)]));
}

} // namespace trajecta::ui
