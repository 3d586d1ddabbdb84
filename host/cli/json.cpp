// json.cpp - recursive-descent JSON reader (see json.hpp).
#include "json.hpp"

#include <cmath>
#include <cstdlib>

namespace kh::cli::json {

namespace {

constexpr int kMaxDepth = 64;

class Parser {
public:
    explicit Parser(const std::string& t) : t_(t) {}

    bool document(Value& v, std::string& error)
    {
        skip_ws();
        if (!value(v, 0))
            return fail_out(error);
        skip_ws();
        if (p_ != t_.size()) {
            err_ = "unexpected text after the end of the document";
            return fail_out(error);
        }
        return true;
    }

private:
    const std::string& t_;
    std::size_t p_ = 0;
    std::string err_;

    bool fail(const std::string& why)
    {
        if (err_.empty())
            err_ = why;
        return false;
    }
    bool fail_out(std::string& error)
    {
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i < p_ && i < t_.size(); i++) {
            if (t_[i] == '\n') {
                line++;
                col = 1;
            } else {
                col++;
            }
        }
        error = "line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + err_;
        return false;
    }
    bool at_end() const { return p_ >= t_.size(); }
    char peek() const { return at_end() ? '\0' : t_[p_]; }
    void skip_ws()
    {
        while (!at_end() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r'))
            p_++;
    }
    bool literal(const char* word)
    {
        std::size_t n = 0;
        while (word[n])
            n++;
        if (t_.compare(p_, n, word) != 0)
            return fail("invalid value");
        p_ += n;
        return true;
    }

    bool value(Value& v, int depth)
    {
        if (depth > kMaxDepth)
            return fail("nested too deeply");
        switch (peek()) {
        case '{':
            return object(v, depth);
        case '[':
            return array(v, depth);
        case '"':
            v.type = Value::Type::kString;
            return string(v.text);
        case 't':
            v.type = Value::Type::kBool;
            v.boolean = true;
            return literal("true");
        case 'f':
            v.type = Value::Type::kBool;
            v.boolean = false;
            return literal("false");
        case 'n':
            v.type = Value::Type::kNull;
            return literal("null");
        default:
            return number(v);
        }
    }

    bool object(Value& v, int depth)
    {
        v.type = Value::Type::kObject;
        p_++;  // '{'
        skip_ws();
        if (peek() == '}') {
            p_++;
            return true;
        }
        while (true) {
            skip_ws();
            if (peek() != '"')
                return fail("expected a key in double quotes");
            std::string key;
            if (!string(key))
                return false;
            if (v.find(key))
                return fail("duplicate key '" + key + "'");
            skip_ws();
            if (peek() != ':')
                return fail("expected ':' after a key");
            p_++;
            skip_ws();
            v.members.emplace_back(key, Value{});
            if (!value(v.members.back().second, depth + 1))
                return false;
            skip_ws();
            if (peek() == ',') {
                p_++;
                continue;
            }
            if (peek() == '}') {
                p_++;
                return true;
            }
            return fail("expected ',' or '}' in an object");
        }
    }

    bool array(Value& v, int depth)
    {
        v.type = Value::Type::kArray;
        p_++;  // '['
        skip_ws();
        if (peek() == ']') {
            p_++;
            return true;
        }
        while (true) {
            skip_ws();
            v.items.emplace_back();
            if (!value(v.items.back(), depth + 1))
                return false;
            skip_ws();
            if (peek() == ',') {
                p_++;
                continue;
            }
            if (peek() == ']') {
                p_++;
                return true;
            }
            return fail("expected ',' or ']' in an array");
        }
    }

    bool hex4(unsigned& u)
    {
        u = 0;
        for (int i = 0; i < 4; i++, p_++) {
            const char c = peek();
            u <<= 4;
            if (c >= '0' && c <= '9')
                u |= (unsigned)(c - '0');
            else if (c >= 'a' && c <= 'f')
                u |= (unsigned)(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                u |= (unsigned)(c - 'A' + 10);
            else
                return fail("bad \\u escape");
        }
        return true;
    }

    static void utf8(unsigned cp, std::string& s)
    {
        if (cp < 0x80) {
            s += (char)cp;
        } else if (cp < 0x800) {
            s += (char)(0xc0 | (cp >> 6));
            s += (char)(0x80 | (cp & 0x3f));
        } else if (cp < 0x10000) {
            s += (char)(0xe0 | (cp >> 12));
            s += (char)(0x80 | ((cp >> 6) & 0x3f));
            s += (char)(0x80 | (cp & 0x3f));
        } else {
            s += (char)(0xf0 | (cp >> 18));
            s += (char)(0x80 | ((cp >> 12) & 0x3f));
            s += (char)(0x80 | ((cp >> 6) & 0x3f));
            s += (char)(0x80 | (cp & 0x3f));
        }
    }

    bool string(std::string& s)
    {
        s.clear();
        p_++;  // '"'
        while (true) {
            if (at_end())
                return fail("unterminated string");
            const char c = t_[p_];
            if (c == '"') {
                p_++;
                return true;
            }
            if ((unsigned char)c < 0x20)
                return fail("control character in a string");
            if (c != '\\') {
                s += c;
                p_++;
                continue;
            }
            p_++;
            const char e = peek();
            p_++;
            switch (e) {
            case '"': s += '"'; break;
            case '\\': s += '\\'; break;
            case '/': s += '/'; break;
            case 'b': s += '\b'; break;
            case 'f': s += '\f'; break;
            case 'n': s += '\n'; break;
            case 'r': s += '\r'; break;
            case 't': s += '\t'; break;
            case 'u': {
                unsigned cp;
                if (!hex4(cp))
                    return false;
                if (cp >= 0xd800 && cp < 0xdc00) {  // a high surrogate needs its low half
                    unsigned lo;
                    if (peek() != '\\' || (p_++, peek() != 'u'))
                        return fail("unpaired surrogate in \\u escape");
                    p_++;
                    if (!hex4(lo))
                        return false;
                    if (lo < 0xdc00 || lo >= 0xe000)
                        return fail("unpaired surrogate in \\u escape");
                    cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
                } else if (cp >= 0xdc00 && cp < 0xe000) {
                    return fail("unpaired surrogate in \\u escape");
                }
                utf8(cp, s);
                break;
            }
            default:
                p_--;
                return fail("bad escape in a string");
            }
        }
    }

    bool digits()
    {
        const std::size_t s = p_;
        while (!at_end() && t_[p_] >= '0' && t_[p_] <= '9')
            p_++;
        return p_ > s;
    }

    bool number(Value& v)
    {
        // JSON's grammar exactly: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
        const std::size_t start = p_;
        if (peek() == '-')
            p_++;
        if (peek() == '0')
            p_++;
        else if (!digits())
            return fail("invalid value");
        if (peek() == '.') {
            p_++;
            if (!digits())
                return fail("digits expected after '.'");
        }
        if (peek() == 'e' || peek() == 'E') {
            p_++;
            if (peek() == '+' || peek() == '-')
                p_++;
            if (!digits())
                return fail("digits expected in the exponent");
        }
        const std::string tok = t_.substr(start, p_ - start);
        v.type = Value::Type::kNumber;
        v.number = std::strtod(tok.c_str(), nullptr);
        if (!std::isfinite(v.number)) {
            p_ = start;
            return fail("number out of range");
        }
        return true;
    }
};

}  // namespace

const Value* Value::find(const std::string& key) const
{
    for (const auto& m : members)
        if (m.first == key)
            return &m.second;
    return nullptr;
}

const char* type_name(Value::Type t)
{
    switch (t) {
    case Value::Type::kNull: return "null";
    case Value::Type::kBool: return "a boolean";
    case Value::Type::kNumber: return "a number";
    case Value::Type::kString: return "a string";
    case Value::Type::kArray: return "an array";
    case Value::Type::kObject: return "an object";
    }
    return "?";
}

bool parse(const std::string& text, Value& out, std::string& error)
{
    out = Value{};
    return Parser(text).document(out, error);
}

}  // namespace kh::cli::json
