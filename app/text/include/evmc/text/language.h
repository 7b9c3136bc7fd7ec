// The user interface language: the one chosen in Settings ("ui/language" in QSettings), else the
// system's. Installs the application's and Qt's own translations.
#pragma once

#include <QLocale>
#include <QString>

namespace evmc::app {

// The locale to translate into: `choice` ("de", "zh_CN", ...) or the system locale when empty.
QLocale uiLocale(const QString& choice);
// Loads ":/i18n/evmc_<lang>.qm" and Qt's qtbase translations; returns false if the application's
// translation for that language is missing (English then stays).
bool installTranslators(const QString& choice);

} // namespace evmc::app
