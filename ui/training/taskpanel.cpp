// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "training/taskpanel.h"

#include "document/filesafety.h"
#include "edr/edrmontecarlopanel.h"
#include "exercise/exercisejson.h"
#include "units/units.h"
#include "views/throwplot.h"

#include <QFile>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <utility>

namespace trajecta::ui {

TaskPanel::TaskPanel(core::Exercise exercise, QWidget* parent)
    : QWidget(parent), m_exercise(std::move(exercise))
{
    auto* outer = new QVBoxLayout(this);
    auto* brief = new QLabel(QString::fromStdString(m_exercise.spec.brief));
    brief->setWordWrap(true);
    outer->addWidget(brief);
    auto* list = new QWidget;
    auto* layout = new QVBoxLayout(list);
    for (std::size_t i = 0; i < m_exercise.spec.tasks.size(); ++i) {
        const core::ExerciseTask& t = m_exercise.spec.tasks[i];
        auto* box = new QGroupBox(tr("Task %1").arg(i + 1));
        auto* v = new QVBoxLayout(box);
        auto* question = new QLabel(QString::fromStdString(t.question));
        question->setWordWrap(true);
        v->addWidget(question);
        TaskWidgets w;
        w.answer = new QLineEdit;
        const std::string unit = core::exerciseTaskUnit(t, m_exercise.c.units);
        w.answer->setPlaceholderText(
            unit.empty() ? tr("a number") : tr("answer in %1").arg(QString::fromStdString(unit)));
        auto* row = new QHBoxLayout;
        row->addWidget(w.answer, 1);
        const int index = static_cast<int>(i);
        for (auto [text, slot] :
             {std::pair{tr("Check"), &TaskPanel::check}, std::pair{tr("Hint"), &TaskPanel::hint},
              std::pair{tr("Reveal"), &TaskPanel::reveal}}) {
            auto* b = new QPushButton(text);
            connect(b, &QPushButton::clicked, this, [this, index, slot] { (this->*slot)(index); });
            row->addWidget(b);
        }
        v->addLayout(row);
        w.hints = new QLabel;
        w.hints->setWordWrap(true);
        w.feedback = new QLabel;
        w.feedback->setWordWrap(true);
        v->addWidget(w.hints);
        v->addWidget(w.feedback);
        connect(w.answer, &QLineEdit::returnPressed, this, [this, index] { check(index); });
        m_tasks.push_back(w);
        layout->addWidget(box);
    }
    layout->addStretch();
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(list);
    outer->addWidget(scroll, 1);
    auto* bottom = new QHBoxLayout;
    m_score = new QLabel;
    bottom->addWidget(m_score, 1);
    auto* exportButton = new QPushButton(tr("Export Score..."));
    connect(exportButton, &QPushButton::clicked, this, &TaskPanel::exportScoreDialog);
    bottom->addWidget(exportButton);
    outer->addLayout(bottom);
    m_revealed.assign(m_tasks.size(), false);
    m_checked.assign(m_tasks.size(), std::nullopt);
    connect(this, &TaskPanel::revealed, this, &TaskPanel::markRevealed);
    updateScore();
}

TaskPanel::~TaskPanel()
{
    clearMarks();
}

core::ExerciseReport TaskPanel::report() const
{
    std::vector<core::ExerciseTaskWork> work;
    for (std::size_t i = 0; i < m_tasks.size(); ++i) {
        core::ExerciseTaskWork w;
        w.checked = m_checked[i].has_value();
        w.answer = w.checked ? m_checked[i] : readAnswer(static_cast<int>(i), nullptr);
        w.revealed = m_revealed[i];
        if (m_expected && (w.checked || w.revealed))
            w.expected = m_expected->at(i);
        work.push_back(w);
    }
    return core::exerciseReport(m_exercise, work, m_exercise.c.units);
}

bool TaskPanel::isRevealed(int index) const
{
    return m_revealed.at(static_cast<std::size_t>(index));
}

void TaskPanel::clearMarks()
{
    for (const QPointer<FigureView>& v : m_markedViews)
        if (v)
            v->setReferenceMarks({});
    m_markedViews.clear();
    if (m_markedEdr)
        m_markedEdr->setReferenceMarks({});
    m_markedEdr.clear();
}

void TaskPanel::markRevealed()
{
    const std::vector<double>* exp = expected();
    QWidget* win = window();
    if (!exp || !win || win == this)
        return;
    clearMarks();
    using Mark = render::ReferenceMark;
    std::vector<Mark> speeds;
    std::vector<EdrMonteCarloPanel::Reference> edr;
    for (std::size_t i = 0; i < m_tasks.size(); ++i) {
        if (!m_revealed[i])
            continue;
        const core::ExerciseTask& t = m_exercise.spec.tasks[i];
        const int n = static_cast<int>(i) + 1;
        std::vector<Mark> marks{{Mark::Kind::Expected, exp->at(i),
                                 tr("Task %1: expected %2").arg(n).arg(formatted(n - 1, exp->at(i)))}};
        if (t.truth)
            marks.push_back({Mark::Kind::Truth, t.truth->value.si,
                             tr("Task %1: measured %2")
                                 .arg(n)
                                 .arg(formatted(n - 1, t.truth->value.si))});
        if (t.ask.kind == core::ExerciseAsk::Kind::Edr) {
            const int chart = t.ask.name == "dv_cg_x"         ? 0
                              : t.ask.name == "dv_cg_y"       ? 1
                              : t.ask.name == "closing_speed" ? 2
                              : t.ask.name == "dv_cg"         ? 3
                                                              : -1;
            if (chart >= 0)
                for (Mark& m : marks) {
                    if (chart == 3)
                        m.label += QStringLiteral(" (%1)").arg(QString::fromStdString(t.ask.recorder));
                    edr.push_back({t.ask.recorder, chart, m});
                }
        } else if (t.ask.dimension == core::Dimension::Speed) {
            speeds.insert(speeds.end(), marks.begin(), marks.end());
        }
    }
    for (ThrowPlot* plot : win->findChildren<ThrowPlot*>()) {
        plot->setReferenceMarks(speeds);
        m_markedViews.emplace_back(plot);
    }
    if (auto* mc = win->findChild<EdrMonteCarloPanel*>()) {
        mc->setReferenceMarks(edr);
        m_markedEdr = mc;
    }
}

QLineEdit* TaskPanel::answerField(int index) const
{
    return m_tasks.at(static_cast<std::size_t>(index)).answer;
}

QLabel* TaskPanel::feedback(int index) const
{
    return m_tasks.at(static_cast<std::size_t>(index)).feedback;
}

const std::vector<double>* TaskPanel::expected()
{
    if (!m_expected && m_gradeError.isEmpty()) {
        try {
            m_expected = core::expectedAnswers(m_exercise);
        } catch (const core::ExerciseError& e) {
            m_gradeError = QString::fromStdString(e.what());
        }
    }
    return m_expected ? &*m_expected : nullptr;
}

std::optional<double> TaskPanel::readAnswer(int index, QString* error) const
{
    const QString text = m_tasks.at(static_cast<std::size_t>(index)).answer->text().trimmed();
    if (text.isEmpty())
        return std::nullopt;
    try {
        return core::parseExerciseAnswer(m_exercise.spec.tasks.at(static_cast<std::size_t>(index)),
                                         text.toStdString());
    } catch (const core::ExerciseError& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return std::nullopt;
    }
}

QString TaskPanel::formatted(int index, double si) const
{
    const core::ExerciseTask& t = m_exercise.spec.tasks.at(static_cast<std::size_t>(index));
    return QString::fromStdString(
        core::formatQuantity(si, core::exerciseTaskUnit(t, m_exercise.c.units), 2));
}

void TaskPanel::check(int index)
{
    TaskWidgets& w = m_tasks.at(static_cast<std::size_t>(index));
    QString error;
    const std::optional<double> answer = readAnswer(index, &error);
    if (!answer) {
        w.feedback->setText(error.isEmpty() ? tr("Type an answer first.")
                                            : tr("Cannot read the answer: %1").arg(error));
        return;
    }
    const std::vector<double>* exp = expected();
    if (!exp) {
        w.feedback->setText(tr("This exercise cannot be graded here: %1").arg(m_gradeError));
        return;
    }
    const core::ExerciseGrade g = core::gradeExercise(
        m_exercise, {{m_exercise.spec.tasks[static_cast<std::size_t>(index)].id, *answer}}, *exp);
    m_checked.at(static_cast<std::size_t>(index)) = *answer;
    w.feedback->setText(
        g.tasks.at(static_cast<std::size_t>(index)).correct
            ? tr("Correct.")
            : tr("Not within the tolerance. Check your method, or ask for a hint."));
    updateScore();
}

void TaskPanel::hint(int index)
{
    TaskWidgets& w = m_tasks.at(static_cast<std::size_t>(index));
    const auto& hints = m_exercise.spec.tasks.at(static_cast<std::size_t>(index)).hints;
    if (w.hintsShown >= hints.size()) {
        w.feedback->setText(hints.empty() ? tr("This task has no hints.") : tr("No more hints."));
        return;
    }
    ++w.hintsShown;
    QStringList shown;
    for (std::size_t i = 0; i < w.hintsShown; ++i)
        shown << tr("Hint %1: %2").arg(i + 1).arg(QString::fromStdString(hints[i]));
    w.hints->setText(shown.join('\n'));
}

void TaskPanel::reveal(int index)
{
    TaskWidgets& w = m_tasks.at(static_cast<std::size_t>(index));
    const std::vector<double>* exp = expected();
    if (!exp) {
        w.feedback->setText(tr("This exercise cannot be graded here: %1").arg(m_gradeError));
        return;
    }
    const core::ExerciseTask& t = m_exercise.spec.tasks.at(static_cast<std::size_t>(index));
    const double value = exp->at(static_cast<std::size_t>(index));
    QStringList lines{tr("Expected (the model's answer): %1").arg(formatted(index, value))};
    if (t.truth)
        lines << tr("Measured truth: %1 (%2)")
                     .arg(formatted(index, t.truth->value.si),
                          QString::fromStdString(t.truth->source));
    if (!t.explanation.empty())
        lines << QString::fromStdString(t.explanation);
    w.feedback->setText(lines.join('\n'));
    m_revealed.at(static_cast<std::size_t>(index)) = true;
    emit revealed(index, value);
}

core::ExerciseGrade TaskPanel::grade()
{
    std::map<std::string, double> answers;
    for (std::size_t i = 0; i < m_tasks.size(); ++i)
        if (auto a = readAnswer(static_cast<int>(i), nullptr))
            answers[m_exercise.spec.tasks[i].id] = *a;
    const std::vector<double>* exp = expected();
    if (!exp)
        return {};
    return core::gradeExercise(m_exercise, answers, *exp);
}

void TaskPanel::updateScore()
{
    if (!m_expected) {
        m_score->setText(tr("%n task(s)", nullptr, static_cast<int>(m_tasks.size())));
        return;
    }
    const core::ExerciseGrade g = grade();
    m_score->setText(tr("Score: %1 of %2 correct").arg(g.correct).arg(m_tasks.size()));
}

bool TaskPanel::exportScore(const QString& path, QString* error)
{
    if (!expected()) {
        if (error)
            *error = m_gradeError;
        return false;
    }
    const std::string text =
        core::exerciseGradeJson(m_exercise, grade(), m_exercise.c.units).dump(2) + "\n";
    // Atomic, and checked byte for byte (document/filesafety.h).
    return writeFileAtomically(path, QByteArray::fromStdString(text), error);
}

void TaskPanel::exportScoreDialog()
{
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export Score"), QString(), tr("Score (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportScore(path, &error))
        QMessageBox::warning(this, tr("Export Score"), error);
}

} // namespace trajecta::ui
