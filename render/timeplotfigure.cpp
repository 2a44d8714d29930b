// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "render/timeplotfigure.h"

#include "pedestrian/trajectory.h"
#include "render/displayunits.h"

#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace trajecta::render {

namespace {
constexpr int kPoints = 100;
constexpr core::Dimension L = core::Dimension::Length;
} // namespace

TimePlotFigure::TimePlotFigure(const FigureStyle& style)
    : ChartFigure(core::UnitSystem::Imperial, style, tr("Pedestrian and vehicle vs time"))
{
    m_t = addAxis(Qt::AlignBottom);
    m_distance = addAxis(Qt::AlignLeft);
    m_height = addAxis(Qt::AlignRight);
    m_x = new QLineSeries;
    m_x->setName(tr("pedestrian x"));
    addSeries(m_x, QColor(0xc0, 0x39, 0x2b), Stroke::Bold);
    m_vehicle = new QLineSeries;
    m_vehicle->setName(tr("vehicle front"));
    addSeries(m_vehicle, QColor(0x2c, 0x3e, 0x50), Stroke::Line, Qt::DashLine);
    m_measured = new QScatterSeries;
    m_measured->setName(tr("measured"));
    m_measured->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    addSeries(m_measured, QColor(0xd3, 0x54, 0x00), Stroke::Marker, Qt::SolidLine, 7.5);
    for (QAbstractSeries* s :
         {static_cast<QAbstractSeries*>(m_x), static_cast<QAbstractSeries*>(m_vehicle),
          static_cast<QAbstractSeries*>(m_measured)}) {
        s->attachAxis(m_t);
        s->attachAxis(m_distance);
    }
    m_y = new QLineSeries;
    m_y->setName(tr("CG height"));
    addSeries(m_y, QColor(0x8e, 0x44, 0xad), Stroke::Line);
    m_y->attachAxis(m_t);
    m_y->attachAxis(m_height);
}

TimePlotFigure::~TimePlotFigure() = default;

QList<QPointF> TimePlotFigure::heightPoints() const
{
    return m_y->points();
}

QList<QPointF> TimePlotFigure::distancePoints() const
{
    return m_x->points();
}

double TimePlotFigure::timeAt(const QPointF& px) const
{
    return toValue(px, m_x).x();
}

QPointF TimePlotFigure::toPixel(double t, double distance) const
{
    return toPosition(QPointF(t, toDisplay(distance, L, units())), m_x);
}

void TimePlotFigure::setData(const PedestrianFigureData& data, core::UnitSystem units)
{
    setUnits(units);
    m_data = data;
    const QString lu = unitLabel(L, units);
    setAxisTitle(m_t, tr("time from first contact (s)"));
    setAxisTitle(m_distance, tr("distance along the road (%1)").arg(lu));
    setAxisTitle(m_height, tr("CG height (%1)").arg(lu));
    if (!data.valid) {
        for (QXYSeries* s :
             {static_cast<QXYSeries*>(m_x), static_cast<QXYSeries*>(m_y),
              static_cast<QXYSeries*>(m_vehicle), static_cast<QXYSeries*>(m_measured)})
            s->clear();
        setMessage(tr("The model cannot be evaluated: %1").arg(QString::fromStdString(data.error)));
        updateLegend();
        return;
    }
    setMessage(QString());
    const core::PedestrianInputs in = data.appliedInputs();
    const core::PedestrianOutputs& out = data.outputs;
    double tEnd = std::max(out.tp, out.vehicleOutputs ? out.tc : 0.0);
    const auto mtp = data.measuredSI("tp"), mtc = data.measuredSI("tc");
    tEnd = std::max({tEnd, mtp.value_or(0.0), mtc.value_or(0.0)});
    tEnd = std::max(tEnd * 1.08, 0.1);

    QList<QPointF> xs, ys, vs;
    double dMax = 0.0, hMax = 0.0;
    for (int i = 0; i <= kPoints; ++i) {
        const double t = tEnd * i / kPoints;
        const core::TrajectoryPoint p = core::pedestrianAt(in, out, data.type, t);
        xs << QPointF(t, toDisplay(p.x, L, units));
        ys << QPointF(t, toDisplay(p.y, L, units));
        dMax = std::max(dMax, p.x);
        hMax = std::max(hMax, p.y);
        if (out.vehicleOutputs) {
            const double xv = core::vehicleFrontAt(in, out, data.type, t);
            vs << QPointF(t, toDisplay(xv, L, units));
            dMax = std::max(dMax, xv);
        }
    }
    m_x->replace(xs);
    m_y->replace(ys);
    m_vehicle->replace(vs);
    QList<QPointF> meas;
    const auto msp = data.measuredSI("sp"), msc = data.measuredSI("sc");
    if (mtp && msp)
        meas << QPointF(*mtp, toDisplay(*msp, L, units));
    if (mtc && msc)
        meas << QPointF(*mtc, toDisplay(*msc, L, units));
    m_measured->replace(meas);
    dMax = std::max({dMax, mtp && msp ? *msp : 0.0, mtc && msc ? *msc : 0.0});

    setStableRange(m_t, 0.0, tEnd);
    setStableRange(m_distance, 0.0, toDisplay(dMax, L, units) * 1.08);
    setStableRange(m_height, 0.0, toDisplay(hMax, L, units) * 1.25);
    updateLegend();
}

} // namespace trajecta::render
