// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/plotspanel.h"

#include "views/throwplot.h"
#include "views/timeplot.h"

#include <QGridLayout>
#include <QLabel>

namespace trajecta::ui {

PlotsPanel::PlotsPanel(CaseDocument* doc, QWidget* parent) : QWidget(parent)
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    m_throw = new ThrowPlot(doc, this);
    m_time = new TimePlot(doc, this);
    // Two plots side by side in a centre that leaves room for both docks on a 1366-px
    // laptop: narrower than a figure's usual minimum, still legible (ticks and legend are
    // laid out for it by the figure layer).
    for (QWidget* plot : {static_cast<QWidget*>(m_throw), static_cast<QWidget*>(m_time)})
        plot->setMinimumSize(260, 220);
    auto* throwReadout = new QLabel(tr("Move the cursor over a plot for a readout."), this);
    auto* timeReadout = new QLabel(this);
    for (QLabel* l : {throwReadout, timeReadout}) {
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        // A long readout must never widen the window (its minimum width would follow the
        // text): the label takes the width it is given, and wraps within it.
        l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        l->setWordWrap(true);
        l->setMinimumHeight(2 * l->fontMetrics().height() + 4);
    }
    throwReadout->setAccessibleName(tr("Throw plot readout"));
    timeReadout->setAccessibleName(tr("Time plot readout"));
    grid->addWidget(m_throw, 0, 0);
    grid->addWidget(m_time, 0, 1);
    grid->addWidget(throwReadout, 1, 0);
    grid->addWidget(timeReadout, 1, 1);
    // Height the splitter gives beyond the minimum goes to the plots, not to the readouts
    // (at 1600 x 1000 a band of empty space opened between the plots and their readout).
    grid->setRowStretch(0, 1);
    connect(m_throw, &ThrowPlot::readout, throwReadout, &QLabel::setText);
    connect(m_time, &TimePlot::readout, timeReadout, &QLabel::setText);
    m_throwReadout = throwReadout;
    m_timeReadout = timeReadout;
}

} // namespace trajecta::ui
