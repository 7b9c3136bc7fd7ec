#include "evmc/core/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace evmc::core::json {

const char* typeName(Type t)
{
    switch (t) {
    case Type::Null: return "null";
    case Type::Bool: return "boolean";
    case Type::Number: return "number";
    case Type::String: return "string";
    case Type::Array: return "array";
    case Type::Object: return "object";
    }
    return "";
}

const Value* Value::get(std::string_view key) const
{
    for (const auto& [k, v] : object)
        if (k == key) return &v;
    return nullptr;
}

std::string_view withoutByteOrderMark(std::string_view text)
{
    return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

bool Value::isInteger() const
{
    return type == Type::Number && std::floor(number) == number && std::fabs(number) < 9.0e15;
}

namespace {

constexpr int kMaxDepth = 200;

class Parser {
public:
    Parser(std::string_view t, ParseError& e, std::initializer_list<std::string_view> streamed = {},
           const ElementHandler* onElement = nullptr)
        : text_(t), error_(e), streamed_(streamed), onElement_(onElement)
    {}

    std::optional<Value> run()
    {
        // Columns count from after the mark, as an editor shows them.
        pos_ = lineStart_ = text_.size() - withoutByteOrderMark(text_).size();
        skipSpace();
        Value v;
        if (onElement_ && !atEnd() && peek() == '{') {
            // Only objects on the way to a streamed array need their path.
            v.line = line_;
            v.column = column();
            const std::string root;
            if (!parseObject(v, 0, &root)) return std::nullopt;
        } else if (!parseValue(v, 0)) {
            return std::nullopt;
        }
        skipSpace();
        if (pos_ < text_.size()) {
            fail("unexpected text after the end of the document");
            return std::nullopt;
        }
        return v;
    }

private:
    bool fail(const std::string& what)
    {
        if (error_.what.empty()) {
            error_.line = line_;
            error_.column = column();
            error_.what = what;
        }
        return false;
    }
    int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }
    bool atEnd() const { return pos_ >= text_.size(); }
    char peek() const { return text_[pos_]; }
    void advance()
    {
        if (text_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
        }
        ++pos_;
    }
    void skipSpace()
    {
        while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) advance();
    }

    bool parseValue(Value& v, int depth)
    {
        if (depth > kMaxDepth) return fail("nesting too deep");
        if (atEnd()) return fail("unexpected end of the document");
        v.line = line_;
        v.column = column();
        const char ch = peek();
        if (ch == '{') return parseObject(v, depth);
        if (ch == '[') return parseArray(v, depth);
        if (ch == '"') {
            v.type = Type::String;
            return parseString(v.string);
        }
        if (ch == '-' || (ch >= '0' && ch <= '9')) return parseNumber(v);
        if (literal("true")) {
            v.type = Type::Bool;
            v.boolean = true;
            return true;
        }
        if (literal("false")) {
            v.type = Type::Bool;
            v.boolean = false;
            return true;
        }
        if (literal("null")) {
            v.type = Type::Null;
            return true;
        }
        return fail(std::string("unexpected character '") + ch + "'");
    }

    bool literal(std::string_view word)
    {
        if (text_.substr(pos_, word.size()) != word) return false;
        for (std::size_t k = 0; k < word.size(); ++k) advance();
        return true;
    }

    // `path`: the dotted path of `v` ("" for the root) while a streamed path may lie below it.
    bool parseObject(Value& v, int depth, const std::string* path = nullptr)
    {
        v.type = Type::Object;
        advance();
        skipSpace();
        if (!atEnd() && peek() == '}') {
            advance();
            return true;
        }
        for (;;) {
            skipSpace();
            if (atEnd() || peek() != '"') return fail("expected a quoted key");
            std::string key;
            if (!parseString(key)) return false;
            skipSpace();
            if (atEnd() || peek() != ':') return fail("expected ':' after the key");
            advance();
            skipSpace();
            Value child;
            const std::string childPath = path ? (path->empty() ? key : *path + "." + key) : std::string();
            if (path && !atEnd() && peek() == '[' && streams(childPath)) {
                child.line = line_;
                child.column = column();
                if (!parseArray(child, depth + 1, &childPath)) return false;
            } else if (path && !atEnd() && peek() == '{' && leadsToStreamed(childPath)) {
                if (depth + 1 > kMaxDepth) return fail("nesting too deep");
                child.line = line_;
                child.column = column();
                if (!parseObject(child, depth + 1, &childPath)) return false;
            } else if (!parseValue(child, depth + 1)) {
                return false;
            }
            v.object.emplace_back(std::move(key), std::move(child));
            skipSpace();
            if (atEnd()) return fail("unexpected end inside an object");
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == '}') {
                advance();
                return true;
            }
            return fail("expected ',' or '}'");
        }
    }

    bool streams(std::string_view path) const
    {
        for (std::string_view k : streamed_)
            if (k == path) return true;
        return false;
    }
    // Whether a streamed path lies inside the object at `path`.
    bool leadsToStreamed(std::string_view path) const
    {
        for (std::string_view k : streamed_)
            if (k.size() > path.size() && k.substr(0, path.size()) == path && k[path.size()] == '.') return true;
        return false;
    }

    // With `streamedKey`, each element goes to the handler instead of into v.array.
    bool parseArray(Value& v, int depth, const std::string* streamedKey = nullptr)
    {
        if (depth > kMaxDepth) return fail("nesting too deep");
        v.type = Type::Array;
        advance();
        skipSpace();
        if (!atEnd() && peek() == ']') {
            advance();
            return true;
        }
        for (std::size_t index = 0;; ++index) {
            skipSpace();
            Value child;
            if (!parseValue(child, depth + 1)) return false;
            if (streamedKey)
                (*onElement_)(*streamedKey, index, child);
            else
                v.array.push_back(std::move(child));
            skipSpace();
            if (atEnd()) return fail("unexpected end inside an array");
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == ']') {
                advance();
                return true;
            }
            return fail("expected ',' or ']'");
        }
    }

    static void appendUtf8(std::string& s, unsigned cp)
    {
        if (cp < 0x80)
            s += static_cast<char>(cp);
        else if (cp < 0x800) {
            s += static_cast<char>(0xC0 | (cp >> 6));
            s += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            s += static_cast<char>(0xE0 | (cp >> 12));
            s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            s += static_cast<char>(0xF0 | (cp >> 18));
            s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    bool hex4(unsigned& out)
    {
        out = 0;
        for (int k = 0; k < 4; ++k) {
            if (atEnd()) return fail("unexpected end in a \\u escape");
            const char h = peek();
            out <<= 4;
            if (h >= '0' && h <= '9')
                out |= static_cast<unsigned>(h - '0');
            else if (h >= 'a' && h <= 'f')
                out |= static_cast<unsigned>(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                out |= static_cast<unsigned>(h - 'A' + 10);
            else
                return fail("bad hex digit in a \\u escape");
            advance();
        }
        return true;
    }

    bool parseString(std::string& out)
    {
        advance(); // opening quote
        for (;;) {
            if (atEnd()) return fail("unterminated string");
            const char ch = peek();
            if (ch == '"') {
                advance();
                return true;
            }
            if (static_cast<unsigned char>(ch) < 0x20) return fail("control character inside a string");
            if (ch != '\\') {
                out += ch;
                advance();
                continue;
            }
            advance();
            if (atEnd()) return fail("unterminated string");
            const char e = peek();
            advance();
            switch (e) {
            case '"': out += '"'; break;
            case '\\': out += '\\'; break;
            case '/': out += '/'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                unsigned cp;
                if (!hex4(cp)) return false;
                if (cp >= 0xD800 && cp < 0xDC00) {
                    if (text_.substr(pos_, 2) != "\\u") return fail("unpaired surrogate in a \\u escape");
                    advance();
                    advance();
                    unsigned lo;
                    if (!hex4(lo)) return false;
                    if (lo < 0xDC00 || lo > 0xDFFF) return fail("unpaired surrogate in a \\u escape");
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    return fail("unpaired surrogate in a \\u escape");
                }
                appendUtf8(out, cp);
                break;
            }
            default: return fail(std::string("unknown escape '\\") + e + "'");
            }
        }
    }

    bool parseNumber(Value& v)
    {
        const std::size_t start = pos_;
        if (peek() == '-') advance();
        if (atEnd() || !(peek() >= '0' && peek() <= '9')) return fail("bad number");
        if (peek() == '0')
            advance();
        else
            while (!atEnd() && peek() >= '0' && peek() <= '9') advance();
        if (!atEnd() && peek() == '.') {
            advance();
            if (atEnd() || !(peek() >= '0' && peek() <= '9')) return fail("bad number: digits must follow '.'");
            while (!atEnd() && peek() >= '0' && peek() <= '9') advance();
        }
        if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
            advance();
            if (!atEnd() && (peek() == '+' || peek() == '-')) advance();
            if (atEnd() || !(peek() >= '0' && peek() <= '9'))
                return fail("bad number: digits must follow the exponent");
            while (!atEnd() && peek() >= '0' && peek() <= '9') advance();
        }
        const std::string s(text_.substr(start, pos_ - start));
        char* end = nullptr;
        v.number = std::strtod(s.c_str(), &end);
        if (!std::isfinite(v.number)) return fail("number out of range");
        v.type = Type::Number;
        return true;
    }

    std::string_view text_;
    ParseError& error_;
    std::initializer_list<std::string_view> streamed_; // lives as long as the parse() call
    const ElementHandler* onElement_;
    std::size_t pos_ = 0;
    std::size_t lineStart_ = 0;
    int line_ = 1;
};

} // namespace

std::optional<Value> parse(std::string_view text, ParseError& error)
{
    error = {};
    return Parser(text, error).run();
}

std::optional<Value> parse(std::string_view text, ParseError& error, std::initializer_list<std::string_view> streamed,
                           const ElementHandler& onElement)
{
    error = {};
    return Parser(text, error, streamed, &onElement).run();
}

std::string quote(std::string_view s)
{
    std::string out = "\"";
    for (const char ch : s) {
        switch (ch) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (static_cast<unsigned char>(ch) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", ch);
                out += buf;
            } else {
                out += ch;
            }
        }
    }
    return out + "\"";
}

void Writer::newline()
{
    out_ += '\n';
    out_.append(stack_.size() * 2, ' ');
}

void Writer::separate()
{
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (stack_.empty()) return;
    Level& l = stack_.back();
    if (l.count++) out_ += l.inline_ ? ", " : ",";
    if (!l.inline_) newline();
}

Writer& Writer::beginObject()
{
    separate();
    out_ += '{';
    stack_.push_back({false, false, 0});
    return *this;
}

Writer& Writer::endObject()
{
    const bool any = stack_.back().count > 0;
    stack_.pop_back();
    if (any) newline();
    out_ += '}';
    return *this;
}

Writer& Writer::beginArray(bool inline_)
{
    separate();
    out_ += '[';
    stack_.push_back({true, inline_, 0});
    return *this;
}

Writer& Writer::endArray()
{
    const Level l = stack_.back();
    stack_.pop_back();
    if (l.count > 0 && !l.inline_) newline();
    out_ += ']';
    return *this;
}

Writer& Writer::key(std::string_view k)
{
    separate();
    out_ += quote(k) + ": ";
    afterKey_ = true;
    return *this;
}

Writer& Writer::value(std::string_view s)
{
    separate();
    out_ += quote(s);
    return *this;
}
Writer& Writer::value(int i)
{
    separate();
    out_ += std::to_string(i);
    return *this;
}
Writer& Writer::value(bool b)
{
    separate();
    out_ += b ? "true" : "false";
    return *this;
}
Writer& Writer::null()
{
    separate();
    out_ += "null";
    return *this;
}
Writer& Writer::written(std::string_view json)
{
    while (!json.empty() && json.back() == '\n') json.remove_suffix(1);
    separate();
    out_.reserve(out_.size() + json.size() + json.size() / 8);
    for (const char ch : json) {
        if (ch == '\n')
            newline();
        else
            out_ += ch;
    }
    return *this;
}

Writer& Writer::value(double d)
{
    // JSON has no NaN or infinity; null makes a reader that wants a number say so.
    if (!std::isfinite(d)) return null();
    separate();
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, d);
    out_.append(buf, r.ptr);
    return *this;
}

} // namespace evmc::core::json
