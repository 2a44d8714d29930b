// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Throw distance against impact speed over the document (render::ThrowPlotFigure), with a
// readout of the speed and distance under the cursor and the Han-Brach value there.

#include "views/liveplot.h"

#include <QList>
#include <QPointF>

namespace trajecta::render {
class ThrowPlotFigure;
}

namespace trajecta::ui {

class ThrowPlot : public LivePlot {
    Q_OBJECT
public:
    explicit ThrowPlot(CaseDocument* doc, QWidget* parent = nullptr);

    /// Points of the Han-Brach curve in display units (tests).
    QList<QPointF> hanBrachPoints() const;
    /// The speed solved from the measured throw distance, SI; NaN when there is none.
    double solvedSpeed() const;
    const render::ThrowPlotFigure* throwFigure() const { return m_figure; }

protected:
    void mouseMoveEvent(QMouseEvent* e) override;
    QString readoutText(const QPointF& pos) override;

private:
    void refresh() override;

    render::ThrowPlotFigure* m_figure;
};

} // namespace trajecta::ui
