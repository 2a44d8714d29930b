// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A Monte Carlo histogram on screen (render::HistogramFigure); the bin under the cursor is
// read out with its count.

#include "render/histogramfigure.h"
#include "views/figureview.h"

namespace trajecta::ui {

class HistogramView : public FigureView {
    Q_OBJECT
public:
    explicit HistogramView(QWidget* parent = nullptr);

    void setData(const render::HistogramFigureData& data, core::UnitSystem units);
    const render::HistogramFigure* histogramFigure() const { return m_figure; }

protected:
    void mouseMoveEvent(QMouseEvent* e) override;

private:
    render::HistogramFigure* m_figure;
};

} // namespace trajecta::ui
