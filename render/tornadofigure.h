// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The tornado of a one-at-a-time uncertainty study (docs/pedestrian-throw.md,
// "Uncertainty"): one row per input, largest swing first, with a bar from the best estimate
// to the quantity at the input's low end and one to its high end, the best estimate as a
// line, and a value axis in the display unit. Painted (a chart of categories and two-sided
// bars reads better drawn directly than through Qt Charts' bar series).

#include "pedestrian/uncertainty.h"
#include "render/figure.h"

#include <QColor>
#include <QString>

#include <optional>
#include <vector>

namespace trajecta::render {

struct TornadoFigureData {
    core::TornadoResult result;
    /// How the quantity is named on the axis ("s_p"); the result's quantity when empty.
    QString quantityLabel;
    /// Speeds as pedestrian work shows them (ft/s, m/s) or as road speeds (mph, km/h).
    core::SpeedStyle speedStyle = core::SpeedStyle::Kinematic;
};

class TornadoFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::TornadoFigure)
public:
    explicit TornadoFigure(const FigureStyle& style = FigureStyle::print());

    void setData(const TornadoFigureData& data, core::UnitSystem units);
    const TornadoFigureData& data() const { return m_data; }

    /// Index into data().result.rows of the row drawn at figure y `py`, if any. Rows with an
    /// undefined end are listed with a note instead of bars.
    std::optional<size_t> rowAt(double py) const;
    /// Quantity value (SI) -> figure x, and back.
    double toPixelX(double value) const;
    double toValue(double px) const;
    /// The plot box (bars and axis) in figure pixels.
    QRectF plotRect() const { return m_plot; }
    /// The colours of the low-end and high-end bars.
    static QColor lowColour() { return QColor(0x29, 0x80, 0xb9); }
    static QColor highColour() { return QColor(0xd3, 0x54, 0x00); }
    double preferredAspect() const override;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    QString rowLabel(const core::TornadoRow& row) const;
    void drawAxis(QPainter* p) const;
    void drawLegend(QPainter* p) const;

    TornadoFigureData m_data;
    double m_lo = 0.0, m_hi = 1.0; ///< value range shown, SI
    QRectF m_plot;
    double m_labelWidth = 0.0;
};

} // namespace trajecta::render
