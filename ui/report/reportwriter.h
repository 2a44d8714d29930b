// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The printed report of a case (docs/case-file-and-cli.md, `trajecta-cli report`): the method
// and its sources, the assumptions, inputs and outputs with units and uncertainties, the
// scene, the throw and time plots, fit, solve, Type I checks, uncertainty and warnings of a
// pedestrian analysis; the off-axis correction tables and the position heat map of an EDR
// analysis. One painter-based path serves File > Print, File > Export Report as PDF and the
// command line. The figures are the render layer's, the same the GUI shows, painted as
// vectors. The writer is the title block and the page frame; ReportLayout places the blocks
// on the pages and PedestrianSection and EdrSection write the analyses.

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "exercise/exercise.h"
#include "output/runoptions.h"
#include "report/reportlayout.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QPageSize>
#include <QString>

#include <optional>

class QPagedPaintDevice;

namespace trajecta::ui {

struct ReportOptions {
    /// Units (the case's own when unset), Monte Carlo samples and seed.
    core::RunOptions run;
    /// Paper size; defaultReportPageSize() when unset.
    std::optional<QPageSize::PageSizeId> pageSize;
    /// File name shown in the footer and the appendix's commands ("" for an untitled case:
    /// the title is used).
    QString caseFileName;
    /// The case file whose bytes the appendix shows and hashes; when empty,
    /// `caseFileName` in the case's folder (Case::baseDir).
    QString casePath;
    /// The date of the run printed in the footer; the current time when invalid.
    QDateTime runTime;
    /// Test only: every figure drawn this many millimetres right of its place (the
    /// golden-page test's deliberately moved figure). 0 in every real report.
    double testFigureOffsetMm = 0.0;
    /// A student's work on the exercise of the case (student mode, docs/exercises.md): the
    /// report gets an Exercise section with the brief, each task, the answer, the grade once
    /// checked, and the expected answer and truth of the tasks revealed.
    std::optional<core::ExerciseReport> exercise;
};

/// Letter for the locales that use it (US, Canada, Mexico, ...), A4 elsewhere.
QPageSize::PageSizeId defaultReportPageSize();

/// A case's report. Needs a QApplication (the charts are Qt Charts scenes).
class ReportWriter {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::ReportWriter)
public:
    /// Analyses the case once as `trajecta-cli run` does (core::analyseCase, the full
    /// analysis: forward model, fit, solve, Type I, impact point, skid, uncertainty, EDR
    /// with its Monte Carlo; samples and seed from `options.run`) and prepares the figures.
    ReportWriter(const core::Case& c, ReportOptions options);
    /// The report of an analysis already made (the GUI's): `analysis` must be the full
    /// analysis of `c`; the writer keeps its own copy. `options.run.samples` and `seed` are
    /// not used (the analysis has its own).
    ReportWriter(const core::Case& c, const core::CaseAnalysis& analysis, ReportOptions options);
    ~ReportWriter();
    ReportWriter(const ReportWriter&) = delete;
    ReportWriter& operator=(const ReportWriter&) = delete;

    /// Paints the report onto `device` (a QPdfWriter or a QPrinter), one page after the
    /// other; returns the number of pages, 0 when the painter could not start.
    int render(QPagedPaintDevice* device);

    /// Writes the report as a 300 dpi vector PDF/A-1b (every font embedded, XMP metadata
    /// with the title, the investigator as author and the case file's SHA-256). The PDF is
    /// made in memory and replaces `path` atomically (document/filesafety.h), so that a
    /// failure leaves the previous file as it was.
    /// `error` gets the reason.
    bool writePdf(const QString& path, QString* error);
    /// The PDF in memory (for a caller with its own writer, such as trajecta-report); false
    /// when Qt cannot start it.
    bool renderPdf(QByteArray* pdf);

    /// SHA-256 (hex) of the case text the appendix shows (the case file's bytes).
    QString caseHash() const;
    /// The figures of the last render(), in reading order, with their pages (empty before).
    std::vector<PlacedFigure> figures() const;

private:
    void prepare();

    struct Impl;
    Impl* m_impl;
};

} // namespace trajecta::ui
