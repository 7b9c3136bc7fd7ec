// Messages for users, kept translatable without Qt: the English source text is marked with
// QT_TRANSLATE_NOOP so lupdate finds it, and the app translates it in context "evmc::core" before
// filling in the %1, %2, ... arguments. format() gives the English text for logs and tests.
#pragma once

#include <string>
#include <vector>

#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(scope, x) x
#endif
#define EVMC_MSG(x) QT_TRANSLATE_NOOP("evmc::core", x)

namespace evmc::core {

struct Message {
    const char* text = ""; // English source with %1..%9 place-holders
    std::vector<std::string> args;

    std::string format() const; // English, arguments filled in
};

// Fills %1..%9 of `pattern` with args (shared with the app's translated patterns).
std::string fillArguments(const std::string& pattern, const std::vector<std::string>& args);

struct Location {
    std::string file;
    int line = 0;      // 1-based; 0 when unknown
    int column = 0;    // 1-based; 0 when unknown
    std::string field; // e.g. "maneuvers[3].axis"
};

struct Diagnostic {
    Location where;
    Message message;

    // "file:line:column: field: message"
    std::string format() const;
};

std::string formatLocation(const Location& where);

} // namespace evmc::core
