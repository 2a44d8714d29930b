// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/reportwriter.h"

#include "document/filesafety.h"

#include "report/appendix.h"
#include "report/edrsection.h"
#include "report/pedestriansection.h"
#include "report/reportlayout.h"
#include "document/diagnostictext.h"
#include "report/reporttext.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QLocale>
#include <QPagedPaintDevice>
#include <QPainter>
#include <QPdfWriter>
#include <QXmlStreamWriter>

#include <exception>
#include <memory>

namespace trajecta::ui {

namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

/// The PDF's XMP metadata: title, the investigator as author, the case file's hash and the
/// PDF/A-1b identification. The dates and the tools repeat what Qt writes into the document
/// information dictionary (PDF/A wants the two to agree): `now` to the second, Qt's
/// "Qt x.y.z" producer.
QByteArray xmpMetadata(const core::Case& c, const QString& fileName, const QString& hash,
                       const QDateTime& now)
{
    QByteArray xmp;
    QXmlStreamWriter w(&xmp);
    w.setAutoFormatting(true);
    w.writeProcessingInstruction(
        QStringLiteral("xpacket"),
        QStringLiteral("begin=\"\ufeff\" id=\"W5M0MpCehiHzreSzNTczkc9d\""));
    const QString rdf = QStringLiteral("http://www.w3.org/1999/02/22-rdf-syntax-ns#");
    w.writeNamespace(QStringLiteral("adobe:ns:meta/"), QStringLiteral("x"));
    w.writeStartElement(QStringLiteral("adobe:ns:meta/"), QStringLiteral("xmpmeta"));
    w.writeNamespace(rdf, QStringLiteral("rdf"));
    w.writeStartElement(rdf, QStringLiteral("RDF"));
    auto description = [&](const QString& ns, const QString& prefix) {
        w.writeStartElement(rdf, QStringLiteral("Description"));
        w.writeAttribute(rdf, QStringLiteral("about"), QString());
        w.writeNamespace(ns, prefix);
    };
    auto alt = [&](const QString& ns, const QString& name, const QString& text) {
        w.writeStartElement(ns, name);
        w.writeStartElement(rdf, QStringLiteral("Alt"));
        w.writeStartElement(rdf, QStringLiteral("li"));
        w.writeAttribute(QStringLiteral("xml:lang"), QStringLiteral("x-default"));
        w.writeCharacters(text);
        w.writeEndElement();
        w.writeEndElement();
        w.writeEndElement();
    };
    const QString dc = QStringLiteral("http://purl.org/dc/elements/1.1/");
    description(dc, QStringLiteral("dc"));
    alt(dc, QStringLiteral("title"), qs(c.title));
    if (!c.investigator.empty()) {
        w.writeStartElement(dc, QStringLiteral("creator"));
        w.writeStartElement(rdf, QStringLiteral("Seq"));
        w.writeTextElement(rdf, QStringLiteral("li"), qs(c.investigator));
        w.writeEndElement();
        w.writeEndElement();
    }
    alt(dc, QStringLiteral("description"),
        ReportWriter::tr("Reconstruction report of %1, case file SHA-256 %2").arg(fileName, hash));
    w.writeEndElement();
    const QString pdf = QStringLiteral("http://ns.adobe.com/pdf/1.3/");
    description(pdf, QStringLiteral("pdf"));
    w.writeTextElement(pdf, QStringLiteral("Producer"), QStringLiteral("Qt " QT_VERSION_STR));
    w.writeTextElement(pdf, QStringLiteral("Keywords"), QStringLiteral("sha256:") + hash);
    w.writeEndElement();
    const QString xmpNs = QStringLiteral("http://ns.adobe.com/xap/1.0/");
    // In UTC with its "Z", as Qt writes the information dictionary's CreationDate: a local
    // time without an offset would not agree with it outside UTC.
    const QString date = now.toUTC().toString(Qt::ISODate);
    description(xmpNs, QStringLiteral("xmp"));
    w.writeTextElement(xmpNs, QStringLiteral("CreatorTool"),
                       QStringLiteral("Trajecta " TRAJECTA_VERSION));
    w.writeTextElement(xmpNs, QStringLiteral("CreateDate"), date);
    w.writeTextElement(xmpNs, QStringLiteral("ModifyDate"), date);
    w.writeTextElement(xmpNs, QStringLiteral("MetadataDate"), date);
    w.writeEndElement();
    const QString pdfaid = QStringLiteral("http://www.aiim.org/pdfa/ns/id/");
    description(pdfaid, QStringLiteral("pdfaid"));
    w.writeTextElement(pdfaid, QStringLiteral("part"), QStringLiteral("1"));
    w.writeTextElement(pdfaid, QStringLiteral("conformance"), QStringLiteral("B"));
    w.writeEndElement();
    w.writeEndElement(); // RDF
    w.writeEndElement(); // xmpmeta
    w.writeProcessingInstruction(QStringLiteral("xpacket"), QStringLiteral("end=\"w\""));
    w.writeEndDocument();
    return xmp;
}

} // namespace

QPageSize::PageSizeId defaultReportPageSize()
{
    // The countries that use US Letter (ISO 216 everywhere else): the system's country, which
    // a language chosen in Settings does not change.
    switch (QLocale::system().territory()) {
    case QLocale::UnitedStates:
    case QLocale::Canada:
    case QLocale::Mexico:
    case QLocale::Chile:
    case QLocale::Colombia:
    case QLocale::Venezuela:
    case QLocale::Philippines:
    case QLocale::PuertoRico:
        return QPageSize::Letter;
    default:
        return QPageSize::A4;
    }
}

struct ReportWriter::Impl {
    core::Case c;
    core::CaseAnalysis analysis;
    ReportOptions options;
    core::UnitSystem units = core::UnitSystem::Imperial;
    std::unique_ptr<PedestrianSection> pedestrian;
    std::unique_ptr<EdrSection> edr;
    std::unique_ptr<ReportAppendix> appendix;
    std::vector<PlacedFigure> placed; ///< of the last render

    void titleBlock(ReportLayout& l) const;
    void summary(ReportLayout& l) const;
    void exercise(ReportLayout& l) const;
    void layout(ReportLayout& l) const;
};

void ReportWriter::Impl::titleBlock(ReportLayout& l) const
{
    l.title(c.title.empty() ? tr("Reconstruction report") : qs(c.title));
    QStringList meta;
    if (!c.investigator.empty())
        meta << tr("Investigator: %1").arg(qs(c.investigator));
    if (!c.agency.empty())
        meta << tr("Agency: %1").arg(qs(c.agency));
    if (!c.date.empty())
        meta << tr("Date: %1").arg(qs(c.date));
    meta << tr("Case file: %1").arg(options.caseFileName);
    meta << tr("Units: %1 (every value converted from the file through one unit module)")
                .arg(qs(core::unitSystemName(units)));
    l.paragraph(meta.join('\n'), ReportLayout::font(9.5), 6);
}

void ReportWriter::Impl::summary(ReportLayout& l) const
{
    // What a reader in court asks first, on page 1: the numbers are the body's, written by
    // the same sections from the same analysis.
    l.heading(tr("Summary of conclusions"));
    if (pedestrian)
        pedestrian->summary(l);
    if (edr)
        edr->summary(l);
    if (!pedestrian && !edr)
        l.paragraph(tr("The case holds no analysis."));
    l.subheading(tr("What limits these conclusions"));
    QStringList warnings;
    if (pedestrian)
        warnings << pedestrian->warningLines();
    if (edr)
        warnings << edr->warningLines();
    if (warnings.isEmpty())
        l.paragraph(tr("No warning: the inputs are inside the published validation ranges and "
                       "no evidence breaks an assumption of the methods."));
    else
        l.list(warnings, false, ReportLayout::warningColour());
    l.paragraph(tr("The body gives the method, the inputs and every stage behind these numbers; "
                   "the appendix holds the case file as read, its SHA-256 %1 and the commands "
                   "that reproduce them.")
                    .arg(appendix->caseHash()),
                ReportLayout::font(8.5, false, true), 4, QColor(0x33, 0x33, 0x33));
}

void ReportWriter::Impl::exercise(ReportLayout& l) const
{
    // The student's work, worded by the core (core::exerciseReport): the expected answers
    // and truths only of the tasks the student revealed.
    const core::ExerciseReport& e = *options.exercise;
    l.heading(tr("Exercise"));
    l.paragraph(qs(e.brief));
    ReportTable t;
    t.header = {tr("Task"), tr("Question"), tr("Answer"), tr("Grade"), tr("Expected"),
                tr("Measured truth")};
    t.weights = {0.5, 2.4, 1.3, 1.4, 1.2, 1.8};
    for (std::size_t i = 0; i < e.tasks.size(); ++i) {
        const core::ExerciseTaskReport& task = e.tasks[i];
        const auto words = [this](const std::optional<core::Diagnostic>& d) {
            return d ? diagnosticMessage(*d, units) : QStringLiteral("\u2014");
        };
        t.rows.push_back({QString::number(i + 1), qs(task.question), words(task.answer),
                          words(task.grade), words(task.expected), words(task.truth)});
    }
    l.table(t);
    l.paragraph(tr("Score: %1").arg(diagnosticMessage(e.score, units)));
}

void ReportWriter::Impl::layout(ReportLayout& l) const
{
    l.setFigureOffset(options.testFigureOffsetMm);
    titleBlock(l);
    summary(l);
    // The notes after the conclusions, so that long notes never push them off page 1.
    if (!c.notes.empty()) {
        l.heading(tr("Notes"));
        l.paragraph(qs(c.notes));
    }
    if (options.exercise)
        exercise(l);
    if (pedestrian)
        pedestrian->write(l);
    if (edr)
        edr->write(l);
    appendix->write(l);
}

namespace {

/// The full analysis of `c` with the samples and seed of `run`.
core::CaseAnalysis analyseForReport(const core::Case& c, const core::RunOptions& run)
{
    core::AnalysisOptions o;
    o.stages = core::AnalysisStages::Full;
    o.samples = run.samples;
    o.seed = run.seed;
    return core::analyseCase(c, o);
}

} // namespace

ReportWriter::ReportWriter(const core::Case& c, ReportOptions options) : m_impl(new Impl)
{
    m_impl->c = c;
    m_impl->options = std::move(options);
    m_impl->units = m_impl->options.run.units.value_or(c.units);
    m_impl->analysis = analyseForReport(c, m_impl->options.run);
    prepare();
}

ReportWriter::ReportWriter(const core::Case& c, const core::CaseAnalysis& analysis,
                           ReportOptions options)
    : m_impl(new Impl)
{
    m_impl->c = c;
    m_impl->analysis = analysis;
    m_impl->options = std::move(options);
    m_impl->units = m_impl->options.run.units.value_or(c.units);
    prepare();
}

namespace {

/// The exercise of an exercise file or a student's copy, with no work on it (no answers: a
/// case file holds none), for a report made from the file (trajecta-report); nullopt for
/// an ordinary case.
std::optional<core::ExerciseReport> exerciseOfCase(const core::Case& c, core::UnitSystem units)
{
    if (c.exercise.empty())
        return std::nullopt;
    try {
        const core::Exercise e = core::readExercise(core::writeCase(c), c.title, c.baseDir);
        return core::exerciseReport(e, {}, units);
    } catch (const std::exception&) {
        return std::nullopt; // the case was read with its block checked: not expected
    }
}

} // namespace

void ReportWriter::prepare()
{
    Impl& d = *m_impl;
    ReportOptions& o = d.options;
    if (!o.exercise)
        o.exercise = exerciseOfCase(d.c, d.units);
    if (o.caseFileName.isEmpty())
        o.caseFileName = qs(d.c.title);
    if (!o.runTime.isValid())
        o.runTime = QDateTime::currentDateTimeUtc();
    if (d.c.pedestrian && d.analysis.pedestrian)
        d.pedestrian =
            std::make_unique<PedestrianSection>(*d.c.pedestrian, *d.analysis.pedestrian, d.units);
    if (d.c.edr)
        d.edr = std::make_unique<EdrSection>(*d.c.edr, d.analysis.edr ? &*d.analysis.edr : nullptr,
                                             d.units);
    d.appendix = std::make_unique<ReportAppendix>(d.c, d.analysis, o, d.units);
}

QString ReportWriter::caseHash() const
{
    return m_impl->appendix->caseHash();
}

ReportWriter::~ReportWriter()
{
    delete m_impl;
}

std::vector<PlacedFigure> ReportWriter::figures() const
{
    return m_impl->placed;
}

int ReportWriter::render(QPagedPaintDevice* device)
{
    const QString left = m_impl->options.caseFileName;
    const QString centre =
        tr("Trajecta %1 \u00b7 run %2")
            .arg(QStringLiteral(TRAJECTA_VERSION), m_impl->options.runTime.toUTC().toString(
                                                       QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));
    // First pass: count the pages for "Page n of N".
    int pages = 0;
    {
        ReportLayout measure(device, nullptr, left, centre, 0);
        m_impl->layout(measure);
        measure.finish();
        pages = measure.pages();
    }
    QPainter painter;
    if (!painter.begin(device))
        return 0;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    ReportLayout l(device, &painter, left, centre, pages);
    m_impl->layout(l);
    l.finish();
    painter.end();
    m_impl->placed = l.placedFigures();
    return l.pages();
}

bool ReportWriter::renderPdf(QByteArray* out)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    int pages = 0;
    {
        QPdfWriter pdf(&buffer);
        pdf.setResolution(300);
        pdf.setPageSize(QPageSize(m_impl->options.pageSize.value_or(defaultReportPageSize())));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setTitle(qs(m_impl->c.title));
        pdf.setCreator(QStringLiteral("Trajecta " TRAJECTA_VERSION));
        // Archival PDF for court filing (CM/ECF): PDF/A-1b. Qt embeds every font (as
        // subsets) and writes the sRGB output intent.
        pdf.setPdfVersion(QPagedPaintDevice::PdfVersion_A1b);
        QDateTime now = QDateTime::currentDateTime();
        now.setTime(QTime(now.time().hour(), now.time().minute(), now.time().second()));
        pdf.setDocumentXmpMetadata(
            xmpMetadata(m_impl->c, m_impl->options.caseFileName, caseHash(), now));
        pages = render(&pdf);
    }
    buffer.close();
    if (pages == 0)
        return false;
    *out = std::move(bytes);
    return true;
}

bool ReportWriter::writePdf(const QString& path, QString* error)
{
    // The PDF is made in memory and then replaces `path` in one step (filesafety), so a full
    // disk or a crash leaves the previous report as it was.
    QByteArray bytes;
    if (!renderPdf(&bytes)) {
        if (error)
            *error = tr("%1: the PDF could not be started").arg(path);
        return false;
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace trajecta::ui
