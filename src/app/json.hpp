// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Writing JSON that reads back exactly: numbers as %.17g, one flat object per line.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace strider::app {

// A finite value as printf's %.17g, so it reads back as the same double (a negative
// zero as -0.0, to keep its sign); non-finite values as NaN, Infinity and -Infinity,
// which Python's json module reads.
std::string json_number(double value);
// json_number of a value that may be missing: null without one.
std::string json_number_or_null(const std::optional<double>& value);
// A JSON string literal, with quotes, backslashes and control characters escaped.
std::string json_string(std::string_view text);
// Arrays of such numbers and strings: [1.5, -2], ["A_1", "k_1"].
// [format(v0), format(v1), ...]: each item as JSON text of its own.
template <class T, class Format>
std::string json_array_of(std::span<const T> values, Format format) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) {
            out += ", ";
        }
        out += format(values[i]);
    }
    return out + "]";
}
std::string json_array(std::span<const double> values);
std::string json_array(std::span<const std::string> values);

// {"key": value, ...} built in insertion order.
class JsonObject {
public:
    JsonObject& add(std::string_view key, double value);
    JsonObject& add(std::string_view key, std::int64_t value);
    JsonObject& add(std::string_view key, bool value);
    JsonObject& add(std::string_view key, std::string_view value);
    JsonObject& add(std::string_view key, const char* value) {
        return add(key, std::string_view(value));
    }
    // A value that is already JSON text (a nested object).
    JsonObject& add_raw(std::string_view key, std::string_view json);
    std::string str() const { return text_ + "}"; }

private:
    void key(std::string_view k);
    std::string text_ = "{";
};

} // namespace strider::app
