// Shared by the app tests: an application object for the whole run, and settings kept apart from
// the user's.
#pragma once

#include <QApplication>
#include <QStandardPaths>

namespace evmc::test {

inline QApplication& app()
{
    static int argc = 1;
    static char name[] = "evmc-tests";
    static char* argv[] = {name, nullptr};
    static QApplication* a = [] {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("EVMC-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("evmc-tests"));
        return new QApplication(argc, argv);
    }();
    return *a;
}

inline QString sourcePath(const char* relative)
{
    return QStringLiteral(EVMC_SOURCE_DIR "/") + QLatin1String(relative);
}

} // namespace evmc::test
