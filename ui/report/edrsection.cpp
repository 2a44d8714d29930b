// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/edrsection.h"

#include "edr/casemap.h"
#include "render/edrheatmapfigure.h"
#include "render/edrsummaryfigure.h"
#include "render/histogramfigure.h"
#include "render/vehiclediagramfigure.h"
#include "report/reporttext.h"

#include <cmath>
#include <functional>
#include <memory>

namespace trajecta::ui {

namespace {

using core::Dimension;
using T = ReportText;

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

QString pair(const QString& a, const QString& b)
{
    return QStringLiteral("(%1, %2)").arg(a, b);
}

/// Two quantity/value pairs a row: a recorder's table is half as long, so that it and its
/// Monte Carlo fit on one page.
ReportTable folded(const ReportTable& t, const QString& quantity, const QString& value)
{
    ReportTable f{{quantity, value, quantity, value}, {}, {2.1, 1.9, 2.1, 1.9}};
    const std::size_t half = (t.rows.size() + 1) / 2;
    for (std::size_t k = 0; k < half; ++k)
        f.rows.push_back(t.rows[k] +
                         (k + half < t.rows.size() ? t.rows[k + half] : QStringList{"", ""}));
    return f;
}

} // namespace

EdrSection::EdrSection(const core::EdrCase& edr, const core::EdrAnalysis* analysis,
                       core::UnitSystem units)
    : m_case(edr), m_analysis(analysis), m_units(units)
{
    if (m_analysis) {
        prepareMaps();
        prepareHistograms();
        prepareDiagrams();
    }
}

void EdrSection::prepareDiagrams()
{
    // The figures of the EDR workspace, from the same builders: the report shows what the
    // desktop shows for the same analysis.
    for (int v = 0; v < 2; ++v) {
        auto figure = std::make_shared<render::VehicleDiagramFigure>();
        figure->setData(render::VehicleDiagramData::fromAnalysis(m_case, *m_analysis, v), m_units);
        if (!figure->data().recorders.empty())
            m_diagrams.emplace_back(v + 1, ReportFigure::of(figure));
    }
    const render::EdrSummaryData summary = render::EdrSummaryData::fromAnalysis(*m_analysis);
    if (!summary.rows.empty()) {
        auto figure = std::make_shared<render::EdrSummaryFigure>();
        figure->setData(summary, m_units);
        m_summaryChart = ReportFigure::of(figure);
    }
}

void EdrSection::prepareHistograms()
{
    for (const core::EdrRecorderAnalysis& r : m_analysis->recorders) {
        if (!r.montecarlo || r.montecarlo->accepted == 0) {
            m_histograms.emplace_back();
            continue;
        }
        std::vector<std::shared_ptr<render::HistogramFigure>> panels;
        for (core::EdrOutput o :
             {core::EdrOutput::DvCgX, core::EdrOutput::DvCgY, core::EdrOutput::ClosingSpeed}) {
            auto h = std::make_shared<render::HistogramFigure>();
            h->setData(render::HistogramFigureData::fromEdr(*r.montecarlo, o), m_units);
            panels.push_back(h);
        }
        // Three panels side by side in one figure: they read together and take a third of
        // the page three figures would.
        ReportFigure f;
        f.aspect = panels.front()->preferredAspect() / double(panels.size()) * 1.65;
        f.paint = [panels](QPainter& p, const QRectF& r) {
            const double w = r.width() / double(panels.size());
            for (std::size_t k = 0; k < panels.size(); ++k)
                panels[k]->paint(&p, QRectF(r.left() + double(k) * w, r.top(), w, r.height()));
        };
        f.parts.assign(panels.begin(), panels.end());
        m_histograms.push_back(f);
    }
}

QString EdrSection::withRange(double best, const core::EdrRecorderAnalysis& r,
                              core::EdrOutput o) const
{
    auto f = [&](double v) { return o == core::EdrOutput::Pdof ? angle(v) : speed(v); };
    if (!r.montecarlo || r.montecarlo->accepted == 0)
        return f(best);
    const core::EdrDistribution& d = (*r.montecarlo)[o];
    return tr("%1 (p05 – p95: %2 – %3)").arg(f(best), f(d.p05), f(d.p95));
}

void EdrSection::summary(ReportLayout& l) const
{
    l.subheading(tr("EDR delta-V, corrected to the centre of gravity"));
    if (!m_analysis) {
        l.paragraph(tr("Not computed: the analysis shown does not cover the EDR section."),
                    ReportLayout::font(9.5), 4, ReportLayout::warningColour());
        return;
    }
    ReportTable t{{tr("Recorder"), tr("|CG delta-V|"), tr("PDOF"), tr("Closing speed")},
                  {},
                  {1.3, 2.4, 2.4, 2.4}};
    for (const core::EdrRecorderAnalysis& r : m_analysis->recorders) {
        const QString name = tr("%1 (vehicle %2)").arg(qs(r.name)).arg(r.vehicle);
        if (r.status != core::EdrStatus::Ok) {
            t.rows.push_back({name, qs(core::edrStatusMessage(r.status)), QString(), QString()});
            continue;
        }
        const core::EdrChainResult& ch = r.chain;
        const core::Vec2 dv = ch.dvCg[r.vehicle - 1];
        t.rows.push_back({name, withRange(std::hypot(dv.x, dv.y), r, core::EdrOutput::DvCg),
                          withRange(ch.pdof, r, core::EdrOutput::Pdof),
                          withRange(ch.closingSpeed, r, core::EdrOutput::ClosingSpeed)});
    }
    l.table(t);
    if (!m_analysis->pairs.empty()) {
        QStringList lines;
        for (const core::EdrRecorderPair& p : m_analysis->pairs)
            lines << tr("Closing speed from recorders %1 and %2: %3 (along the PDOF %4).")
                         .arg(qs(m_analysis->recorders[p.recorder1].name),
                              qs(m_analysis->recorders[p.recorder2].name), speed(p.closingSpeed),
                              speed(p.closingPdof));
        l.list(lines, false);
    }
}

QStringList EdrSection::warningLines() const
{
    QStringList out;
    if (!m_analysis)
        return out;
    for (const core::Diagnostic& x : m_analysis->diagnostics)
        if (x.severity != core::Severity::Note)
            out << T::diagnostic(x, m_units);
    for (const core::EdrRecorderAnalysis& r : m_analysis->recorders)
        for (const core::Diagnostic& x : r.diagnostics)
            if (x.severity != core::Severity::Note)
                out << tr("recorder %1: %2").arg(qs(r.name), T::diagnostic(x, m_units));
    return out;
}

void EdrSection::diagnosticList(ReportLayout& l, const core::Diagnostics& d) const
{
    QStringList notes, warnings;
    for (const core::Diagnostic& x : d)
        (x.severity == core::Severity::Note ? notes : warnings) << T::diagnostic(x, m_units);
    if (!notes.isEmpty())
        l.list(notes, false);
    if (!warnings.isEmpty())
        l.list(warnings, false, ReportLayout::warningColour());
}

QString EdrSection::vehicleLabel(int vehicle, bool sentenceStart) const
{
    const std::string& name = m_case.vehicles[static_cast<std::size_t>(vehicle - 1)].name;
    if (name.empty())
        return sentenceStart ? tr("Vehicle %1").arg(vehicle) : tr("vehicle %1").arg(vehicle);
    return (sentenceStart ? tr("Vehicle %1, %2") : tr("vehicle %1, %2")).arg(vehicle).arg(qs(name));
}

QString EdrSection::speed(double si) const
{
    return T::quantity(si, Dimension::Speed, m_units, core::SpeedStyle::Road);
}

QString EdrSection::length(double si) const
{
    return T::quantity(si, Dimension::Length, m_units);
}

QString EdrSection::angle(double si) const
{
    return T::quantity(si, Dimension::Angle, m_units, core::SpeedStyle::Kinematic, 1);
}

QString EdrSection::uncertain(const core::UncertainQuantity& q, Dimension d) const
{
    const QString v = T::quantity(q.si(), d, m_units);
    return q.uncertain() ? v + " (" + T::uncertainty(q, d, m_units) + ")" : v;
}

void EdrSection::prepareMaps()
{
    // One map per vehicle that carries a recorder, from its first recorder's correction.
    for (int v = 1; v <= 2; ++v) {
        const core::EdrVehicle& vehicle = m_case.vehicles[v - 1];
        for (const core::EdrRecorderAnalysis& r : m_analysis->recorders) {
            if (r.vehicle != v)
                continue;
            if (r.status == core::EdrStatus::OnR0Line || !vehicle.width)
                break;
            core::EdrMapRequest req;
            req.recorder = r.name;
            req.nx = 300;
            req.ny = 120;
            render::EdrHeatMapData data;
            try {
                data.map = std::make_shared<core::EdrMap>(core::edrCaseMap(m_case, req));
            } catch (const core::EdrMapError& e) {
                m_maps.push_back({v, r.name, {}, qs(e.what())});
                break;
            }
            data.outline = vehicle.outline();
            for (const core::EdrCaseRecorder& cr : m_case.recorders)
                if (cr.recorder.vehicle == v)
                    data.recorders.push_back({cr.recorder.name, cr.recorder.position()});
            auto figure = std::make_shared<render::EdrHeatMapFigure>();
            figure->setData(data, m_units);
            m_maps.push_back({v, r.name, ReportFigure::of(figure), {}});
            break;
        }
    }
}

void EdrSection::write(ReportLayout& l) const
{
    method(l);
    if (!m_analysis) {
        l.paragraph(tr("Not computed: the analysis shown does not cover the EDR section."),
                    ReportLayout::font(9.5), 4, ReportLayout::warningColour());
        return;
    }
    vehicles(l);
    diagrams(l);
    for (std::size_t k = 0; k < m_analysis->recorders.size(); ++k)
        recorder(l, k);
    pairs(l);
    summaryChart(l);
    maps(l);
    warnings(l);
}

void EdrSection::method(ReportLayout& l) const
{
    l.heading(tr("EDR delta-V: off-axis correction"));
    l.paragraph(tr("A recorder away from the centre of gravity measures the CG delta-V "
                   "changed by the vehicle's rotation; the correction inverts that relation "
                   "(R matrix) for each recorder."));
    l.list({tr("B. Scurlock, A. Rich, K. Poe, \"Corrections to Off-Axis \u0394v Measurements "
               "from Event Data Recorders\", 2019.")},
           false);
}

void EdrSection::vehicles(ReportLayout& l) const
{
    l.subheading(tr("Vehicles"));
    ReportTable t{{tr("Input"), tr("Vehicle 1"), tr("Vehicle 2")}, {}, {1.6, 2.2, 2.2}};
    auto both = [&](const QString& label,
                    const std::function<QString(const core::EdrVehicle&)>& f) {
        t.rows.push_back({label, f(m_case.vehicles[0]), f(m_case.vehicles[1])});
    };
    both(tr("Name"), [](const core::EdrVehicle& v) { return qs(v.name); });
    both(tr("Mass"), [&](const core::EdrVehicle& v) { return uncertain(v.mass, Dimension::Mass); });
    both(tr("Length, wheelbase"), [&](const core::EdrVehicle& v) {
        return uncertain(v.length, Dimension::Length) + ", " +
               uncertain(v.wheelbase, Dimension::Length);
    });
    both(tr("Width"), [&](const core::EdrVehicle& v) {
        return v.width ? uncertain(*v.width, Dimension::Length) : tr("not given");
    });
    both(tr("Yaw inertia"), [&](const core::EdrVehicle& v) {
        return v.usesMacInnis()
                   ? T::quantity(v.yawInertiaSI(), Dimension::MomentOfInertia, m_units) + ' ' +
                         tr("(MacInnis et al., SAE 970951)")
                   : uncertain(*v.yawInertia, Dimension::MomentOfInertia);
    });
    both(tr("Impulse centroid r (x, y)"), [&](const core::EdrVehicle& v) {
        return pair(uncertain(v.impulseX, Dimension::Length),
                    uncertain(v.impulseY, Dimension::Length));
    });
    both(tr("Heading relative to vehicle 1"), [&](const core::EdrVehicle& v) {
        return v.heading ? uncertain(*v.heading, Dimension::Angle) : QStringLiteral("–");
    });
    t.rows.push_back(
        {tr("Restitution"),
         m_case.restitution ? uncertain(*m_case.restitution, Dimension::None) : tr("0 (not given)"),
         QString()});
    l.table(t);
}

ReportTable EdrSection::correctionTable(std::size_t index) const
{
    const core::EdrRecorderAnalysis& r = m_analysis->recorders[index];
    const core::EdrRecorder& rec = m_case.recorders[index].recorder;
    const int own = r.vehicle - 1, other = 1 - own;
    const core::EdrChainResult& ch = r.chain;
    auto vec = [](core::Vec2 v, const std::function<QString(double)>& f) {
        return pair(f(v.x), f(v.y));
    };
    auto sp = [this](double v) { return speed(v); };
    ReportTable t;
    auto row = [&t](const QString& a, const QString& b) { t.rows.push_back({a, b}); };
    row(tr("Position r\u1d2c from the CG (x, y)"),
        vec(rec.position(), [this](double v) { return length(v); }));
    row(tr("Reading, recorder axes (long., lat.)"), vec(r.readingRecorder, sp));
    row(tr("Reading, vehicle axes (x, y)"), vec(r.readingVehicle, sp));
    if (r.pulseEnd)
        row(tr("End of the crash pulse"), T::quantity(*r.pulseEnd, Dimension::Time, m_units));
    if (r.status != core::EdrStatus::Ok) {
        row(tr("Status"), qs(core::edrStatusMessage(r.status)));
        return t;
    }
    auto fixed = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
    row(tr("R matrix [[a, b], [c, d]]"),
        QStringLiteral("[[%1, %2], [%3, %4]]")
            .arg(fixed(ch.R.a, 4), fixed(ch.R.b, 4), fixed(ch.R.c, 4), fixed(ch.R.d, 4)));
    row(tr("|R|"), fixed(ch.R.det, 4));
    row(tr("CG delta-V, vehicle %1 (x, y)").arg(own + 1), vec(ch.dvCg[own], sp));
    row(tr("|CG delta-V|, vehicle %1").arg(own + 1),
        speed(std::hypot(ch.dvCg[own].x, ch.dvCg[own].y)));
    row(tr("CG delta-V, vehicle %1 by momentum (x, y)").arg(other + 1), vec(ch.dvCg[other], sp));
    row(tr("PDOF"), angle(ch.pdof));
    for (int k = 0; k < 2; ++k) {
        row(tr("\u0394\u03c9, vehicle %1").arg(k + 1),
            T::quantity(ch.dw[k], Dimension::AngularRate, m_units, core::SpeedStyle::Kinematic, 3));
        row(tr("Lever arm h, vehicle %1").arg(k + 1), length(ch.h[k]));
        row(tr("\u03b3, vehicle %1").arg(k + 1), fixed(ch.gamma[k], 4));
    }
    row(tr("Closing speed"), speed(ch.closingSpeed));
    return t;
}

void EdrSection::recorder(ReportLayout& l, std::size_t index) const
{
    const core::EdrRecorderAnalysis& r = m_analysis->recorders[index];
    l.subheading(tr("Recorder %1 (vehicle %2)").arg(qs(r.name)).arg(r.vehicle));
    const ReportTable correction = folded(correctionTable(index), tr("Quantity"), tr("Value"));
    // A recorder's correction and its Monte Carlo read together: one page when they fit.
    double height = l.tableHeight(correction);
    if (r.montecarlo)
        height += l.tableHeight(monteCarloTable(*r.montecarlo));
    l.keepTogether(height);
    l.table(correction);
    monteCarlo(l, r);
    diagnosticList(l, r.diagnostics);
}

ReportTable EdrSection::monteCarloTable(const core::EdrMonteCarloResult& mc) const
{
    ReportTable m{
        {tr("Monte Carlo"), tr("Best"), tr("Min"), tr("Max"), tr("p05"), tr("p50"), tr("p95")},
        {},
        {1.9, 1, 1, 1, 1, 1, 1}};
    const std::pair<core::EdrOutput, QString> outs[] = {
        {core::EdrOutput::DvCgX, tr("CG delta-V x")},
        {core::EdrOutput::DvCgY, tr("CG delta-V y")},
        {core::EdrOutput::DvCg, tr("|CG delta-V|")},
        {core::EdrOutput::Pdof, tr("PDOF")},
        {core::EdrOutput::ClosingSpeed, tr("Closing speed")},
    };
    for (const auto& [o, label] : outs) {
        const core::EdrDistribution& d = mc[o];
        auto f = [&](double v) { return o == core::EdrOutput::Pdof ? angle(v) : speed(v); };
        m.rows.push_back({label, f(d.best), f(d.min), f(d.max), f(d.p05), f(d.p50), f(d.p95)});
    }
    return m;
}

void EdrSection::monteCarlo(ReportLayout& l, const core::EdrRecorderAnalysis& r) const
{
    if (!r.montecarlo)
        return;
    const core::EdrMonteCarloResult& mc = *r.montecarlo;
    l.table(monteCarloTable(mc));
    l.paragraph(tr("%n samples drawn, %1 accepted, %2 refused by the correction, %3 removed "
                   "by the selection cuts%4.",
                   nullptr, static_cast<int>(mc.samples))
                    .arg(mc.accepted)
                    .arg(mc.failed)
                    .arg(mc.cut)
                    .arg(r.corridorSampled ? tr("; the recorder corridor is sampled") : QString()));
    const std::size_t index = std::size_t(&r - m_analysis->recorders.data());
    if (index < m_histograms.size() && m_histograms[index])
        l.figure(*m_histograms[index],
                 tr("Figure %1. Monte Carlo of recorder %2: distributions of \u0394v_x^CG, "
                    "\u0394v_y^CG and the closing speed, with the best estimate, the 5th, 50th "
                    "and 95th percentiles and the range.")
                     .arg(l.nextFigureNumber())
                     .arg(qs(r.name)));
}

void EdrSection::pairs(ReportLayout& l) const
{
    const core::EdrAnalysis& a = *m_analysis;
    if (a.pairs.empty())
        return;
    l.subheading(tr("Closing speed from both vehicles' recorders"));
    ReportTable t{{tr("Recorders"), tr("Along the PDOF"), tr("Closing speed"),
                   tr("Momentum ratio m1|\u0394v1| / m2|\u0394v2|")},
                  {},
                  {1.4, 1.2, 1.2, 1.8}};
    for (const core::EdrRecorderPair& p : a.pairs)
        t.rows.push_back(
            {qs(a.recorders[p.recorder1].name) + " / " + qs(a.recorders[p.recorder2].name),
             speed(p.closingPdof), speed(p.closingSpeed),
             QString::number(p.momentumRatio, 'f', 3)});
    l.table(t);
}

void EdrSection::maps(ReportLayout& l) const
{
    for (const Map& m : m_maps) {
        if (!m.error.isEmpty()) {
            l.paragraph(tr("No map for vehicle %1: %2").arg(m.vehicle).arg(m.error),
                        ReportLayout::font(9.5), 4, ReportLayout::warningColour());
            continue;
        }
        l.figure(m.figure,
                 tr("Figure %1. |\u0394v_y^CG estimate| over candidate recorder positions on "
                    "%2, for the CG delta-V corrected from recorder %3 at the "
                    "impulse centroid, recorded through the threshold-offset model; grey: no "
                    "estimate. Solid line: R0 line (no correction exists); cross: R0 point; "
                    "dotted lines: zero corridors; dashed box: zero box; diamond and arrow: "
                    "impulse centroid and the direction of the CG delta-V; plus: the CG; dots: "
                    "the case's recorders.")
                     .arg(l.nextFigureNumber())
                     .arg(vehicleLabel(m.vehicle, false), qs(m.recorder)));
    }
}

void EdrSection::diagrams(ReportLayout& l) const
{
    for (const auto& [v, figure] : m_diagrams)
        l.figure(figure,
                 tr("Figure %1. %2 to scale in SAE axes (x forward, y right): "
                    "outline and axles; plus: the CG; diamond and arrow: the impulse centroid "
                    "and the direction of the estimated CG delta-V (PDOF); each recorder with "
                    "its longitudinal axis as mounted and its zero box (dashed); solid line: "
                    "the R0 line, where no correction exists; cross: the R0 point.")
                     .arg(l.nextFigureNumber())
                     .arg(vehicleLabel(v, true)),
                 0.8);
}

void EdrSection::summaryChart(ReportLayout& l) const
{
    if (!m_summaryChart)
        return;
    l.subheading(tr("All recorders"));
    l.figure(*m_summaryChart,
             tr("Figure %1. |CG delta-V| of each recorder's vehicle as corrected from that "
                "recorder: the best estimate (dot), the Monte Carlo's 5th to 95th percentile "
                "(bar) and its minimum and maximum (whiskers) where it ran, and the module's "
                "raw reading |\u0394v^A| before the correction (diamond).")
                 .arg(l.nextFigureNumber()));
}

void EdrSection::warnings(ReportLayout& l) const
{
    // The case-wide findings, and again every recorder that could not be corrected.
    l.subheading(tr("Warnings"));
    core::Diagnostics d = m_analysis->diagnostics;
    for (const core::EdrRecorderAnalysis& r : m_analysis->recorders)
        for (const core::Diagnostic& x : r.diagnostics)
            if (x.severity == core::Severity::Error)
                d.push_back(x);
    if (d.empty())
        l.paragraph(tr("None beyond the recorders' own."));
    else
        diagnosticList(l, d);
}

} // namespace trajecta::ui
