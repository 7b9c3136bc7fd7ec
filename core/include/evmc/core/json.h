// A small JSON reader and writer that remembers where every value stood (line and column), so that
// errors in scripts and project files can name their place. Strict RFC 8259: no comments, no
// trailing commas; duplicate object keys are reported by the caller's schema checks.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace evmc::core::json {

enum class Type : std::uint8_t { Null, Bool, Number, String, Array, Object };
const char* typeName(Type t);

struct Value {
    Type type = Type::Null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Value> array;
    std::vector<std::pair<std::string, Value>> object; // in file order
    int line = 0, column = 0;

    const Value* get(std::string_view key) const;
    bool isInteger() const;
};

struct ParseError {
    int line = 0, column = 0;
    std::string what; // English
};

// nullopt and `error` filled when the text is not JSON. A leading UTF-8 byte-order mark is skipped.
std::optional<Value> parse(std::string_view text, ParseError& error);

// Like parse(), but each element of an array whose path is in `streamed` goes to `onElement` as soon
// as it is complete and is not kept: the array's Value stays empty. A path is the keys from the root
// object down, joined by dots ("cubes" for the root's key, "script.cubes" for the "cubes" of the
// root's "script" object); `path` passes it to the handler. A file of a million cubes then never
// exists as a million objects at once. When the text turns out not to be JSON after some elements
// were handed out, the caller discards what it did with them.
using ElementHandler = std::function<void(std::string_view path, std::size_t index, const Value& element)>;
std::optional<Value> parse(std::string_view text, ParseError& error, std::initializer_list<std::string_view> streamed,
                           const ElementHandler& onElement);

// `text` without a leading UTF-8 byte-order mark (which Windows editors write): every reader of
// text files (JSON, CSV, tables) accepts one.
std::string_view withoutByteOrderMark(std::string_view text);

// Writing: a tiny builder that indents with two spaces.
class Writer {
public:
    Writer& beginObject();
    Writer& endObject();
    Writer& beginArray(bool inline_ = false);
    Writer& endArray();
    Writer& key(std::string_view k);
    Writer& value(std::string_view s);
    Writer& value(const char* s) { return value(std::string_view(s)); }
    Writer& value(double d);
    Writer& value(int i);
    Writer& value(bool b);
    Writer& null();
    // A value another Writer wrote (its str()), nested here with this level's indentation: the
    // text is copied, never parsed again.
    Writer& written(std::string_view json);
    void reserve(std::size_t bytes) { out_.reserve(bytes); }
    std::string str() const& { return out_ + "\n"; }
    // The text without a copy, for large documents.
    std::string str() &&
    {
        out_ += '\n';
        return std::move(out_);
    }

private:
    void separate();
    void newline();
    struct Level {
        bool array;
        bool inline_;
        int count;
    };
    std::vector<Level> stack_;
    std::string out_;
    bool afterKey_ = false;
};

std::string quote(std::string_view s);

} // namespace evmc::core::json
