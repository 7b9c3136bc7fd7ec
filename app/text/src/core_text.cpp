#include "evmc/text/core_text.h"

#include <QCoreApplication>

namespace evmc::app {

QString translated(const core::Message& m)
{
    const QString pattern = QCoreApplication::translate("evmc::core", m.text);
    return QString::fromStdString(core::fillArguments(pattern.toStdString(), m.args));
}

QString translatedName(const char* english) { return QCoreApplication::translate("evmc::core", english); }

QString translated(const core::Diagnostic& d)
{
    const QString where = QString::fromStdString(core::formatLocation(d.where));
    return where.isEmpty() ? translated(d.message) : where + QStringLiteral(": ") + translated(d.message);
}

} // namespace evmc::app
