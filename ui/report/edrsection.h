// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The EDR part of the report (docs/edr-offaxis.md): the off-axis correction's method and
// source, the vehicles, each recorder's reading, correction and Monte Carlo, the closing
// speed from both vehicles' recorders, the map of the correction over recorder positions
// and the warnings.

#include "edr/analysis.h"
#include "edr/case.h"
#include "report/reportlayout.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace trajecta::ui {

class EdrSection {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::EdrSection)
public:
    /// The section of `analysis`, the analysis of `edr`, in `units`; both must outlive the
    /// section (a null `analysis`: the analysis given did not cover the EDR section).
    /// Computes the maps of the correction over recorder positions.
    EdrSection(const core::EdrCase& edr, const core::EdrAnalysis* analysis, core::UnitSystem units);

    /// Writes the section; its maps take the layout's next figure numbers.
    void write(ReportLayout& l) const;
    /// The conclusions for the summary page: each recorder's CG delta-V, PDOF and closing
    /// speed with their Monte Carlo ranges, and the closing speed from both vehicles, in
    /// the same words and digits as the body.
    void summary(ReportLayout& l) const;
    /// The warnings and errors that limit the EDR conclusions (case-wide and per recorder).
    QStringList warningLines() const;

private:
    struct Map {
        int vehicle;
        std::string recorder;
        ReportFigure figure;
        QString error; ///< why the map cannot be computed ("" when it is drawn)
    };
    void method(ReportLayout& l) const;
    void vehicles(ReportLayout& l) const;
    void recorder(ReportLayout& l, std::size_t index) const;
    ReportTable correctionTable(std::size_t index) const;
    ReportTable monteCarloTable(const core::EdrMonteCarloResult& mc) const;
    void monteCarlo(ReportLayout& l, const core::EdrRecorderAnalysis& r) const;
    void pairs(ReportLayout& l) const;
    void maps(ReportLayout& l) const;
    void diagrams(ReportLayout& l) const;
    void summaryChart(ReportLayout& l) const;
    void warnings(ReportLayout& l) const;
    void prepareMaps();
    void prepareHistograms();
    void prepareDiagrams();
    /// "best (p05 – p95)" of one output, the Monte Carlo's range when it ran.
    QString withRange(double best, const core::EdrRecorderAnalysis& r, core::EdrOutput o) const;

    /// "Vehicle 1, <name>", or "Vehicle 2" when it has no name ("vehicle ..." mid-sentence).
    QString vehicleLabel(int vehicle, bool sentenceStart) const;
    QString speed(double si) const;
    QString length(double si) const;
    QString angle(double si) const;
    /// The value with its uncertainty in brackets, when it has one.
    QString uncertain(const core::UncertainQuantity& q, core::Dimension d) const;

    /// A list of diagnostics; warnings and errors in the warning colour.
    void diagnosticList(ReportLayout& l, const core::Diagnostics& d) const;

    const core::EdrCase& m_case;
    const core::EdrAnalysis* m_analysis;
    core::UnitSystem m_units;
    std::vector<Map> m_maps;
    /// Per recorder: its Monte Carlo histograms (Δv_x^CG, Δv_y^CG, closing speed) side by
    /// side, when its Monte Carlo accepted samples.
    std::vector<std::optional<ReportFigure>> m_histograms;
    /// Each vehicle that carries a recorder to scale, with the desktop's diagram (vehicle
    /// 1-based, figure), and the desktop's Monte Carlo summary chart.
    std::vector<std::pair<int, ReportFigure>> m_diagrams;
    std::optional<ReportFigure> m_summaryChart;
};

} // namespace trajecta::ui
