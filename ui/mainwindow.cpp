// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "mainwindow.h"

#include "about/aboutdialog.h"
#include "document/analysisrunner.h"
#include "document/autosave.h"
#include "document/casedocument.h"
#include "document/pulsefiles.h"
#include "document/settings.h"
#include "edr/edreditorpanel.h"
#include "edr/edrmontecarlopanel.h"
#include "edr/edrworkspace.h"
#include "i18n/i18n.h"
#include "panels/fitpanel.h"
#include "panels/parameterpanel.h"
#include "panels/plotspanel.h"
#include "panels/resultspanel.h"
#include "panels/solvepanel.h"
#include "report/reportwriter.h"
#include "settings/settingsdialog.h"
#include "training/saveexercisedialog.h"
#include "training/taskpanel.h"
#include "training/traininggallery.h"
#include "views/sceneview.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <memory>

namespace trajecta::ui {

namespace {

/// Asks before a save overwrites a case file that someone else changed since it was opened
/// or last saved (a box named "ChangedOnDiskBox").
bool confirmOverwriteChanged(QWidget* parent, const QString& path)
{
    QMessageBox box(QMessageBox::Warning, MainWindow::tr("File changed on disk"),
                    MainWindow::tr("%1 was changed on disk since it was opened or last saved.")
                        .arg(QDir::toNativeSeparators(path)),
                    QMessageBox::Cancel, parent);
    box.setObjectName(QStringLiteral("ChangedOnDiskBox"));
    box.setInformativeText(MainWindow::tr("Overwrite those changes with this case? The file on "
                                          "disk is kept as %1.")
                               .arg(QFileInfo(backupPath(path)).fileName()));
    QPushButton* overwrite =
        box.addButton(MainWindow::tr("&Overwrite"), QMessageBox::DestructiveRole);
    overwrite->setObjectName(QStringLiteral("overwrite"));
    box.button(QMessageBox::Cancel)->setObjectName(QStringLiteral("cancel"));
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    return box.clickedButton() == overwrite;
}

/// The report's paper: the user's choice (Edit > Settings), else the locale's.
QPageSize::PageSizeId reportPageSize()
{
    const QString paper = settings::paperSize.get();
    if (paper == QLatin1String("A4"))
        return QPageSize::A4;
    if (paper == QLatin1String("Letter"))
        return QPageSize::Letter;
    return defaultReportPageSize();
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_doc(new CaseDocument(this))
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    auto* centre = new QSplitter(Qt::Vertical, this);
    centre->setObjectName(QStringLiteral("CentreSplitter"));
    m_scene = new SceneView(m_doc, centre);
    m_plots = new PlotsPanel(m_doc, centre);
    centre->setStretchFactor(0, 4);
    centre->setStretchFactor(1, 5);
    centre->setSizes({290, 610});
    // Two workspaces in tabs: the pedestrian one (the centre here, its docks this window's)
    // and the EDR one (a window of its own with its docks).
    m_workspaces = new QTabWidget(this);
    m_workspaces->setObjectName(QStringLiteral("Workspaces"));
    m_workspaces->setDocumentMode(true);
    m_workspaces->addTab(centre, tr("Pedestrian"));
    m_edr = new EdrWorkspace(m_doc, m_workspaces);
    m_workspaces->addTab(m_edr, tr("EDR"));
    setCentralWidget(m_workspaces);
    connect(m_workspaces, &QTabWidget::currentChanged, this, &MainWindow::workspaceChanged);
    connect(m_doc, &CaseDocument::caseReset, this, &MainWindow::updateWorkspaces);
    updateWorkspaces();

    createDocks();
    createChrome();

    connect(m_doc, &CaseDocument::modifiedChanged, this, &QWidget::setWindowModified);
    connect(m_doc, &CaseDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &CaseDocument::detailsChanged, this, &MainWindow::updateTitle);
    connectScene();
    connect(m_doc, &CaseDocument::caseReset, this, &MainWindow::updateTitle);
    connect(m_doc, &CaseDocument::unitSystemChanged, this, [this] {
        m_imperial->setChecked(m_doc->unitSystem() == core::UnitSystem::Imperial);
        m_metric->setChecked(m_doc->unitSystem() == core::UnitSystem::Metric);
    });
    connect(m_doc, &CaseDocument::caseReset, this, [this] {
        m_imperial->setChecked(m_doc->unitSystem() == core::UnitSystem::Imperial);
        m_metric->setChecked(m_doc->unitSystem() != core::UnitSystem::Imperial);
    });
    updateTitle();
    updateRecentMenu();

    // The layout a first start has, for View > Reset Layout; the size from the screen the
    // window opens on, so that it fits a 1366 x 768 laptop as well as a large monitor.
    m_defaultState = saveState();
    m_defaultCentreSizes = centre->sizes();
    const QSize available = screen()->availableGeometry().size();
    resize(defaultSize(available));
    const QByteArray geometry = settings::windowGeometry.get();
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    // A size saved on a larger screen (or grown by an earlier version) is cut to this one.
    if (width() > available.width() || height() > available.height())
        resize(defaultSize(available));
    const QByteArray state = settings::windowState.get();
    if (!state.isEmpty())
        restoreState(state);
    statusBar()->showMessage(tr("Ready"), 2000);

    // Unsaved work is kept every few seconds, so that a crash loses nothing; a new case
    // starts in the user's unit system.
    m_autosave = new Autosave(m_doc, this);
    connect(m_autosave, &Autosave::autosaveFailed, this,
            [this](const QString& error) { statusBar()->showMessage(error, 10000); });
    try {
        m_doc->setUnitSystem(core::parseUnitSystem(settings::unitSystem.get().toStdString()));
    } catch (const std::exception&) {
        // An unknown name in the settings file: the built-in default stays.
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks()
{
    // Called again on a language switch: the docks stay (and with them the layout), their
    // titles and panels are made anew.
    const bool first =
        !findChild<QDockWidget*>(QStringLiteral("ParametersDock"), Qt::FindDirectChildrenOnly);
    auto dock = [this](const QString& title, const QString& name, QWidget* w,
                       Qt::DockWidgetArea area) {
        if (auto* d = findChild<QDockWidget*>(name, Qt::FindDirectChildrenOnly)) {
            d->setWindowTitle(title);
            QWidget* old = d->widget();
            d->setWidget(w);
            delete old;
            return d;
        }
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    m_parameters = new ParameterPanel(m_doc);
    QScrollArea* scroll = parameterScrollArea(m_parameters);
    scroll->setAccessibleName(tr("Parameters"));
    dock(tr("Parameters"), QStringLiteral("ParametersDock"), scroll, Qt::LeftDockWidgetArea);

    m_results = new ResultsPanel(m_doc);
    auto* results =
        dock(tr("Results"), QStringLiteral("ResultsDock"), m_results, Qt::RightDockWidgetArea);
    m_fit = new FitPanel(m_doc);
    auto* fit = dock(tr("Fit"), QStringLiteral("FitDock"), m_fit, Qt::RightDockWidgetArea);
    m_solve = new SolvePanel(m_doc);
    auto* solve = dock(tr("Solve"), QStringLiteral("SolveDock"), m_solve, Qt::RightDockWidgetArea);
    if (!first)
        return;
    tabifyDockWidget(results, fit);
    tabifyDockWidget(fit, solve);
    results->raise();
    resizeDocks({results}, {400}, Qt::Horizontal);
}

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName(QStringLiteral("MainToolBar"));
    tb->setToolButtonStyle(Qt::ToolButtonTextOnly);

    auto action = [this](const QString& text, QKeySequence key, auto slot) {
        auto* a = new QAction(text, this);
        if (!key.isEmpty())
            a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    QAction* newAct = action(tr("&New Pedestrian Case"), QKeySequence::New, [this] { newCase(); });
    QAction* newEdrAct = action(tr("New E&DR Case"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N),
                                [this] { newEdrCase(); });
    auto* newMenu = new QMenu(tr("New"), this);
    newMenu->addAction(newAct);
    newMenu->addAction(newEdrAct);
    QAction* openAct = action(tr("&Open\u2026"), QKeySequence::Open, [this] { open(); });
    QAction* saveAct = action(tr("&Save"), QKeySequence::Save, [this] { save(); });
    QAction* saveAsAct = action(tr("Save &As\u2026"), QKeySequence(), [this] { saveAs(); });
    {
        // Ctrl+Shift+S everywhere (the platform's key, where it has one, too).
        QList<QKeySequence> keys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)};
        for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::SaveAs))
            if (!keys.contains(k))
                keys << k;
        saveAsAct->setShortcuts(keys);
    }
    m_revert = action(tr("Re&vert"), QKeySequence(), [this] { revert(); });
    QAction* quitAct = action(tr("&Quit"), QKeySequence::Quit, [this] { close(); });
    QAction* exportAct =
        action(tr("&Export Report as PDF\u2026"), QKeySequence(), [this] { exportReport(); });
    QAction* printAct = action(tr("&Print\u2026"), QKeySequence::Print, [this] { printReport(); });
    QAction* previewAct =
        action(tr("Print Previe&w\u2026"), QKeySequence(), [this] { printPreview(); });
    file->addAction(newAct);
    file->addAction(newEdrAct);
    file->addAction(openAct);
    QMenu* examples = file->addMenu(tr("Open E&xample"));
    for (const QString& name : exampleNames())
        examples->addAction(name, this, [this, name] {
            if (maybeSave())
                openExample(name);
        });
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(saveAct);
    file->addAction(saveAsAct);
    file->addAction(tr("Save as Exer&cise\u2026"), this, [this] { saveAsExercise(this, m_doc); });
    file->addAction(m_revert);
    file->addSeparator();
    file->addAction(exportAct);
    file->addAction(previewAct);
    file->addAction(printAct);
    file->addSeparator();
    file->addAction(quitAct);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_doc->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_doc->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(action(tr("Case &Details\u2026"), QKeySequence(Qt::CTRL | Qt::Key_D),
                           [this] { editCaseDetails(); }));
    edit->addSeparator();
    edit->addAction(
        action(tr("&Settings\u2026"), QKeySequence::Preferences, [this] { showSettings(); }));

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    auto* units = new QActionGroup(this);
    m_imperial = new QAction(tr("&Imperial units"), units);
    m_metric = new QAction(tr("&Metric units"), units);
    for (QAction* a : {m_imperial, m_metric}) {
        a->setCheckable(true);
        m_viewMenu->addAction(a);
    }
    m_imperial->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    m_metric->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    m_imperial->setChecked(m_doc->unitSystem() == core::UnitSystem::Imperial);
    m_metric->setChecked(!m_imperial->isChecked());
    connect(m_imperial, &QAction::triggered, this,
            [this] { m_doc->setUnitSystem(core::UnitSystem::Imperial); });
    connect(m_metric, &QAction::triggered, this,
            [this] { m_doc->setUnitSystem(core::UnitSystem::Metric); });
    m_viewMenu->addSeparator();
    QAction* zoomIn = action(tr("&Zoom In"), QKeySequence::ZoomIn, [this] { m_scene->zoomIn(); });
    QAction* zoomOut =
        action(tr("Zoom &Out"), QKeySequence::ZoomOut, [this] { m_scene->zoomOut(); });
    QAction* fitView = action(tr("&Fit Scene to View"), QKeySequence(Qt::CTRL | Qt::Key_0),
                              [this] { m_scene->fitToView(); });
    m_viewMenu->addAction(zoomIn);
    m_viewMenu->addAction(zoomOut);
    m_viewMenu->addAction(fitView);
    m_viewMenu->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>())
        m_viewMenu->addAction(d->toggleViewAction());
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(action(tr("&Reset Layout"), QKeySequence(), [this] { resetLayout(); }));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(action(tr("&Manual"), QKeySequence::HelpContents, [this] { showManual(); }));
    help->addAction(tr("&Training Gallery..."), this, [this] { openTrainingGallery(this, m_doc); });
    help->addAction(tr("&About Trajecta"), this, &MainWindow::about);

    // The toolbar's New offers both kinds of case; a click starts a pedestrian one.
    auto* tbNew = new QAction(tr("New"), this);
    tbNew->setMenu(newMenu);
    connect(tbNew, &QAction::triggered, this, [this] { newCase(); });
    tb->addAction(tbNew);
    tb->addAction(openAct);
    tb->addAction(saveAct);
    tb->addSeparator();
    tb->addAction(undo);
    tb->addAction(redo);
    tb->addSeparator();
    tb->addAction(m_imperial);
    tb->addAction(m_metric);
    tb->addSeparator();
    tb->addAction(fitView);
}

bool MainWindow::raisePanel(const QString& name)
{
    if (m_workspaces->currentIndex() == 1 && m_edr->raisePanel(name))
        return true;
    const QString objectName =
        name.left(1).toUpper() + name.mid(1).toLower() + QStringLiteral("Dock");
    auto* dock = findChild<QDockWidget*>(objectName);
    if (!dock)
        return m_edr->raisePanel(name); // the EDR workspace's docks
    dock->show();
    dock->raise();
    return true;
}

QStringList MainWindow::exampleNames()
{
    return QDir(QStringLiteral(":/examples"))
        .entryList({QStringLiteral("*.trajecta.json")}, QDir::Files, QDir::Name);
}

bool MainWindow::openExample(const QString& fileName)
{
    // From a copy on disk, as an untitled case: the core reads pulse tables from files
    // beside the case, and Save asks where the investigator's copy goes.
    QString error;
    const QString copy = extractExample(fileName, &error);
    QFile f(copy);
    if (copy.isEmpty() || !f.open(QIODevice::ReadOnly)) {
        QMessageBox::warning(this, tr("Example"), error);
        return false;
    }
    if (!m_doc->openText(f.readAll(), fileName, &error, QFileInfo(copy).absolutePath())) {
        QMessageBox::warning(this, tr("Example"), error);
        return false;
    }
    statusBar()->showMessage(tr("Opened the bundled example %1").arg(fileName), 4000);
    return true;
}

bool MainWindow::openFile(const QString& path, bool quiet)
{
    QString error;
    if (!m_doc->open(path, &error)) {
        if (!quiet)
            QMessageBox::warning(this, tr("Open case"), error);
        else
            statusBar()->showMessage(error, 10000);
        return false;
    }
    addRecentFile(m_doc->filePath());
    settings::lastDirectory.set(QFileInfo(path).absolutePath());
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] \u2014 Trajecta").arg(m_doc->displayName()));
    setWindowModified(m_doc->isModified());
    m_revert->setEnabled(!m_doc->filePath().isEmpty());
}

void MainWindow::addRecentFile(const QString& path)
{
    QStringList files = settings::recentFiles.get();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > std::max(settings::recentFilesLength.get(), 1))
        files.removeLast();
    settings::recentFiles.set(files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files =
        settings::recentFiles.get().mid(0, std::max(settings::recentFilesLength.get(), 0));
    int i = 1;
    for (const QString& f : files) {
        const QString text = QStringLiteral("&%1 %2").arg(i++).arg(QFileInfo(f).fileName());
        QAction* a = m_recentMenu->addAction(text, this, [this, f] {
            if (maybeSave())
                openFile(f);
        });
        a->setToolTip(QDir::toNativeSeparators(f));
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

bool MainWindow::maybeSave()
{
    if (!m_doc->isModified())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_doc->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::save()
{
    if (m_doc->filePath().isEmpty())
        return saveAs();
    if (m_doc->changedOnDisk() && !confirmOverwriteChanged(this, m_doc->filePath()))
        return false;
    QString error;
    if (!m_doc->save(m_doc->filePath(), &error)) {
        QMessageBox::warning(this, tr("Save case"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_doc->filePath()), 4000);
    return true;
}

bool MainWindow::saveAs()
{
    QString suggested = m_doc->filePath();
    if (suggested.isEmpty())
        suggested = QDir(settings::lastDirectory.get()).filePath(suggestedFileName());
    if (!suggested.endsWith(QLatin1String(".json")))
        suggested += QStringLiteral(".trajecta.json");
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save case as"), suggested, tr("Trajecta cases (*.trajecta.json);;JSON (*.json)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QLatin1String(".json")))
        path += QStringLiteral(".trajecta.json");
    if (QFileInfo(path).absoluteFilePath() == m_doc->filePath() && m_doc->changedOnDisk() &&
        !confirmOverwriteChanged(this, path))
        return false;
    QString error;
    if (!m_doc->save(path, &error)) {
        QMessageBox::warning(this, tr("Save case"), error);
        return false;
    }
    addRecentFile(m_doc->filePath());
    settings::lastDirectory.set(QFileInfo(path).absolutePath());
    return true;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open case"), settings::lastDirectory.get(),
                                     tr("Trajecta cases (*.trajecta.json);;JSON (*.json)"));
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::revert()
{
    if (m_doc->filePath().isEmpty())
        return;
    if (m_doc->isModified() &&
        QMessageBox::question(
            this, tr("Revert"),
            tr("Discard every change since %1 was last saved?").arg(m_doc->displayName())) !=
            QMessageBox::Yes)
        return;
    QString error;
    if (!m_doc->revert(&error))
        QMessageBox::warning(this, tr("Revert"), error);
}

void MainWindow::newCase()
{
    if (maybeSave())
        m_doc->newCase();
}

void MainWindow::newEdrCase()
{
    if (maybeSave())
        m_doc->newEdrCase();
}

void MainWindow::updateWorkspaces()
{
    const bool pedestrian = m_doc->hasPedestrian(), edr = m_doc->hasEdr();
    m_workspaces->setTabEnabled(0, pedestrian);
    m_workspaces->setTabEnabled(1, edr);
    m_workspaces->setTabToolTip(0, pedestrian ? QString()
                                              : tr("The case has no pedestrian analysis."));
    m_workspaces->setTabToolTip(1, edr ? QString() : tr("The case has no EDR analysis."));
    if (!pedestrian && edr)
        m_workspaces->setCurrentIndex(1);
    else if (!edr)
        m_workspaces->setCurrentIndex(0);
    workspaceChanged(m_workspaces->currentIndex());
}

void MainWindow::workspaceChanged(int index)
{
    // Only the workspace on show sets the window's minimum size: a hidden page's docks and
    // maps must not make the window wider than a laptop's screen (QStackedWidget otherwise
    // takes the largest minimum of all its pages).
    for (int i = 0; i < m_workspaces->count(); ++i) {
        QWidget* page = m_workspaces->widget(i);
        const auto policy = i == index ? QSizePolicy::Preferred : QSizePolicy::Ignored;
        page->setSizePolicy(policy, policy);
        page->updateGeometry();
    }
    const QList<QDockWidget*> docks = findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly);
    if (index == 1) {
        for (QDockWidget* d : docks)
            if (!d->isHidden()) { // shown, or to be shown with the window
                m_pedestrianDocks << d;
                d->hide();
            }
    } else {
        for (QDockWidget* d : std::as_const(m_pedestrianDocks))
            d->show();
        m_pedestrianDocks.clear();
    }
}

ReportOptions MainWindow::reportOptions() const
{
    ReportOptions o;
    // The Monte Carlo of the user's defaults where the case sets none, as in the document.
    o.run = desktopRunOptions(m_doc->caseData());
    o.run.units = m_doc->unitSystem();
    o.pageSize = reportPageSize();
    o.caseFileName = m_doc->filePath().isEmpty() ? m_doc->displayName()
                                                 : QFileInfo(m_doc->filePath()).fileName();
    // Student mode: the work on the exercise, as the task panel holds it.
    if (auto* panel = findChild<TaskPanel*>(); panel && m_doc->isStudentMode())
        o.exercise = panel->report();
    return o;
}

std::unique_ptr<ReportWriter> MainWindow::reportWriter() const
{
    // The analysis the document already holds, when it is the full analysis of the case as
    // it is: the report then shows the very numbers on screen, with no second fit or Monte
    // Carlo. A case with an EDR section is analysed by the report (the document analyses
    // only the pedestrian section).
    const core::Case& c = m_doc->caseData();
    if (m_doc->isStudentMode() && (!m_doc->hasFullAnalysis() || m_edr->isConcealed())) {
        // Student mode: the report shows what the student has computed, no more: without
        // the fit, solve and Monte Carlo the student has not run (they would find the
        // answers), and without the EDR results while the workspace conceals them.
        core::Case shown = c;
        core::CaseAnalysis analysis;
        if (c.pedestrian) {
            analysis.pedestrian = m_doc->analysis(); // the full one once the student ran it
            analysis.diagnostics = analysis.pedestrian->diagnostics;
        }
        if (m_edr->isConcealed())
            shown.edr.reset();
        else if (c.edr)
            return std::make_unique<ReportWriter>(c, reportOptions());
        return std::make_unique<ReportWriter>(shown, analysis, reportOptions());
    }
    if (m_doc->hasFullAnalysis() && !c.edr) {
        core::CaseAnalysis analysis;
        analysis.pedestrian = m_doc->analysis();
        analysis.diagnostics = analysis.pedestrian->diagnostics;
        return std::make_unique<ReportWriter>(c, analysis, reportOptions());
    }
    return std::make_unique<ReportWriter>(c, reportOptions());
}

bool MainWindow::exportReport(const QString& path, QString* error)
{
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const std::unique_ptr<ReportWriter> writer = reportWriter();
    const bool ok = writer->writePdf(path, error);
    QApplication::restoreOverrideCursor();
    return ok;
}

void MainWindow::exportReport()
{
    QString suggestion = m_doc->filePath();
    if (suggestion.endsWith(QLatin1String(".trajecta.json")))
        suggestion.chop(int(qstrlen(".trajecta.json")));
    suggestion = suggestion.isEmpty() ? m_doc->displayName() + QStringLiteral(".pdf")
                                      : suggestion + QStringLiteral(".pdf");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Report as PDF"), suggestion,
                                                      tr("PDF files (*.pdf)"));
    if (path.isEmpty())
        return;
    QString error;
    if (exportReport(path, &error))
        statusBar()->showMessage(tr("Report written to %1").arg(path), 5000);
    else
        QMessageBox::warning(this, tr("Export Report"), error);
}

void MainWindow::printReport()
{
    QPrinter printer(QPrinter::HighResolution);
    printer.setPageSize(QPageSize(reportPageSize()));
    printer.setDocName(m_doc->displayName());
    QPrintDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print Report"));
    if (dialog.exec() != QDialog::Accepted)
        return;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const std::unique_ptr<ReportWriter> writer = reportWriter();
    const int pages = writer->render(&printer);
    QApplication::restoreOverrideCursor();
    if (pages == 0)
        QMessageBox::warning(this, tr("Print Report"), tr("The printer could not be started."));
}

QSize MainWindow::defaultSize(const QSize& available)
{
    // The design size, or what the screen has room for (a margin for the window frame).
    return {std::min(1600, available.width() - 16), std::min(1000, available.height() - 40)};
}

QString MainWindow::suggestedFileName() const
{
    if (!m_doc->filePath().isEmpty())
        return QFileInfo(m_doc->filePath()).fileName();
    // Characters Windows refuses, and '/': a title such as "S8: wrap" gives "S8 - wrap".
    QString name = m_doc->displayName();
    name.replace(QRegularExpression(QStringLiteral("\\s*[:/\\\\*?\"<>|]+\\s*")),
                 QStringLiteral(" - "));
    name = name.simplified();
    while (name.endsWith(QLatin1Char('.')) || name.endsWith(QLatin1Char('-')))
        name = name.chopped(1).trimmed();
    return name.isEmpty() ? tr("case") : name;
}

void MainWindow::resetLayout()
{
    restoreState(m_defaultState);
    for (QDockWidget* d : findChildren<QDockWidget*>())
        d->show();
    raisePanel(QStringLiteral("results"));
    if (auto* centre = findChild<QSplitter*>(QStringLiteral("CentreSplitter")))
        centre->setSizes(m_defaultCentreSizes);
    if (auto* params = findChild<QDockWidget*>(QStringLiteral("ParametersDock")))
        resizeDocks({params}, {params->widget()->minimumSizeHint().width()}, Qt::Horizontal);
    if (auto* results = findChild<QDockWidget*>(QStringLiteral("ResultsDock")))
        resizeDocks({results}, {std::min(400, width() / 4)}, Qt::Horizontal);
    if (!isMaximized() && !isFullScreen())
        resize(defaultSize(screen()->availableGeometry().size()));
}

void MainWindow::editCaseDetails()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Case Details"));
    auto* form = new QFormLayout;
    const CaseDocument::Details old = m_doc->details();
    auto* title = new QLineEdit(old.title, &dialog);
    auto* investigator = new QLineEdit(old.investigator, &dialog);
    investigator->setObjectName(QStringLiteral("DetailsInvestigator"));
    auto* agency = new QLineEdit(old.agency, &dialog);
    agency->setObjectName(QStringLiteral("DetailsAgency"));
    auto* date = new QLineEdit(old.date, &dialog);
    date->setPlaceholderText(tr("YYYY-MM-DD"));
    auto* notes = new QPlainTextEdit(old.notes, &dialog);
    notes->setTabChangesFocus(true);
    form->addRow(tr("&Title:"), title);
    form->addRow(tr("&Investigator:"), investigator);
    form->addRow(tr("&Agency:"), agency);
    form->addRow(tr("&Date:"), date);
    form->addRow(tr("&Notes:"), notes);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addLayout(form);
    layout->addWidget(buttons);
    dialog.resize(520, 360);
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_doc->setDetails({title->text().trimmed(), investigator->text().trimmed(),
                       agency->text().trimmed(), date->text().trimmed(), notes->toPlainText()});
}

void MainWindow::showManual()
{
    // One browser window, kept: a second Help > Manual brings it to the front.
    auto* browser = findChild<QTextBrowser*>(QStringLiteral("ManualBrowser"));
    if (!browser) {
        browser = new QTextBrowser(this);
        browser->setObjectName(QStringLiteral("ManualBrowser"));
        browser->setWindowFlag(Qt::Window);
        browser->setWindowTitle(tr("Trajecta Manual"));
        browser->setOpenExternalLinks(true);
        browser->setSearchPaths({QStringLiteral(":/manual")});
        browser->setSource(QUrl(QStringLiteral("qrc:/manual/README.md")),
                           QTextDocument::MarkdownResource);
        const QSize avail = screen()->availableGeometry().size();
        browser->resize(std::min(900, avail.width() - 40), std::min(800, avail.height() - 60));
    }
    browser->show();
    browser->raise();
    browser->activateWindow();
}

void MainWindow::printPreview()
{
    QPrinter printer(QPrinter::HighResolution);
    printer.setPageSize(QPageSize(reportPageSize()));
    printer.setDocName(m_doc->displayName());
    QPrintPreviewDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print Preview"));
    // The report is laid out once and painted on each request (zoom, page setup).
    const std::unique_ptr<ReportWriter> writer = reportWriter();
    connect(&dialog, &QPrintPreviewDialog::paintRequested, this,
            [&writer](QPrinter* p) { writer->render(p); });
    const QSize avail = screen()->availableGeometry().size();
    dialog.resize(std::min(1000, avail.width() - 40), avail.height() - 60);
    dialog.exec();
}

void MainWindow::about()
{
    AboutDialog dialog(this);
    dialog.exec();
}

void MainWindow::showSettings()
{
    SettingsDialog dialog(this);
    connect(&dialog, &SettingsDialog::recentFilesCleared, this, &MainWindow::updateRecentMenu);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const SettingsDialog::Changes& c = dialog.changes();
    // The unit system through the View menu's switch: a view of the same values.
    if (c.unitSystem) {
        try {
            m_doc->setUnitSystem(core::parseUnitSystem(settings::unitSystem.get().toStdString()));
        } catch (const std::exception&) {
        }
    }
    // At once: every window and dialog of the program hears QEvent::LanguageChange.
    if (c.language)
        installTranslatorsFromSettings();
    if (c.recentFilesLength)
        updateRecentMenu();
    if (c.autosaveInterval)
        m_autosave->setIntervalSeconds(settings::autosaveIntervalSeconds.get());
}

void MainWindow::createChrome()
{
    // What createActions() adds to this window directly (actions, action groups, the tool
    // bar, the New menu), so that a language switch replaces exactly that.
    QMenuBar* bar = menuBar();
    const QObjectList before = children();
    createActions();
    for (QObject* o : children())
        if (o != bar && !before.contains(o))
            m_chrome << o;
}

void MainWindow::connectScene()
{
    // The scene's cursor readout in the status bar: a message there never sizes the window.
    connect(m_scene, &SceneView::readout, this, [this](const QString& text) {
        if (text.isEmpty())
            statusBar()->clearMessage();
        else
            statusBar()->showMessage(text);
    });
}

void MainWindow::changeEvent(QEvent* e)
{
    // Once per switch, after the event has gone through the widgets (a switch removes and
    // installs translators, and each sends one).
    if (e->type() == QEvent::LanguageChange && !m_retranslatePending) {
        m_retranslatePending = true;
        QMetaObject::invokeMethod(this, &MainWindow::retranslate, Qt::QueuedConnection);
    }
    QMainWindow::changeEvent(e);
}

void MainWindow::retranslate()
{
    if (m_doc->isAnalysing()) {
        // The panels show the analysis' progress: they are made anew once it has ended. Asked
        // again shortly rather than on fullAnalysisFinished, which a cancelled or superseded
        // run never sends (a switch then stayed pending, and every later switch was lost).
        QTimer::singleShot(50, this, &MainWindow::retranslate);
        return;
    }
    m_retranslatePending = false;
    // The findings first, so that the new panels show them in the new language.
    m_doc->retranslate();
    const QByteArray state = saveState();
    const QSize size = this->size();
    const SolvePanel::Mode solveMode = m_solve->mode();
    createDocks();
    m_solve->setMode(solveMode);
    rebuildCentre();
    rebuildEdrWorkspace();
    for (const QPointer<QObject>& o : std::as_const(m_chrome)) {
        if (auto* tb = qobject_cast<QToolBar*>(o.data()))
            removeToolBar(tb);
        delete o.data();
    }
    m_chrome.clear();
    menuBar()->clear();
    qDeleteAll(menuBar()->findChildren<QMenu*>(Qt::FindDirectChildrenOnly));
    createChrome();
    restoreState(state);
    resize(size); // new panels must not grow the window (beyond what their minimum needs)
    m_workspaces->setTabText(0, tr("Pedestrian"));
    m_workspaces->setTabText(1, tr("EDR"));
    updateWorkspaces();
    updateTitle();
    updateRecentMenu();
    // The fit and solve panels show a full analysis when the document announces it: the
    // new ones hear of the one the document holds.
    if (m_doc->hasFullAnalysis())
        emit m_doc->fullAnalysisFinished(true);
}

void MainWindow::rebuildCentre()
{
    auto* centre = findChild<QSplitter*>(QStringLiteral("CentreSplitter"));
    m_scene = new SceneView(m_doc);
    m_plots = new PlotsPanel(m_doc);
    delete centre->replaceWidget(0, m_scene);
    delete centre->replaceWidget(1, m_plots);
    connectScene();
}

bool MainWindow::rebuildEdrWorkspace()
{
    // A Monte Carlo result (or run) lives in its panel, not in the document: that is kept.
    if (m_edr->monteCarlo()->isRunning() || m_edr->monteCarlo()->result())
        return false;
    const QByteArray state = m_edr->saveState();
    const int vehicle = m_edr->vehicles()->current();
    const int recorder = m_edr->recorders()->current();
    const bool concealed = m_edr->isConcealed(); // student mode: results computed or not
    const int current = m_workspaces->currentIndex();
    EdrWorkspace* old = m_edr;
    {
        const QSignalBlocker block(m_workspaces);
        m_edr = new EdrWorkspace(m_doc);
        // A hidden page does not set the window's minimum (workspaceChanged()).
        if (current != 1)
            m_edr->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
        m_workspaces->removeTab(1);
        m_workspaces->insertTab(1, m_edr, tr("EDR"));
        m_workspaces->setCurrentIndex(current);
    }
    delete old;
    m_edr->restoreState(state);
    if (vehicle >= 0)
        m_edr->setVehicle(vehicle);
    if (recorder >= 0)
        m_edr->selectRecorder(recorder);
    if (!concealed)
        m_edr->computeResults();
    return true;
}

bool MainWindow::offerRecovery()
{
    const QList<RecoveryFile> orphans = Autosave::orphans();
    if (orphans.isEmpty())
        return false;
    // The newest first; older ones are offered at the next start.
    const RecoveryFile& r = orphans.first();
    QMessageBox box(QMessageBox::Warning, tr("Recover unsaved work"),
                    tr("Trajecta did not close normally. Unsaved changes to %1 were kept "
                       "on %2.")
                        .arg(r.casePath.isEmpty() ? r.name : QDir::toNativeSeparators(r.casePath),
                             QLocale().toString(r.saved, QLocale::ShortFormat)),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("RecoveryBox"));
    box.setInformativeText(tr("Recover them, or discard them for good?"));
    QPushButton* recover = box.addButton(tr("&Recover"), QMessageBox::AcceptRole);
    recover->setObjectName(QStringLiteral("recover"));
    QPushButton* discard = box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
    discard->setObjectName(QStringLiteral("discard"));
    QPushButton* later = box.addButton(tr("&Later"), QMessageBox::RejectRole);
    later->setObjectName(QStringLiteral("later"));
    box.setDefaultButton(recover);
    box.exec();
    if (box.clickedButton() == discard) {
        Autosave::discard(r);
        return false;
    }
    if (box.clickedButton() != recover)
        return false;
    QString error;
    if (!Autosave::restore(r, m_doc, &error)) {
        QMessageBox::warning(this, tr("Recover unsaved work"), error);
        return false;
    }
    // Into this session's recovery file before the old one goes, so that a second crash
    // does not lose it either.
    if (m_autosave->autosaveNow(&error))
        Autosave::discard(r);
    else
        statusBar()->showMessage(error, 10000);
    statusBar()->showMessage(tr("Recovered the unsaved changes to %1").arg(m_doc->displayName()),
                             5000);
    return true;
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    settings::windowGeometry.set(saveGeometry());
    settings::windowState.set(saveState());
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (e->mimeData()->hasUrls()) {
        for (const QUrl& u : e->mimeData()->urls())
            if (u.isLocalFile() && u.toLocalFile().endsWith(QLatin1String(".json"))) {
                e->acceptProposedAction();
                return;
            }
    }
}

void MainWindow::dropEvent(QDropEvent* e)
{
    for (const QUrl& u : e->mimeData()->urls()) {
        if (u.isLocalFile() && u.toLocalFile().endsWith(QLatin1String(".json"))) {
            e->acceptProposedAction();
            if (maybeSave())
                openFile(u.toLocalFile());
            return;
        }
    }
}

} // namespace trajecta::ui
