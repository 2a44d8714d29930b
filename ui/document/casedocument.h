// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The open case: owns the core::Case and its QUndoStack, runs the core's analysis of it
// after every change and tells the panels what changed. Widgets never write the case: they
// call the edit functions here, which push undoable commands, and refresh from the signals.
//
// One case, one answer: after every edit the document runs the forward stage of the same
// analysis `trajecta-cli run` runs (core::analysePedestrian, AnalysisStages::Forward: the
// inputs, forward outputs and every check), and on request (the fit and solve panels) the
// full analysis on a worker thread. It has no check of its own: its warnings are the core's
// diagnostics in the GUI's words (document/diagnostictext.h).

#include "casefile/casefile.h"
#include "document/filesafety.h"
#include "edr/analysis.h"
#include "pedestrian/analysis.h"
#include "pedestrian/model.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace trajecta::ui {

class AnalysisRunner;

class CaseDocument : public QObject {
    Q_OBJECT
public:
    /// What an edit touched, so that only the affected widgets refresh.
    enum class Change { Input, Measured, Impact, Fit, Solve, ImpactPoint, Many };

    explicit CaseDocument(QObject* parent = nullptr);
    ~CaseDocument() override;

    const core::Case& caseData() const { return m_case; }
    /// The pedestrian section; an EDR-only case has none (hasPedestrian() false), and this is
    /// then an empty section that the pedestrian workspace does not show.
    const core::PedestrianCase& pedestrian() const;
    bool hasPedestrian() const { return m_case.pedestrian.has_value(); }
    /// Student mode (docs/exercises.md): the case is a student's copy of an exercise. The
    /// document then does not run the fit or solve that would find the hidden inputs when the
    /// case opens (the student runs them), and the panels show hiddenInputs() as "?".
    bool isStudentMode() const { return m_student; }
    /// In student mode, the inputs the exercise hides that the case has no value for.
    const std::vector<std::string>& hiddenInputs() const { return m_hidden; }
    QUndoStack* undoStack() const { return m_undo; }

    // Files. Errors come back as text naming the file and the JSON location.
    QString filePath() const { return m_path; }
    /// File name, or the case title for an untitled case.
    QString displayName() const;
    /// Unsaved edits, or a unit system other than the file's (Save writes it).
    bool isModified() const { return !m_undo->isClean() || m_case.units != m_savedUnits; }
    void newCase();
    bool open(const QString& path, QString* error);
    /// Loads case text that has no file (the bundled example): Save asks for a name. Pulse
    /// tables named in it are read relative to `folder` (document/pulsefiles.h).
    bool openText(const QByteArray& text, const QString& name, QString* error,
                  const QString& folder = QString());
    /// Writes the case atomically (document/filesafety.h), keeping the file it replaces as
    /// NAME.trajecta.json~; on failure the file on disk is untouched and `error` says why.
    /// Into another folder, the pulse tables the case names go with it.
    bool save(const QString& path, QString* error);
    bool revert(QString* error);
    /// True when filePath() was changed on disk by someone else since it was opened or last
    /// saved: ask before overwriting it.
    bool changedOnDisk() const;
    /// The stamp of filePath() when it was opened or last saved (kept by the autosave).
    const DiskStamp& diskStampAtLoad() const { return m_diskStamp; }
    /// Puts recovered work in place (document/autosave.h): the case text, the file it
    /// belongs to (empty for an untitled case), the folder its pulse tables are read from
    /// (empty: the folder of `path`), that file's stamp when it was opened, and whether it had
    /// unsaved changes.
    bool restoreRecovered(const QByteArray& caseText, const QString& path, const QString& folder,
                          const DiskStamp& stamp, bool modified, QString* error);

    // The core's analysis of the case as it is now: the full analysis when one was run
    // since the last edit (and not cancelled), else the forward stage of the last edit.
    const core::PedestrianAnalysis& analysis() const;
    /// The forward stage, run after every edit.
    const core::PedestrianAnalysis& forwardAnalysis() const { return m_forward; }
    /// True when analysis() is a full analysis of the current case.
    bool hasFullAnalysis() const
    {
        return m_full && m_fullRevision == m_revision && !m_full->cancelled;
    }
    /// The last full analysis that finished (of this case or of an earlier state of it:
    /// see hasFullAnalysis()), or nullptr.
    const core::PedestrianAnalysis* lastFullAnalysis() const { return m_full ? &*m_full : nullptr; }
    /// Every finding of analysis(), in the order of the `run` output.
    const core::Diagnostics& diagnostics() const { return analysis().diagnostics; }
    /// diagnostics()[i] in the GUI's words and the display units.
    const QStringList& diagnosticTexts() const { return m_texts; }
    /// The worded diagnostics of one severity.
    QStringList diagnosticTexts(core::Severity s) const;

    // Thin views of analysis() for the panels and views.
    /// The inputs the forward outputs use (SI, defaults, fixed values and found values
    /// applied); where the analysis has none (an input missing), the case's values.
    const core::PedestrianInputs& inputs() const;
    /// The forward outputs; all zero when !isValid().
    const core::PedestrianOutputs& outputs() const;
    bool isValid() const { return analysis().outputs.has_value(); }
    /// The input the first error is located at ("" for the whole case or when there is no
    /// error), and that error in words.
    QString errorField() const;
    QString errorMessage() const;
    /// The Warning diagnostics in words: inputs outside the validated ranges, assumptions
    /// the evidence breaks, lower bounds.
    QStringList warnings() const { return diagnosticTexts(core::Severity::Warning); }
    /// The Note diagnostics in words (method notes).
    QStringList notes() const { return diagnosticTexts(core::Severity::Note); }
    /// The Error diagnostics in words.
    QStringList errors() const { return diagnosticTexts(core::Severity::Error); }
    /// How often the forward stage was evaluated (for tests and the benchmark).
    quint64 evaluationCount() const { return m_evaluations; }
    /// Increases with every change of the case (edit, undo, open).
    quint64 revision() const { return m_revision; }

    // The full analysis (fit, solve, Type I, impact point, skid, uncertainty) of the
    // current case, on a worker thread: what `trajecta-cli run` computes.
    /// False when one is already running.
    bool startFullAnalysis();
    void cancelFullAnalysis();
    bool isAnalysing() const;

    /// The unit system the case is shown in: a view of the same SI values.
    core::UnitSystem unitSystem() const { return m_case.units; }
    void setUnitSystem(core::UnitSystem system);
    /// Words the findings again in the language now installed (after QEvent::LanguageChange);
    /// the values stay, so no signal is sent.
    void retranslate();

    core::ImpactType impactType() const { return pedestrian().impact; }
    /// The input as written in the case, or nullopt when absent (a2, g take defaults).
    std::optional<core::UncertainQuantity> input(const std::string& name) const;
    /// The value the model uses for an input (defaults applied), SI.
    double inputSI(const std::string& name) const;
    std::optional<core::UncertainQuantity> measured(const std::string& name) const;

    // Edits: each is one undo step. Between beginInteractiveEdit() and
    // endInteractiveEdit() (a slider drag) the edits of one field merge into one step.
    void beginInteractiveEdit();
    void endInteractiveEdit();
    void setInputValue(const std::string& name, double si);
    void setInput(const std::string& name, const core::UncertainQuantity& q);
    void setMeasured(const std::string& name, const std::optional<core::UncertainQuantity>& q);
    void setImpactType(core::ImpactType type);
    void setFitSpec(const std::optional<core::PedestrianFitSpec>& fit);
    void setSolveSpec(const std::optional<core::PedestrianSolveSpec>& solve);
    void setImpactPointSpec(const std::optional<core::PedestrianImpactPointSpec>& spec);
    /// Several inputs at once (fitted or solved values) as one step named `text`.
    void setInputValues(const std::map<std::string, double>& si, const QString& text);

    /// The case's own details, printed at the head of the report.
    struct Details {
        QString title, investigator, agency, date, notes;
        bool operator==(const Details&) const = default;
    };
    Details details() const;
    /// Sets the details as one undo step (none when nothing changes).
    void setDetails(const Details& details);
    /// Used by the details' undo command.
    void restoreDetails(const Details& details);

    /// Used by the undo commands: puts `pc` in place and announces the change.
    void restorePedestrian(const core::PedestrianCase& pc, Change change, const QString& name);

    // The EDR section (docs/edr-offaxis.md). After every EDR edit the document runs the best
    // estimates of the same analysis `trajecta-cli run` runs (core::analyseEdr without the
    // Monte Carlo), so that the EDR workspace shows the core's numbers and diagnostics.
    bool hasEdr() const { return m_case.edr.has_value(); }
    /// The EDR section, or nullptr.
    const core::EdrCase* edr() const { return m_case.edr ? &*m_case.edr : nullptr; }
    /// The best-estimate EDR analysis of the case as it is (empty without an EDR section).
    const core::EdrAnalysis& edrAnalysis() const { return m_edrAnalysis; }
    /// edrAnalysis().allDiagnostics() in the GUI's words and the display units.
    const QStringList& edrDiagnosticTexts() const { return m_edrTexts; }
    /// Replaces the EDR section as one undo step named `text`; between
    /// beginInteractiveEdit() and endInteractiveEdit() (a drag) the edits merge into one.
    void setEdr(const core::EdrCase& after, const QString& text);
    /// Starts a new, untitled case holding only an EDR section (two vehicles, one recorder).
    void newEdrCase();
    /// Used by the undo commands: puts `edr` in place and announces the change.
    void restoreEdr(const std::optional<core::EdrCase>& edr);

signals:
    void caseReset();
    void inputChanged(const QString& name);
    void measuredChanged(const QString& name);
    void impactTypeChanged();
    void fitSpecChanged();
    void solveSpecChanged();
    void impactPointSpecChanged();
    void unitSystemChanged();
    void detailsChanged();
    /// analysis() changed: outputs, validity and warnings were recomputed (after an edit,
    /// or when a full analysis of the current case arrived).
    void evaluated();
    void fullAnalysisStarted();
    void fullAnalysisProgress(double fraction);
    /// A full analysis finished; lastFullAnalysis() holds it. `current`: of the case as it
    /// is now and not cancelled (it is then analysis()).
    void fullAnalysisFinished(bool current);
    void filePathChanged();
    void modifiedChanged(bool modified);
    /// The EDR section changed (edit, undo): edrAnalysis() was recomputed.
    void edrChanged();

private:
    void reset(core::Case c, const QString& path);
    void push(core::PedestrianCase after, Change change, const std::string& name,
              const QString& text, bool mergeable);
    void evaluate();
    void evaluateEdr();
    void wordDiagnostics();
    void fullAnalysisArrived(const core::PedestrianAnalysis& analysis, quint64 revision);
    core::Quantity newQuantity(const std::string& name, double si) const;

    core::Case m_case;
    QString m_path;
    DiskStamp m_diskStamp; ///< of m_path when it was opened or last saved
    QUndoStack* m_undo;
    AnalysisRunner* m_runner;
    int m_mergeKey = 0;
    int m_nextMergeKey = 1;
    core::PedestrianAnalysis m_forward;
    std::optional<core::PedestrianAnalysis> m_full;
    quint64 m_fullRevision = 0;
    quint64 m_revision = 0;
    core::PedestrianInputs m_caseInputs; ///< inputs() when the analysis has none
    QStringList m_texts;
    quint64 m_evaluations = 0;
    core::UnitSystem m_savedUnits = core::UnitSystem::Imperial; ///< as the file has it
    core::EdrAnalysis m_edrAnalysis;
    QStringList m_edrTexts;
    bool m_student = false;
    std::vector<std::string> m_hidden; ///< student mode's hidden inputs, fixed at open
};

} // namespace trajecta::ui
