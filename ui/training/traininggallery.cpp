// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "training/traininggallery.h"

#include "document/casedocument.h"
#include "render/evidencescenefigure.h"
#include "render/vehiclediagramfigure.h"
#include "training/taskpanel.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMessageBox>
#include <QPainter>
#include <QTemporaryDir>
#include <QVBoxLayout>

namespace trajecta::ui {

namespace {

const char* const kResourceDir = ":/exercises";
const char* const kDockName = "trainingDock";

} // namespace

QString topicText(const std::string& topic)
{
    const char* label = core::exerciseTopicLabel(topic);
    return label ? QCoreApplication::translate("ExerciseTopic", label)
                 : QString::fromStdString(topic);
}

QString levelText(const std::string& level)
{
    const char* label = core::exerciseLevelLabel(level);
    return label ? QCoreApplication::translate("ExerciseLevel", label)
                 : QString::fromStdString(level);
}

std::vector<core::Exercise> bundledExercises(QString* error)
{
    // The core reads files (an exercise and the pulse tables it names), so the embedded
    // folder is copied to a temporary one first; nothing is read from it afterwards.
    QTemporaryDir dir;
    const QDir resources(kResourceDir);
    for (const QString& name : resources.entryList(QDir::Files))
        QFile::copy(resources.filePath(name), dir.filePath(name));
    std::vector<core::Exercise> exercises;
    QStringList problems;
    for (const QString& name :
         QDir(dir.path()).entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name)) {
        try {
            exercises.push_back(core::readExerciseFile(dir.filePath(name).toStdString()));
        } catch (const core::CaseFileError& e) {
            problems << name + ": " + QString::fromStdString(e.what());
        }
    }
    if (error)
        *error = problems.join('\n');
    return exercises;
}

ExerciseThumbnail exerciseThumbnail(const core::Exercise& exercise, const QSize& size,
                                    const render::FigureStyle& style)
{
    ExerciseThumbnail t;
    t.source = core::stripExercise(exercise).c;
    t.image = QImage(size, QImage::Format_ARGB32_Premultiplied);
    t.image.fill(style.background());
    QPainter p(&t.image);
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (t.source.pedestrian) {
        render::PedestrianFigureData data;
        data.type = t.source.pedestrian->impact;
        data.measured = t.source.pedestrian->measured;
        render::EvidenceSceneFigure figure(style);
        figure.setData(data, t.source.units);
        figure.paint(&p, target);
        t.texts = figure.texts();
    } else if (t.source.edr) {
        core::EdrAnalysisOptions options;
        options.monteCarlo = false;
        const core::EdrAnalysis analysis = core::analyseEdr(*t.source.edr, options);
        const auto& recorders = t.source.edr->recorders;
        const int vehicle = recorders.empty() || recorders.front().recorder.vehicle != 2 ? 0 : 1;
        render::VehicleDiagramData data =
            render::VehicleDiagramData::fromAnalysis(*t.source.edr, analysis, vehicle);
        data.pdof.reset();
        data.r0Point.reset();
        render::VehicleDiagramFigure figure(style);
        figure.setData(data, t.source.units);
        // The diagram's labels need more room than a card has: drawn at twice the size and
        // scaled down.
        QImage large(size * 2, QImage::Format_ARGB32_Premultiplied);
        large.fill(style.background());
        {
            QPainter lp(&large);
            figure.paint(&lp, QRectF(QPointF(0, 0), QSizeF(size * 2)));
        }
        p.drawImage(target, large.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation));
        t.texts << QString::fromStdString(data.vehicleName);
        for (const auto& r : data.recorders)
            t.texts << QString::fromStdString(r.name);
    }
    return t;
}

TrainingGallery::TrainingGallery(std::vector<core::Exercise> exercises, QWidget* parent)
    : QDialog(parent), m_exercises(std::move(exercises))
{
    setWindowTitle(tr("Training Gallery"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Exercises on instrumented crash tests with published data. "
                                "Opening one starts student mode: the hidden inputs are not "
                                "in the case you work, and the task panel grades your answers "
                                "against the model and shows the measured truth."));
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_cards = new QListWidget;
    // Cards in rows: the thumbnail above the title, topic and level.
    m_cards->setViewMode(QListView::IconMode);
    m_cards->setMovement(QListView::Static);
    m_cards->setResizeMode(QListView::Adjust);
    m_cards->setWrapping(true);
    m_cards->setWordWrap(true);
    m_cards->setSpacing(4);
    const QSize thumb(220, 110);
    m_cards->setIconSize(thumb);
    m_cards->setGridSize(QSize(thumb.width() + 24, thumb.height() + 6 * fontMetrics().height()));
    const render::FigureStyle style = render::FigureStyle::screen(palette(), font());
    for (std::size_t i = 0; i < m_exercises.size(); ++i) {
        const core::ExerciseSpec& s = m_exercises[i].spec;
        auto* item =
            new QListWidgetItem(tr("%1\n%2 - %3")
                                    .arg(QString::fromStdString(s.title),
                                         topicText(s.topic), levelText(s.level)));
        item->setData(Qt::UserRole, static_cast<int>(i));
        // The same picture when the card is selected (not tinted with the highlight).
        const QPixmap picture =
            QPixmap::fromImage(exerciseThumbnail(m_exercises[i], thumb, style).image);
        QIcon icon(picture);
        icon.addPixmap(picture, QIcon::Selected);
        item->setIcon(icon);
        item->setToolTip(QString::fromStdString(s.brief));
        m_cards->addItem(item);
    }
    if (m_cards->count() > 0)
        m_cards->setCurrentRow(0);
    layout->addWidget(m_cards, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_cards, &QListWidget::itemActivated, this, &QDialog::accept);
    layout->addWidget(buttons);
    resize(3 * (thumb.width() + 24) + 60, 640);
}

const core::Exercise* TrainingGallery::chosen() const
{
    const QListWidgetItem* item = m_cards->currentItem();
    if (!item)
        return nullptr;
    return &m_exercises.at(static_cast<std::size_t>(item->data(Qt::UserRole).toInt()));
}

bool startStudentMode(QMainWindow* window, CaseDocument* doc, const core::Exercise& exercise,
                      QString* error)
{
    // The document never holds a hidden value: it gets the student's copy (pulse tables
    // inline), whose solve and fit it does not run in student mode: the student runs them
    // with the solve and fit panels, and the parameter panel shows the hidden inputs as "?".
    const std::string text = core::writeCase(core::stripExercise(exercise).c);
    if (!doc->openText(QByteArray::fromStdString(text), QString::fromStdString(exercise.spec.title),
                       error))
        return false;
    if (auto* old = window->findChild<QDockWidget*>(kDockName)) {
        window->removeDockWidget(old);
        old->deleteLater();
    }
    auto* dock = new QDockWidget(QDockWidget::tr("Exercise"), window);
    dock->setObjectName(kDockName);
    dock->setWidget(new TaskPanel(exercise, dock));
    window->addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->show();
    // The tasks are what the student works on: half the right column, not the little the
    // results leave (at 1366 x 738 the brief and the first task did not fit).
    window->resizeDocks({dock}, {window->height() / 2}, Qt::Vertical);
    return true;
}

void openTrainingGallery(QMainWindow* window, CaseDocument* doc)
{
    QString error;
    TrainingGallery gallery(bundledExercises(&error), window);
    if (!error.isEmpty())
        QMessageBox::warning(window, TrainingGallery::tr("Training Gallery"), error);
    if (gallery.exec() != QDialog::Accepted || !gallery.chosen())
        return;
    if (doc->isModified() &&
        QMessageBox::question(
            window, TrainingGallery::tr("Training Gallery"),
            TrainingGallery::tr("Discard the unsaved changes of the open case?")) !=
            QMessageBox::Yes)
        return;
    if (!startStudentMode(window, doc, *gallery.chosen(), &error))
        QMessageBox::warning(window, TrainingGallery::tr("Training Gallery"), error);
}

} // namespace trajecta::ui
