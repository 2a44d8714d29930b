// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// The printed report (ReportWriter, trajecta-cli report, File > Export Report): the PDF's
// text holds the core's numbers in the case's units, the method's sources and the
// assumptions; its pages are not blank and carry the figures; the command line writes a PDF
// without a display and leaves nothing behind on a bad file.

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "clirunner.h"
#include "document/casedocument.h"
#include "document/unitformat.h"
#include "edr/analysis.h"
#include "mainwindow.h"
#include "output/pedestrianjson.h"
#include "output/pedestrianreconstruction.h"
#include "pedestrian/model.h"
#include "render/displayunits.h"
#include "render/edrheatmapfigure.h"
#include "render/edrsummaryfigure.h"
#include "render/figurestyle.h"
#include "render/histogramfigure.h"
#include "render/vehiclediagramfigure.h"
#include "report/reporttext.h"
#include "report/reportwriter.h"
#include "units/units.h"

#include <QAction>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLegend>
#include <QPaintEngine>
#include <QPainter>
#include <QPrinter>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace core = trajecta::core;
using trajecta::testing::CliRun;
using trajecta::testing::runCli;
using trajecta::ui::ReportOptions;
using trajecta::ui::ReportWriter;

namespace {

const QString kS8 = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/arc-csi-2017-s8.trajecta.json");
const QString kIptm = QStringLiteral(TRAJECTA_EXAMPLES_DIR "/iptm2018-test3.trajecta.json");

/// The PDF's text with every run of white space made one space (table cells and wrapped
/// lines come out on separate lines).
QString pdfText(const QString& pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    if (!p.waitForFinished(30000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput())
        .replace(QRegularExpression(QStringLiteral("\\s+")), QStringLiteral(" "));
}

int pdfPages(const QString& pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdfinfo"), {pdf});
    p.waitForFinished(30000);
    const auto m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)"))
                       .match(QString::fromUtf8(p.readAllStandardOutput()));
    return m.hasMatch() ? m.captured(1).toInt() : 0;
}

/// `text` (from pdfText) without the case's free-text notes, which the report prints as the
/// user wrote them (S8's speak of a "10-15 ft window" whatever the display units).
QString withoutCaseNotes(QString text, const core::Case& c)
{
    const QString notes = QString::fromStdString(c.notes).replace(
        QRegularExpression(QStringLiteral("\\s+")), QStringLiteral(" "));
    if (!notes.isEmpty() && text.contains(notes))
        text.remove(notes);
    return text;
}

/// The imperial unit symbols found in `text`: none may be in a metric report.
QStringList imperialUnits(const QString& text)
{
    QStringList found;
    const QRegularExpression unit(QStringLiteral("\\b(ft|mph|slug|lbf?)\\b[^ ]*"));
    for (auto it = unit.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.removeDuplicates();
    return found;
}

/// Page `page` rasterised at 50 dpi.
QImage pdfPage(const QString& pdf, int page, const QString& dir)
{
    const QString prefix = dir + QStringLiteral("/page");
    QProcess p;
    p.start(QStringLiteral("pdftoppm"),
            {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("50"),
             QStringLiteral("-f"), QString::number(page), QStringLiteral("-l"),
             QString::number(page), QStringLiteral("-singlefile"), pdf, prefix});
    if (!p.waitForFinished(30000) || p.exitCode() != 0)
        return {};
    return QImage(prefix + QStringLiteral(".png"));
}

/// Share of pixels that are not white, and of those that are clearly blue or green.
std::pair<double, double> inkAndColour(const QImage& img)
{
    qint64 ink = 0, colour = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QColor c = img.pixelColor(x, y);
            if (c.red() < 235 || c.green() < 235 || c.blue() < 235)
                ++ink;
            // Blue to green: the curves, bands and heat map, not the red-brown warnings.
            if (c.hsvSaturation() > 60 && c.value() > 60 && c.hsvHue() >= 90 && c.hsvHue() <= 270)
                ++colour;
        }
    const double n = double(img.width()) * img.height();
    return {ink / n, colour / n};
}

QString quantityText(double si, core::Dimension d, core::UnitSystem units,
                     core::SpeedStyle style = core::SpeedStyle::Kinematic)
{
    return QString::fromStdString(core::formatQuantity(si, core::displayUnit(d, units, style),
                                                       trajecta::ui::displayDecimals(d)));
}

/// Page `page`'s text only (pdftotext -f -l), white space as in pdfText.
QString pdfPageText(const QString& pdf, int page)
{
    QProcess p;
    // -raw: in the order drawn, so that a table cell's wrapped lines stay together.
    p.start(QStringLiteral("pdftotext"),
            {QStringLiteral("-raw"), QStringLiteral("-f"), QString::number(page),
             QStringLiteral("-l"), QString::number(page), pdf, QStringLiteral("-")});
    if (!p.waitForFinished(30000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput())
        .replace(QRegularExpression(QStringLiteral("\\s+")), QStringLiteral(" "));
}

QString toolOutput(const QString& tool, const QStringList& args)
{
    QProcess p;
    p.start(tool, args);
    if (!p.waitForFinished(30000))
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

/// The report's text up to its verbatim copy of the case file (the appendix's last block,
/// which holds the file's own units).
QString withoutVerbatimCase(const QString& text)
{
    const qsizetype at = text.indexOf(QStringLiteral("Case file as read (verbatim)"));
    return at < 0 ? text : text.left(at);
}

/// The metric unit symbols found in `text`: none may be in an imperial report.
QStringList metricUnits(const QString& text)
{
    QStringList found;
    const QRegularExpression unit(
        QStringLiteral("\\d (m|m/s|km/h|kg|N|N·s|kg·m²|m/s²)(?![\\w/²·])(?! L WB)"));
    for (auto it = unit.globalMatch(text); it.hasNext();) {
        const auto m = it.next();
        found << text.mid(std::max<qsizetype>(0, m.capturedStart() - 12), 24);
    }
    found.removeDuplicates();
    return found;
}

/// A run-output value ({"value", "unit"} or a number with the unit beside it) in SI.
double cliSI(const QJsonValue& v, const QString& unit = {})
{
    if (v.isObject())
        return core::toSI(v[QStringLiteral("value")].toDouble(),
                          v[QStringLiteral("unit")].toString().toStdString());
    return core::toSI(v.toDouble(), unit.toStdString());
}

/// 50 dpi page rasters differ where a channel moves by more than this (antialiasing and
/// font hinting stay inside it) ...
constexpr int kGoldenChannelTolerance = 48;
/// ... and a page matches its reference when at most this share of its pixels differ.
constexpr double kGoldenPixelShare = 0.002;

bool writeReport(const QString& casePath, const QString& pdf, ReportOptions o = {})
{
    const core::Case c = core::readCaseFile(casePath.toStdString());
    o.caseFileName = QFileInfo(casePath).fileName();
    o.pageSize = QPageSize::A4;
    ReportWriter w(c, o);
    QString error;
    const bool ok = w.writePdf(pdf, &error);
    if (!ok)
        qWarning() << error;
    return ok;
}

/// A paint device of 2000 x 1200 pixels at 300 dpi (a report page's resolution) that
/// records the pen of every line, path, polygon, rectangle and ellipse drawn on it.
class PenRecorder : public QPaintDevice {
public:
    std::vector<QPen> pens() const { return m_engine.used; }
    QPaintEngine* paintEngine() const override { return &m_engine; }

protected:
    int metric(PaintDeviceMetric m) const override
    {
        switch (m) {
        case PdmWidth:
            return 2000;
        case PdmHeight:
            return 1200;
        case PdmWidthMM:
            return 169;
        case PdmHeightMM:
            return 102;
        case PdmDpiX:
        case PdmDpiY:
        case PdmPhysicalDpiX:
        case PdmPhysicalDpiY:
            return 300;
        case PdmDepth:
            return 32;
        case PdmNumColors:
            return 0x7fffffff;
        case PdmDevicePixelRatio:
            return 1;
        case PdmDevicePixelRatioScaled:
            return static_cast<int>(devicePixelRatioFScale());
        default:
            return 0;
        }
    }

private:
    struct Engine : QPaintEngine {
        Engine() : QPaintEngine(QPaintEngine::AllFeatures) {}
        bool begin(QPaintDevice*) override { return true; }
        bool end() override { return true; }
        void updateState(const QPaintEngineState& s) override
        {
            if (s.state() & QPaintEngine::DirtyPen)
                pen = s.pen();
        }
        void drawLines(const QLineF*, int) override { used.push_back(pen); }
        void drawPath(const QPainterPath&) override { used.push_back(pen); }
        void drawPolygon(const QPointF*, int, PolygonDrawMode) override { used.push_back(pen); }
        void drawRects(const QRectF*, int) override { used.push_back(pen); }
        void drawEllipse(const QRectF&) override { used.push_back(pen); }
        void drawPixmap(const QRectF&, const QPixmap&, const QRectF&) override {}
        void drawTextItem(const QPointF&, const QTextItem&) override {}
        Type type() const override { return QPaintEngine::User; }
        QPen pen;
        std::vector<QPen> used;
    };
    mutable Engine m_engine;
};

/// The dashed and dotted pens `figure` draws at 300 dpi, and those of them that are not
/// print data pens (at least the style's minimum width, the pattern set in points).
std::pair<int, QStringList> brokenPens(trajecta::render::Figure& figure)
{
    PenRecorder device;
    {
        QPainter p(&device);
        figure.paint(&p, QRectF(0, 0, 2000, 1200));
    }
    const double minWidth = figure.style().minDataPt * 300.0 / 72.0;
    int dashed = 0;
    QStringList bad;
    for (const QPen& pen : device.pens()) {
        if (pen.style() == Qt::SolidLine || pen.style() == Qt::NoPen)
            continue;
        ++dashed;
        if (pen.style() != Qt::CustomDashLine || pen.widthF() < minWidth - 1e-9)
            bad << QStringLiteral("style %1 width %2").arg(int(pen.style())).arg(pen.widthF());
    }
    return {dashed, bad};
}

/// The render-layer figures of type F among a report's figures, with their pages.
template <class F>
std::vector<std::pair<int, std::shared_ptr<F>>>
figuresOf(const std::vector<trajecta::ui::PlacedFigure>& placed)
{
    std::vector<std::pair<int, std::shared_ptr<F>>> out;
    for (const trajecta::ui::PlacedFigure& f : placed)
        for (const auto& part : f.parts)
            if (auto typed = std::dynamic_pointer_cast<F>(part))
                out.emplace_back(f.page, typed);
    return out;
}

} // namespace

class TestReport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void pedestrianText_data();
    void pedestrianText();
    void solveSection();
    void metricHasNoImperialUnit_data();
    void metricHasNoImperialUnit();
    void warningsAreTheRunsWarnings();
    void givenAnalysisGivesTheSameReport();
    void edrText();
    void pagesAreDrawn();
    void cliWritesReportWithoutDisplay();
    void cliBadFileWritesNothing_data();
    void cliBadFileWritesNothing();
    void summaryIsTheCliRun_data();
    void summaryIsTheCliRun();
    void imperialHasNoMetricUnit();
    void archivalPdf();
    void goldenPages_data();
    void goldenPages();
    void movedFigureFailsGoldenPages_data();
    void movedFigureFailsGoldenPages();
    void edrFiguresAreTheWorkspaces();
    void histogramKeysCoverNoBar();
    void overlaysUsePrintPens();
    void exportFromMainWindow();
    void printerTakesTheSamePath();

private:
    /// Rasterises every page of `pdf` at 50 dpi into `dir` ("page-1.png", ...).
    QStringList rasterise(const QString& pdf, const QString& dir);
    /// Compares the pages with tests/golden/report/<name>-<n>.png; a differing page writes
    /// <name>-<n>-diff.png next to the test's output. Returns the failures ("" if none).
    QString compareGolden(const QString& name, const QStringList& pages, const QString& dir);
    QTemporaryDir m_dir;
};

void TestReport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // TRAJECTA_KEEP_TEST_OUTPUT=1 keeps the PDFs and page rasters to look at.
    if (qEnvironmentVariableIntValue("TRAJECTA_KEEP_TEST_OUTPUT")) {
        m_dir.setAutoRemove(false);
        qInfo("report test output kept in %s", qPrintable(m_dir.path()));
    }
    for (const char* tool : {"pdftotext", "pdftoppm", "pdfinfo", "pdfimages"})
        if (QStandardPaths::findExecutable(QString::fromLatin1(tool)).isEmpty())
            QSKIP("poppler-utils (pdftotext, pdftoppm, pdfinfo, pdfimages) is needed to read the "
                  "PDFs");
}

void TestReport::pedestrianText_data()
{
    QTest::addColumn<core::UnitSystem>("units");
    QTest::newRow("imperial") << core::UnitSystem::Imperial;
    QTest::newRow("metric") << core::UnitSystem::Metric;
}

void TestReport::pedestrianText()
{
    QFETCH(core::UnitSystem, units);
    const QString pdf = m_dir.filePath(QStringLiteral("s8-%1.pdf").arg(QTest::currentDataTag()));
    ReportOptions o;
    o.run.units = units;
    o.run.samples = 2000;
    QVERIFY(writeReport(kS8, pdf, o));
    const QString text = pdfText(pdf);
    QVERIFY(!text.isEmpty());

    // The core's outputs at the published S8 inputs; first that they are the published
    // values (Brach et al., S8: s_p 74.9 ft, v''_c0 45.54 ft/s), then that the report shows
    // them in the chosen units.
    const core::Case c = core::readCaseFile(kS8.toStdString());
    const core::PedestrianCase& pc = *c.pedestrian;
    const core::PedestrianOutputs out = core::evaluatePedestrianChecked(
        core::applyImpactType(pc.modelInputs(), pc.impact), pc.impact);
    QVERIFY(std::abs(core::fromSI(out.sp, "ft") - 74.9) < 0.05);
    QVERIFY(std::abs(core::fromSI(out.vpp, "ft/s") - 45.54) < 0.01);
    for (const double si : {out.sp, out.sc, out.R})
        QVERIFY2(text.contains(quantityText(si, core::Dimension::Length, units)),
                 qPrintable(quantityText(si, core::Dimension::Length, units)));
    QVERIFY2(text.contains(quantityText(out.vpp, core::Dimension::Speed, units)),
             qPrintable(quantityText(out.vpp, core::Dimension::Speed, units)));
    QVERIFY(text.contains(quantityText(out.tp, core::Dimension::Time, units)));
    // The inputs table carries the uncertainties as written.
    QVERIFY(text.contains(QStringLiteral("uniform ± ") +
                          quantityText(core::toSI(0.25, "ft"), core::Dimension::Length, units)));

    // Method, sources, the assumptions and the method notes.
    for (const char* s : {"Han-Brach",
                          "SAE 2001-01-0898",
                          "I. Han and R. M. Brach",
                          "R. M. Brach, D. Fortenbaugh, J. Van Poppel",
                          "ARC-CSI 2017",
                          "No aerodynamic drag in flight",
                          "Planar motion",
                          "Roof vault and somersault can be computed but have no validation data",
                          "consistent with s2",
                          "distances in feet and times in seconds whatever the display units",
                          "Fit to the evidence",
                          "Type I checks",
                          "Uncertainty",
                          "Tornado",
                          "Monte Carlo",
                          "Warnings",
                          "Figure 1.",
                          "Figure 2.",
                          "Figure 3.",
                          "Figure 4.",
                          "Figure 5."})
        QVERIFY2(text.contains(QString::fromUtf8(s)), s);
    // Footer: the case file, the version, the page numbers.
    const int pages = pdfPages(pdf);
    QVERIFY(pages >= 3);
    QVERIFY(text.contains(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
    QVERIFY(text.contains(QStringLiteral("Trajecta " TRAJECTA_VERSION)));
    QVERIFY(text.contains(QStringLiteral("Page 1 of %1").arg(pages)));
    QVERIFY(text.contains(QStringLiteral("Page %1 of %1").arg(pages)));
}

void TestReport::solveSection()
{
    // S8 with a solve for v_c0 from the measured throw distance instead of the fit.
    core::Case c = core::readCaseFile(kS8.toStdString());
    c.pedestrian->fit.reset();
    core::PedestrianSolveSpec solve;
    solve.unknown = "vc0";
    solve.target = "sp";
    solve.targetValue = core::Quantity::fromText("74.9 ft", core::Dimension::Length);
    c.pedestrian->solve = solve;
    const core::PedestrianSolveResult r =
        core::solvePedestrian(core::solveProblemFromCase(*c.pedestrian));
    QCOMPARE(r.status, core::PedestrianSolveResult::Status::Ok);
    // The published S8 inputs reproduce s_p = 74.9 ft at v_c0 = 49.867 ft/s.
    QVERIFY(std::abs(core::fromSI(r.value, "ft/s") - 49.867) < 0.05);

    ReportOptions o;
    o.caseFileName = QStringLiteral("s8-solve.trajecta.json");
    o.run.samples = 500;
    const QString pdf = m_dir.filePath(QStringLiteral("s8-solve.pdf"));
    QVERIFY(ReportWriter(c, o).writePdf(pdf, nullptr));
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral("Target: s_p = 74.90 ft")));
    const QString solved = QStringLiteral("Solved v_c0 = %1 ft/s")
                               .arg(QString::number(core::fromSI(r.value, "ft/s"), 'f', 2));
    QVERIFY2(text.contains(solved), qPrintable(solved));
    QVERIFY(!text.contains(QStringLiteral("Fit to the evidence")));
}

void TestReport::metricHasNoImperialUnit_data()
{
    QTest::addColumn<QString>("casePath");
    QTest::newRow("S8") << kS8;
    QTest::newRow("IPTM") << kIptm;
}

void TestReport::metricHasNoImperialUnit()
{
    // Every number the report writes itself is in the chosen units, down to the figures'
    // axes, the Type I sources and the diagnostics; only the user's notes stay as written.
    QFETCH(QString, casePath);
    const QString pdf =
        m_dir.filePath(QStringLiteral("metric-%1.pdf").arg(QTest::currentDataTag()));
    ReportOptions o;
    o.run.units = core::UnitSystem::Metric;
    o.run.samples = 500;
    QVERIFY(writeReport(casePath, pdf, o));
    const core::Case c = core::readCaseFile(casePath.toStdString());
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral(" m ")));
    QVERIFY(text.contains(QStringLiteral("km/h")));
    // The appendix's verbatim copy of the case file keeps the file's own units.
    const QStringList found = imperialUnits(withoutCaseNotes(withoutVerbatimCase(text), c));
    QVERIFY2(found.isEmpty(), qPrintable(found.join(", ")));
    // The check finds them in the imperial report.
    o.run.units = core::UnitSystem::Imperial;
    QVERIFY(writeReport(casePath, pdf, o));
    QVERIFY(!imperialUnits(withoutCaseNotes(withoutVerbatimCase(pdfText(pdf)), c))
                 .filter(QRegularExpression(QStringLiteral("^mph")))
                 .isEmpty());
}

void TestReport::warningsAreTheRunsWarnings()
{
    // The report's warnings are the analysis' own, as `trajecta-cli run` lists them: each
    // line of the run's "warnings" array is in the PDF. S8 has two parameters the fit does
    // not determine; raised 40 % above its published value, vc0 also misses the evidence.
    core::Case c = core::readCaseFile(kS8.toStdString());
    for (int edit = 0; edit < 2; ++edit) {
        if (edit == 1)
            c.pedestrian->inputs["vc0"].value.si *= 1.4;
        ReportOptions o;
        o.run.samples = 300;
        const QString pdf = m_dir.filePath(QStringLiteral("warnings-%1.pdf").arg(edit));
        QVERIFY(ReportWriter(c, o).writePdf(pdf, nullptr));
        const QString letters = pdfText(pdf).remove(' ');
        core::AnalysisOptions ao;
        ao.samples = 300;
        const core::CaseAnalysis a = core::analyseCase(c, ao);
        const std::vector<std::string> lines =
            core::pedestrianWarnings(*a.pedestrian, core::UnitSystem::Imperial);
        QVERIFY(lines.size() >= std::size_t(2 + edit));
        for (const std::string& line : lines) {
            const QString bare =
                QString::fromStdString(line).remove(QRegularExpression(QStringLiteral("\\s+")));
            QVERIFY2(letters.contains(bare), line.c_str());
        }
    }
}

void TestReport::givenAnalysisGivesTheSameReport()
{
    // The GUI hands the report the analysis it has: the same pages as the report that
    // analyses the case itself with the same samples and seed.
    const core::Case c = core::readCaseFile(kS8.toStdString());
    ReportOptions o;
    o.caseFileName = QStringLiteral("arc-csi-2017-s8.trajecta.json");
    o.run.samples = 700;
    o.run.seed = 7;
    o.runTime = QDateTime(QDate(2026, 1, 2), QTime(3, 4), Qt::UTC);
    core::AnalysisOptions ao;
    ao.samples = 700;
    ao.seed = 7;
    const QString own = m_dir.filePath(QStringLiteral("own.pdf"));
    const QString given = m_dir.filePath(QStringLiteral("given.pdf"));
    QVERIFY(ReportWriter(c, o).writePdf(own, nullptr));
    QVERIFY(ReportWriter(c, core::analyseCase(c, ao), o).writePdf(given, nullptr));
    QCOMPARE(pdfText(given), pdfText(own));
    QVERIFY(pdfText(given).contains(QStringLiteral("700 samples drawn (seed 7)")));
    // A forward analysis only: the stages say they were not computed, nothing is made up.
    ao.stages = core::AnalysisStages::Forward;
    const QString forward = m_dir.filePath(QStringLiteral("forward.pdf"));
    QVERIFY(ReportWriter(c, core::analyseCase(c, ao), o).writePdf(forward, nullptr));
    const QString text = pdfText(forward);
    QVERIFY(text.contains(QStringLiteral("Not computed: the analysis shown is the forward stage")));
    QVERIFY(!text.contains(QStringLiteral("samples drawn")));
}

void TestReport::edrText()
{
    const QString pdf = m_dir.filePath(QStringLiteral("iptm.pdf"));
    ReportOptions o;
    o.run.samples = 5000;
    QVERIFY(writeReport(kIptm, pdf, o));
    const QString text = pdfText(pdf);
    QVERIFY(!text.isEmpty());
    QVERIFY(text.contains(QStringLiteral("B. Scurlock, A. Rich, K. Poe")));
    QVERIFY(text.contains(QStringLiteral("Corrections to Off-Axis")));

    const core::Case c = core::readCaseFile(kIptm.toStdString());
    core::EdrAnalysisOptions eo;
    eo.samples = o.run.samples;
    eo.seed = o.run.seed;
    const core::EdrAnalysis a = core::analyseEdr(*c.edr, eo);
    QCOMPARE(a.recorders.size(), std::size_t(4));
    for (const core::EdrRecorderAnalysis& r : a.recorders) {
        QVERIFY(text.contains(QStringLiteral("Recorder %1 (vehicle %2)")
                                  .arg(QString::fromStdString(r.name))
                                  .arg(r.vehicle)));
        QCOMPARE(r.status, core::EdrStatus::Ok);
        // The corrected CG delta-V of the recorder's vehicle and |R|, as the core has them.
        const QString dvy = quantityText(r.chain.dvCg[r.vehicle - 1].y, core::Dimension::Speed,
                                         core::UnitSystem::Imperial, core::SpeedStyle::Road);
        QVERIFY2(text.contains(dvy), qPrintable(dvy));
        QVERIFY(text.contains(QString::number(r.chain.R.det, 'f', 4)));
        QVERIFY(r.montecarlo.has_value());
    }
    // Recorder A's corrected lateral CG delta-V is near the accelerometer truth, -6.30 +-
    // 0.25 mph (the case notes; the paper corrects A to within its Monte Carlo spread).
    const double dvyA = core::fromSI(a.recorders.front().chain.dvCg[0].y, "mph");
    QVERIFY2(std::abs(dvyA - -6.30) < 0.5, qPrintable(QString::number(dvyA)));
    QVERIFY(text.contains(QStringLiteral("over candidate recorder positions")));
    // The heat map's colour scale ends at twice recorder A's corrected lateral delta-V, in
    // the road-speed unit it is labelled with.
    const QString top = QString::number(2.0 * std::abs(dvyA), 'f', 1) + '+';
    QVERIFY2(text.contains(top), qPrintable(top));
    QVERIFY(text.contains(QStringLiteral("Monte Carlo")));
}

void TestReport::pagesAreDrawn()
{
    for (const QString& path : {kS8, kIptm}) {
        const QString pdf = m_dir.filePath(QFileInfo(path).baseName() + QStringLiteral("-r.pdf"));
        ReportOptions o;
        o.run.samples = 2000;
        QVERIFY(writeReport(path, pdf, o));
        // Vector throughout: the figures and the heat map hold no raster image.
        QProcess images;
        images.start(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QVERIFY(images.waitForFinished(30000));
        QCOMPARE(QString::fromUtf8(images.readAllStandardOutput()).trimmed().split('\n').size(),
                 2); // the two header lines only
        const QImage first = pdfPage(pdf, 1, m_dir.path());
        QVERIFY(!first.isNull());
        // A4 at 50 dpi.
        QVERIFY(std::abs(first.width() - 413) <= 2);
        const auto [ink, colourFirst] = inkAndColour(first);
        QVERIFY2(ink > 0.02, qPrintable(QString::number(ink)));
        // Some page holds the figures: clearly coloured pixels (curves, heat map).
        double colour = 0.0;
        for (int page = 1; page <= pdfPages(pdf); ++page)
            colour = std::max(colour, inkAndColour(pdfPage(pdf, page, m_dir.path())).second);
        QVERIFY2(colour > 0.001, qPrintable(QString::number(colour)));
    }
}

void TestReport::cliWritesReportWithoutDisplay()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Neither a display nor a platform: the command must pick offscreen itself.
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    const QString pdf = m_dir.filePath(QStringLiteral("cli-s8.pdf"));
    const CliRun r =
        runCli({QStringLiteral("report"), kS8, QStringLiteral("-o"), pdf, QStringLiteral("--units"),
                QStringLiteral("metric"), QStringLiteral("--samples"), QStringLiteral("1000")},
               env);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(5) == "%PDF-");
    QVERIFY(pdfText(pdf).contains(QStringLiteral(" m ")));
    // No temporary file is left next to it.
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("cli-s8*")}, QDir::Files).size(), 1);
}

void TestReport::cliBadFileWritesNothing_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("location");
    QTest::newRow("bad value") << QByteArray(R"({"trajecta": 1, "pedestrian": {"impact": "wrap",
             "inputs": {"vc0": "fast"}}})")
                               << QStringLiteral("/pedestrian/inputs/vc0");
    QTest::newRow("not JSON") << QByteArray("{\"trajecta\": 1,,}") << QStringLiteral("line 1");
    QTest::newRow("unknown key") << QByteArray(R"({"trajecta": 1, "titel": "x"})")
                                 << QStringLiteral("/titel");
}

void TestReport::cliBadFileWritesNothing()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, location);
    const QString bad = m_dir.filePath(
        QStringLiteral("bad-%1.trajecta.json").arg(QTest::currentDataTag()).replace(' ', '-'));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content);
    }
    const QString pdf = m_dir.filePath(QStringLiteral("bad.pdf"));
    const CliRun r = runCli({QStringLiteral("report"), bad, QStringLiteral("-o"), pdf});
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(QFileInfo(bad).fileName()), qPrintable(err));
    QVERIFY2(err.contains(location), qPrintable(err));
    QVERIFY(r.out.isEmpty());
    QVERIFY(!QFile::exists(pdf));
    // An output that cannot be written: exit 2, nothing left.
    const QString nowhere = m_dir.filePath(QStringLiteral("no-such-dir/out.pdf"));
    const CliRun w = runCli({QStringLiteral("report"), kS8, QStringLiteral("-o"), nowhere,
                             QStringLiteral("--samples"), QStringLiteral("100")});
    QCOMPARE(w.exitCode, 2);
    QVERIFY(!QFile::exists(nowhere));
    // No output named: a usage error.
    QCOMPARE(runCli({QStringLiteral("report"), kS8}).exitCode, 2);
}

void TestReport::summaryIsTheCliRun_data()
{
    QTest::addColumn<QString>("casePath");
    QTest::addColumn<QString>("samples");
    QTest::newRow("S8") << kS8 << QStringLiteral("2000");
    QTest::newRow("IPTM") << kIptm << QStringLiteral("3000");
}

void TestReport::summaryIsTheCliRun()
{
    // Page 1 states the conclusions; the appendix prints the case file's SHA-256 and the
    // `trajecta-cli run` command; running that command gives the very numbers of page 1.
    QFETCH(QString, casePath);
    QFETCH(QString, samples);
    const QString pdf =
        m_dir.filePath(QStringLiteral("summary-%1.pdf").arg(QTest::currentDataTag()));
    ReportOptions o;
    o.run.samples = samples.toULongLong();
    QVERIFY(writeReport(casePath, pdf, o));
    const QString text = pdfText(pdf);
    const QString page1 = pdfPageText(pdf, 1);
    QVERIFY2(page1.contains(QStringLiteral("Summary of conclusions")), qPrintable(page1));
    QVERIFY(page1.contains(QStringLiteral("What limits these conclusions")));

    // The SHA-256 printed is sha256sum's.
    const QString sum = toolOutput(QStringLiteral("sha256sum"), {casePath}).section(' ', 0, 0);
    QCOMPARE(sum.size(), 64);
    QVERIFY2(text.contains(sum), qPrintable(sum));

    // The printed run command, run in the case file's folder.
    const auto m = QRegularExpression(QStringLiteral("trajecta-cli run (\\S+) --units (\\w+) "
                                                     "--samples (\\d+) --seed (\\d+)"))
                       .match(text);
    QVERIFY2(m.hasMatch(), qPrintable(text.right(3000)));
    QCOMPARE(m.captured(1), QFileInfo(casePath).fileName());
    QCOMPARE(m.captured(3), samples);
    trajecta::testing::CliSetup setup;
    setup.workingDirectory = QFileInfo(casePath).absolutePath();
    const CliRun run = runCli({QStringLiteral("run"), m.captured(1), QStringLiteral("--units"),
                               m.captured(2), QStringLiteral("--samples"), m.captured(3),
                               QStringLiteral("--seed"), m.captured(4)},
                              QProcessEnvironment::systemEnvironment(), setup);
    QVERIFY2(run.exitCode == 0 || run.exitCode == 3, run.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(run.out).object();
    QVERIFY(!json.isEmpty());
    const core::UnitSystem units = core::parseUnitSystem(m.captured(2).toStdString());
    using T = trajecta::ui::ReportText;
    using core::Dimension;
    const auto road = core::SpeedStyle::Road;
    QStringList expected;
    if (json.contains(QStringLiteral("pedestrian"))) {
        const QJsonObject ped = json[QStringLiteral("pedestrian")].toObject();
        auto both = [&](double si) {
            return QStringLiteral("%1 (%2)").arg(T::value(si, Dimension::Speed, units),
                                                 T::value(si, Dimension::Speed, units, road));
        };
        expected << both(cliSI(ped[QStringLiteral("inputs")][QStringLiteral("vc0")]));
        const QJsonObject typeI = ped[QStringLiteral("typeI")][QStringLiteral("checks")].toObject();
        QVERIFY(!typeI.isEmpty());
        for (const QJsonValue v : typeI)
            expected << both(cliSI(v));
        const QJsonObject mc =
            ped[QStringLiteral("uncertainty")][QStringLiteral("montecarlo")].toObject();
        const QString unit = mc[QStringLiteral("unit")].toString();
        for (const char* key : {"best", "p05", "p95"})
            expected << T::value(cliSI(mc[QLatin1String(key)], unit), Dimension::Length, units);
    }
    if (json.contains(QStringLiteral("edr"))) {
        const QJsonArray recorders =
            json[QStringLiteral("edr")][QStringLiteral("recorders")].toArray();
        QVERIFY(!recorders.isEmpty());
        for (const QJsonValue r : recorders) {
            const QJsonObject mc = r[QStringLiteral("montecarlo")].toObject();
            expected << T::quantity(cliSI(r[QStringLiteral("closing_speed")]), Dimension::Speed,
                                    units, road);
            for (const char* key : {"dv_cg", "closing_speed"}) {
                const QJsonObject d = mc[QLatin1String(key)].toObject();
                const QString unit = d[QStringLiteral("unit")].toString();
                for (const char* p : {"p05", "p95"})
                    expected << T::quantity(cliSI(d[QLatin1String(p)], unit), Dimension::Speed,
                                            units, road);
            }
        }
    }
    QVERIFY(!expected.isEmpty());
    for (const QString& e : expected)
        QVERIFY2(page1.contains(e), qPrintable(e + QStringLiteral(" not on page 1: ") + page1));
    // The metadata carry the hash too.
    QVERIFY(toolOutput(QStringLiteral("pdfinfo"), {QStringLiteral("-meta"), pdf}).contains(sum));
}

void TestReport::imperialHasNoMetricUnit()
{
    // One speed unit per report: an imperial report names no metric unit outside the
    // verbatim case file, and gives the road speed beside every impact speed.
    for (const QString& path : {kS8, kIptm}) {
        const QString pdf = m_dir.filePath(QFileInfo(path).baseName() + QStringLiteral("-imp.pdf"));
        ReportOptions o;
        o.run.units = core::UnitSystem::Imperial;
        o.run.samples = 500;
        QVERIFY(writeReport(path, pdf, o));
        const core::Case c = core::readCaseFile(path.toStdString());
        const QString text = withoutCaseNotes(withoutVerbatimCase(pdfText(pdf)), c);
        const QStringList found = metricUnits(text);
        QVERIFY2(found.isEmpty(), qPrintable(found.join(" | ")));
        // The check finds them in the metric report.
        o.run.units = core::UnitSystem::Metric;
        QVERIFY(writeReport(path, pdf, o));
        QVERIFY(!metricUnits(withoutVerbatimCase(pdfText(pdf))).isEmpty());
        QVERIFY(imperialUnits(withoutCaseNotes(withoutVerbatimCase(pdfText(pdf)), c)).isEmpty());
    }
    const QString pdf = m_dir.filePath(QStringLiteral("s8-imp.pdf"));
    ReportOptions o;
    o.run.samples = 500;
    QVERIFY(writeReport(kS8, pdf, o));
    const QString text = pdfText(pdf);
    // Every ft/s speed of an impact (the Type I table, the summary, v_c0) has its mph beside it.
    const QRegularExpression lone(QStringLiteral("Type I: [^)]*? \\d+\\.\\d+ ft/s(?! \\()"));
    QVERIFY(!lone.match(text).hasMatch());
    QVERIFY(text.contains(
        QRegularExpression(QStringLiteral("\\d+\\.\\d+ ft/s \\(\\d+\\.\\d+ mph\\)"))));
}

void TestReport::archivalPdf()
{
    // PDF/A-1b: declared in the XMP metadata, every font embedded; the metadata name the
    // case, its investigator and the case file's hash.
    const QString pdf = m_dir.filePath(QStringLiteral("archival.pdf"));
    core::Case c = core::readCaseFile(kS8.toStdString());
    c.investigator = "A. N. Investigator";
    ReportOptions o;
    o.run.samples = 500;
    o.caseFileName = QFileInfo(kS8).fileName();
    ReportWriter w(c, o);
    QVERIFY(w.writePdf(pdf, nullptr));
    const QString meta = toolOutput(QStringLiteral("pdfinfo"), {QStringLiteral("-meta"), pdf});
    QVERIFY2(meta.contains(w.caseHash()), qPrintable(meta));
    QVERIFY2(meta.contains(QRegularExpression(QStringLiteral("pdfaid:part[>=\"]+1"))),
             qPrintable(meta));
    QVERIFY2(meta.contains(QRegularExpression(QStringLiteral("pdfaid:conformance[>=\"]+B"))),
             qPrintable(meta));
    QVERIFY(meta.contains(QString::fromStdString(c.title)));
    QVERIFY2(meta.contains(QString::fromStdString(c.investigator)), qPrintable(meta));
    // The XMP dates agree with the information dictionary's (UTC, "Z") in any time zone.
    QVERIFY2(meta.contains(QRegularExpression(QStringLiteral(
                 "<xmp:CreateDate>\\d{4}-\\d\\d-\\d\\dT[\\d:]{8}Z</xmp:CreateDate>"))),
             qPrintable(meta));
    const QString fonts = toolOutput(QStringLiteral("pdffonts"), {pdf});
    const QStringList rows = fonts.split('\n', Qt::SkipEmptyParts).mid(2);
    QVERIFY2(!rows.isEmpty(), qPrintable(fonts));
    for (const QString& row : rows) {
        // name type encoding emb sub uni object ID: "emb" is the 4th column from the end
        // but one (object and generation numbers end the row).
        const QStringList cols = row.simplified().split(' ');
        QVERIFY2(cols.size() >= 7 && cols[cols.size() - 5] == QStringLiteral("yes"),
                 qPrintable(row));
    }
}

QStringList TestReport::rasterise(const QString& pdf, const QString& dir)
{
    QDir().mkpath(dir);
    QProcess p;
    p.start(QStringLiteral("pdftoppm"), {QStringLiteral("-png"), QStringLiteral("-r"),
                                         QStringLiteral("50"), pdf, dir + QStringLiteral("/page")});
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    QStringList pages;
    const QStringList files =
        QDir(dir).entryList({QStringLiteral("page-*.png")}, QDir::Files, QDir::Name);
    // pdftoppm pads the page number to the width of the last one: sort by number.
    std::vector<std::pair<int, QString>> numbered;
    for (const QString& f : files)
        numbered.emplace_back(f.section('-', 1).section('.', 0, 0).toInt(), dir + '/' + f);
    std::sort(numbered.begin(), numbered.end());
    for (const auto& [n, f] : numbered)
        pages << f;
    return pages;
}

QString TestReport::compareGolden(const QString& name, const QStringList& pages, const QString& dir)
{
    const QString golden = QStringLiteral(TRAJECTA_SOURCE_DIR "/tests/golden/report");
    if (qEnvironmentVariableIntValue("TRAJECTA_UPDATE_GOLDEN")) {
        QDir().mkpath(golden);
        for (const QString& f : QDir(golden).entryList({name + QStringLiteral("-*.png")}))
            QFile::remove(golden + '/' + f);
        for (int k = 0; k < pages.size(); ++k)
            QFile::copy(pages[k], golden + QStringLiteral("/%1-%2.png").arg(name).arg(k + 1));
        return {};
    }
    QStringList failures;
    const int references =
        QDir(golden).entryList({name + QStringLiteral("-*.png")}, QDir::Files).size();
    if (references != pages.size())
        failures << QStringLiteral("%1 pages, %2 references").arg(pages.size()).arg(references);
    for (int k = 0; k < pages.size() && k < references; ++k) {
        const QImage page = QImage(pages[k]).convertToFormat(QImage::Format_RGB32);
        const QImage ref = QImage(golden + QStringLiteral("/%1-%2.png").arg(name).arg(k + 1))
                               .convertToFormat(QImage::Format_RGB32);
        if (page.size() != ref.size()) {
            failures << QStringLiteral("page %1: size differs").arg(k + 1);
            continue;
        }
        // The footer's band (date and time of the run) is not compared: its bottom 20 mm.
        const int footerTop = page.height() - int(std::lround(20.0 / 25.4 * 50.0));
        QImage diff(page.size(), QImage::Format_RGB32);
        diff.fill(Qt::white);
        qint64 differing = 0;
        for (int y = 0; y < footerTop; ++y)
            for (int x = 0; x < page.width(); ++x) {
                const QRgb a = page.pixel(x, y), b = ref.pixel(x, y);
                const int d =
                    std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b))});
                if (d > kGoldenChannelTolerance) {
                    ++differing;
                    diff.setPixel(x, y, qRgb(220, 0, 0));
                } else if (qGray(b) < 200) {
                    diff.setPixel(x, y, qRgb(190, 190, 190));
                }
            }
        const double share = double(differing) / (double(page.width()) * footerTop);
        if (share > kGoldenPixelShare) {
            const QString out = dir + QStringLiteral("/%1-%2-diff.png").arg(name).arg(k + 1);
            diff.save(out);
            failures << QStringLiteral("page %1: %2 % of the pixels differ (difference image %3)")
                            .arg(k + 1)
                            .arg(100.0 * share, 0, 'f', 2)
                            .arg(out);
        }
    }
    return failures.join(QStringLiteral("; "));
}

void TestReport::goldenPages_data()
{
    QTest::addColumn<QString>("casePath");
    QTest::addColumn<QString>("name");
    QTest::newRow("S8") << kS8 << QStringLiteral("s8");
    QTest::newRow("IPTM") << kIptm << QStringLiteral("iptm");
}

void TestReport::goldenPages()
{
    // Every page of the bundled S8 and IPTM reports against the committed 50 dpi rasters
    // (tests/README.md: "Golden report pages"). Fixed samples, seed, paper and run date.
    QFETCH(QString, casePath);
    QFETCH(QString, name);
    const QString pdf = m_dir.filePath(name + QStringLiteral("-golden.pdf"));
    ReportOptions o;
    o.run.samples = 2000;
    o.run.seed = 1;
    o.runTime = QDateTime(QDate(2026, 1, 2), QTime(3, 4), Qt::UTC);
    QVERIFY(writeReport(casePath, pdf, o));
    const QStringList pages = rasterise(pdf, m_dir.filePath(name + QStringLiteral("-pages")));
    QVERIFY(!pages.isEmpty());
    const QString failures = compareGolden(name, pages, QDir::currentPath());
    QVERIFY2(failures.isEmpty(), qPrintable(failures));
}

void TestReport::movedFigureFailsGoldenPages_data()
{
    goldenPages_data();
}

void TestReport::movedFigureFailsGoldenPages()
{
    // The comparison sees a figure moved by 4 mm (the test-only offset): every page that
    // holds a figure fails, the IPTM report's vehicle diagrams and summary chart included.
    if (qEnvironmentVariableIntValue("TRAJECTA_UPDATE_GOLDEN"))
        QSKIP("updating the references");
    QFETCH(QString, casePath);
    QFETCH(QString, name);
    const QString pdf = m_dir.filePath(name + QStringLiteral("-moved.pdf"));
    ReportOptions o;
    o.run.samples = 2000;
    o.run.seed = 1;
    o.runTime = QDateTime(QDate(2026, 1, 2), QTime(3, 4), Qt::UTC);
    o.testFigureOffsetMm = 4.0;
    o.caseFileName = QFileInfo(casePath).fileName();
    o.pageSize = QPageSize::A4;
    ReportWriter w(core::readCaseFile(casePath.toStdString()), o);
    QString error;
    QVERIFY2(w.writePdf(pdf, &error), qPrintable(error));
    const QString moved = m_dir.filePath(name + QStringLiteral("-moved"));
    const QStringList pages = rasterise(pdf, m_dir.filePath(name + QStringLiteral("-moved-pages")));
    QDir().mkpath(moved);
    const QString failures = compareGolden(name, pages, moved);
    QVERIFY(!w.figures().empty());
    for (const trajecta::ui::PlacedFigure& f : w.figures())
        QVERIFY2(failures.contains(QStringLiteral("page %1: ").arg(f.page)),
                 qPrintable(QStringLiteral("page %1 (%2) passes: %3")
                                .arg(f.page)
                                .arg(f.caption.left(40), failures)));
    // The difference image is written next to the output.
    QVERIFY(!QDir(moved).entryList({name + QStringLiteral("-*-diff.png")}).isEmpty());
}

void TestReport::edrFiguresAreTheWorkspaces()
{
    // Issue 9 item 8: the EDR section shows the EDR workspace's figures, built by the same
    // builders from the same analysis: each vehicle with a recorder to scale (before the
    // recorders' tables), and the Monte Carlo summary chart (after them).
    const core::Case c = core::readCaseFile(kIptm.toStdString());
    ReportOptions o;
    o.run.samples = 2000;
    o.run.seed = 1;
    o.pageSize = QPageSize::A4;
    ReportWriter w(c, o);
    QByteArray pdf;
    QVERIFY(w.renderPdf(&pdf));
    const std::vector<trajecta::ui::PlacedFigure> placed = w.figures();
    core::EdrAnalysisOptions eo;
    eo.samples = 2000;
    eo.seed = 1;
    const core::EdrAnalysis a = core::analyseEdr(*c.edr, eo);

    const auto diagrams = figuresOf<trajecta::render::VehicleDiagramFigure>(placed);
    const auto histograms = figuresOf<trajecta::render::HistogramFigure>(placed);
    const auto summaries = figuresOf<trajecta::render::EdrSummaryFigure>(placed);
    // One diagram per vehicle that carries a recorder, in vehicle order.
    std::vector<std::size_t> carrying;
    for (std::size_t v = 0; v < 2; ++v)
        for (const core::EdrCaseRecorder& r : c.edr->recorders)
            if (r.recorder.vehicle == int(v) + 1) {
                carrying.push_back(v);
                break;
            }
    QVERIFY(!carrying.empty());
    QCOMPARE(diagrams.size(), carrying.size());
    QCOMPARE(histograms.size(), 3 * a.recorders.size());
    QCOMPARE(summaries.size(), std::size_t(1));
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < carrying.size(); ++i) {
        const std::size_t v = carrying[i];
        const trajecta::render::VehicleDiagramData& d = diagrams[i].second->data();
        QCOMPARE(d.vehicleName, c.edr->vehicles[v].name);
        QVERIFY(diagrams[i].first <= histograms.front().first);
        drawn += d.recorders.size();
        QCOMPARE(d.r0Line.exists, a.r0Lines[v].exists);
        QVERIFY(d.pdof.has_value());
        for (const trajecta::render::VehicleDiagramData::Recorder& r : d.recorders) {
            const auto k = static_cast<std::size_t>(r.caseIndex);
            QCOMPARE(c.edr->recorders[k].recorder.vehicle, int(v) + 1);
            QCOMPARE(r.position.x, c.edr->recorders[k].recorder.position().x);
            QCOMPARE(r.position.y, c.edr->recorders[k].recorder.position().y);
            QCOMPARE(r.zero.has_value(), a.recorders[k].zero.has_value());
            if (r.zero)
                QCOMPARE(r.zero->rxLo, a.recorders[k].zero->rxLo);
        }
        // The desktop's builder gives the same figure for the same analysis.
        const auto desktop = trajecta::render::VehicleDiagramData::fromAnalysis(*c.edr, a, int(v));
        QCOMPARE(d.recorders.size(), desktop.recorders.size());
        QCOMPARE(d.pdof->x, desktop.pdof->x);
        QCOMPARE(d.r0Point.has_value(), desktop.r0Point.has_value());
        // Each recorder's name is legible: it covers no other name, and no recorder's mark or
        // its axis arrow (EDR A's name once sat on its own arrow, and A's and B's
        // in the trunk on each other).
        const trajecta::render::VehicleDiagramFigure& fig = *diagrams[i].second;
        const std::vector<QRectF> names = fig.recorderNameRects();
        QCOMPARE(names.size(), d.recorders.size());
        for (std::size_t m = 0; m < names.size(); ++m) {
            for (std::size_t n = m + 1; n < names.size(); ++n)
                QVERIFY2(!names[m].intersects(names[n]),
                         qPrintable(QStringLiteral("%1 / %2")
                                        .arg(QString::fromStdString(d.recorders[m].name),
                                             QString::fromStdString(d.recorders[n].name))));
            for (const trajecta::render::VehicleDiagramData::Recorder& r : d.recorders) {
                const QPointF at = fig.toPixel(r.position);
                const QPointF ax = QPointF(std::cos(r.yaw), std::sin(r.yaw)) * fig.unitsPerPoint();
                for (double along : {0.0, 4.0, 8.0, 12.0, 16.0}) // points along the arrow
                    QVERIFY2(!names[m].contains(at + ax * along),
                             qPrintable(QString::fromStdString(d.recorders[m].name + " on " +
                                                               r.name)));
            }
        }
    }
    QCOMPARE(drawn, a.recorders.size());
    // The summary chart: each recorder's |dv^CG| and its Monte Carlo's 5-95 % and min-max.
    QVERIFY(summaries.front().first >= histograms.back().first);
    const trajecta::render::EdrSummaryData& sum = summaries.front().second->data();
    QCOMPARE(sum.rows.size(), a.recorders.size());
    for (std::size_t k = 0; k < a.recorders.size(); ++k) {
        const core::EdrRecorderAnalysis& r = a.recorders[k];
        const auto& row = sum.rows[k];
        QCOMPARE(row.name, QString::fromStdString(r.name));
        QCOMPARE(row.best, core::norm(r.chain.dvCg[std::size_t(r.vehicle - 1)]));
        QCOMPARE(row.reading, core::norm(r.readingVehicle));
        const core::EdrDistribution& d = (*r.montecarlo)[core::EdrOutput::DvCg];
        QVERIFY(row.p05 && row.p95 && row.min && row.max);
        QCOMPARE(*row.p05, d.p05);
        QCOMPARE(*row.p95, d.p95);
        QCOMPARE(*row.min, d.min);
        QCOMPARE(*row.max, d.max);
    }
    // Captioned as figures of the section.
    int captions = 0;
    for (const trajecta::ui::PlacedFigure& f : placed)
        captions += f.caption.contains(QStringLiteral("to scale in SAE axes")) ||
                    f.caption.contains(QStringLiteral("raw reading"));
    QCOMPARE(captions, int(carrying.size()) + 1);
}

void TestReport::histogramKeysCoverNoBar()
{
    // The small EDR histograms (three side by side) and the pedestrian one: the key of the
    // marks lies under the plot, never over a bar, and names every mark's value.
    for (const QString& path : {kIptm, kS8}) {
        ReportOptions o;
        o.run.samples = 2000;
        o.pageSize = QPageSize::A4;
        ReportWriter w(core::readCaseFile(path.toStdString()), o);
        QByteArray pdf;
        QVERIFY(w.renderPdf(&pdf));
        const auto histograms = figuresOf<trajecta::render::HistogramFigure>(w.figures());
        QVERIFY(!histograms.empty());
        for (const auto& [page, h] : histograms) {
            QVERIFY(!h->chart()->legend()->isVisible());
            const QRectF key = h->keyRect(), plot = h->plotArea();
            QVERIFY(!key.isEmpty());
            QVERIFY2(key.top() >= plot.bottom(),
                     qPrintable(QStringLiteral("key top %1, plot bottom %2")
                                    .arg(key.top())
                                    .arg(plot.bottom())));
            QVERIFY(key.bottom() <= h->size().height() + 0.5);
            const QStringList texts = h->keyTexts();
            QCOMPARE(texts.size(), 6);
            const trajecta::render::HistogramFigureData& d = h->data();
            const QString p05 = QString::number(
                trajecta::render::toDisplay(d.p05, d.dimension, h->units(), d.speedStyle), 'f', 2);
            QVERIFY2(texts.contains(QStringLiteral("p05 ") + p05), qPrintable(texts.join('|')));
        }
    }
}

void TestReport::overlaysUsePrintPens()
{
    // Every dotted or dashed line of the EDR figures on paper is a print data pen (at least
    // 0.75 pt, its pattern in points): the heat map's zero corridors and zero box, the
    // diagram's zero boxes.
    ReportOptions o;
    o.run.samples = 500;
    o.pageSize = QPageSize::A4;
    ReportWriter w(core::readCaseFile(kIptm.toStdString()), o);
    QByteArray pdf;
    QVERIFY(w.renderPdf(&pdf));
    const auto maps = figuresOf<trajecta::render::EdrHeatMapFigure>(w.figures());
    const auto diagrams = figuresOf<trajecta::render::VehicleDiagramFigure>(w.figures());
    QVERIFY(!maps.empty() && !diagrams.empty());
    std::vector<std::shared_ptr<trajecta::render::Figure>> figures;
    for (const auto& m : maps)
        figures.push_back(m.second);
    for (const auto& d : diagrams)
        figures.push_back(d.second);
    for (const auto& f : figures) {
        QCOMPARE(f->style().minDataPt, trajecta::render::FigureStyle::print().minDataPt);
        QVERIFY(f->style().minDataPt >= 0.75);
        const auto [dashed, bad] = brokenPens(*f);
        QVERIFY(dashed > 0);
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QStringLiteral(", "))));
    }
}

void TestReport::exportFromMainWindow()
{
    trajecta::ui::MainWindow w;
    QVERIFY(w.openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json")));
    const QString pdf = m_dir.filePath(QStringLiteral("gui.pdf"));
    QString error;
    QVERIFY2(w.exportReport(pdf, &error), qPrintable(error));
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral("ARC-CSI 2017 test S8")));
    QVERIFY(text.contains(w.document()->displayName()));
    // File > Print is on the standard shortcut, next to the export.
    QStringList texts;
    bool print = false;
    for (QAction* a : w.findChildren<QAction*>()) {
        texts << a->text();
        print = print || (a->shortcut() == QKeySequence(QKeySequence::Print) &&
                          a->text().contains(QStringLiteral("Print")));
    }
    QVERIFY(print);
    QVERIFY(texts.contains(QStringLiteral("&Export Report as PDF\u2026")));
}

void TestReport::printerTakesTheSamePath()
{
    // File > Print paints the same pages on a printer: a PDF printer gives the same pages
    // and text as the exported PDF.
    const core::Case c = core::readCaseFile(kS8.toStdString());
    ReportOptions o;
    o.caseFileName = QStringLiteral("arc-csi-2017-s8.trajecta.json");
    o.pageSize = QPageSize::A4;
    o.run.samples = 1000;
    o.runTime = QDateTime(QDate(2026, 1, 2), QTime(3, 4), Qt::UTC);
    const QString exported = m_dir.filePath(QStringLiteral("same-export.pdf"));
    const QString printed = m_dir.filePath(QStringLiteral("same-print.pdf"));
    {
        ReportWriter w(c, o);
        QVERIFY(w.writePdf(exported, nullptr));
        QPrinter printer(QPrinter::HighResolution);
        printer.setOutputFormat(QPrinter::PdfFormat);
        printer.setOutputFileName(printed);
        printer.setPageSize(QPageSize(QPageSize::A4));
        printer.setFullPage(true);
        printer.setResolution(300);
        QCOMPARE(w.render(&printer), pdfPages(exported));
    }
    QCOMPARE(pdfPages(printed), pdfPages(exported));
    QCOMPARE(pdfText(printed), pdfText(exported));
    QVERIFY(pdfText(printed).contains(QStringLiteral("run 2026-01-02 03:04 UTC")));
}

QTEST_MAIN(TestReport)
#include "test_report.moc"
