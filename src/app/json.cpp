// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Exact JSON numbers, escaped strings and flat objects.

#include "app/json.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace strider::app {

std::string json_number(double value) {
    if (std::isnan(value)) {
        return "NaN";
    }
    if (std::isinf(value)) {
        return value > 0 ? "Infinity" : "-Infinity";
    }
    if (value == 0.0 && std::signbit(value)) {
        return "-0.0"; // "-0" would read back as the integer 0
    }
    // %.17g: 17 significant digits are enough for any double to read back exactly.
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
    assert(n > 0 && n < static_cast<int>(sizeof buffer));
    return std::string(buffer, static_cast<std::size_t>(n));
}

std::string json_number_or_null(const std::optional<double>& value) {
    return value ? json_number(*value) : "null";
}

std::string json_string(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char escaped[8];
                std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
                out += escaped;
            } else {
                out += c;
            }
        }
    }
    return out + "\"";
}

namespace {} // namespace

std::string json_array(std::span<const double> values) {
    return json_array_of(values, json_number);
}

std::string json_array(std::span<const std::string> values) {
    return json_array_of(values, [](const std::string& s) { return json_string(s); });
}

void JsonObject::key(std::string_view k) {
    if (text_.size() > 1) {
        text_ += ", ";
    }
    text_ += json_string(k) + ": ";
}

JsonObject& JsonObject::add(std::string_view k, double value) {
    key(k);
    text_ += json_number(value);
    return *this;
}

JsonObject& JsonObject::add(std::string_view k, std::int64_t value) {
    key(k);
    text_ += std::to_string(value);
    return *this;
}

JsonObject& JsonObject::add(std::string_view k, bool value) {
    key(k);
    text_ += value ? "true" : "false";
    return *this;
}

JsonObject& JsonObject::add(std::string_view k, std::string_view value) {
    key(k);
    text_ += json_string(value);
    return *this;
}

JsonObject& JsonObject::add_raw(std::string_view k, std::string_view json) {
    key(k);
    text_ += json;
    return *this;
}

} // namespace strider::app
