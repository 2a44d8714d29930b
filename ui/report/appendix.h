// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The report's reproducibility appendix: what the other side's expert needs to check every
// number with nothing but the PDF. The case file exactly as read (its bytes, verbatim), its
// SHA-256 and that of every pulse file it names, the program and its build (compiler, Qt,
// NLopt, Eigen), the options of the run (units, Monte Carlo samples and seed, paper) and
// the exact `trajecta-cli run` and `trajecta-cli report` commands that reproduce it.

#include "analysis/caseanalysis.h"
#include "casefile/casefile.h"
#include "report/reportlayout.h"
#include "report/reportwriter.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>

#include <cstdint>
#include <vector>

namespace trajecta::ui {

class ReportAppendix {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::ReportAppendix)
public:
    /// Reads the case file (`options.casePath`, else `options.caseFileName` in the case's
    /// folder) and the pulse files it names, and hashes them. When the file cannot be read
    /// or no longer holds the case analysed (a GUI case with unsaved edits), the appendix
    /// shows the case as Trajecta writes it (core::writeCase) and says so.
    ReportAppendix(const core::Case& c, const core::CaseAnalysis& analysis,
                   const ReportOptions& options, core::UnitSystem units);

    /// SHA-256 (hex) of the case text shown in the appendix.
    QString caseHash() const { return m_caseHash; }
    /// Whether the text shown is the file's own bytes (false: Trajecta's writing of it).
    bool isFileAsRead() const { return m_fileAsRead; }
    /// The Monte Carlo samples and seed the analysis used (what the commands pass).
    std::size_t samples() const { return m_samples; }
    std::uint64_t seed() const { return m_seed; }
    /// `trajecta-cli run ...` and `trajecta-cli report ...`, as printed.
    QString runCommand() const;
    QString reportCommand() const;

    void write(ReportLayout& l) const;

private:
    struct Fingerprint {
        QString file, role, hash; ///< hash "" when the file cannot be read
        QString error;
    };
    void readCaseText(const core::Case& c, const ReportOptions& options);
    void fingerprintPulses(const core::Case& c);
    void usedMonteCarlo(const core::Case& c, const core::CaseAnalysis& a,
                        const ReportOptions& options);
    QString commandOptions() const;

    QString m_fileName;
    QByteArray m_caseText;
    QString m_caseHash;
    bool m_fileAsRead = false;
    QString m_unreadReason; ///< why the file's own bytes are not shown
    std::vector<Fingerprint> m_pulses;
    core::UnitSystem m_units;
    std::size_t m_samples = 0;
    std::uint64_t m_seed = 0;
    QString m_paper;
};

} // namespace trajecta::ui
