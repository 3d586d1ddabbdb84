// json.hpp - a small strict JSON reader (RFC 8259) for the specs and robot descriptions kinhls
// reads: whole-document validation, duplicate keys rejected, nesting depth bounded so that a
// hostile file cannot exhaust the stack, errors with line and column.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace kh::cli::json {

struct Value {
    enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
    Type type = Type::kNull;
    bool boolean = false;
    double number = 0;
    std::string text;                                    // kString (UTF-8)
    std::vector<Value> items;                            // kArray
    std::vector<std::pair<std::string, Value>> members;  // kObject, in file order

    // The member named key of an object, or nullptr.
    const Value* find(const std::string& key) const;
};

const char* type_name(Value::Type t);

// Parses the whole text; false with "line L, column C: ..." in error.
bool parse(const std::string& text, Value& out, std::string& error);

}  // namespace kh::cli::json
