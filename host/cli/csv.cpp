// csv.cpp - line reader, field splitter and strict number parser (see csv.hpp).
#include "csv.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace kh::cli {

namespace {

bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

}  // namespace

bool LineReader::next(InputLine& line)
{
    std::string text;
    while (std::getline(in_, text)) {
        ++number_;
        std::size_t i = 0;
        while (i < text.size() && is_blank(text[i]))
            ++i;
        if (i == text.size() || text[i] == '#')
            continue;
        line.number = number_;
        line.fields.clear();
        line.error.clear();
        split_fields(text, line.fields, line.error);
        return true;
    }
    return false;
}

bool LineReader::read_failed() const
{
    // std::cin reads through C stdio (it is synced with it), and a failed read there (stdin a
    // directory, EIO) reaches the stream as a plain end of file: only ferror(stdin) tells the two
    // apart. A file stream's failed read sets badbit.
    return in_.bad() || (&in_ == &std::cin && std::ferror(stdin) != 0);
}

bool split_fields(const std::string& text, std::vector<std::string>& fields, std::string& error)
{
    // Comma-separated segments, each holding one or more whitespace-separated tokens; a segment
    // without a token is an empty field. A line without commas is one segment.
    fields.clear();
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (true) {
        std::size_t tokens_in_segment = 0;
        while (true) {
            while (i < n && is_blank(text[i]))
                ++i;
            if (i == n || text[i] == ',')
                break;
            const std::size_t start = i;
            while (i < n && text[i] != ',' && !is_blank(text[i]))
                ++i;
            fields.push_back(text.substr(start, i - start));
            ++tokens_in_segment;
        }
        if (tokens_in_segment == 0) {
            error = "field " + std::to_string(fields.size() + 1) + " is empty";
            return false;
        }
        if (i == n)
            return true;
        ++i;  // the comma
    }
}

namespace {

bool parse_uint(const std::string& s, unsigned& v)
{
    if (s.empty() || s.size() > 3) return false;
    v = 0;
    for (char ch : s) {
        if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
        v = 10 * v + static_cast<unsigned>(ch - '0');
    }
    return true;
}

}  // namespace

bool parse_em(const std::string& token, unsigned& e, unsigned& m)
{
    const auto comma = token.find(',');
    return comma != std::string::npos && parse_uint(token.substr(0, comma), e) && parse_uint(token.substr(comma + 1), m);
}

bool parse_real(const std::string& token, double& value)
{
    if (token.empty())
        return false;
    for (char c : token) {
        const bool ok = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E';
        if (!ok)
            return false;
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size())
        return false;
    // overflow gives +-HUGE_VAL with ERANGE; underflow to a tiny or zero value is a fine number
    if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0))
        return false;
    value = v;
    return true;
}

std::string quote_token(const std::string& token)
{
    constexpr std::size_t kMax = 32;
    std::string q = "'";
    for (std::size_t i = 0; i < token.size() && i < kMax; i++) {
        const unsigned char c = (unsigned char)token[i];
        if (c >= 0x20 && c < 0x7f && c != '\'') {
            q += (char)c;
        } else {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02x", c);
            q += b;
        }
    }
    if (token.size() > kMax)
        q += "...";
    return q + "'";
}

}  // namespace kh::cli
