// evmc: the main window without arguments, the headless command-line mode with a command.
#include "cli/cli.h"
#include "gui/main_window.h"

#include <QApplication>
#include <QCoreApplication>

#include <memory>

int main(int argc, char** argv)
{
    QCoreApplication::setOrganizationName(QStringLiteral("EVMC"));
    QCoreApplication::setApplicationName(QStringLiteral("evmc"));
    QCoreApplication::setApplicationVersion(QStringLiteral(EVMC_VERSION));

    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);

    if (evmc::app::cli::isCommandLine(arguments)) {
        // Headless: a core application only, so no platform plugin and no OpenGL are touched.
        QCoreApplication app(argc, argv);
        return evmc::app::cli::run(arguments);
    }
    QApplication app(argc, argv);
    evmc::app::MainWindow window;
    window.show();
    return app.exec();
}
