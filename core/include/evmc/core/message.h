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

// A reader keeps at most this many errors of one file and counts the rest: a file of millions of
// bad lines would otherwise hold a message for each (1.2 GB for 16 MB of CSV lines).
constexpr std::size_t kMaxErrorsPerFile = 100;
// Appends `d` unless `errors` holds kMaxErrorsPerFile already; then counts it in `dropped`.
void addError(std::vector<Diagnostic>& errors, Diagnostic d, std::size_t& dropped);
// Cuts `errors` to kMaxErrorsPerFile and ends them with one note, naming `file`, of how many more
// there were: `dropped`, those cut, and the counts of earlier notes (which it replaces).
void limitErrors(std::vector<Diagnostic>& errors, std::size_t dropped, const std::string& file);
// How many errors `errors` stands for: those it holds, plus the count of a further-errors note
// limitErrors() left instead of itself. What a summary line ("%n error(s) in F") should print.
std::size_t errorCount(const std::vector<Diagnostic>& errors);

} // namespace evmc::core
