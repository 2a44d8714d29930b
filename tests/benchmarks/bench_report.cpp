// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The report of a case, offscreen (what `trajecta-cli report` and File > Print do): the
// case analysed once (core::analyseCase), the figures prepared, the pages laid out twice
// (count, then paint) and the PDF written, for S8 (fit, Monte Carlo, five figures) and the
// IPTM test (four recorders' Monte Carlo, heat map); and the S8 report of an analysis the
// GUI already has (layout and PDF only).

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "report/reportwriter.h"

#include <QApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

namespace {

QString g_dir;

void reportPdf(benchmark::State& state, const char* example, std::size_t samples)
{
    const trajecta::core::Case c =
        trajecta::core::readCaseFile(std::string(TRAJECTA_EXAMPLES_DIR "/") + example);
    trajecta::ui::ReportOptions o;
    o.caseFileName = QString::fromLatin1(example);
    o.pageSize = QPageSize::A4;
    o.run.samples = samples;
    const QString path = g_dir + QStringLiteral("/report.pdf");
    for (auto _ : state) {
        trajecta::ui::ReportWriter w(c, o);
        QString error;
        if (!w.writePdf(path, &error)) {
            state.SkipWithError(error.toStdString().c_str());
            break;
        }
    }
}

void BM_ReportS8(benchmark::State& state)
{
    reportPdf(state, "arc-csi-2017-s8.trajecta.json", 10000);
}
BENCHMARK(BM_ReportS8)->Unit(benchmark::kMillisecond);

void BM_ReportIptm(benchmark::State& state)
{
    reportPdf(state, "iptm2018-test3.trajecta.json", 10000);
}
BENCHMARK(BM_ReportIptm)->Unit(benchmark::kMillisecond);

void BM_ReportS8GivenAnalysis(benchmark::State& state)
{
    const trajecta::core::Case c = trajecta::core::readCaseFile(
        std::string(TRAJECTA_EXAMPLES_DIR "/") + "arc-csi-2017-s8.trajecta.json");
    trajecta::core::AnalysisOptions ao;
    ao.samples = 10000;
    const trajecta::core::CaseAnalysis a = trajecta::core::analyseCase(c, ao);
    trajecta::ui::ReportOptions o;
    o.caseFileName = QStringLiteral("arc-csi-2017-s8.trajecta.json");
    o.pageSize = QPageSize::A4;
    const QString path = g_dir + QStringLiteral("/report.pdf");
    for (auto _ : state) {
        trajecta::ui::ReportWriter w(c, a, o);
        QString error;
        if (!w.writePdf(path, &error)) {
            state.SkipWithError(error.toStdString().c_str());
            break;
        }
    }
}
BENCHMARK(BM_ReportS8GivenAnalysis)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    if (qgetenv("QT_QPA_PLATFORM").isEmpty())
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QTemporaryDir dir;
    if (!dir.isValid())
        return 1;
    g_dir = dir.path();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
