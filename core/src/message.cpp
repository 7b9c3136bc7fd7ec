#include "evmc/core/message.h"

#include <charconv>
#include <cstring>
#include <optional>

namespace evmc::core {

std::string fillArguments(const std::string& pattern, const std::vector<std::string>& args)
{
    std::string out;
    out.reserve(pattern.size() + 16);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const std::size_t k = static_cast<std::size_t>(pattern[i + 1] - '1');
            if (k < args.size()) {
                out += args[k];
                ++i;
                continue;
            }
        }
        out += pattern[i];
    }
    return out;
}

std::string Message::format() const { return fillArguments(text, args); }

std::string formatLocation(const Location& w)
{
    std::string s = w.file;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    if (w.line > 0) {
        s.append(":").append(std::to_string(w.line));
        if (w.column > 0) s.append(":").append(std::to_string(w.column));
    }
    if (!w.field.empty()) s.append(s.empty() ? "" : ": ").append(w.field);
    return s;
}

std::string Diagnostic::format() const
{
    const std::string loc = formatLocation(where);
    return loc.empty() ? message.format() : loc + ": " + message.format();
}

namespace {
const char* const kFurtherErrors = EVMC_MSG("further errors not shown: %1");
}

void addError(std::vector<Diagnostic>& errors, Diagnostic d, std::size_t& dropped)
{
    if (errors.size() < kMaxErrorsPerFile)
        errors.push_back(std::move(d));
    else
        ++dropped;
}

namespace {
// The count a further-errors note carries, or nullopt when `d` is another message.
std::optional<std::size_t> furtherErrors(const Diagnostic& d)
{
    if (std::strcmp(d.message.text, kFurtherErrors) != 0 || d.message.args.empty()) return std::nullopt;
    std::size_t n = 0;
    const std::string& a = d.message.args.front();
    std::from_chars(a.data(), a.data() + a.size(), n);
    return n;
}
} // namespace

void limitErrors(std::vector<Diagnostic>& errors, std::size_t dropped, const std::string& file)
{
    std::size_t more = dropped;
    std::erase_if(errors, [&](const Diagnostic& d) {
        const std::optional<std::size_t> n = furtherErrors(d);
        if (n) more += *n;
        return n.has_value();
    });
    if (errors.size() > kMaxErrorsPerFile) {
        more += errors.size() - kMaxErrorsPerFile;
        errors.resize(kMaxErrorsPerFile);
    }
    if (more > 0) errors.push_back({Location{file, 0, 0, {}}, {kFurtherErrors, {std::to_string(more)}}});
}

std::size_t errorCount(const std::vector<Diagnostic>& errors)
{
    std::size_t n = 0;
    for (const Diagnostic& d : errors) n += furtherErrors(d).value_or(1);
    return n;
}

} // namespace evmc::core
