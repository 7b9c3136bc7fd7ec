// Translation of core's messages (English sources marked with QT_TRANSLATE_NOOP in core).
#pragma once

#include "evmc/core/message.h"

#include <QString>

namespace evmc::app {

QString translated(const core::Message& m);
QString translated(const core::Diagnostic& d); // "file:line:col: field: message"
// The display text of a library enum's English name marked with EVMC_MSG (core::phaseName,
// preview::outcomeName, ...), in the user's language.
QString translatedName(const char* english);

} // namespace evmc::app
