// Translation of core's messages (English sources marked with QT_TRANSLATE_NOOP in core).
#pragma once

#include "evmc/core/message.h"

#include <QString>

namespace evmc::app {

QString translated(const core::Message& m);
QString translated(const core::Diagnostic& d); // "file:line:col: field: message"

} // namespace evmc::app
