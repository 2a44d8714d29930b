// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Pedestrian CG height and distance along the road against time, with the vehicle front's
// position and the measured times (docs/pedestrian-throw.md: contact, flight, slide, rest).

#include "render/chartfigure.h"
#include "render/pedestrianfiguredata.h"

#include <QList>
#include <QPointF>

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace trajecta::render {

class TimePlotFigure : public ChartFigure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::TimePlotFigure)
public:
    explicit TimePlotFigure(const FigureStyle& style = FigureStyle::print());
    ~TimePlotFigure() override;

    void setData(const PedestrianFigureData& data, core::UnitSystem units);
    const PedestrianFigureData& data() const { return m_data; }

    /// The CG height curve, (s, display length unit).
    QList<QPointF> heightPoints() const;
    /// The pedestrian's distance curve, (s, display length unit).
    QList<QPointF> distancePoints() const;
    /// Figure pixel -> time (s) on the time axis.
    double timeAt(const QPointF& px) const;
    /// (time, distance along the road) in SI -> figure pixel.
    QPointF toPixel(double t, double distance) const;
    double preferredAspect() const override { return 0.62; }

private:
    QValueAxis* m_t;
    QValueAxis* m_distance;
    QValueAxis* m_height;
    QLineSeries* m_x;
    QLineSeries* m_y;
    QLineSeries* m_vehicle;
    QScatterSeries* m_measured;
    PedestrianFigureData m_data;
};

} // namespace trajecta::render
