// Saving from the window and the command line alike: every file goes through
// core::writeFileAtomically, which checks each write, the flush and the rename and leaves the old
// file byte-identical on failure. Here without widgets, so the model, the docks and the CLI share it.
#pragma once

#include <QByteArray>
#include <QString>

namespace evmc::app {

// Empty on success, otherwise the translated reason, naming the file.
QString saveFile(const QString& path, const QByteArray& bytes);

} // namespace evmc::app
