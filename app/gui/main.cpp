// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

// trajecta: the desktop application. Argument parsing only; the window is in ui/.

#include "document/casedocument.h"
#include "edr/edrworkspace.h"
#include "edr/vehiclediagramview.h"
#include "i18n/i18n.h"
#include "mainwindow.h"
#include "panels/fitpanel.h"
#include "views/sceneview.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QIcon>
#include <QPointer>
#include <QTimer>

#include <cstdio>
#include <functional>

namespace {

/// Reports the first paint of a widget once (start-up measurement and screenshots).
class FirstPaint : public QObject {
public:
    explicit FirstPaint(std::function<void()> done) : m_done(std::move(done)) {}
    bool eventFilter(QObject* o, QEvent* e) override
    {
        if (e->type() == QEvent::Paint && m_done) {
            auto done = std::move(m_done);
            m_done = nullptr;
            // After this paint has finished.
            QTimer::singleShot(0, o, done);
        }
        return false;
    }

private:
    std::function<void()> m_done;
};

} // namespace

int main(int argc, char* argv[])
{
    QElapsedTimer sinceStart;
    sinceStart.start();
    // --help and --version print and quit: they need no display (a terminal over ssh, a
    // script), so they run on the offscreen platform unless the user chose one.
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if ((arg == "--help" || arg == "-h" || arg == "-?" || arg == "--help-all" ||
             arg == "--version" || arg == "-v") &&
            !qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Trajecta"));
    QApplication::setOrganizationName(QStringLiteral("Trajecta"));
    QApplication::setApplicationVersion(QStringLiteral(TRAJECTA_VERSION));
    // The installed desktop entry and icon (packaging/), so that docks, task bars and
    // Wayland compositors show Trajecta's name and icon for this window.
    QGuiApplication::setDesktopFileName(QStringLiteral(TRAJECTA_APP_ID));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/" TRAJECTA_APP_ID ".svg")));

    // Trajecta's and Qt's translations: the language of the settings, or the system's.
    trajecta::ui::installTranslatorsFromSettings();

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Traffic-crash reconstruction: pedestrian throw "
                                        "(Han-Brach) with scene diagram and live plots."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("case"),
                                 QApplication::translate("main", "Case file to open "
                                                                 "(.trajecta.json). Without "
                                                                 "one, the bundled S8 example "
                                                                 "opens."));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QApplication::translate("main", "Render the main window to FILE (PNG) and quit."),
        QStringLiteral("FILE"));
    const QCommandLineOption measure(
        QStringLiteral("measure-startup"),
        QApplication::translate("main", "Print the time from start to the first paint and "
                                        "quit."));
    const QCommandLineOption units(
        QStringLiteral("units"),
        QApplication::translate("main", "Show the case in 'imperial' or 'metric' units."),
        QStringLiteral("SYSTEM"));
    const QCommandLineOption size(QStringLiteral("size"),
                                  QApplication::translate("main", "Window size WxH."),
                                  QStringLiteral("WxH"));
    const QCommandLineOption panel(
        QStringLiteral("panel"),
        QApplication::translate("main",
                                "Bring the 'results', 'fit' or 'solve' panel to the front."),
        QStringLiteral("NAME"));
    const QCommandLineOption runFit(
        QStringLiteral("run-fit"),
        QApplication::translate("main", "Run the case's fit at start (with --panel fit)."));
    const QCommandLineOption language(
        QStringLiteral("language"),
        QApplication::translate("main", "Show the interface in LANGUAGE ('en', 'de' or 'es') "
                                        "for this run, whatever the settings say."),
        QStringLiteral("LANGUAGE"));
    parser.addOptions({screenshot, measure, units, size, panel, runFit, language});
    parser.process(app);
    if (parser.isSet(language))
        trajecta::ui::installTranslators(parser.value(language));

    trajecta::ui::MainWindow window;
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty()) {
        if (!window.openFile(files.first(), true))
            std::fprintf(
                stderr, "trajecta: %s\n",
                qPrintable(
                    QApplication::translate("main", "could not open %1").arg(files.first())));
    } else {
        window.openExample(QStringLiteral("arc-csi-2017-s8.trajecta.json"));
    }
    if (parser.isSet(units)) {
        try {
            window.document()->setUnitSystem(
                trajecta::core::parseUnitSystem(parser.value(units).toStdString()));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "trajecta: --units: %s\n", e.what());
            return 2;
        }
    }
    if (parser.isSet(size)) {
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        if (wh.size() == 2)
            window.resize(wh[0].toInt(), wh[1].toInt());
    }

    if (parser.isSet(panel) && !window.raisePanel(parser.value(panel))) {
        std::fprintf(stderr, "trajecta: --panel: %s\n",
                     qPrintable(QApplication::translate("main", "expected results, fit or solve")));
        return 2;
    }
    if (parser.isSet(runFit))
        window.fitPanel()->runFit();

    const bool shot = parser.isSet(screenshot);
    const bool timing = parser.isSet(measure);
    FirstPaint firstPaint([&] {
        if (timing)
            std::printf("first paint after %lld ms\n",
                        static_cast<long long>(sinceStart.elapsed()));
        if (shot) {
            // Let the charts and docks settle their layout before grabbing.
            QTimer::singleShot(300, &window, [&] {
                if (window.fitPanel()->isRunning()) {
                    QEventLoop wait;
                    QObject::connect(window.fitPanel(), &trajecta::ui::FitPanel::fitFinished, &wait,
                                     &QEventLoop::quit);
                    wait.exec();
                    QCoreApplication::processEvents();
                }
                const QString path = parser.value(screenshot);
                if (!window.grab().save(path)) {
                    std::fprintf(
                        stderr, "trajecta: %s\n",
                        qPrintable(QApplication::translate("main", "cannot write %1").arg(path)));
                    QApplication::exit(1);
                    return;
                }
                QApplication::exit(0);
            });
        } else if (timing) {
            QApplication::exit(0);
        }
    });
    if (shot || timing)
        // An EDR-only case shows the EDR workspace: its diagram paints first there.
        (window.document()->hasPedestrian() ? window.sceneView()->viewport()
                                            : window.edrWorkspace()->diagram()->viewport())
            ->installEventFilter(&firstPaint);
    window.show();
    // Work a crashed or killed session left behind (ui/document/autosave.h).
    if (!shot && !timing)
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return QApplication::exec();
}
