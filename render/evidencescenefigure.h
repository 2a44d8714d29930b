// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The scene's measured evidence alone: the road, the vehicle and the pedestrian at first
// contact, and the measured rest positions with their dimension lines and values, the other
// measurements (times, heights) listed. It draws nothing the model computes and no model
// input, so that it can show a case whose inputs the student must find (a student's copy of
// an exercise, the Training Gallery's thumbnails), where the scene figure cannot evaluate
// the model.

#include "render/figure.h"
#include "render/pedestrianfiguredata.h"

#include <QStringList>

#include <optional>

namespace trajecta::render {

class EvidenceSceneFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::EvidenceSceneFigure)
public:
    explicit EvidenceSceneFigure(const FigureStyle& style = FigureStyle::print());

    /// Draws the measured evidence of `data` (its inputs and outputs are not read).
    void setData(const PedestrianFigureData& data, core::UnitSystem units);
    /// Every text the figure draws.
    QStringList texts() const;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    double m_sp = 0.0, m_sc = 0.0; ///< measured rests, m from first contact (0: none)
    bool m_hasSp = false, m_hasSc = false, m_vehicle = true;
    QString m_spLabel, m_scLabel;
    QStringList m_others; ///< the other measurements, one a line
};

} // namespace trajecta::render
