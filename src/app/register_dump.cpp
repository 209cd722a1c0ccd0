// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writing a register file as a JSON line or as a table.

#include "app/register_dump.hpp"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdio>

namespace strider::app {

namespace {

// %.17g: 17 significant digits are enough for any double to read back exactly.
std::string exact_text(double value) {
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
    assert(n > 0 && n < static_cast<int>(sizeof buffer));
    return std::string(buffer, static_cast<std::size_t>(n));
}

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
    return exact_text(value);
}

} // namespace

std::string registers_json(std::span<const double> registers, const lgp::RegisterLayout& layout) {
    assert(registers.size() >= static_cast<std::size_t>(layout.count));
    std::string out = "{\"registers\": {";
    for (int r = 1; r <= layout.count; ++r) {
        if (r > 1) {
            out += ", ";
        }
        out += '"' + lgp::register_name(r) +
               "\": " + json_number(registers[static_cast<std::size_t>(r - 1)]);
    }
    out += "}}\n";
    return out;
}

std::string registers_table(std::span<const double> registers, const lgp::RegisterLayout& layout) {
    assert(registers.size() >= static_cast<std::size_t>(layout.count));
    std::string out;
    char line[128];
    std::snprintf(line, sizeof line, "%-9s %-25s %s\n", "register", "value", "role");
    out += line;
    for (int r = 1; r <= layout.count; ++r) {
        std::string role(layout.role(r));
        if (layout.outputs.contains(r)) {
            role += ", output";
        }
        std::snprintf(line, sizeof line, "%-9s %-25s %s\n", lgp::register_name(r).c_str(),
                      exact_text(registers[static_cast<std::size_t>(r - 1)]).c_str(), role.c_str());
        out += line;
    }
    return out;
}

} // namespace strider::app
