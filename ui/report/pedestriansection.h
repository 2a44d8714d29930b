// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The pedestrian-throw part of the report (docs/pedestrian-throw.md): the method and its
// sources, the model's assumptions, the inputs (and where each value came from) and the
// outputs with their units and uncertainties, the scene, throw-plot and time-plot figures,
// the fit, the solve, the Type I checks, the impact point, the skid, the uncertainty
// analysis and the warnings. It shows a core::PedestrianAnalysis; it computes nothing.

#include "pedestrian/analysis.h"
#include "pedestrian/case.h"
#include "report/reportlayout.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace trajecta::ui {

class PedestrianSection {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::PedestrianSection)
public:
    /// The section of `analysis`, the full analysis of `pc`, in `units`. Both must outlive
    /// the section. Prepares the figures (needs a QApplication: the charts are Qt Charts
    /// scenes).
    PedestrianSection(const core::PedestrianCase& pc, const core::PedestrianAnalysis& analysis,
                      core::UnitSystem units);

    /// Writes the section; its figures take the layout's next figure numbers.
    void write(ReportLayout& l) const;
    /// The conclusions for the summary page: the impact speed from each method with its
    /// range (Han-Brach, its Monte Carlo, Type I, the skid) and how Type II compares with
    /// Type I, in the same words and digits as the body.
    void summary(ReportLayout& l) const;
    /// Every warning and error of the analysis, as the `run` output lists them.
    QStringList warningLines() const;

private:
    void method(ReportLayout& l) const;
    void inputs(ReportLayout& l) const;
    void outputs(ReportLayout& l) const;
    void figures(ReportLayout& l) const;
    void fit(ReportLayout& l) const;
    void fitParameters(ReportLayout& l, const core::PedestrianFitResult& r) const;
    void fitResiduals(ReportLayout& l, const core::PedestrianFitResult& r) const;
    void solve(ReportLayout& l) const;
    void typeOne(ReportLayout& l) const;
    void impactPoint(ReportLayout& l) const;
    void skid(ReportLayout& l) const;
    void uncertainty(ReportLayout& l) const;
    void monteCarlo(ReportLayout& l, const core::MonteCarloResult& mc, const QString& q) const;
    void tornado(ReportLayout& l, const core::TornadoResult& t, const QString& q) const;
    void warnings(ReportLayout& l) const;
    /// "Type II against Type I" in words, empty without both.
    QString typeTwoAgainstTypeOne() const;
    /// A value of `d` in the report's units; a speed with its road speed beside it.
    QString valueOf(double si, core::Dimension d) const;

    /// Every diagnostic in words (ReportText::diagnostic).
    QStringList texts(const core::Diagnostics& d) const;
    /// A list of diagnostics; warnings and errors in the warning colour.
    void diagnosticList(ReportLayout& l, const core::Diagnostics& d) const;
    /// A stage without a result: its error (or that it was not run) in the warning colour.
    void notComputed(ReportLayout& l, const std::optional<core::Diagnostic>& error) const;
    QString quantity(double si, core::Dimension d,
                     core::SpeedStyle style = core::SpeedStyle::Kinematic) const;
    /// "49.87 ft/s (34.00 mph)": a speed and the same as a road speed.
    QString speedBoth(double si) const;
    /// The citation of a Type I formula, its published check in the report's units.
    QString typeOneCitation(core::TypeOneFormula f) const;

    const core::PedestrianCase& m_case;
    const core::PedestrianAnalysis& m_analysis;
    core::UnitSystem m_units;
    /// Scene, throw plot and time plot; the tornado and the histogram when computed.
    std::vector<ReportFigure> m_figures;
    std::optional<ReportFigure> m_tornado, m_histogram;
};

} // namespace trajecta::ui
