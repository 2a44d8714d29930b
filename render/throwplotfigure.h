// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Throw distance against impact speed: the Han-Brach curve at the current inputs with the
// 5-95 % band from the inputs' uncertainties, the Wood hybrid minimum/mean/maximum and the
// Searle (1983) minimum/maximum, the current inputs' point, the measured throw distance and
// the speed solved from it (docs/pedestrian-throw.md, "Type I checks").

#include "render/chartfigure.h"
#include "render/pedestrianfiguredata.h"

#include <QList>
#include <QPointF>

#include <optional>
#include <vector>

class QAbstractSeries;
class QAreaSeries;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace trajecta::render {

class ThrowPlotFigure : public ChartFigure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::ThrowPlotFigure)
public:
    explicit ThrowPlotFigure(const FigureStyle& style = FigureStyle::print());
    ~ThrowPlotFigure() override;

    /// Recomputes every curve from `data`, shown in `units`. The axes keep their range while
    /// the curves stay inside it (a slider drag does not re-layout the chart).
    void setData(const PedestrianFigureData& data, core::UnitSystem units);

    /// Points of the Han-Brach curve in display units.
    QList<QPointF> hanBrachPoints() const;
    /// The speed solved from the measured throw distance (SI), NaN when there is none.
    double solvedSpeed() const { return m_solved; }
    /// Figure pixel -> (impact speed, throw distance), SI.
    QPointF toData(const QPointF& px) const;
    /// (impact speed, throw distance), SI -> figure pixel.
    QPointF toPixel(double speed, double throwDistance) const;
    /// The Han-Brach throw distance at `speed` (SI) read off the plotted curve, if the curve
    /// covers it.
    std::optional<double> hanBrachAt(double speed) const;
    double preferredAspect() const override { return 0.66; }
    /// Reference marks are impact speeds (render/referencemark.h).
    std::optional<ReferencePlace> referenceX(double speed) const override;

protected:
    /// Thins the axes' ticks until every tick label has room.
    void fitAxes(const QRectF& plot) override;

private:
    void fitTicks(QValueAxis* axis, double pixels, bool horizontal);
    /// ChartFigure::setStableRange for an axis whose ticks fitTicks may have thinned.
    void setRange(QValueAxis* axis, double lo, double hi);

    void clearSeries();
    void computeSolved(const PedestrianFigureData& data, double vMinModel);
    double fillBand(const PedestrianFigureData& data, double vLo, double vHi);
    void fillTypeOne(const core::PedestrianInputs& in, double vLo, double vHi);
    double fillMarks(const PedestrianFigureData& data, double vLo);

    QValueAxis* m_x;
    QValueAxis* m_y;
    QLineSeries* m_hanBrach;
    QLineSeries* m_bandLo;
    QLineSeries* m_bandHi;
    QAreaSeries* m_band;
    std::vector<QLineSeries*> m_typeOne;
    QScatterSeries* m_current;
    QScatterSeries* m_measured;
    QLineSeries* m_solvedLine;
    std::vector<double> m_speed, m_sp; ///< the Han-Brach curve, SI
    double m_solved;
};

} // namespace trajecta::render
