// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The task panel of student mode (docs/exercises.md): each task's question, an answer field
// and Check / Hint / Reveal, and the score, which can be exported as the JSON that
// `trajecta-cli exercise grade` prints. It holds the trainer's copy of the exercise, whose
// hidden values it never shows: the expected answers are computed from the analysis of the
// student's case (core::expectedAnswers) when a task is first checked or revealed.

#include "exercise/exercise.h"

#include <QPointer>
#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QLineEdit;
class QPushButton;

namespace trajecta::ui {

class EdrMonteCarloPanel;
class FigureView;

class TaskPanel : public QWidget {
    Q_OBJECT
public:
    explicit TaskPanel(core::Exercise exercise, QWidget* parent = nullptr);
    /// Takes its marks off the window's plots.
    ~TaskPanel() override;

    const core::Exercise& exercise() const { return m_exercise; }
    /// The current grade of the answers typed so far (an unreadable answer is unanswered).
    core::ExerciseGrade grade();
    /// Writes the score summary (the grade JSON); false with `error` set on failure.
    bool exportScore(const QString& path, QString* error);

    // For the tests and the buttons: act on task `index`.
    void check(int index);
    void hint(int index);
    void reveal(int index);
    QLineEdit* answerField(int index) const;
    QLabel* feedback(int index) const;
    /// True once task `index` was revealed.
    bool isRevealed(int index) const;
    /// The work as a report prints it (core::exerciseReport): each task's answer (the one
    /// last checked, else as typed), its grade once checked, and the expected answer and
    /// truth only of the tasks revealed.
    core::ExerciseReport report() const;

signals:
    /// A task's expected answer was revealed (the window may mark it on its plots).
    void revealed(int index, double expectedSI);

private:
    struct TaskWidgets {
        QLineEdit* answer = nullptr;
        QLabel* feedback = nullptr;
        QLabel* hints = nullptr;
        std::size_t hintsShown = 0;
    };
    /// The expected answers, computed once; nullptr (and a message shown) when the
    /// exercise cannot be graded (a student's copy).
    const std::vector<double>* expected();
    std::optional<double> readAnswer(int index, QString* error) const;
    QString formatted(int index, double si) const;
    void updateScore();
    /// Marks every revealed task's expected answer and truth on the plots of the window
    /// that holds the panel (revealed()): a speed on the throw plot, an EDR result on the
    /// Monte Carlo panel's histogram or summary chart of its recorder.
    void markRevealed();
    void clearMarks();
    void exportScoreDialog();

    core::Exercise m_exercise;
    std::optional<std::vector<double>> m_expected;
    QString m_gradeError;
    std::vector<TaskWidgets> m_tasks;
    QLabel* m_score = nullptr;
    std::vector<bool> m_revealed;
    std::vector<std::optional<double>> m_checked; ///< SI, the answer last checked
    std::vector<QPointer<FigureView>> m_markedViews;
    QPointer<EdrMonteCarloPanel> m_markedEdr;
};

} // namespace trajecta::ui
