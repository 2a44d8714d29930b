// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// Figure data from the bundled examples, shared by the figure and the view tests: the S8
// pedestrian case (its model, tornado and Monte Carlo) and the IPTM test 3 EDR case (its
// correction map for recorder A and the closing-speed Monte Carlo).
#pragma once

#include "casefile/casefile.h"
#include "edr/analysis.h"
#include "edr/casemap.h"
#include "render/edrheatmapfigure.h"
#include "render/histogramfigure.h"
#include "render/pedestrianfiguredata.h"
#include "render/tornadofigure.h"

#include <QImage>
#include <QSet>

#include <memory>
#include <stdexcept>

namespace trajecta::testing {

inline core::Case exampleCase(const char* name)
{
    return core::readCaseFile(std::string(TRAJECTA_EXAMPLES_DIR) + "/" + name);
}

inline render::PedestrianFigureData s8Data()
{
    return render::PedestrianFigureData::fromCase(
        *exampleCase("arc-csi-2017-s8.trajecta.json").pedestrian);
}

/// The S8 throw distance's uncertainty problem: every uncertain input of the file.
inline core::PedestrianUncertaintyProblem s8Problem()
{
    const core::PedestrianCase pc = *exampleCase("arc-csi-2017-s8.trajecta.json").pedestrian;
    core::PedestrianUncertaintyProblem p;
    p.type = pc.impact;
    p.inputs = pc.modelInputs();
    for (const auto& [name, q] : pc.inputs)
        if (q.uncertain())
            p.uncertain[name] = q;
    p.quantity.output = "sp";
    return p;
}

inline render::TornadoFigureData s8Tornado()
{
    render::TornadoFigureData d;
    d.result = core::pedestrianTornado(s8Problem());
    d.quantityLabel = QStringLiteral("s_p");
    return d;
}

inline render::HistogramFigureData s8Histogram()
{
    core::MonteCarloOptions o;
    o.samples = 2000;
    o.threads = 1;
    return render::HistogramFigureData::fromMonteCarlo(core::pedestrianMonteCarlo(s8Problem(), o),
                                                       QStringLiteral("s_p"));
}

inline core::EdrCase iptmCase()
{
    core::Case c = exampleCase("iptm2018-test3.trajecta.json");
    if (!c.edr)
        throw std::runtime_error("the IPTM example has no edr section");
    return std::move(*c.edr);
}

/// Recorder A's map over vehicle 1 with the case's recorders of that vehicle.
inline render::EdrHeatMapData iptmHeatMap(int nx = 300, int ny = 120)
{
    const core::EdrCase e = iptmCase();
    core::EdrMapRequest req;
    req.recorder = "EDR A";
    req.nx = nx;
    req.ny = ny;
    render::EdrHeatMapData d;
    d.map = std::make_shared<core::EdrMap>(core::edrCaseMap(e, req));
    d.outline = e.vehicles[0].outline();
    for (const core::EdrCaseRecorder& r : e.recorders)
        if (r.recorder.vehicle == 1)
            d.recorders.push_back({r.recorder.name, r.recorder.position()});
    return d;
}

/// The closing speed's distribution for recorder A, with the GPS speed (27 mph) as truth.
inline render::HistogramFigureData iptmClosingSpeed()
{
    const core::EdrCase e = iptmCase();
    core::EdrMonteCarloSettings s;
    s.samples = 5000;
    s.threads = 1;
    core::EdrMonteCarlo mc;
    const core::EdrMonteCarloResult r = mc.run(core::edrMonteCarloInput(e, 0), s);
    render::HistogramFigureData d =
        render::HistogramFigureData::fromEdr(r, core::EdrOutput::ClosingSpeed);
    d.trueValue = core::toSI(27.0, "mph");
    return d;
}

/// Distinct colours on a sampling grid, and the share of pixels unlike the top-left one.
struct ImageStats {
    int colours = 0;
    double notBackground = 0.0;
};
inline ImageStats imageStats(const QImage& image)
{
    QSet<QRgb> colours;
    qint64 differ = 0, total = 0;
    const QRgb background = image.pixel(0, 0);
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QRgb p = image.pixel(x, y);
            colours.insert(p);
            differ += p != background;
            ++total;
        }
    return {static_cast<int>(colours.size()), total ? double(differ) / double(total) : 0.0};
}

} // namespace trajecta::testing
