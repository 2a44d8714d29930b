// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR correction map on screen (render::EdrHeatMapFigure), with a readout of the
// position under the cursor and the estimate a recorder there would give.

#include "render/edrheatmapfigure.h"
#include "views/figureview.h"

namespace trajecta::ui {

class HeatMapView : public FigureView {
    Q_OBJECT
public:
    explicit HeatMapView(QWidget* parent = nullptr);

    void setData(const render::EdrHeatMapData& data, core::UnitSystem units);
    const render::EdrHeatMapFigure* heatMapFigure() const { return m_figure; }
    QSize sizeHint() const override { return QSize(720, 420); }

protected:
    void mouseMoveEvent(QMouseEvent* e) override;

private:
    render::EdrHeatMapFigure* m_figure;
};

} // namespace trajecta::ui
