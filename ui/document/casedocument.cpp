// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/casedocument.h"

#include "document/analysisrunner.h"
#include "document/diagnostictext.h"
#include "document/edreditcommand.h"
#include "document/pedestrianeditcommand.h"
#include "document/pulsefiles.h"
#include "document/unitformat.h"
#include "exercise/exercise.h"

#include <QFile>
#include <QFileInfo>

#include <cmath>

namespace trajecta::ui {

namespace {

QString symbolOf(const std::string& name)
{
    if (const auto* i = core::findPedestrianInput(name))
        return QString::fromLatin1(i->symbol);
    if (const auto* o = core::findPedestrianOutput(name))
        return QString::fromLatin1(o->symbol);
    return QString::fromStdString(name);
}

core::Dimension dimensionOf(const std::string& name)
{
    if (const auto* i = core::findPedestrianInput(name))
        return i->dimension;
    if (const auto* o = core::findPedestrianOutput(name))
        return o->dimension;
    return core::Dimension::None;
}

/// The case's own values, for inputs() when the analysis has no inputs (a required input
/// is missing, or one is left to a fit or solve that has not run): what the panels show.
core::PedestrianInputs caseValues(const core::PedestrianCase& pc)
{
    try {
        return pc.modelInputs();
    } catch (const std::exception&) {
        // A missing input: the values that are there, the rest at zero.
    }
    core::PedestrianInputs in;
    for (const core::PedestrianInputRule& r : core::pedestrianInputRules())
        if (const auto it = pc.inputs.find(r.name); it != pc.inputs.end())
            in.*r.member = it->second.si();
    return core::applyImpactType(in, pc.impact);
}

core::UncertainQuantity exact(const char* text, core::Dimension d)
{
    core::UncertainQuantity q;
    q.value = core::Quantity::fromText(text, d);
    q.value.jsonNumber = d == core::Dimension::None;
    return q;
}

} // namespace

CaseDocument::CaseDocument(QObject* parent)
    : QObject(parent), m_undo(new QUndoStack(this)), m_runner(new AnalysisRunner(this))
{
    connect(m_undo, &QUndoStack::cleanChanged, this,
            [this] { emit modifiedChanged(isModified()); });
    connect(m_runner, &AnalysisRunner::started, this, &CaseDocument::fullAnalysisStarted);
    connect(m_runner, &AnalysisRunner::progress, this, &CaseDocument::fullAnalysisProgress);
    connect(m_runner, &AnalysisRunner::finished, this, &CaseDocument::fullAnalysisArrived);
    newCase();
}

CaseDocument::~CaseDocument() = default;

QString CaseDocument::displayName() const
{
    if (!m_path.isEmpty())
        return QFileInfo(m_path).fileName();
    if (!m_case.title.empty())
        return QString::fromStdString(m_case.title);
    return tr("Untitled");
}

void CaseDocument::newCase()
{
    // A new case starts from round values inside the ranges of the validation tests, so
    // that it computes at once and every field shows what kind of value it expects.
    using D = core::Dimension;
    core::Case c;
    c.title = tr("Untitled case").toStdString();
    c.units = m_case.units;
    core::PedestrianCase pc;
    pc.impact = core::ImpactType::Wrap;
    pc.inputs = {{"vc0", exact("50 ft/s", D::Speed)}, {"a0", exact("0.7", D::None)},
                 {"a2", exact("0.7", D::None)},       {"s0", exact("7 ft", D::Length)},
                 {"s1", exact("0 ft", D::Length)},    {"xL", exact("5 ft", D::Length)},
                 {"h", exact("3.5 ft", D::Length)},   {"theta", exact("15 deg", D::Angle)},
                 {"alpha", exact("1", D::None)},      {"mu", exact("0.7", D::None)},
                 {"fp", exact("0.55", D::None)},      {"phi", exact("0 deg", D::Angle)},
                 {"m", exact("90 slug", D::Mass)},    {"mp", exact("5 slug", D::Mass)}};
    c.pedestrian = std::move(pc);
    reset(std::move(c), QString());
}

bool CaseDocument::open(const QString& path, QString* error)
{
    try {
        core::Case c = core::readCaseOrExerciseFile(path.toStdString());
        if (!c.pedestrian && !c.edr) {
            if (error)
                *error = tr("%1 holds neither a pedestrian nor an EDR analysis.").arg(path);
            return false;
        }
        reset(std::move(c), QFileInfo(path).absoluteFilePath());
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

bool CaseDocument::openText(const QByteArray& text, const QString& name, QString* error,
                            const QString& folder)
{
    try {
        core::Case c =
            core::readCaseOrExercise(text.toStdString(), name.toStdString(), folder.toStdString());
        if (!c.pedestrian && !c.edr) {
            if (error)
                *error = tr("%1 holds neither a pedestrian nor an EDR analysis.").arg(name);
            return false;
        }
        reset(std::move(c), QString());
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

bool CaseDocument::save(const QString& path, QString* error)
{
    QByteArray text;
    try {
        text = QByteArray::fromStdString(core::writeCase(m_case));
    } catch (const std::exception& e) {
        if (error)
            *error = tr("Could not save %1: %2").arg(path, QString::fromStdString(e.what()));
        return false;
    }
    // The previous version first, then the new one, each replaced only once complete: a
    // failure at any point leaves the case file as it was.
    const QString abs = QFileInfo(path).absoluteFilePath();
    if (!carryPulseFiles(m_case, QFileInfo(abs).absolutePath(), error) || !keepBackup(abs, error) ||
        !writeFileAtomically(abs, text, error))
        return false;
    m_diskStamp = diskStamp(abs, text);
    if (abs != m_path) {
        m_path = abs;
        m_case.baseDir = QFileInfo(abs).absolutePath().toStdString();
        emit filePathChanged();
    }
    const bool unitsChanged = m_savedUnits != m_case.units;
    m_savedUnits = m_case.units;
    m_undo->setClean();
    if (unitsChanged)
        emit modifiedChanged(isModified());
    return true;
}

bool CaseDocument::changedOnDisk() const
{
    return !m_path.isEmpty() && changedSince(m_path, m_diskStamp);
}

bool CaseDocument::restoreRecovered(const QByteArray& caseText, const QString& path,
                                    const QString& folder, const DiskStamp& stamp, bool modified,
                                    QString* error)
{
    try {
        const QFileInfo info(path);
        const std::string name =
            path.isEmpty() ? tr("recovered case").toStdString() : info.fileName().toStdString();
        const std::filesystem::path base =
            !folder.isEmpty() ? std::filesystem::path(folder.toStdString())
            : path.isEmpty()  ? std::filesystem::path()
                              : std::filesystem::path(info.absolutePath().toStdString());
        reset(core::readCaseOrExercise(caseText.toStdString(), name, base), path);
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    // The stamp of the file as the recovered work knew it, so that a change on disk since
    // then is still noticed before it is overwritten.
    m_diskStamp = stamp;
    if (modified) {
        m_undo->resetClean();
        emit modifiedChanged(true);
    }
    return true;
}

bool CaseDocument::revert(QString* error)
{
    if (m_path.isEmpty())
        return false;
    return open(m_path, error);
}

void CaseDocument::reset(core::Case c, const QString& path)
{
    m_case = std::move(c);
    m_path = path;
    m_diskStamp = path.isEmpty() ? DiskStamp() : diskStamp(path);
    // A full analysis of the previous case is of no use for this one.
    m_runner->cancel();
    m_full.reset();
    m_undo->clear();
    m_undo->setClean();
    m_savedUnits = m_case.units;
    // Fixed at open: a value the student's fit finds and applies stays hidden in the panels.
    m_student = core::isStudentCase(m_case);
    m_hidden = core::studentHiddenInputs(m_case);
    evaluate();
    evaluateEdr();
    // A case that leaves inputs to its fit or solve has forward outputs only after them: run
    // them at once, as `trajecta-cli run` would; not in student mode, where they would find
    // the answers the student is to find.
    if (m_case.pedestrian && !m_student && !m_forward.outputs &&
        !core::hasError(m_forward.diagnostics) &&
        (m_case.pedestrian->fit || m_case.pedestrian->solve))
        startFullAnalysis();
    emit filePathChanged();
    emit caseReset();
    emit evaluated();
    emit modifiedChanged(false);
}

void CaseDocument::setUnitSystem(core::UnitSystem system)
{
    // A view of the same values: no undo step, the values stay as they are.
    if (system == m_case.units)
        return;
    const bool wasModified = isModified();
    m_case.units = system;
    wordDiagnostics();
    evaluateEdr();
    emit unitSystemChanged();
    // The file records the unit system: a switch is a change to save (no undo step).
    if (isModified() != wasModified)
        emit modifiedChanged(isModified());
}

const core::PedestrianAnalysis& CaseDocument::analysis() const
{
    return hasFullAnalysis() ? *m_full : m_forward;
}

QStringList CaseDocument::diagnosticTexts(core::Severity s) const
{
    QStringList out;
    const core::Diagnostics& d = diagnostics();
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i].severity == s)
            out << m_texts.value(static_cast<qsizetype>(i));
    return out;
}

const core::PedestrianInputs& CaseDocument::inputs() const
{
    const core::PedestrianAnalysis& a = analysis();
    return a.inputs ? *a.inputs : m_caseInputs;
}

const core::PedestrianOutputs& CaseDocument::outputs() const
{
    static const core::PedestrianOutputs none{};
    const core::PedestrianAnalysis& a = analysis();
    return a.outputs ? *a.outputs : none;
}

QString CaseDocument::errorField() const
{
    for (const core::Diagnostic& d : diagnostics())
        if (d.severity == core::Severity::Error)
            return diagnosticInput(d);
    return {};
}

QString CaseDocument::errorMessage() const
{
    const core::Diagnostics& d = diagnostics();
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i].severity == core::Severity::Error)
            return m_texts.value(static_cast<qsizetype>(i));
    if (!isValid())
        // Nothing is wrong: the inputs the case leaves to its fit or solve have no value
        // before the full analysis has run.
        return tr("the case leaves inputs to its fit or solve: run the fit or the solve for "
                  "the forward outputs");
    return {};
}

std::optional<core::UncertainQuantity> CaseDocument::input(const std::string& name) const
{
    const auto it = pedestrian().inputs.find(name);
    if (it == pedestrian().inputs.end())
        return std::nullopt;
    return it->second;
}

double CaseDocument::inputSI(const std::string& name) const
{
    if (const auto* i = core::findPedestrianInputRule(name))
        return inputs().*(i->member);
    return 0.0;
}

std::optional<core::UncertainQuantity> CaseDocument::measured(const std::string& name) const
{
    const auto it = pedestrian().measured.find(name);
    if (it == pedestrian().measured.end())
        return std::nullopt;
    return it->second;
}

void CaseDocument::beginInteractiveEdit()
{
    m_mergeKey = m_nextMergeKey++;
}

void CaseDocument::endInteractiveEdit()
{
    m_mergeKey = 0;
}

core::Quantity CaseDocument::newQuantity(const std::string& name, double si) const
{
    const core::Dimension d = dimensionOf(name);
    core::Quantity q = core::Quantity::fromSI(si, d, unitLabel(d, m_case.units).toStdString());
    q.jsonNumber = d == core::Dimension::None;
    return q;
}

void CaseDocument::setInputValue(const std::string& name, double si)
{
    core::PedestrianCase after = pedestrian();
    auto it = after.inputs.find(name);
    if (it == after.inputs.end()) {
        if (inputSI(name) == si)
            return;
        core::UncertainQuantity q;
        q.value = newQuantity(name, si);
        after.inputs.emplace(name, q);
    } else {
        if (it->second.value.si == si)
            return;
        it->second.value.setSI(si);
    }
    push(std::move(after), Change::Input, name, tr("Change %1").arg(symbolOf(name)), true);
}

void CaseDocument::setInput(const std::string& name, const core::UncertainQuantity& q)
{
    core::PedestrianCase after = pedestrian();
    after.inputs[name] = q;
    push(std::move(after), Change::Input, name, tr("Change uncertainty of %1").arg(symbolOf(name)),
         false);
}

void CaseDocument::setMeasured(const std::string& name,
                               const std::optional<core::UncertainQuantity>& q)
{
    core::PedestrianCase after = pedestrian();
    if (q)
        after.measured[name] = *q;
    else if (!after.measured.erase(name))
        return;
    push(std::move(after), Change::Measured, name,
         q ? tr("Change measured %1").arg(symbolOf(name))
           : tr("Remove measured %1").arg(symbolOf(name)),
         q.has_value());
}

void CaseDocument::setImpactType(core::ImpactType type)
{
    if (type == impactType())
        return;
    core::PedestrianCase after = pedestrian();
    after.impact = type;
    push(std::move(after), Change::Impact, {}, tr("Change impact type"), false);
}

void CaseDocument::setFitSpec(const std::optional<core::PedestrianFitSpec>& fit)
{
    core::PedestrianCase after = pedestrian();
    after.fit = fit;
    push(std::move(after), Change::Fit, {}, tr("Change fit settings"), true);
}

void CaseDocument::setSolveSpec(const std::optional<core::PedestrianSolveSpec>& solve)
{
    core::PedestrianCase after = pedestrian();
    after.solve = solve;
    push(std::move(after), Change::Solve, {}, tr("Change solve settings"), true);
}

void CaseDocument::setImpactPointSpec(const std::optional<core::PedestrianImpactPointSpec>& spec)
{
    core::PedestrianCase after = pedestrian();
    after.impactPoint = spec;
    push(std::move(after), Change::ImpactPoint, {}, tr("Change point-of-impact settings"), true);
}

void CaseDocument::setInputValues(const std::map<std::string, double>& si, const QString& text)
{
    core::PedestrianCase after = pedestrian();
    bool changed = false;
    for (const auto& [name, value] : si) {
        auto it = after.inputs.find(name);
        if (it == after.inputs.end()) {
            core::UncertainQuantity q;
            q.value = newQuantity(name, value);
            after.inputs.emplace(name, q);
            changed = true;
        } else if (it->second.value.si != value) {
            it->second.value.setSI(value);
            changed = true;
        }
    }
    if (changed)
        push(std::move(after), Change::Many, {}, text, false);
}

void CaseDocument::push(core::PedestrianCase after, Change change, const std::string& name,
                        const QString& text, bool mergeable)
{
    m_undo->push(new PedestrianEditCommand(this, pedestrian(), std::move(after), change,
                                           QString::fromStdString(name), mergeable ? m_mergeKey : 0,
                                           text));
}

void CaseDocument::restorePedestrian(const core::PedestrianCase& pc, Change change,
                                     const QString& name)
{
    m_case.pedestrian = pc;
    evaluate();
    switch (change) {
    case Change::Input:
        emit inputChanged(name);
        break;
    case Change::Measured:
        emit measuredChanged(name);
        break;
    case Change::Impact:
        emit impactTypeChanged();
        break;
    case Change::Fit:
        emit fitSpecChanged();
        break;
    case Change::Solve:
        emit solveSpecChanged();
        break;
    case Change::ImpactPoint:
        emit impactPointSpecChanged();
        break;
    case Change::Many:
        emit caseReset();
        break;
    }
    emit evaluated();
}

void CaseDocument::evaluate()
{
    // The forward stage of the analysis `trajecta-cli run` runs: the same inputs, outputs and
    // checks, so that the GUI, the command line and the report say the same.
    ++m_evaluations;
    ++m_revision;
    if (!m_case.pedestrian) {
        // An EDR-only case: nothing for the pedestrian workspace to show.
        m_forward = {};
        m_caseInputs = {};
        m_texts.clear();
        return;
    }
    core::AnalysisOptions options;
    options.stages = core::AnalysisStages::Forward;
    m_forward = core::analysePedestrian(pedestrian(), options);
    if (!m_forward.inputs)
        m_caseInputs = caseValues(pedestrian());
    wordDiagnostics();
}

void CaseDocument::retranslate()
{
    wordDiagnostics();
    m_edrTexts.clear();
    if (m_case.edr)
        for (const core::Diagnostic& d : m_edrAnalysis.allDiagnostics())
            m_edrTexts << diagnosticMessage(d, m_case.units);
}

void CaseDocument::wordDiagnostics()
{
    m_texts.clear();
    for (const core::Diagnostic& d : diagnostics())
        m_texts << diagnosticMessage(d, m_case.units);
}

bool CaseDocument::startFullAnalysis()
{
    return m_runner->start(pedestrian(), m_revision);
}

void CaseDocument::cancelFullAnalysis()
{
    m_runner->cancel();
}

bool CaseDocument::isAnalysing() const
{
    return m_runner->isRunning();
}

void CaseDocument::fullAnalysisArrived(const core::PedestrianAnalysis& analysis, quint64 revision)
{
    const bool wasFull = hasFullAnalysis();
    m_full = analysis;
    m_fullRevision = revision;
    const bool current = hasFullAnalysis();
    if (current || wasFull) {
        wordDiagnostics();
        emit evaluated();
    }
    emit fullAnalysisFinished(current);
}

} // namespace trajecta::ui

// ---- The EDR section ---------------------------------------------------------------------

namespace trajecta::ui {

const core::PedestrianCase& CaseDocument::pedestrian() const
{
    static const core::PedestrianCase none{};
    return m_case.pedestrian ? *m_case.pedestrian : none;
}

void CaseDocument::newEdrCase()
{
    // Round values of a mid-size car struck on its right side behind the axle, inside every
    // physical limit, so that the new case computes at once and shows what each field expects.
    static const char* const kNewEdrCase = R"({
  "trajecta": 1,
  "edr": {
    "vehicles": {
      "1": {"name": "Vehicle 1", "weight": "3000 lb", "length": "190 in", "width": "70 in",
            "wheelbase": "107 in", "impulse_centroid": ["-6 ft", "1.5 ft"]},
      "2": {"name": "Vehicle 2", "weight": "3500 lb", "length": "200 in", "width": "73 in",
            "wheelbase": "112 in", "impulse_centroid": ["7 ft", "0 ft"], "heading": "-90 deg"}
    },
    "restitution": 0.1,
    "recorders": [
      {"name": "EDR 1", "vehicle": "1", "position": ["-0.5 ft", "0 ft"],
       "dv": ["2 mph", "-6 mph"]}
    ]
  }
})";
    core::Case c = core::readCase(kNewEdrCase, "new EDR case");
    c.title = tr("Untitled EDR case").toStdString();
    c.units = m_case.units;
    reset(std::move(c), QString());
}

void CaseDocument::setEdr(const core::EdrCase& after, const QString& text)
{
    if (!m_case.edr)
        return;
    m_undo->push(new EdrEditCommand(this, m_case.edr, after, m_mergeKey, text));
}

void CaseDocument::restoreEdr(const std::optional<core::EdrCase>& edr)
{
    m_case.edr = edr;
    evaluateEdr();
    emit edrChanged();
}

void CaseDocument::evaluateEdr()
{
    // The best estimates and every diagnostic of `trajecta-cli run`'s EDR analysis; the
    // Monte Carlo runs on request (the EDR workspace's Monte Carlo panel).
    m_edrTexts.clear();
    if (!m_case.edr) {
        m_edrAnalysis = {};
        return;
    }
    core::EdrAnalysisOptions options;
    options.monteCarlo = false;
    m_edrAnalysis = core::analyseEdr(*m_case.edr, options);
    for (const core::Diagnostic& d : m_edrAnalysis.allDiagnostics())
        m_edrTexts << diagnosticMessage(d, m_case.units);
}

namespace {
/// One edit of the case details: before and after.
class DetailsCommand : public QUndoCommand {
public:
    DetailsCommand(CaseDocument* doc, CaseDocument::Details before, CaseDocument::Details after)
        : QUndoCommand(CaseDocument::tr("Edit case details")), m_doc(doc),
          m_before(std::move(before)), m_after(std::move(after))
    {
    }
    void undo() override { m_doc->restoreDetails(m_before); }
    void redo() override { m_doc->restoreDetails(m_after); }

private:
    CaseDocument* m_doc;
    CaseDocument::Details m_before, m_after;
};
} // namespace

CaseDocument::Details CaseDocument::details() const
{
    return {QString::fromStdString(m_case.title), QString::fromStdString(m_case.investigator),
            QString::fromStdString(m_case.agency), QString::fromStdString(m_case.date),
            QString::fromStdString(m_case.notes)};
}

void CaseDocument::setDetails(const Details& details)
{
    if (details == this->details())
        return;
    m_undo->push(new DetailsCommand(this, this->details(), details));
}

void CaseDocument::restoreDetails(const Details& details)
{
    m_case.title = details.title.toStdString();
    m_case.investigator = details.investigator.toStdString();
    m_case.agency = details.agency.toStdString();
    m_case.date = details.date.toStdString();
    m_case.notes = details.notes.toStdString();
    // The analysis does not read the details: it stays the analysis of the case.
    emit detailsChanged();
}

} // namespace trajecta::ui
