// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/appendix.h"

#include "report/reporttext.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSysInfo>
#include <QtGlobal>

#include <filesystem>

namespace trajecta::ui {

namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

QString sha256(const QByteArray& bytes)
{
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

/// A shell word: as it is when it needs no quoting, else in single quotes.
QString shellWord(const QString& s)
{
    static const QRegularExpression plain(QStringLiteral("^[A-Za-z0-9_./+=:,@%-]+$"));
    if (plain.match(s).hasMatch())
        return s;
    QString q = s;
    q.replace(QLatin1Char('\''), QStringLiteral("'\\''"));
    return QLatin1Char('\'') + q + QLatin1Char('\'');
}

QString compilerName()
{
#if defined(__clang__)
    return QStringLiteral("Clang " __clang_version__);
#elif defined(__GNUC__)
    return QStringLiteral("GCC " __VERSION__);
#elif defined(_MSC_FULL_VER)
    return QStringLiteral("MSVC %1").arg(_MSC_FULL_VER);
#else
    return QStringLiteral("unknown");
#endif
}

std::filesystem::path toPath(const QString& s)
{
    return std::filesystem::path(s.toStdU16String());
}

} // namespace

ReportAppendix::ReportAppendix(const core::Case& c, const core::CaseAnalysis& analysis,
                               const ReportOptions& options, core::UnitSystem units)
    : m_units(units)
{
    readCaseText(c, options);
    fingerprintPulses(c);
    usedMonteCarlo(c, analysis, options);
    const QPageSize::PageSizeId paper = options.pageSize.value_or(defaultReportPageSize());
    m_paper = paper == QPageSize::Letter ? QStringLiteral("letter") : QStringLiteral("a4");
}

void ReportAppendix::readCaseText(const core::Case& c, const ReportOptions& options)
{
    m_fileName = options.caseFileName;
    QString path = options.casePath;
    if (path.isEmpty() && !options.caseFileName.isEmpty())
        path = QString::fromStdU16String((c.baseDir / toPath(options.caseFileName)).u16string());
    QFile file(path);
    if (path.isEmpty() || !file.open(QIODevice::ReadOnly)) {
        m_unreadReason = tr("The case has not been read from a file (%1): it is shown as "
                            "Trajecta writes it.")
                             .arg(path.isEmpty() ? tr("no file name") : file.errorString());
    } else {
        const QByteArray bytes = file.readAll();
        // The file's bytes stand for the case only when they still read as the case the
        // report analysed: a GUI case with unsaved edits does not.
        try {
            const core::Case read =
                core::readCase(bytes.toStdString(), m_fileName.toStdString(), c.baseDir);
            m_fileAsRead = core::caseToJson(read) == core::caseToJson(c);
        } catch (const std::exception&) {
            m_fileAsRead = false;
        }
        if (m_fileAsRead)
            m_caseText = bytes;
        else
            m_unreadReason = tr("The file on disk no longer holds the case this report "
                                "analysed (unsaved edits): the case is shown as Trajecta "
                                "writes it. Save the case and write the report again to "
                                "have the file's own bytes here.");
    }
    if (!m_fileAsRead)
        m_caseText = QByteArray::fromStdString(core::writeCase(c));
    m_caseHash = sha256(m_caseText);
}

void ReportAppendix::fingerprintPulses(const core::Case& c)
{
    if (!c.edr)
        return;
    for (const core::EdrCaseRecorder& r : c.edr->recorders) {
        if (!r.pulseSource || !r.pulseSource->file)
            continue;
        const std::string& name = *r.pulseSource->file;
        Fingerprint f{qs(name), tr("pulse of recorder %1").arg(qs(r.recorder.name)), {}, {}};
        QFile file(QString::fromStdU16String((c.baseDir / name).u16string()));
        if (file.open(QIODevice::ReadOnly))
            f.hash = sha256(file.readAll());
        else
            f.error = file.errorString();
        m_pulses.push_back(f);
    }
}

void ReportAppendix::usedMonteCarlo(const core::Case& c, const core::CaseAnalysis& a,
                                    const ReportOptions& options)
{
    // What the analysis used, so that the commands repeat it whatever the defaults become:
    // the pedestrian Monte Carlo records its samples and seed; otherwise the rule of
    // core::RunOptions (given, else the case's EDR setting, else the default).
    const core::EdrMonteCarloSpec* spec =
        c.edr && c.edr->montecarlo ? &*c.edr->montecarlo : nullptr;
    m_samples = options.run.samples.value_or(
        spec && spec->samples ? *spec->samples : core::RunOptions::kDefaultSamples);
    m_seed = options.run.seed.value_or(spec && spec->seed ? *spec->seed
                                                          : core::RunOptions::kDefaultSeed);
    if (a.pedestrian && a.pedestrian->uncertainty && a.pedestrian->uncertainty->montecarlo) {
        const core::MonteCarloResult& mc = *a.pedestrian->uncertainty->montecarlo;
        if (mc.requested > 0) {
            m_samples = mc.requested;
            m_seed = mc.seed;
        }
    }
}

QString ReportAppendix::commandOptions() const
{
    return QStringLiteral("--units %1 --samples %2 --seed %3")
        .arg(qs(core::unitSystemName(m_units)))
        .arg(m_samples)
        .arg(m_seed);
}

QString ReportAppendix::runCommand() const
{
    return QStringLiteral("trajecta-cli run %1 %2").arg(shellWord(m_fileName), commandOptions());
}

QString ReportAppendix::reportCommand() const
{
    const QString pdf = QFileInfo(m_fileName).completeBaseName().section('.', 0, 0);
    return QStringLiteral("trajecta-cli report %1 %2 --paper %3 -o %4")
        .arg(shellWord(m_fileName), commandOptions(), m_paper,
             shellWord((pdf.isEmpty() ? QStringLiteral("report") : pdf) + QStringLiteral(".pdf")));
}

void ReportAppendix::write(ReportLayout& l) const
{
    l.heading(tr("Appendix: reproducibility"));
    l.paragraph(tr("Everything needed to repeat this report and every number in it: the case "
                   "file as read, its fingerprint, the program that read it and the options "
                   "of the run."));

    l.subheading(tr("Fingerprints (SHA-256)"));
    ReportTable files{{tr("File"), tr("Role"), tr("SHA-256")}, {}, {2.2, 1.6, 4.6}};
    files.rows.push_back(
        {m_fileName, m_fileAsRead ? tr("case file, as read") : tr("case, as Trajecta writes it"),
         m_caseHash});
    for (const Fingerprint& f : m_pulses)
        files.rows.push_back(
            {f.file, f.role, f.hash.isEmpty() ? tr("cannot be read: %1").arg(f.error) : f.hash});
    l.table(files);
    if (!m_fileAsRead)
        l.paragraph(m_unreadReason, ReportLayout::font(9.5), 4, ReportLayout::warningColour());

    l.subheading(tr("Program and build"));
    ReportTable build{{tr("Component"), tr("Version")}, {}, {2.0, 6.0}};
    build.rows.push_back({tr("Trajecta"), QStringLiteral(TRAJECTA_VERSION)});
    build.rows.push_back({tr("Compiler"), compilerName()});
    build.rows.push_back({tr("Qt"), tr("%1 (built against %2)").arg(qVersion(), QT_VERSION_STR)});
    build.rows.push_back({tr("NLopt"), QStringLiteral(TRAJECTA_NLOPT_VERSION)});
    build.rows.push_back({tr("Eigen"), QStringLiteral(TRAJECTA_EIGEN_VERSION)});
    build.rows.push_back({tr("Build type"), QStringLiteral(TRAJECTA_BUILD_TYPE)});
    build.rows.push_back(
        {tr("Platform"), QSysInfo::kernelType() + ' ' + QSysInfo::buildCpuArchitecture()});
    l.table(build);

    l.subheading(tr("Options of the run"));
    ReportTable opts{{tr("Option"), tr("Value")}, {}, {2.0, 6.0}};
    opts.rows.push_back({tr("Units"), qs(core::unitSystemName(m_units))});
    opts.rows.push_back({tr("Monte Carlo samples"), QString::number(m_samples)});
    opts.rows.push_back({tr("Monte Carlo seed"), QString::number(m_seed)});
    opts.rows.push_back({tr("Paper"), m_paper});
    l.table(opts);

    l.subheading(tr("Commands"));
    l.lead(tr("In the case file's folder, the first command prints every number of this "
              "report (as JSON, in the same units); the second writes this report again."));
    l.verbatim(runCommand() + '\n' + reportCommand() + '\n');

    l.subheading(tr("Case file as read (verbatim)"));
    l.lead(m_fileAsRead ? tr("The bytes of %1 (UTF-8; a line too long for the page continues "
                             "on the next, marked \u21aa in the margin).")
                              .arg(m_fileName)
                        : tr("The case as Trajecta writes it (see above)."));
    l.verbatim(QString::fromUtf8(m_caseText));
}

} // namespace trajecta::ui
