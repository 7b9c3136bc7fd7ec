// evmc: the main window without arguments, the headless command-line mode with a command.
#include "evmc/cli/cli.h"
#include "evmc/gui/main_window.h"
#include "evmc/text/language.h"

#include <QFileInfo>
#include <QSettings>

#include <QApplication>
#include <QCoreApplication>

#include <cstdlib>
#include <cstdio>

namespace {
void setIdentity()
{
    QCoreApplication::setOrganizationName(QStringLiteral("EVMC"));
    QCoreApplication::setApplicationName(QStringLiteral("evmc"));
    QCoreApplication::setApplicationVersion(QStringLiteral(EVMC_VERSION));
    // The language chosen in Settings, else the system's (the command line follows it too).
    evmc::app::installTranslators(QSettings().value(QStringLiteral("ui/language")).toString());
}
} // namespace

int main(int argc, char** argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);

    using evmc::app::cli::Needs;
    // `evmc FILE` (a project, script or shape; the desktop entry's %f) opens the window with it.
    const bool openInWindow =
        arguments.size() == 2 && !evmc::app::cli::findCommand(arguments) && QFileInfo(arguments.at(1)).isFile();
    if (!openInWindow && evmc::app::cli::isCommandLine(arguments)) {
        const auto* command = evmc::app::cli::findCommand(arguments);
        const Needs needs = command ? command->needs : Needs::Core;
        if (needs == Needs::Core) {
            // Headless: a core application only, so no platform plugin and no OpenGL are touched.
            QCoreApplication app(argc, argv);
            setIdentity();
            return evmc::app::cli::run(arguments);
        }
        if (needs == Needs::Widgets)
            qputenv("QT_QPA_PLATFORM", "offscreen");
        else if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
                 qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            std::fprintf(stderr, "evmc: %s\n",
                         qPrintable(QCoreApplication::translate(
                             "evmc::app::cli::Text", "no display: this command needs an X or Wayland display for "
                                                     "OpenGL (for example run it under xvfb-run)")));
            return evmc::app::cli::kExitFailure;
        }
        QApplication app(argc, argv);
        setIdentity();
        return evmc::app::cli::run(arguments);
    }
    QApplication app(argc, argv);
    setIdentity();
    evmc::app::MainWindow window;
    window.show();
    if (openInWindow) window.openFile(arguments.at(1), /*ask=*/false);
    return app.exec();
}
