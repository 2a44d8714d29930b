// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The case workspace: the scene and plots in the centre, the parameters on the left, the
// results, fit and solve on the right. It wires the panels to one CaseDocument and owns
// the file actions; each panel knows only the document.

#include <QMainWindow>
#include <QPointer>

#include <memory>

class QAction;
class QActionGroup;
class QMenu;
class QTabWidget;

namespace trajecta::ui {

class Autosave;
class CaseDocument;
class EdrWorkspace;
class FitPanel;
class ParameterPanel;
class PlotsPanel;
class ResultsPanel;
class SceneView;
class SolvePanel;
class ReportWriter;
struct ReportOptions;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    CaseDocument* document() const { return m_doc; }
    ParameterPanel* parameterPanel() const { return m_parameters; }
    SceneView* sceneView() const { return m_scene; }
    PlotsPanel* plotsPanel() const { return m_plots; }
    ResultsPanel* resultsPanel() const { return m_results; }
    FitPanel* fitPanel() const { return m_fit; }
    SolvePanel* solvePanel() const { return m_solve; }
    /// The workspaces: tab 0 pedestrian (the docks of this window), tab 1 EDR (its own docks).
    QTabWidget* workspaces() const { return m_workspaces; }
    EdrWorkspace* edrWorkspace() const { return m_edr; }
    /// Starts a new untitled EDR case (File > New > EDR Case), asking to save first.
    void newEdrCase();

    /// Opens a case file; errors are shown in a message box unless `quiet`.
    bool openFile(const QString& path, bool quiet = false);
    /// Opens a bundled example by file name ("arc-csi-2017-s8.trajecta.json").
    bool openExample(const QString& fileName);
    /// Brings a right-hand panel to the front: "results", "fit" or "solve" (screenshots).
    bool raisePanel(const QString& name);
    /// Writes the report of the open case (its current state and units) as a PDF.
    bool exportReport(const QString& path, QString* error = nullptr);
    /// The bundled example files.
    static QStringList exampleNames();
    /// The window's starting size on a screen whose available area is `available`: the
    /// design size where it fits, else what the screen has room for.
    static QSize defaultSize(const QSize& available);
    /// The file name Save As offers: the file's, or the case title without characters a
    /// file system refuses (':' '/' '\\' '*' '?' '"' '<' '>' '|').
    QString suggestedFileName() const;
    /// Docks, toolbar and splitter back to where a first start puts them (View > Reset Layout).
    void resetLayout();
    /// The Case Details dialog (title, investigator, date, notes): one undo step on OK.
    void editCaseDetails();
    /// Help > Manual: the bundled manual in a browser window.
    void showManual();
    /// The autosave of the open case (document/autosave.h).
    Autosave* autosave() const { return m_autosave; }
    /// At start: offers the work of a session that crashed or was killed (Recover, Discard
    /// or Later, in a box named "RecoveryBox"). True when work was recovered.
    bool offerRecovery();
    /// Edit > Settings; applies the unit system, recent-list length and autosave interval.
    void showSettings();

protected:
    void changeEvent(QEvent* e) override;
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void createActions();
    void createDocks();
    /// createActions(), remembering what it added, so that a language switch can replace it.
    void createChrome();
    /// The window in the language now installed (QEvent::LanguageChange): menus, tool bar,
    /// dock and tab titles and the panels, made anew from the document; the layout, the
    /// current tab, the selections, the unit system and the undo stack stay.
    void retranslate();
    void rebuildCentre();
    /// False when the EDR workspace was kept: its Monte Carlo panel holds a result or a run.
    bool rebuildEdrWorkspace();
    void connectScene();
    void updateTitle();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    bool maybeSave();
    bool save();
    bool saveAs();
    void open();
    void revert();
    void newCase();
    void about();
    void exportReport();
    void printReport();
    void printPreview();
    ReportOptions reportOptions() const;
    /// The report of the open case in its current state and units.
    std::unique_ptr<ReportWriter> reportWriter() const;

    CaseDocument* m_doc;
    ParameterPanel* m_parameters = nullptr;
    SceneView* m_scene = nullptr;
    PlotsPanel* m_plots = nullptr;
    ResultsPanel* m_results = nullptr;
    FitPanel* m_fit = nullptr;
    SolvePanel* m_solve = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QAction* m_revert = nullptr;
    QAction* m_imperial = nullptr;
    QAction* m_metric = nullptr;
    Autosave* m_autosave = nullptr;
    /// Shows the workspace of each section the case has: an EDR-only case opens in the EDR
    /// workspace, a case with both sections shows both tabs.
    void updateWorkspaces();
    /// The pedestrian docks belong to the pedestrian workspace: hidden while the EDR one shows.
    void workspaceChanged(int index);
    QTabWidget* m_workspaces = nullptr;
    EdrWorkspace* m_edr = nullptr;
    QList<QDockWidget*> m_pedestrianDocks; ///< the docks that were open when the EDR tab came
    QByteArray m_defaultState;
    QList<int> m_defaultCentreSizes;
    QList<QPointer<QObject>> m_chrome; ///< what createActions() added to the window
    bool m_retranslatePending = false;
};

} // namespace trajecta::ui
