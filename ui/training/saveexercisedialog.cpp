// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "training/saveexercisedialog.h"

#include "document/casedocument.h"
#include "document/diagnostictext.h"
#include "document/filesafety.h"
#include "document/pulsefiles.h"
#include "pedestrian/typeone.h"
#include "training/traininggallery.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <set>

namespace trajecta::ui {

namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

/// The units of a dimension the parser knows, each symbol once; "" for a plain number.
QStringList unitsOf(core::Dimension d)
{
    QStringList units;
    if (d == core::Dimension::None)
        return {QString()};
    for (const core::UnitInfo& u : core::knownUnits())
        if (u.dimension == d && u.toSI > 0.0 && !u.symbol.empty() && !units.contains(qs(u.symbol)))
            units << qs(u.symbol);
    return units;
}

void fillUnitCombo(QComboBox* box, const QStringList& units, const QString& preferred)
{
    const QString keep = box->currentData().toString();
    box->clear();
    for (const QString& u : units)
        box->addItem(u.isEmpty() ? SaveExerciseDialog::tr("(plain number)") : u, u);
    int at = box->findData(units.contains(keep) && !keep.isEmpty() ? keep : preferred);
    box->setCurrentIndex(at < 0 ? 0 : at);
}

/// A quantity as the file writes it: the number in `unit` ("2 mph", "0.05").
core::Quantity quantityOf(double value, const QString& unit, core::Dimension d)
{
    const QString text = QString::number(value, 'g', 12) + (unit.isEmpty() ? "" : " " + unit);
    return core::Quantity::fromText(text.toStdString(), d);
}

QStringList lines(const QPlainTextEdit* edit)
{
    QStringList out;
    for (const QString& l : edit->toPlainText().split('\n'))
        if (!l.trimmed().isEmpty())
            out << l.trimmed();
    return out;
}

} // namespace

// ---- one task -----------------------------------------------------------------------------

ExerciseTaskEditor::ExerciseTaskEditor(const core::Case& c, const QString& id, QWidget* parent)
    : QWidget(parent), m_case(c)
{
    auto* form = new QFormLayout(this);
    m_id = new QLineEdit(id);
    m_id->setObjectName("taskId");
    connect(m_id, &QLineEdit::textChanged, this, &ExerciseTaskEditor::idChanged);
    form->addRow(tr("Task id:"), m_id);
    m_question = new QPlainTextEdit;
    m_question->setObjectName("taskQuestion");
    m_question->setPlaceholderText(tr("The question as the student reads it"));
    m_question->setMaximumHeight(64);
    form->addRow(tr("Question:"), m_question);

    m_kind = new QComboBox;
    m_kind->setObjectName("taskKind");
    if (c.pedestrian) {
        m_kind->addItem(tr("Input (the fit's or solve's value)"), "input");
        m_kind->addItem(tr("Pedestrian output"), "output");
        m_kind->addItem(tr("Type I speed"), "type_one");
        if (c.pedestrian->skid)
            m_kind->addItem(tr("Speed at the start of the skid"), "skid");
        m_kind->addItem(tr("Uncertainty percentile"), "uncertainty");
    }
    if (c.edr && !c.edr->recorders.empty())
        m_kind->addItem(tr("EDR recorder result"), "edr");
    m_name = new QComboBox;
    m_name->setObjectName("taskName");
    m_recorder = new QComboBox;
    m_recorder->setObjectName("taskRecorder");
    if (c.edr)
        for (const auto& rec : c.edr->recorders)
            m_recorder->addItem(qs(rec.recorder.name), qs(rec.recorder.name));
    m_percentile = new QComboBox;
    m_percentile->setObjectName("taskPercentile");
    m_percentile->addItem(tr("best estimate"), QString());
    for (const char* p : {"p05", "p50", "p95"})
        m_percentile->addItem(QString::fromLatin1(p), QString::fromLatin1(p));
    // Long item texts (input labels, German) must not widen the dialog past the screen.
    for (QComboBox* box : {m_kind, m_name, m_recorder}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(12);
    }
    auto* askRow = new QHBoxLayout;
    askRow->addWidget(m_kind);
    askRow->addWidget(m_name, 1);
    form->addRow(tr("Quantity asked:"), askRow);
    auto* edrRow = new QHBoxLayout;
    edrRow->addWidget(m_recorder, 1);
    edrRow->addWidget(m_percentile);
    auto* edrLabel = new QLabel(tr("Recorder:"));
    form->addRow(edrLabel, edrRow);

    m_unit = new QComboBox;
    m_unit->setObjectName("taskUnit");
    form->addRow(tr("Answer unit:"), m_unit);

    m_tolMode = new QComboBox;
    m_tolMode->setObjectName("toleranceMode");
    m_tolMode->addItem(tr("relative (%)"), "relative");
    m_tolMode->addItem(tr("absolute"), "absolute");
    m_tolValue = new QDoubleSpinBox;
    m_tolValue->setObjectName("toleranceValue");
    m_tolValue->setDecimals(3);
    m_tolValue->setRange(0.0, 1e6);
    m_tolValue->setValue(5.0);
    m_tolUnit = new QComboBox;
    m_tolUnit->setObjectName("toleranceUnit");
    auto* tolRow = new QHBoxLayout;
    tolRow->addWidget(m_tolMode);
    tolRow->addWidget(m_tolValue, 1);
    tolRow->addWidget(m_tolUnit);
    form->addRow(tr("Tolerance:"), tolRow);

    m_hints = new QPlainTextEdit;
    m_hints->setObjectName("taskHints");
    m_hints->setPlaceholderText(tr("One hint a line, shown one at a time"));
    m_hints->setMaximumHeight(64);
    form->addRow(tr("Hints:"), m_hints);
    m_explanation = new QPlainTextEdit;
    m_explanation->setObjectName("taskExplanation");
    m_explanation->setPlaceholderText(
        tr("Shown after the answer: why it is what it is, and why it differs from the truth"));
    m_explanation->setMaximumHeight(64);
    form->addRow(tr("Explanation:"), m_explanation);

    m_truth = new QGroupBox(tr("Measured truth"));
    m_truth->setObjectName("taskTruth");
    m_truth->setCheckable(true);
    m_truth->setChecked(false);
    auto* truthForm = new QFormLayout(m_truth);
    m_truthValue = new QDoubleSpinBox;
    m_truthValue->setObjectName("truthValue");
    m_truthValue->setDecimals(4);
    m_truthValue->setRange(-1e9, 1e9);
    m_truthUnit = new QComboBox;
    m_truthUnit->setObjectName("truthUnit");
    auto* truthRow = new QHBoxLayout;
    truthRow->addWidget(m_truthValue, 1);
    truthRow->addWidget(m_truthUnit);
    truthForm->addRow(tr("Value:"), truthRow);
    m_truthSource = new QLineEdit;
    m_truthSource->setObjectName("truthSource");
    m_truthSource->setPlaceholderText(tr("Where it was measured and published"));
    truthForm->addRow(tr("Source:"), m_truthSource);
    form->addRow(m_truth);

    connect(m_kind, &QComboBox::currentIndexChanged, this, [this, edrLabel] {
        const bool edr = m_kind->currentData().toString() == "edr";
        edrLabel->setVisible(edr);
        m_recorder->setVisible(edr);
        m_percentile->setVisible(edr);
        fillNames();
    });
    connect(m_name, &QComboBox::currentIndexChanged, this, &ExerciseTaskEditor::fillUnits);
    connect(m_tolMode, &QComboBox::currentIndexChanged, this, &ExerciseTaskEditor::updateTolerance);
    const bool edr = m_kind->currentData().toString() == "edr";
    edrLabel->setVisible(edr);
    m_recorder->setVisible(edr);
    m_percentile->setVisible(edr);
    fillNames();
    updateTolerance();
}

void ExerciseTaskEditor::fillNames()
{
    const QString kind = m_kind->currentData().toString();
    const QSignalBlocker block(m_name);
    m_name->clear();
    if (kind == "input") {
        for (const auto& i : core::pedestrianInputInfo())
            m_name->addItem(
                QStringLiteral("%1 - %2").arg(QString::fromLatin1(i.name),
                                              QCoreApplication::translate("Quantity", i.label)),
                QString::fromLatin1(i.name));
        // The solve's unknown first: the usual question.
        if (m_case.pedestrian && m_case.pedestrian->solve)
            m_name->setCurrentIndex(
                std::max(0, m_name->findData(qs(m_case.pedestrian->solve->unknown))));
    } else if (kind == "output") {
        for (const auto& o : core::pedestrianOutputInfo())
            if (!(o.vehicle && m_case.pedestrian &&
                  m_case.pedestrian->impact == core::ImpactType::RiderVault))
                m_name->addItem(
                    QStringLiteral("%1 - %2").arg(QString::fromLatin1(o.name),
                                                  QCoreApplication::translate("Quantity", o.label)),
                    QString::fromLatin1(o.name));
    } else if (kind == "type_one") {
        for (core::TypeOneFormula f : core::typeOneFormulas())
            m_name->addItem(qs(core::typeOneLabel(f)), qs(core::typeOneKey(f)));
    } else if (kind == "skid") {
        m_name->addItem(tr("speed"), "speed");
    } else if (kind == "uncertainty") {
        for (const char* p : {"p05", "p50", "p95"})
            m_name->addItem(QString::fromLatin1(p), QString::fromLatin1(p));
    } else if (kind == "edr") {
        m_name->addItem(tr("CG delta-V, x (dv_cg_x)"), "dv_cg_x");
        m_name->addItem(tr("CG delta-V, y (dv_cg_y)"), "dv_cg_y");
        m_name->addItem(tr("CG delta-V magnitude (dv_cg)"), "dv_cg");
        m_name->addItem(tr("PDOF (pdof)"), "pdof");
        m_name->addItem(tr("closing speed (closing_speed)"), "closing_speed");
        m_name->addItem(tr("end of the pulse (pulse_end)"), "pulse_end");
    }
    fillUnits();
}

core::ExerciseAsk ExerciseTaskEditor::ask() const
{
    core::ExerciseAsk a;
    const QString kind = m_kind->currentData().toString();
    using K = core::ExerciseAsk::Kind;
    a.kind = kind == "output"        ? K::Output
             : kind == "type_one"    ? K::TypeOne
             : kind == "skid"        ? K::Skid
             : kind == "uncertainty" ? K::Uncertainty
             : kind == "edr"         ? K::Edr
                                     : K::Input;
    a.name = m_name->currentData().toString().toStdString();
    if (a.kind == K::Edr) {
        a.recorder = m_recorder->currentData().toString().toStdString();
        a.percentile = m_percentile->currentData().toString().toStdString();
    }
    core::setExerciseAskDimension(m_case, a);
    return a;
}

void ExerciseTaskEditor::fillUnits()
{
    const core::ExerciseAsk a = ask();
    const QStringList units = unitsOf(a.dimension);
    const QString preferred = qs(core::displayUnit(a.dimension, m_case.units, a.style));
    fillUnitCombo(m_unit, units, preferred);
    fillUnitCombo(m_tolUnit, units, preferred);
    fillUnitCombo(m_truthUnit, units, preferred);
}

void ExerciseTaskEditor::updateTolerance()
{
    const bool relative = m_tolMode->currentData().toString() == "relative";
    m_tolUnit->setVisible(!relative);
    m_tolValue->setSuffix(relative ? QStringLiteral(" %") : QString());
}

core::ExerciseTask ExerciseTaskEditor::task() const
{
    core::ExerciseTask t;
    t.id = m_id->text().trimmed().toStdString();
    t.question = m_question->toPlainText().trimmed().toStdString();
    t.ask = ask();
    t.unit = m_unit->currentData().toString().toStdString();
    if (m_tolMode->currentData().toString() == "relative") {
        t.tolerance.relative = true;
        t.tolerance.value = m_tolValue->value() / 100.0;
    } else {
        t.tolerance.absolute =
            quantityOf(m_tolValue->value(), m_tolUnit->currentData().toString(), t.ask.dimension);
        t.tolerance.value = t.tolerance.absolute.si;
    }
    for (const QString& h : lines(m_hints))
        t.hints.push_back(h.toStdString());
    t.explanation = m_explanation->toPlainText().trimmed().toStdString();
    if (m_truth->isChecked())
        t.truth =
            core::ExerciseTruth{quantityOf(m_truthValue->value(),
                                           m_truthUnit->currentData().toString(), t.ask.dimension),
                                m_truthSource->text().trimmed().toStdString()};
    return t;
}

void ExerciseTaskEditor::setTask(const core::ExerciseTask& t)
{
    using K = core::ExerciseAsk::Kind;
    const char* kind = t.ask.kind == K::Output        ? "output"
                       : t.ask.kind == K::TypeOne     ? "type_one"
                       : t.ask.kind == K::Skid        ? "skid"
                       : t.ask.kind == K::Uncertainty ? "uncertainty"
                       : t.ask.kind == K::Edr         ? "edr"
                                                      : "input";
    const auto select = [](QComboBox* box, const QString& data) {
        const int i = box->findData(data);
        if (i >= 0)
            box->setCurrentIndex(i);
    };
    m_id->setText(qs(t.id));
    m_question->setPlainText(qs(t.question));
    select(m_kind, QString::fromLatin1(kind));
    select(m_name, qs(t.ask.name));
    select(m_recorder, qs(t.ask.recorder));
    select(m_percentile, qs(t.ask.percentile));
    fillUnits();
    if (!t.unit.empty())
        select(m_unit, qs(t.unit));
    select(m_tolMode, t.tolerance.relative ? "relative" : "absolute");
    if (t.tolerance.relative) {
        m_tolValue->setValue(t.tolerance.value * 100.0);
    } else {
        select(m_tolUnit, qs(t.tolerance.absolute.unit));
        m_tolValue->setValue(core::fromSI(t.tolerance.absolute.si, t.tolerance.absolute.unit));
    }
    QStringList hints;
    for (const std::string& h : t.hints)
        hints << qs(h);
    m_hints->setPlainText(hints.join('\n'));
    m_explanation->setPlainText(qs(t.explanation));
    m_truth->setChecked(t.truth.has_value());
    if (t.truth) {
        select(m_truthUnit, qs(t.truth->value.unit));
        m_truthValue->setValue(core::fromSI(t.truth->value.si, t.truth->value.unit));
        m_truthSource->setText(qs(t.truth->source));
    }
}

// ---- the dialog ---------------------------------------------------------------------------

SaveExerciseDialog::SaveExerciseDialog(core::Case c, QWidget* parent)
    : QDialog(parent), m_case(std::move(c))
{
    setWindowTitle(tr("Save as Exercise"));
    auto* outer = new QVBoxLayout(this);
    auto* splitter = new QSplitter(Qt::Horizontal);
    outer->addWidget(splitter, 1);

    // Left: the exercise as a whole.
    auto* left = new QWidget;
    auto* form = new QFormLayout(left);
    form->setContentsMargins(0, 0, 0, 0);
    auto* title =
        new QLabel(m_case.title.empty() ? tr("(untitled: Edit > Case Details)") : qs(m_case.title));
    title->setWordWrap(true);
    form->addRow(tr("Title:"), title);
    m_brief = new QPlainTextEdit;
    m_brief->setObjectName("brief");
    m_brief->setPlaceholderText(tr("What happened, what the student must find, and where the "
                                   "data come from. Keep measured speeds out of it."));
    form->addRow(tr("Brief:"), m_brief);
    m_notes = new QPlainTextEdit(qs(m_case.notes));
    m_notes->setObjectName("notes");
    m_notes->setToolTip(tr("The student's copy keeps the case's notes as written: take the "
                           "measured values and the answers out of them."));
    m_notes->setMaximumHeight(90);
    form->addRow(tr("Notes:"), m_notes);
    m_topic = new QComboBox;
    m_topic->setObjectName("topic");
    for (const std::string& t : core::exerciseTopics())
        m_topic->addItem(topicText(t), qs(t));
    form->addRow(tr("Topic:"), m_topic);
    m_level = new QComboBox;
    m_level->setObjectName("level");
    for (const std::string& l : core::exerciseLevels())
        m_level->addItem(levelText(l), qs(l));
    form->addRow(tr("Level:"), m_level);
    m_hidden = new QListWidget;
    m_hidden->setObjectName("hiddenInputs");
    if (m_case.pedestrian) {
        const core::PedestrianCase& pc = *m_case.pedestrian;
        for (const auto& info : core::pedestrianInputInfo()) {
            if (!pc.inputs.count(info.name))
                continue;
            QString text =
                QStringLiteral("%1 - %2").arg(QString::fromLatin1(info.name),
                                              QCoreApplication::translate("Quantity", info.label));
            if (pc.solve && pc.solve->unknown == info.name)
                text += tr(" (the solve's unknown)");
            else if (pc.fit && pc.fit->free.count(info.name))
                text += tr(" (free in the fit)");
            auto* item = new QListWidgetItem(text, m_hidden);
            item->setData(Qt::UserRole, QString::fromLatin1(info.name));
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(Qt::Unchecked);
        }
    }
    auto* hiddenNote = new QLabel(
        m_hidden->count() > 0
            ? tr("Each hidden input must be the solve's unknown or free in the fit.")
            : tr("No pedestrian inputs to hide. The EDR section's known true values are left "
                 "out of the student's copy."));
    m_hidden->setVisible(m_hidden->count() > 0);
    // An EDR case's exercise is on the EDR topics.
    if (!m_case.pedestrian && m_case.edr)
        m_topic->setCurrentIndex(std::max(0, m_topic->findData("edr-closing-speed")));
    hiddenNote->setWordWrap(true);
    auto* hiddenBox = new QWidget;
    auto* hiddenLayout = new QVBoxLayout(hiddenBox);
    hiddenLayout->setContentsMargins(0, 0, 0, 0);
    hiddenLayout->addWidget(m_hidden);
    hiddenLayout->addWidget(hiddenNote);
    form->addRow(tr("Hidden inputs:"), hiddenBox);
    m_tasks = new QListWidget;
    m_tasks->setObjectName("tasks");
    auto* add = new QPushButton(tr("Add Task"));
    auto* remove = new QPushButton(tr("Remove Task"));
    connect(add, &QPushButton::clicked, this, [this] { addTask(); });
    connect(remove, &QPushButton::clicked, this, &SaveExerciseDialog::removeTask);
    auto* taskButtons = new QHBoxLayout;
    taskButtons->addWidget(add);
    taskButtons->addWidget(remove);
    auto* tasksBox = new QWidget;
    auto* tasksLayout = new QVBoxLayout(tasksBox);
    tasksLayout->setContentsMargins(0, 0, 0, 0);
    tasksLayout->addWidget(m_tasks);
    tasksLayout->addLayout(taskButtons);
    form->addRow(tr("Tasks:"), tasksBox);
    splitter->addWidget(left);

    // Right: the task chosen.
    m_editors = new QStackedWidget;
    auto* none = new QLabel(tr("Add a task: what the student must find."));
    none->setAlignment(Qt::AlignCenter);
    m_editors->addWidget(none);
    splitter->addWidget(m_editors);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({460, 520});
    connect(m_tasks, &QListWidget::currentRowChanged, this,
            [this](int row) { m_editors->setCurrentIndex(row < 0 ? 0 : row + 1); });

    m_writeStudent =
        new QCheckBox(tr("Also write the student's copy (NAME.student.trajecta.json)"));
    m_writeStudent->setObjectName("writeStudentCopy");
    m_writeStudent->setChecked(true);
    m_noRequests = new QCheckBox(tr("Leave the solve and fit to the student"));
    m_noRequests->setObjectName("studentSetsUpRequests");
    connect(m_writeStudent, &QCheckBox::toggled, m_noRequests, &QWidget::setEnabled);
    outer->addWidget(m_writeStudent);
    outer->addWidget(m_noRequests);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &SaveExerciseDialog::chooseAndSave);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    outer->addWidget(buttons);
    resize(980, 640);

    // A trainer's copy of an exercise: its block, to edit.
    if (!m_case.exercise.empty() && !core::isStudentCase(m_case)) {
        try {
            setSpec(core::readExercise(core::writeCase(m_case), m_case.title, m_case.baseDir).spec);
        } catch (const std::exception&) {
            // A block the core refuses starts empty; Save names its problems.
        }
    }
}

void SaveExerciseDialog::setSpec(const core::ExerciseSpec& s)
{
    m_brief->setPlainText(qs(s.brief));
    if (const int i = m_topic->findData(qs(s.topic)); i >= 0)
        m_topic->setCurrentIndex(i);
    if (const int i = m_level->findData(qs(s.level)); i >= 0)
        m_level->setCurrentIndex(i);
    for (int i = 0; i < m_hidden->count(); ++i) {
        QListWidgetItem* item = m_hidden->item(i);
        item->setCheckState(s.isHidden(item->data(Qt::UserRole).toString().toStdString())
                                ? Qt::Checked
                                : Qt::Unchecked);
    }
    while (taskCount() > 0) {
        m_tasks->setCurrentRow(0);
        removeTask();
    }
    for (const core::ExerciseTask& t : s.tasks)
        addTask()->setTask(t);
    if (taskCount() > 0)
        m_tasks->setCurrentRow(0);
}

ExerciseTaskEditor* SaveExerciseDialog::addTask()
{
    // A fresh id: task1, task2, ... not yet used.
    std::set<QString> used;
    for (int i = 0; i < taskCount(); ++i)
        used.insert(taskEditor(i)->id()->text());
    QString id;
    do
        id = QStringLiteral("task%1").arg(m_nextTask++);
    while (used.count(id));
    auto* editor = new ExerciseTaskEditor(m_case, id);
    m_editors->addWidget(editor);
    auto* item = new QListWidgetItem(id, m_tasks);
    connect(editor, &ExerciseTaskEditor::idChanged, this,
            [item](const QString& text) { item->setText(text); });
    m_tasks->setCurrentItem(item);
    return editor;
}

void SaveExerciseDialog::removeTask()
{
    const int row = m_tasks->currentRow();
    if (row < 0)
        return;
    delete m_tasks->takeItem(row);
    QWidget* editor = m_editors->widget(row + 1);
    m_editors->removeWidget(editor);
    editor->deleteLater();
    m_editors->setCurrentIndex(m_tasks->currentRow() < 0 ? 0 : m_tasks->currentRow() + 1);
}

int SaveExerciseDialog::taskCount() const
{
    return m_tasks->count();
}

ExerciseTaskEditor* SaveExerciseDialog::taskEditor(int index) const
{
    return qobject_cast<ExerciseTaskEditor*>(m_editors->widget(index + 1));
}

core::ExerciseSpec SaveExerciseDialog::spec() const
{
    core::ExerciseSpec s;
    s.title = m_case.title;
    s.brief = m_brief->toPlainText().trimmed().toStdString();
    s.topic = m_topic->currentData().toString().toStdString();
    s.level = m_level->currentData().toString().toStdString();
    for (int i = 0; i < m_hidden->count(); ++i)
        if (m_hidden->item(i)->checkState() == Qt::Checked)
            s.hidden.push_back(m_hidden->item(i)->data(Qt::UserRole).toString().toStdString());
    for (int i = 0; i < taskCount(); ++i)
        s.tasks.push_back(taskEditor(i)->task());
    return s;
}

QString SaveExerciseDialog::fieldName(const std::string& pointer) const
{
    // "/exercise/tasks/1/tolerance/relative" -> "Task 2 (speed), tolerance".
    const QStringList parts = qs(pointer).split('/', Qt::SkipEmptyParts);
    if (parts.size() < 2 || parts[0] != "exercise")
        return qs(pointer);
    const QString& key = parts[1];
    if (key == "brief")
        return tr("Brief");
    if (key == "topic")
        return tr("Topic");
    if (key == "level")
        return tr("Level");
    if (key == "hidden") {
        bool ok = false;
        const int i = parts.size() > 2 ? parts[2].toInt(&ok) : -1;
        if (ok && i >= 0 && i < static_cast<int>(spec().hidden.size()))
            return tr("Hidden input %1").arg(qs(spec().hidden[static_cast<std::size_t>(i)]));
        return tr("Hidden inputs");
    }
    if (key != "tasks" || parts.size() < 3)
        return tr("Tasks");
    bool ok = false;
    const int i = parts[2].toInt(&ok);
    if (!ok || i < 0 || i >= taskCount())
        return tr("Tasks");
    const QString task = tr("Task %1 (%2)").arg(i + 1).arg(taskEditor(i)->id()->text());
    if (parts.size() < 4)
        return task;
    const QString& field = parts[3];
    QString name = field;
    if (field == "id")
        name = tr("id");
    else if (field == "question")
        name = tr("question");
    else if (field == "ask")
        name = tr("quantity asked");
    else if (field == "unit")
        name = tr("answer unit");
    else if (field == "tolerance")
        name = tr("tolerance");
    else if (field == "hints")
        name = tr("hints");
    else if (field == "explanation")
        name = tr("explanation");
    else if (field == "truth")
        name =
            parts.size() > 4 && parts[4] == "source" ? tr("truth's source") : tr("measured truth");
    return tr("%1, %2").arg(task, name);
}

std::optional<core::Exercise> SaveExerciseDialog::exercise(QString* error) const
{
    core::Case c = m_case;
    c.notes = m_notes->toPlainText().trimmed().toStdString();
    try {
        return core::makeExercise(c, spec());
    } catch (const core::CaseFileError& e) {
        if (error) {
            QStringList problems;
            for (const core::CaseProblem& p : e.problems())
                problems << tr("%1: %2").arg(fieldName(p.pointer), qs(p.message));
            *error = problems.join('\n');
        }
    } catch (const std::exception& e) {
        if (error)
            *error = qs(e.what());
    }
    return std::nullopt;
}

QStringList SaveExerciseDialog::secretsInText() const
{
    QStringList out;
    if (const std::optional<core::Exercise> e = exercise(nullptr))
        for (const core::ExerciseLeak& leak : core::exerciseSecretsInText(*e))
            out << diagnosticMessage(leak.note, e->c.units);
    return out;
}

QString SaveExerciseDialog::studentCopyPath(const QString& path)
{
    const QFileInfo info(path);
    QString name = info.fileName();
    for (const QString& ext : {QStringLiteral(".trajecta.json"), QStringLiteral(".json")})
        if (name.endsWith(ext)) {
            name.chop(ext.size());
            break;
        }
    return info.absoluteDir().filePath(name + QStringLiteral(".student.trajecta.json"));
}

bool SaveExerciseDialog::saveTo(const QString& path, QString* error)
{
    std::optional<core::Exercise> e = exercise(error);
    if (!e)
        return false;
    const QString abs = QFileInfo(path).absoluteFilePath();
    QByteArray trainer, student;
    try {
        trainer = QByteArray::fromStdString(core::writeExercise(*e));
        if (m_writeStudent->isChecked())
            student = QByteArray::fromStdString(
                core::writeExercise(core::stripExercise(*e, !m_noRequests->isChecked())));
    } catch (const std::exception& ex) {
        if (error)
            *error = tr("Could not save %1: %2").arg(abs, qs(ex.what()));
        return false;
    }
    // As File > Save writes a case: the pulse tables it names go with it, the file it
    // replaces is kept as NAME~, and each file is replaced only once complete. The student's
    // copy has its pulse tables inline.
    if (!carryPulseFiles(e->c, QFileInfo(abs).absolutePath(), error) || !keepBackup(abs, error) ||
        !writeFileAtomically(abs, trainer, error))
        return false;
    if (m_writeStudent->isChecked()) {
        const QString studentPath = studentCopyPath(abs);
        if (!keepBackup(studentPath, error) || !writeFileAtomically(studentPath, student, error))
            return false;
    }
    return true;
}

void SaveExerciseDialog::chooseAndSave()
{
    QString error;
    if (!exercise(&error)) {
        QMessageBox::warning(this, tr("Save as Exercise"), error);
        return;
    }
    // Free text the student's copy keeps (notes, brief, hints) may still print an answer.
    if (const QStringList leaks = secretsInText(); !leaks.isEmpty()) {
        QMessageBox box(QMessageBox::Warning, tr("Save as Exercise"),
                        tr("The student's copy would give secrets away:"),
                        QMessageBox::Save | QMessageBox::Cancel, this);
        box.setInformativeText(leaks.join(QStringLiteral("\n\n")));
        box.setDefaultButton(QMessageBox::Cancel);
        if (box.exec() != QMessageBox::Save)
            return;
    }
    QString suggested = QDir::home().filePath(QStringLiteral("exercise.trajecta.json"));
    if (!m_case.baseDir.empty())
        suggested =
            QDir(qs(m_case.baseDir.string())).filePath(QStringLiteral("exercise.trajecta.json"));
    QString path = QFileDialog::getSaveFileName(this, tr("Save as Exercise"), suggested,
                                                tr("Trajecta cases (*.trajecta.json)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(".json")))
        path += QStringLiteral(".trajecta.json");
    if (!saveTo(path, &error)) {
        QMessageBox::warning(this, tr("Save as Exercise"), error);
        return;
    }
    accept();
}

void saveAsExercise(QWidget* parent, const CaseDocument* doc)
{
    if (doc->isStudentMode()) {
        QMessageBox::information(
            parent, SaveExerciseDialog::tr("Save as Exercise"),
            SaveExerciseDialog::tr("This is a student's copy: it holds no hidden values. Open "
                                   "the trainer's copy or a case to make an exercise of it."));
        return;
    }
    SaveExerciseDialog dialog(doc->caseData(), parent);
    dialog.exec();
}

} // namespace trajecta::ui
