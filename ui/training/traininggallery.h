// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// Help > Training Gallery: the bundled exercises (resources/exercises/, embedded) as cards
// with title, topic, level and a thumbnail drawn by the figure layer from the student's
// copy (the measured evidence of a pedestrian case, the vehicle diagram of an EDR one).
// Opening one starts student mode: the document gets the case as the student works it (the
// student's copy: the hidden inputs removed, so that no widget, plot or report can show
// them; its solve and fit are the student's to run) and a task panel is docked in the
// window.

#include "exercise/exercise.h"

#include "render/figurestyle.h"

#include <QDialog>
#include <QImage>
#include <QStringList>

#include <vector>

class QListWidget;
class QMainWindow;

namespace trajecta::ui {

class CaseDocument;

/// The bundled exercises, read from the program's resources; `error` lists the files that
/// could not be read (none in a good build).
std::vector<core::Exercise> bundledExercises(QString* error = nullptr);

/// An exercise topic's name for people (core::exerciseTopicLabel) in the interface language.
QString topicText(const std::string& topic);
/// An exercise level's name for people (core::exerciseLevelLabel) in the interface language;
/// a level the core does not know as written.
QString levelText(const std::string& level);

/// A card's picture and what it was drawn from.
struct ExerciseThumbnail {
    QImage image;
    /// The case drawn: the student's copy (core::stripExercise), never the trainer's.
    core::Case source;
    /// The texts the picture shows (measured values, recorder names).
    QStringList texts;
};

/// The thumbnail of `exercise` at `size` pixels: for a pedestrian case the scene's measured
/// evidence (render::EvidenceSceneFigure: no model input, no model output), for an EDR case
/// the diagram of the first vehicle with a recorder, without the PDOF arrow and the R0
/// point (results of the correction an exercise may ask for).
ExerciseThumbnail exerciseThumbnail(const core::Exercise& exercise, const QSize& size,
                                    const render::FigureStyle& style);

/// The gallery's cards.
class TrainingGallery : public QDialog {
    Q_OBJECT
public:
    explicit TrainingGallery(std::vector<core::Exercise> exercises, QWidget* parent = nullptr);
    QListWidget* cards() const { return m_cards; }
    /// The chosen exercise, or nullptr.
    const core::Exercise* chosen() const;

private:
    std::vector<core::Exercise> m_exercises;
    QListWidget* m_cards = nullptr;
};

/// Starts student mode for `exercise` in `window`: opens the student's case in `doc` and
/// docks its task panel (replacing an earlier one). False with `error` set when the case
/// cannot be opened.
bool startStudentMode(QMainWindow* window, CaseDocument* doc, const core::Exercise& exercise,
                      QString* error);

/// Help > Training Gallery: shows the gallery and starts student mode for the card chosen
/// (asking first when the open case has unsaved edits).
void openTrainingGallery(QMainWindow* window, CaseDocument* doc);

} // namespace trajecta::ui
