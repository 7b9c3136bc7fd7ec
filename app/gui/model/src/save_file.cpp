#include "evmc/model/save_file.h"

#include "evmc/core/atomic_file.h"

#include <QCoreApplication>
#include <QDir>

namespace evmc::app {

QString saveFile(const QString& path, const QByteArray& bytes)
{
    const auto failure =
        core::writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
    if (!failure) return {};
    const QString reason = QCoreApplication::translate("evmc::core", failure->message.text);
    return QDir::toNativeSeparators(path) + QStringLiteral(": ") +
           QString::fromStdString(core::fillArguments(reason.toStdString(), failure->message.args));
}

} // namespace evmc::app
