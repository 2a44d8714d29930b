// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The tornado of an uncertainty study on screen (render::TornadoFigure); the row under the
// cursor is read out with both ends.

#include "render/tornadofigure.h"
#include "views/figureview.h"

namespace trajecta::ui {

class TornadoView : public FigureView {
    Q_OBJECT
public:
    explicit TornadoView(QWidget* parent = nullptr);

    void setData(const render::TornadoFigureData& data, core::UnitSystem units);
    const render::TornadoFigure* tornadoFigure() const { return m_figure; }

protected:
    void mouseMoveEvent(QMouseEvent* e) override;

private:
    render::TornadoFigure* m_figure;
};

} // namespace trajecta::ui
