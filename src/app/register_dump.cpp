// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writing a register file as a JSON line or as a table.

#include "app/register_dump.hpp"

#include "app/json.hpp"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdio>

namespace strider::app {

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
                      json_number(registers[static_cast<std::size_t>(r - 1)]).c_str(),
                      role.c_str());
        out += line;
    }
    return out;
}

} // namespace strider::app
