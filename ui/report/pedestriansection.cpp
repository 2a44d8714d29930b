// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/pedestriansection.h"

#include "document/diagnostictext.h"
#include "pedestrian/rules.h"
#include "render/histogramfigure.h"
#include "render/scenefigure.h"
#include "render/throwplotfigure.h"
#include "render/timeplotfigure.h"
#include "render/tornadofigure.h"
#include "report/reporttext.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string_view>

namespace trajecta::ui {

namespace {

using core::Dimension;
using core::Severity;
using T = ReportText;

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

/// The papers' symbol of an input or output name ("v_c0", "s_p"), the name itself if it is
/// neither.
QString symbolOf(const std::string& name)
{
    if (const auto* in = core::findPedestrianInputRule(name))
        return T::symbol(qs(in->symbol));
    if (const auto* out = core::findPedestrianOutputRule(name))
        return T::symbol(qs(out->symbol));
    return T::symbol(qs(name));
}

const core::Diagnostic* firstError(const core::Diagnostics& d)
{
    const auto it = std::find_if(d.begin(), d.end(), [](const core::Diagnostic& x) {
        return x.severity == Severity::Error;
    });
    return it == d.end() ? nullptr : &*it;
}

/// What the pedestrian figures show: the analysis's inputs (with the values the fit and the
/// solve found) and outputs, as the GUI's views draw them.
render::PedestrianFigureData figureData(const core::PedestrianCase& pc,
                                        const core::PedestrianAnalysis& a, core::UnitSystem units)
{
    render::PedestrianFigureData d;
    d.type = pc.impact;
    d.inputUncertainty = pc.inputs;
    d.measured = pc.measured;
    if (a.inputs) {
        d.inputs = *a.inputs;
    } else {
        try {
            d.inputs = pc.modelInputs();
        } catch (const std::exception&) {
            // An input is missing: the figures say why instead of drawing.
        }
    }
    if (a.outputs) {
        d.outputs = *a.outputs;
        d.valid = true;
    } else if (const core::Diagnostic* e = firstError(a.diagnostics)) {
        d.error = T::diagnostic(*e, units).toStdString();
    }
    return d;
}

QString fitStatus(core::PedestrianFitResult::Status s)
{
    using S = core::PedestrianFitResult::Status;
    switch (s) {
    case S::Ok:
        return PedestrianSection::tr("converged");
    case S::Cancelled:
        return PedestrianSection::tr("cancelled (the best point found so far)");
    case S::Infeasible:
        return PedestrianSection::tr("infeasible");
    }
    return {};
}

QString solveStatus(core::PedestrianSolveResult::Status s)
{
    using S = core::PedestrianSolveResult::Status;
    switch (s) {
    case S::Ok:
        return PedestrianSection::tr("solved");
    case S::NoRoot:
        return PedestrianSection::tr("no solution in the bracket");
    case S::MultipleRoots:
        return PedestrianSection::tr("several solutions");
    case S::Infeasible:
        return PedestrianSection::tr("infeasible");
    }
    return {};
}

QString sourceNote(core::InputSource s)
{
    using S = core::InputSource;
    switch (s) {
    case S::Case:
        return {};
    case S::Default:
        return PedestrianSection::tr("default");
    case S::Fixed:
        return PedestrianSection::tr("fixed by the impact type");
    case S::Ignored:
        return PedestrianSection::tr("not used for this impact type");
    case S::Fit:
        return PedestrianSection::tr("fitted");
    case S::Solve:
        return PedestrianSection::tr("solved");
    case S::Tie:
        return PedestrianSection::tr("tied to a fitted or solved input");
    }
    return {};
}

} // namespace

PedestrianSection::PedestrianSection(const core::PedestrianCase& pc,
                                     const core::PedestrianAnalysis& analysis,
                                     core::UnitSystem units)
    : m_case(pc), m_analysis(analysis), m_units(units)
{
    const render::PedestrianFigureData data = figureData(pc, analysis, units);
    auto scene = std::make_shared<render::SceneFigure>();
    scene->setData(data, units);
    auto throwPlot = std::make_shared<render::ThrowPlotFigure>();
    throwPlot->setData(data, units);
    auto timePlot = std::make_shared<render::TimePlotFigure>();
    timePlot->setData(data, units);
    m_figures = {ReportFigure::of(scene), ReportFigure::of(throwPlot), ReportFigure::of(timePlot)};
    if (!analysis.uncertainty)
        return;
    const core::PedestrianUncertaintyStage& u = *analysis.uncertainty;
    if (u.tornado && !u.tornado->rows.empty()) {
        auto tornado = std::make_shared<render::TornadoFigure>();
        tornado->setData({*u.tornado, symbolOf(u.tornado->quantity)}, units);
        m_tornado = ReportFigure::of(tornado);
    }
    if (u.montecarlo && u.montecarlo->status == core::MonteCarloResult::Status::Ok) {
        auto histogram = std::make_shared<render::HistogramFigure>();
        histogram->setData(render::HistogramFigureData::fromMonteCarlo(
                               *u.montecarlo, symbolOf(u.montecarlo->quantity)),
                           units);
        m_histogram = ReportFigure::of(histogram);
    }
}

QString PedestrianSection::quantity(double si, Dimension d, core::SpeedStyle style) const
{
    return T::value(si, d, m_units, style);
}

QString PedestrianSection::speedBoth(double si) const
{
    return QStringLiteral("%1 (%2)").arg(quantity(si, Dimension::Speed),
                                         quantity(si, Dimension::Speed, core::SpeedStyle::Road));
}

QString PedestrianSection::valueOf(double si, Dimension d) const
{
    return d == Dimension::Speed ? speedBoth(si) : quantity(si, d);
}

QStringList PedestrianSection::texts(const core::Diagnostics& d) const
{
    QStringList out;
    for (const core::Diagnostic& x : d)
        out << T::diagnostic(x, m_units);
    return out;
}

void PedestrianSection::diagnosticList(ReportLayout& l, const core::Diagnostics& d) const
{
    // Notes first in black, then what limits the result in the warning colour.
    core::Diagnostics notes, warnings;
    for (const core::Diagnostic& x : d)
        (x.severity == Severity::Note ? notes : warnings).push_back(x);
    if (!notes.empty())
        l.list(texts(notes), false);
    if (!warnings.empty())
        l.list(texts(warnings), false, ReportLayout::warningColour());
}

void PedestrianSection::notComputed(ReportLayout& l,
                                    const std::optional<core::Diagnostic>& error) const
{
    // Without an error the analysis given was the forward stage only.
    l.paragraph(error ? tr("Not computed: %1").arg(T::diagnostic(*error, m_units))
                      : tr("Not computed: the analysis shown is the forward stage only."),
                ReportLayout::font(9.5), 4, ReportLayout::warningColour());
}

void PedestrianSection::write(ReportLayout& l) const
{
    method(l);
    inputs(l);
    outputs(l);
    figures(l);
    fit(l);
    solve(l);
    typeOne(l);
    impactPoint(l);
    skid(l);
    uncertainty(l);
    warnings(l);
}

void PedestrianSection::method(ReportLayout& l) const
{
    l.heading(tr("Pedestrian throw: method"));
    l.paragraph(tr("Han-Brach vehicle-pedestrian impact mechanics model (a Type II, "
                   "physics-based throw model), impact type: %1.")
                    .arg(qs(core::impactTypeName(m_case.impact))));
    l.list({tr("I. Han and R. M. Brach, \"Throw Model for Frontal Pedestrian Collisions\", "
               "SAE 2001-01-0898."),
            tr("R. M. Brach, D. Fortenbaugh, J. Van Poppel, \"Validation of the Han-Brach "
               "Vehicle-Pedestrian Impact Mechanics Model\", on the ARC-CSI 2017 crash "
               "tests.")},
           false);
    l.subheading(tr("Assumptions of the model"));
    l.list({tr("Planar motion: negligible lateral motion of pedestrian and vehicle."),
            tr("The pedestrian's own pre-impact speed is small enough for (1)."),
            tr("Point-mass impact; vehicle and pedestrian interact once (no run-over, no "
               "carry)."),
            tr("No rotational motion of the pedestrian in the ground impact."),
            tr("Only the vehicle mass enters; the front shape decides wrap vs forward "
               "projection."),
            tr("One ground impact with a delta-V, then uniform deceleration."),
            tr("No impacts with curbs, poles, parked vehicles on the way to rest."),
            tr("No aerodynamic drag in flight."),
            tr("Validated for wrap and forward projection. Roof vault and somersault can be "
               "computed but have no validation data; carry and fender vault are out of "
               "scope.")},
           true);
    l.subheading(tr("Method notes"));
    // Said in words, not unit symbols: a metric report names no imperial unit, but the
    // published Q is defined in these units.
    QStringList notes{
        tr("The fit quality Q is evaluated with distances in feet and times in seconds whatever "
           "the display units, so that a fit gives the same parameters and the same Q in a "
           "metric and an imperial view.")};
    for (const core::Diagnostic& d : m_analysis.forward)
        if (d.severity == Severity::Note)
            notes << T::diagnostic(d, m_units);
    l.list(notes, false);
}

void PedestrianSection::inputs(ReportLayout& l) const
{
    l.heading(tr("Inputs"));
    ReportTable t{{tr("Symbol"), tr("Input"), tr("Value"), tr("Uncertainty"), tr("Note")},
                  {},
                  {0.8, 3.2, 1.5, 2.0, 1.5}};
    const auto& rules = core::pedestrianInputRules();
    for (std::size_t k = 0; k < rules.size(); ++k) {
        const core::PedestrianInputRule& rule = rules[k];
        const auto it = m_case.inputs.find(rule.name);
        QString value = tr("missing"), unc = T::uncertainty({}, rule.dimension, m_units);
        if (m_analysis.inputs)
            value = valueOf((*m_analysis.inputs).*rule.member, rule.dimension);
        else if (it != m_case.inputs.end())
            value = valueOf(it->second.si(), rule.dimension);
        if (it != m_case.inputs.end())
            unc = T::uncertainty(it->second, rule.dimension, m_units);
        t.rows.push_back({T::symbol(qs(rule.symbol)),
                          QCoreApplication::translate("Quantity", rule.label), value, unc,
                          sourceNote(m_analysis.inputSources[k])});
    }
    l.table(t);
}

void PedestrianSection::outputs(ReportLayout& l) const
{
    l.heading(tr("Outputs"));
    if (!m_analysis.outputs) {
        const core::Diagnostic* e = firstError(m_analysis.forward);
        l.paragraph(tr("The best-estimate inputs cannot be evaluated: %1")
                        .arg(e ? T::diagnostic(*e, m_units) : tr("an input is missing")),
                    ReportLayout::font(9.5, true), 4, QColor(0xa0, 0x20, 0x20));
        return;
    }
    const core::PedestrianOutputs& out = *m_analysis.outputs;
    ReportTable t{{tr("Symbol"), tr("Output"), tr("Model"), tr("Measured"), tr("Residual")},
                  {},
                  {0.8, 3.4, 1.5, 1.5, 1.5}};
    for (const core::PedestrianOutputRule& rule : core::pedestrianOutputRules()) {
        if (rule.vehicle && !out.vehicleOutputs)
            continue;
        const double model = out.*rule.member;
        QString measured, residual;
        if (const auto m = m_case.measured.find(rule.name); m != m_case.measured.end()) {
            measured = T::quantity(m->second.si(), rule.dimension, m_units);
            residual = T::quantity(model - m->second.si(), rule.dimension, m_units);
        }
        t.rows.push_back({T::symbol(qs(rule.symbol)),
                          QCoreApplication::translate("Quantity", rule.label),
                          T::quantity(model, rule.dimension, m_units), measured, residual});
    }
    l.table(t);
}

void PedestrianSection::figures(ReportLayout& l) const
{
    l.heading(tr("Figures"));
    if (!m_analysis.outputs) {
        l.paragraph(tr("No figures: the model cannot be evaluated at the best-estimate inputs."));
        return;
    }
    l.figure(m_figures[0],
             tr("Figure %1. The scene to scale: vehicle at first contact, separation and rest; "
                "the pedestrian's CG path through contact, flight and slide; measured rest "
                "positions and dimensions.")
                 .arg(l.nextFigureNumber()));
    l.figure(m_figures[1],
             tr("Figure %1. Throw distance against impact speed: the Han-Brach curve at the "
                "case's inputs with the 5-95 % band from their uncertainties, Type I "
                "(Wood, Searle) curves, the inputs' point and the measured throw distance.")
                 .arg(l.nextFigureNumber()),
             0.85);
    l.figure(m_figures[2],
             tr("Figure %1. Pedestrian CG height and distance along the road against time, "
                "with the vehicle front's position and the measured times.")
                 .arg(l.nextFigureNumber()),
             0.85);
}

void PedestrianSection::fit(ReportLayout& l) const
{
    if (!m_analysis.fit)
        return;
    const core::PedestrianFitStage& f = *m_analysis.fit;
    l.heading(tr("Fit to the evidence"));
    if (!f.result) {
        notComputed(l, f.error);
        return;
    }
    const core::PedestrianFitResult& r = *f.result;
    QString head = tr("Status: %1. Q = %2 (distances in feet, times in seconds).")
                       .arg(fitStatus(r.status), T::number(r.Q));
    if (r.statusDiagnostic)
        head += ' ' + T::diagnostic(*r.statusDiagnostic, m_units);
    l.lead(head);
    fitParameters(l, r);
    fitResiduals(l, r);
    l.list({tr("Determination: profile: each parameter held on a grid over its bounds with the "
               "others re-fitted; its range is where Q <= Qmin + %1. Std. error: linearised "
               "from the Jacobian of the weighted residuals (pseudo-inverse of J^T J).")
                .arg(T::number(core::PedestrianFitOptions{}.profileTolerance)),
            tr("Condition number of the fit: %1").arg(T::number(r.conditionNumber))},
           false);
    if (!r.limitsSatisfied)
        l.paragraph(tr("The output limits are not all satisfied."), ReportLayout::font(9.5), 4,
                    ReportLayout::warningColour());
    // The units of Q are stated above in words; the core's note on them is the same fact.
    core::Diagnostics notes;
    for (const core::Diagnostic& d : r.diagnostics)
        if (d.code != "pedestrian.fit.quality_units")
            notes.push_back(d);
    diagnosticList(l, notes);
}

void PedestrianSection::fitParameters(ReportLayout& l, const core::PedestrianFitResult& r) const
{
    ReportTable t{{tr("Parameter"), tr("Fitted"), tr("Bounds"), tr("Profile range"),
                   tr("Std. error"), tr("Determined"), tr("Note")},
                  {},
                  {1.2, 1.3, 1.6, 1.6, 1.1, 1.3, 2.4}};
    for (const core::FitParameterResult& p : r.parameters) {
        auto range = [&](double lo, double hi) {
            if (!std::isfinite(lo) || !std::isfinite(hi))
                return QStringLiteral("–");
            return T::value(lo, p.dimension, m_units).section(' ', 0, 0) + " – " +
                   T::value(hi, p.dimension, m_units);
        };
        // The fit panel's words (document/diagnostictext.h): one answer in both places.
        const QString determined = fitDeterminedText(p);
        t.rows.push_back({symbolOf(p.name), valueOf(p.value, p.dimension), range(p.lo, p.hi),
                          range(p.profileLo, p.profileHi), quantity(p.stdError, p.dimension),
                          determined,
                          p.determination ? T::diagnostic(*p.determination, m_units) : QString()});
    }
    l.table(t);
}

void PedestrianSection::fitResiduals(ReportLayout& l, const core::PedestrianFitResult& r) const
{
    ReportTable t{{tr("Output"), tr("Measured"), tr("Fitted"), tr("Residual"), tr("Weight"),
                   tr("Contribution to Q")},
                  {},
                  {1.0, 1.4, 1.4, 1.4, 1.0, 1.4}};
    for (const core::FitResidual& q : r.residuals)
        t.rows.push_back({symbolOf(q.output), quantity(q.measured, q.dimension),
                          quantity(q.fitted, q.dimension), quantity(q.residual, q.dimension),
                          T::number(q.weight), T::number(q.contribution)});
    l.table(t);
}

void PedestrianSection::solve(ReportLayout& l) const
{
    if (!m_analysis.solve)
        return;
    const core::PedestrianSolveStage& s = *m_analysis.solve;
    l.heading(tr("Solve"));
    if (!s.result || !s.problem) {
        notComputed(l, s.error);
        return;
    }
    const core::PedestrianSolveProblem& p = *s.problem;
    const core::PedestrianSolveResult& r = *s.result;
    const core::PedestrianInputRule* unknown = core::findPedestrianInputRule(p.unknown);
    const core::PedestrianOutputRule* target = core::findPedestrianOutputRule(p.target);
    const Dimension du = unknown ? unknown->dimension : Dimension::None;
    QStringList lines{tr("Status: %1").arg(solveStatus(r.status)),
                      tr("Target: %1 = %2")
                          .arg(symbolOf(p.target),
                               quantity(p.targetSI, target ? target->dimension : Dimension::None))};
    if (r.status == core::PedestrianSolveResult::Status::Ok)
        lines << tr("Solved %1 = %2")
                     .arg(symbolOf(p.unknown),
                          du == Dimension::Speed ? speedBoth(r.value) : quantity(r.value, du));
    if (r.roots.size() > 1) {
        QStringList roots;
        for (double x : r.roots)
            roots << quantity(x, du);
        lines << tr("All roots in the bracket: %1").arg(roots.join(", "));
    }
    lines << tr("Search bracket: %1 – %2")
                 .arg(quantity(r.bracketUsed.first, du), quantity(r.bracketUsed.second, du));
    l.list(lines, false);
    diagnosticList(l, s.diagnostics);
}

QString PedestrianSection::typeOneCitation(core::TypeOneFormula f) const
{
    using F = core::TypeOneFormula;
    switch (f) {
    case F::WoodMinimum:
    case F::WoodMean:
    case F::WoodMaximum: {
        // The coefficients and their published check (s_p = 40.6 ft), in this report's units.
        const std::string road =
            core::displayUnit(Dimension::Speed, m_units, core::SpeedStyle::Road);
        const double sp = core::toSI(40.6, "ft");
        // The published coefficients (m/s per sqrt(m)) in this report's units, so that an
        // imperial report names no metric unit: V = c sqrt(s) holds for c' = c sqrt(1 unit).
        const std::string speedUnit = core::displayUnit(Dimension::Speed, m_units);
        const std::string lengthUnit = core::displayUnit(Dimension::Length, m_units);
        QStringList c, v;
        for (F w : {F::WoodMinimum, F::WoodMean, F::WoodMaximum}) {
            const double coefficient = core::fromSI(core::woodCoefficient(w), speedUnit) *
                                       std::sqrt(core::toSI(1.0, lengthUnit));
            c << QString::number(coefficient, 'g', 3);
            v << T::number(core::fromSI(core::typeOneSpeed(w, sp), road));
        }
        return tr("D. P. Wood, C. K. Simms, \"A hybrid model for pedestrian impact and "
                  "projection\", Int. J. Crashworthiness 5(4), 2000: V = c_W sqrt(s_p), c_W = "
                  "%1 %5 per sqrt(%6) (minimum / mean / maximum; as published, s_p = %2 gives "
                  "%3 %4)")
            .arg(c.join(" / "), quantity(sp, Dimension::Length), v.join(", "), qs(road),
                 qs(speedUnit), qs(lengthUnit));
    }
    default:
        return qs(core::typeOneSource(f));
    }
}

void PedestrianSection::typeOne(ReportLayout& l) const
{
    if (!m_analysis.typeOne)
        return;
    const core::PedestrianTypeOneStage& t1 = *m_analysis.typeOne;
    l.heading(tr("Type I checks (empirical throw-distance formulas)"));
    l.lead(tr("Throw distance s_p = %1 (%2), pedestrian-ground friction \u03bc = %3, CG height "
              "change H = %4.")
               .arg(quantity(t1.sp, Dimension::Length), qs(core::typeOneSourceName(t1.source)),
                    T::number(t1.parameters.mu), quantity(t1.parameters.H, Dimension::Length)));
    ReportTable t{{tr("Formula"), tr("Impact speed"), tr("Source")}, {}, {2.3, 1.8, 3.8}};
    for (const core::TypeOneResult& c : t1.checks)
        t.rows.push_back({qs(c.label), speedBoth(c.speed), typeOneCitation(c.formula)});
    if (t1.hanBrachVc0 && std::isfinite(*t1.hanBrachVc0))
        t.rows.push_back({tr("Han-Brach (this case's v_c0)"), speedBoth(*t1.hanBrachVc0),
                          tr("I. Han and R. M. Brach, SAE 2001-01-0898")});
    l.table(t);
    diagnosticList(l, t1.notes);
}

void PedestrianSection::impactPoint(ReportLayout& l) const
{
    if (!m_analysis.impactPoint)
        return;
    const core::PedestrianImpactPointStage& s = *m_analysis.impactPoint;
    l.heading(tr("Point of impact from the recorded speed"));
    if (!s.result || !s.inputs) {
        notComputed(l, s.error);
        return;
    }
    const core::PointOfImpactResult& p = *s.result;
    const auto road = core::SpeedStyle::Road;
    ReportTable t{{tr("Quantity"), tr("Value")}, {}, {3.0, 2.0}};
    auto row = [&t](const QString& a, const QString& b) { t.rows.push_back({a, b}); };
    row(tr("Impact speed v_c0 (from the %1)").arg(qs(core::impactSpeedSourceName(s.source))),
        speedBoth(s.inputs->vc0));
    row(tr("Throw distance s_p at that speed"), quantity(p.sp, Dimension::Length));
    row(tr("Pedestrian rest position"), quantity(p.pedestrianRest, Dimension::Length));
    row(tr("Impact position"), quantity(p.impact, Dimension::Length));
    if (p.outputs.vehicleOutputs) {
        row(tr("Vehicle travel to rest s_c"), quantity(p.sc, Dimension::Length));
        row(tr("Vehicle rest position"), quantity(p.vehicleRest, Dimension::Length));
    }
    if (s.momentumDeltaV)
        row(tr("Vehicle delta-V by momentum"), quantity(*s.momentumDeltaV, Dimension::Speed, road));
    if (s.deltaV) {
        row(tr("Recorded delta-V"), quantity(s.deltaV->recorded, Dimension::Speed, road));
        row(tr("Difference (momentum - recorded)"),
            QStringLiteral("%1 (%2 %)")
                .arg(quantity(s.deltaV->difference, Dimension::Speed, road),
                     T::number(100.0 * s.deltaV->relative)));
    }
    l.table(t);
    diagnosticList(l, s.notes);
}

void PedestrianSection::skid(ReportLayout& l) const
{
    if (!m_analysis.skid)
        return;
    const core::PedestrianSkidStage& s = *m_analysis.skid;
    l.heading(tr("Skid to impact"));
    if (!s.speed) {
        notComputed(l, s.error);
        return;
    }
    ReportTable t{{tr("Quantity"), tr("Value")}, {}, {3.0, 2.0}};
    t.rows.push_back({tr("Skid length L"), quantity(s.length, Dimension::Length)});
    t.rows.push_back({tr("Drag factor f"), T::number(s.f)});
    t.rows.push_back(
        {tr("Impact speed (from the %1)").arg(qs(core::impactSpeedSourceName(s.source))),
         speedBoth(s.impactSpeed)});
    t.rows.push_back({s.lowerBound ? tr("Speed at the start of the skid (a lower bound)")
                                   : tr("Speed at the start of the skid"),
                      speedBoth(*s.speed)});
    l.table(t);
    diagnosticList(l, s.notes);
}

void PedestrianSection::uncertainty(ReportLayout& l) const
{
    if (!m_analysis.uncertainty)
        return;
    const core::PedestrianUncertaintyStage& u = *m_analysis.uncertainty;
    l.heading(tr("Uncertainty"));
    if (!u.tornado && !u.montecarlo) {
        notComputed(l, u.error);
        return;
    }
    if (u.montecarlo)
        monteCarlo(l, *u.montecarlo, symbolOf(u.montecarlo->quantity));
    if (u.tornado && !u.tornado->rows.empty())
        tornado(l, *u.tornado, symbolOf(u.tornado->quantity));
    diagnosticList(l, u.diagnostics);
}

void PedestrianSection::monteCarlo(ReportLayout& l, const core::MonteCarloResult& mc,
                                   const QString& q) const
{
    l.subheading(tr("Monte Carlo of %1").arg(q));
    if (mc.status != core::MonteCarloResult::Status::Ok) {
        l.paragraph(qs(mc.message), ReportLayout::font(9.5), 4, ReportLayout::warningColour());
        return;
    }
    const Dimension d = mc.dimension;
    ReportTable t{
        {tr("Best"), tr("Min"), tr("p05"), tr("p50"), tr("p95"), tr("Max"), tr("Mean"), tr("SD")},
        {},
        {}};
    QStringList row;
    for (double v : {mc.best, mc.min, mc.p05.value, mc.p50.value, mc.p95.value, mc.max})
        row << valueOf(v, d);
    for (double v : {mc.mean, mc.sd})
        row << quantity(v, d);
    t.rows.push_back(row);
    l.table(t);
    l.paragraph(tr("%n samples drawn (seed %1), %2 valid, %3 outside the model's domain. 95 % "
                   "confidence of the percentiles: p05 %4 – %5, p95 %6 – %7.",
                   nullptr, static_cast<int>(mc.requested))
                    .arg(mc.seed)
                    .arg(mc.valid)
                    .arg(mc.outsideDomain)
                    .arg(quantity(mc.p05.ciLow, d), quantity(mc.p05.ciHigh, d),
                         quantity(mc.p95.ciLow, d), quantity(mc.p95.ciHigh, d)));
    if (m_histogram)
        l.figure(*m_histogram,
                 tr("Figure %1. Monte Carlo distribution of %2 with the best estimate, the 5th, "
                    "50th and 95th percentiles and the range.")
                     .arg(l.nextFigureNumber())
                     .arg(q),
                 0.8);
}

void PedestrianSection::tornado(ReportLayout& l, const core::TornadoResult& result,
                                const QString& q) const
{
    const Dimension d = result.dimension;
    l.subheading(tr("Tornado: %1 at each input's low and high end, the others at their best "
                    "estimates (best %2)")
                     .arg(q, quantity(result.best, d)));
    ReportTable t{{tr("Input"), tr("Low"), tr("High"), tr("%1 at low").arg(q),
                   tr("%1 at high").arg(q), tr("Swing")},
                  {},
                  {1.0, 1.4, 1.4, 1.4, 1.4, 1.2}};
    for (const core::TornadoRow& r : result.rows)
        t.rows.push_back({symbolOf(r.input), quantity(r.inputLow, r.inputDimension),
                          quantity(r.inputHigh, r.inputDimension), quantity(r.atLow, d),
                          quantity(r.atHigh, d), quantity(r.swing, d)});
    l.table(t);
    if (m_tornado)
        l.figure(*m_tornado,
                 tr("Figure %1. Tornado diagram of %2: each bar spans %2 from the best estimate "
                    "to its value at the input's low or high end; the line is the best "
                    "estimate.")
                     .arg(l.nextFigureNumber())
                     .arg(q),
                 0.8);
}

QStringList PedestrianSection::warningLines() const
{
    // The `run` output's "warnings" list, in this report's words: errors with their location
    // in the case file, a stage's warnings prefixed with the stage.
    const core::PedestrianAnalysis& a = m_analysis;
    QStringList out;
    auto add = [&](const core::Diagnostics& d, const QString& prefix) {
        for (const core::Diagnostic& x : d) {
            if (x.severity == Severity::Error)
                out << T::located(x, m_units);
            else if (x.severity == Severity::Warning)
                out << prefix + T::diagnostic(x, m_units);
        }
    };
    add(a.forward, {});
    if (a.fit) {
        if (a.fit->error)
            out << T::located(*a.fit->error, m_units);
        if (const auto& r = a.fit->result) {
            const QString fit = tr("fit: ");
            if (r->statusDiagnostic)
                out << fit + T::diagnostic(*r->statusDiagnostic, m_units);
            // A parameter's finding names it here, away from its table row.
            for (const core::FitParameterResult& p : r->parameters)
                if (p.determination)
                    out << fit + qs(p.name) + ' ' + T::diagnostic(*p.determination, m_units);
            add(r->diagnostics, fit);
        }
    }
    if (a.solve)
        add(a.solve->diagnostics, tr("solve: "));
    if (a.uncertainty)
        add(a.uncertainty->diagnostics, tr("uncertainty: "));
    for (const auto* error :
         {a.impactPoint ? &a.impactPoint->error : nullptr, a.skid ? &a.skid->error : nullptr})
        if (error && *error)
            out << T::located(**error, m_units);
    return out;
}

QString PedestrianSection::typeTwoAgainstTypeOne() const
{
    if (!m_analysis.typeOne || !m_analysis.typeOne->hanBrachVc0)
        return {};
    const core::PedestrianTypeOneStage& t1 = *m_analysis.typeOne;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const core::TypeOneResult& c : t1.checks)
        if (std::isfinite(c.speed)) {
            lo = std::min(lo, c.speed);
            hi = std::max(hi, c.speed);
        }
    const double v = *t1.hanBrachVc0;
    if (!std::isfinite(v) || !(lo <= hi))
        return {};
    const QString where = v < lo   ? tr("below the range of the Type I formulas")
                          : v > hi ? tr("above the range of the Type I formulas")
                                   : tr("inside the range of the Type I formulas");
    return tr("Type II against Type I: the Han-Brach impact speed %1 lies %2, %3 to %4, at "
              "the throw distance s_p = %5 (%6). The Type I formulas describe the scatter of "
              "test populations; the Han-Brach model is this case's.")
        .arg(speedBoth(v), where, speedBoth(lo), speedBoth(hi), quantity(t1.sp, Dimension::Length),
             qs(core::typeOneSourceName(t1.source)));
}

void PedestrianSection::summary(ReportLayout& l) const
{
    const core::PedestrianAnalysis& a = m_analysis;
    l.subheading(tr("Pedestrian impact speed"));
    ReportTable t{
        {tr("Method"), tr("Best estimate"), tr("Range"), tr("From")}, {}, {2.4, 2.0, 2.6, 2.2}};
    const auto& rules = core::pedestrianInputRules();
    const auto vc0 = std::find_if(rules.begin(), rules.end(),
                                  [](const auto& r) { return std::string_view(r.name) == "vc0"; });
    const core::MonteCarloResult* mc =
        a.uncertainty && a.uncertainty->montecarlo &&
                a.uncertainty->montecarlo->status == core::MonteCarloResult::Status::Ok
            ? &*a.uncertainty->montecarlo
            : nullptr;
    auto span = [this](double lo, double hi, Dimension d, const QString& what) {
        return tr("%1: %2 – %3").arg(what, valueOf(lo, d), valueOf(hi, d));
    };
    if (a.inputs && vc0 != rules.end()) {
        const std::size_t k = std::size_t(vc0 - rules.begin());
        const QString source = sourceNote(a.inputSources[k]);
        QString range = QStringLiteral("–");
        if (mc && mc->quantity == "vc0")
            range = span(mc->p05.value, mc->p95.value, Dimension::Speed, tr("p05 – p95"));
        else if (a.fit && a.fit->result)
            for (const core::FitParameterResult& p : a.fit->result->parameters)
                if (p.name == "vc0" && std::isfinite(p.profileLo))
                    range = span(p.profileLo, p.profileHi, Dimension::Speed, tr("profile"));
        t.rows.push_back({tr("Han-Brach (Type II) v_c0"), speedBoth(a.inputs->vc0), range,
                          source.isEmpty() ? tr("the case's input") : source});
    }
    if (mc && mc->quantity != "vc0")
        t.rows.push_back(
            {tr("Han-Brach Monte Carlo of %1").arg(symbolOf(mc->quantity)),
             valueOf(mc->best, mc->dimension),
             span(mc->p05.value, mc->p95.value, mc->dimension, tr("p05 – p95")),
             tr("%n samples, seed %1", nullptr, static_cast<int>(mc->requested)).arg(mc->seed)});
    if (a.skid && a.skid->speed)
        t.rows.push_back({a.skid->lowerBound ? tr("Speed at the start of the skid (lower bound)")
                                             : tr("Speed at the start of the skid"),
                          speedBoth(*a.skid->speed), QStringLiteral("–"), tr("skid to impact")});
    if (a.typeOne)
        for (const core::TypeOneResult& c : a.typeOne->checks)
            t.rows.push_back({tr("Type I: %1").arg(qs(c.label)), speedBoth(c.speed),
                              QStringLiteral("–"),
                              tr("s_p = %1").arg(quantity(a.typeOne->sp, Dimension::Length))});
    if (t.rows.empty()) {
        notComputed(l, {});
        return;
    }
    l.table(t);
    if (const QString compare = typeTwoAgainstTypeOne(); !compare.isEmpty())
        l.paragraph(compare);
}

void PedestrianSection::warnings(ReportLayout& l) const
{
    l.heading(tr("Warnings"));
    const QStringList w = warningLines();
    if (w.isEmpty())
        l.paragraph(tr("None: the inputs are inside the published validation ranges and no "
                       "evidence breaks an assumption."));
    else
        l.list(w, false, ReportLayout::warningColour());
}

} // namespace trajecta::ui
