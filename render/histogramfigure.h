// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// A Monte Carlo histogram: the distribution of one output with the best estimate (from the
// best-estimate inputs), the minimum and maximum, the 5th, 50th and 95th percentiles and,
// where a test knows it, the true value marked (docs/edr-offaxis.md, "Uncertainty: Monte
// Carlo"; docs/pedestrian-throw.md, "Uncertainty").

#include "edr/montecarlo.h"
#include "pedestrian/uncertainty.h"
#include "render/chartfigure.h"

#include <cstdint>
#include <optional>
#include <vector>

class QAreaSeries;
class QLineSeries;
class QValueAxis;

namespace trajecta::render {

struct HistogramFigureData {
    /// The output's name on the axis ("s_p", "closing speed").
    QString quantity;
    core::Dimension dimension = core::Dimension::None;
    core::SpeedStyle speedStyle = core::SpeedStyle::Kinematic;
    std::vector<double> edges;         ///< bins + 1 edges, SI
    std::vector<std::uint64_t> counts; ///< bins
    std::size_t samples = 0;           ///< accepted samples
    double best = 0.0, min = 0.0, max = 0.0, p05 = 0.0, p50 = 0.0, p95 = 0.0; ///< SI
    std::optional<double> trueValue;                                          ///< SI

    /// From a pedestrian Monte Carlo (its bins, percentiles and best estimate).
    static HistogramFigureData fromMonteCarlo(const core::MonteCarloResult& r,
                                              const QString& quantity);
    /// From one output of an EDR Monte Carlo (speeds as road speeds, the PDOF an angle).
    static HistogramFigureData fromEdr(const core::EdrMonteCarloResult& r, core::EdrOutput output);
};

class HistogramFigure : public ChartFigure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::HistogramFigure)
public:
    explicit HistogramFigure(const FigureStyle& style = FigureStyle::print());
    ~HistogramFigure() override;

    void setData(const HistogramFigureData& data, core::UnitSystem units);
    const HistogramFigureData& data() const { return m_data; }

    /// Figure x -> output value (SI).
    double valueAt(const QPointF& px) const;
    /// Output value (SI) and count -> figure pixel.
    QPointF toPixel(double value, double count) const;
    /// The bin under figure x, if any.
    std::optional<size_t> binAt(const QPointF& px) const;
    double preferredAspect() const override { return 0.6; }
    /// Reference marks are values of the output (render/referencemark.h).
    std::optional<ReferencePlace> referenceX(double value) const override;
    /// The key of the marks (best, p50, p05, p95, min, max, true value) in figure
    /// coordinates: the chart's legend strip in columns under the axis title, outside the
    /// plot, so that it covers no bar however narrow the figure (the report's three EDR
    /// panels side by side).
    QRectF keyRect() const { return legendRect(); }
    /// The key's entries as drawn ("p05 20.48"), in order.
    QStringList keyTexts() const { return legendTexts(); }

private:
    /// The key's entries for the current data: the marks' values without their unit.
    /// A mark's value in the key: display units, two decimals, without the unit.
    QString valueText(double si) const;
    /// The key's entries; `paired`: p05 and p95, and min and max, one entry each.
    std::vector<LegendEntry> keyEntries(bool paired) const;

    struct Marker {
        QLineSeries* series;
        double HistogramFigureData::*value;
        const char* name;
    };
    QValueAxis* m_x;
    QValueAxis* m_y;
    QLineSeries* m_upper;
    QLineSeries* m_lower;
    QAreaSeries* m_bars;
    std::vector<Marker> m_markers;
    QLineSeries* m_true;
    HistogramFigureData m_data;
};

} // namespace trajecta::render
