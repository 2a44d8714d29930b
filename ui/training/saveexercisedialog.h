// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Trainer mode: File > Save as Exercise (docs/exercises.md, "Save as Exercise"). The
// dialog turns the open case, pedestrian or EDR, into an exercise: the trainer writes the
// brief, picks the topic, the level and the inputs the student must not see, and adds the
// tasks, each with the quantity asked for, a tolerance, hints, an explanation and the
// measured truth. The core's makeExercise checks the whole file as it would read it, so
// that the dialog refuses exactly what `trajecta-cli exercise grade` would refuse, each
// problem named by the dialog's field. The trainer's copy is written as File > Save writes
// a case (atomically, the previous file kept as NAME~, the pulse tables carried along), and
// optionally the student's copy beside it, as `trajecta-cli exercise strip` writes it.

#include "exercise/exercise.h"

#include <QDialog>
#include <QString>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QStackedWidget;

namespace trajecta::ui {

class CaseDocument;

/// The editor of one task.
class ExerciseTaskEditor : public QWidget {
    Q_OBJECT
public:
    ExerciseTaskEditor(const core::Case& c, const QString& id, QWidget* parent = nullptr);

    /// The task as entered (the core checks it).
    core::ExerciseTask task() const;
    /// Shows `t` (a task of an exercise read by the core) for editing.
    void setTask(const core::ExerciseTask& t);

    QLineEdit* id() const { return m_id; }
    QPlainTextEdit* question() const { return m_question; }
    /// The kind of quantity: data "input", "output", "type_one", "skid", "uncertainty",
    /// "edr" (only those the case can be asked about).
    QComboBox* kind() const { return m_kind; }
    /// The input, output, Type I formula, percentile or EDR result (data: the core's name).
    QComboBox* name() const { return m_name; }
    QComboBox* recorder() const { return m_recorder; }
    /// EDR: data "" (the best estimate), "p05", "p50", "p95".
    QComboBox* percentile() const { return m_percentile; }
    /// The unit answers are shown in (data: the symbol).
    QComboBox* unit() const { return m_unit; }
    /// Data "absolute" or "relative".
    QComboBox* toleranceMode() const { return m_tolMode; }
    /// Absolute: in toleranceUnit(); relative: in percent.
    QDoubleSpinBox* toleranceValue() const { return m_tolValue; }
    QComboBox* toleranceUnit() const { return m_tolUnit; }
    /// One hint a line.
    QPlainTextEdit* hints() const { return m_hints; }
    QPlainTextEdit* explanation() const { return m_explanation; }
    /// Checkable: the measured truth.
    QGroupBox* truth() const { return m_truth; }
    QDoubleSpinBox* truthValue() const { return m_truthValue; }
    QComboBox* truthUnit() const { return m_truthUnit; }
    QLineEdit* truthSource() const { return m_truthSource; }

signals:
    void idChanged(const QString& id);

private:
    core::ExerciseAsk ask() const;
    void fillNames();
    void fillUnits();
    void updateTolerance();

    const core::Case& m_case;
    QLineEdit* m_id = nullptr;
    QPlainTextEdit* m_question = nullptr;
    QComboBox* m_kind = nullptr;
    QComboBox* m_name = nullptr;
    QComboBox* m_recorder = nullptr;
    QComboBox* m_percentile = nullptr;
    QComboBox* m_unit = nullptr;
    QComboBox* m_tolMode = nullptr;
    QDoubleSpinBox* m_tolValue = nullptr;
    QComboBox* m_tolUnit = nullptr;
    QPlainTextEdit* m_hints = nullptr;
    QPlainTextEdit* m_explanation = nullptr;
    QGroupBox* m_truth = nullptr;
    QDoubleSpinBox* m_truthValue = nullptr;
    QComboBox* m_truthUnit = nullptr;
    QLineEdit* m_truthSource = nullptr;
};

class SaveExerciseDialog : public QDialog {
    Q_OBJECT
public:
    /// `c`: the case to turn into an exercise (a trainer's case: not a student's copy).
    /// A trainer's copy of an exercise starts with its block, to be edited.
    explicit SaveExerciseDialog(core::Case c, QWidget* parent = nullptr);
    /// Shows the exercise block `s` for editing (the hidden inputs checked, its tasks).
    void setSpec(const core::ExerciseSpec& s);

    QPlainTextEdit* brief() const { return m_brief; }
    /// The case's notes, which the student's copy keeps as written: the trainer takes the
    /// measured values and answers out of them here.
    QPlainTextEdit* notes() const { return m_notes; }
    /// Data: the core's topic and level names.
    QComboBox* topic() const { return m_topic; }
    QComboBox* level() const { return m_level; }
    /// The case's pedestrian inputs, checkable (data: the input's name).
    QListWidget* hiddenInputs() const { return m_hidden; }
    QListWidget* taskList() const { return m_tasks; }
    /// Adds a task with a fresh id and shows it; returns its editor.
    ExerciseTaskEditor* addTask();
    /// Removes the task shown.
    void removeTask();
    int taskCount() const;
    ExerciseTaskEditor* taskEditor(int index) const;
    QCheckBox* writeStudentCopy() const { return m_writeStudent; }
    /// With the student's copy: leave the pedestrian solve and fit to the student.
    QCheckBox* studentSetsUpRequests() const { return m_noRequests; }

    /// The exercise block as entered.
    core::ExerciseSpec spec() const;
    /// The exercise the core makes of the case and spec(); nullopt with `error` listing
    /// every problem by the dialog's field ("Task 2 (speed), tolerance: ...").
    std::optional<core::Exercise> exercise(QString* error) const;
    /// What the student's copy's text would give away (core::exerciseSecretsInText), one
    /// line each in the interface language (the leaks' catalogue notes); empty when nothing,
    /// or when the exercise cannot be made.
    QStringList secretsInText() const;
    /// Writes the trainer's copy to `path` (and, when writeStudentCopy() is checked, the
    /// student's copy to studentCopyPath(path)). False with `error` set when the exercise
    /// is refused or a file cannot be written; nothing is written for a refused exercise.
    bool saveTo(const QString& path, QString* error);
    /// "NAME.trajecta.json" -> "NAME.student.trajecta.json" in the same folder.
    static QString studentCopyPath(const QString& path);

private:
    void chooseAndSave();
    QString fieldName(const std::string& pointer) const;

    core::Case m_case;
    QPlainTextEdit* m_brief = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QComboBox* m_topic = nullptr;
    QComboBox* m_level = nullptr;
    QListWidget* m_hidden = nullptr;
    QListWidget* m_tasks = nullptr;
    QStackedWidget* m_editors = nullptr;
    QCheckBox* m_writeStudent = nullptr;
    QCheckBox* m_noRequests = nullptr;
    int m_nextTask = 1;
};

/// File > Save as Exercise: refuses a student's copy (it has no hidden values to hide),
/// else shows the dialog for the document's case.
void saveAsExercise(QWidget* parent, const CaseDocument* doc);

} // namespace trajecta::ui
