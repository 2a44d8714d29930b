// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/liveplot.h"

#include "document/casedocument.h"

namespace trajecta::ui {

render::PedestrianFigureData pedestrianFigureData(const CaseDocument& doc)
{
    render::PedestrianFigureData d;
    d.type = doc.impactType();
    d.inputs = doc.inputs();
    d.outputs = doc.outputs();
    d.valid = doc.isValid();
    d.error = doc.errorMessage().toStdString();
    d.inputUncertainty = doc.pedestrian().inputs;
    d.measured = doc.pedestrian().measured;
    return d;
}

LivePlot::LivePlot(CaseDocument* doc, std::unique_ptr<render::Figure> figure, QWidget* parent)
    : FigureView(std::move(figure), parent), m_doc(doc)
{
}

void LivePlot::followDocument()
{
    connect(m_doc, &CaseDocument::evaluated, this, &LivePlot::refreshWithReadout);
    connect(m_doc, &CaseDocument::unitSystemChanged, this, &LivePlot::refreshWithReadout);
    refresh();
}

void LivePlot::refreshWithReadout()
{
    refresh();
    if (m_cursor) {
        showReadout(*m_cursor);
    } else if (m_readoutShown) {
        m_readoutShown = false;
        emit readout(QString());
    }
}

void LivePlot::showReadout(const QPointF& pos)
{
    m_cursor = pos;
    layoutFigure();
    m_readoutShown = true;
    emit readout(readoutText(pos));
}

void LivePlot::leaveEvent(QEvent* e)
{
    m_cursor.reset();
    FigureView::leaveEvent(e);
}

} // namespace trajecta::ui
