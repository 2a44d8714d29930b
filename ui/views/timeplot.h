// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Pedestrian CG height and distance along the road against time over the document
// (render::TimePlotFigure), with a readout of the pedestrian's position and phase at the
// time under the cursor.

#include "views/liveplot.h"

#include <QList>
#include <QPointF>

namespace trajecta::render {
class TimePlotFigure;
}

namespace trajecta::ui {

class TimePlot : public LivePlot {
    Q_OBJECT
public:
    explicit TimePlot(CaseDocument* doc, QWidget* parent = nullptr);

    QList<QPointF> heightPoints() const;
    const render::TimePlotFigure* timeFigure() const { return m_figure; }

protected:
    void mouseMoveEvent(QMouseEvent* e) override;
    QString readoutText(const QPointF& pos) override;

private:
    void refresh() override;

    render::TimePlotFigure* m_figure;
};

} // namespace trajecta::ui
