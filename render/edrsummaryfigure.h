// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The Monte Carlo summary of an EDR analysis (docs/edr-offaxis.md, "Uncertainty: Monte
// Carlo"): one row per recorder with its best estimate of |Δv^CG|, the 5-95 % range as a
// bar and the minimum and maximum as whiskers, the raw reading |Δv^A| beside it (what the
// module says before the correction), and a reference value (a known true |Δv^CG|) as a
// vertical line. Painted; the same figure on screen and on paper.

#include "edr/analysis.h"
#include "render/figure.h"

#include <optional>
#include <vector>

namespace trajecta::render {

struct EdrSummaryData {
    struct Row {
        QString name;
        double best = 0.0;              ///< m/s
        std::optional<double> p05, p95; ///< the Monte Carlo's, when it ran
        std::optional<double> min, max;
        double reading = 0.0; ///< |Δv^A|, m/s
    };
    std::vector<Row> rows;
    std::optional<double> reference; ///< m/s

    /// The rows of an analysis, the one builder of the desktop's chart and the report's:
    /// every recorder with a correction (not on its R0 line), its |Δv^CG| estimate and raw
    /// reading from `analysis`, and the 5-95 % and min-max ranges of |Δv^CG| from the Monte
    /// Carlo of `monteCarlo` (an analysis of the same case that ran it; null: `analysis`'s
    /// own). A Monte Carlo that accepted no sample gives no range.
    static EdrSummaryData fromAnalysis(const core::EdrAnalysis& analysis,
                                       const core::EdrAnalysis* monteCarlo = nullptr);
};

class EdrSummaryFigure : public Figure {
    Q_DECLARE_TR_FUNCTIONS(trajecta::render::EdrSummaryFigure)
public:
    explicit EdrSummaryFigure(const FigureStyle& style = FigureStyle::print());

    void setData(const EdrSummaryData& data, core::UnitSystem units);
    /// Reference marks are |Δv| values (render/referencemark.h).
    std::optional<ReferencePlace> referenceX(double dv) const override;
    const EdrSummaryData& data() const { return m_data; }
    /// Value (m/s) -> figure x, and the centre y of row `k`.
    double xAt(double si) const;
    double rowY(int k) const;
    double preferredAspect() const override;

protected:
    void relayout() override;
    void draw(QPainter* p) override;

private:
    EdrSummaryData m_data;
    double m_hi = 1.0; ///< top of the axis, display units
    double m_step = 1.0;
    QRectF m_plot;
    double m_rowH = 10.0;
};

} // namespace trajecta::render
