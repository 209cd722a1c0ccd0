// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Parsing and checking of "--set rN=VALUE" register assignments.

#include "app/register_assignment.hpp"

#include "app/usage_error.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>
#include <utility>

namespace strider::app {

namespace {

constexpr std::string_view form_hint = "expected rN=VALUE, e.g. r1=0.5";

[[noreturn]] void refuse(std::string_view what, const std::string& why) {
    throw UsageError("--set " + std::string(what) + ": " + why);
}

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// The shortest text that reads back as `value`, e.g. "0.1" (not "0.10000000000000001").
std::string shortest_text(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace

RegisterAssignment parse_register_assignment(std::string_view text) {
    const std::size_t equals = text.find('=');
    if (equals == std::string_view::npos) {
        refuse(text, std::string(form_hint));
    }
    const std::string_view name = text.substr(0, equals);
    std::string_view value_text = text.substr(equals + 1);

    // The register: 'r' and decimal digits, the paper's 1-based name.
    if (name.size() < 2 || name.front() != 'r') {
        refuse(text, std::string(form_hint));
    }
    for (char c : name.substr(1)) {
        if (!is_digit(c)) {
            refuse(text, std::string(form_hint));
        }
    }
    RegisterAssignment assignment;
    assignment.name = std::string(name);
    const auto reg = std::from_chars(name.data() + 1, name.data() + name.size(), assignment.reg);
    if (reg.ec != std::errc{}) {
        assignment.reg = 0; // far too large; reported as outside the layout
    }

    // The value: a decimal number. from_chars takes no leading '+', so allow one here.
    if (value_text.empty()) {
        refuse(text, "no value after '='; " + std::string(form_hint));
    }
    if (value_text.size() > 1 && value_text.front() == '+' && value_text[1] != '-' &&
        value_text[1] != '+') {
        value_text.remove_prefix(1);
    }
    const char* const first = value_text.data();
    const char* const last = first + value_text.size();
    const auto value = std::from_chars(first, last, assignment.value);
    if (value.ec == std::errc::result_out_of_range && value.ptr == last) {
        refuse(text, "value " + std::string(value_text) +
                         " does not fit a double (it overflows or underflows)");
    }
    if (value.ec != std::errc{} || value.ptr != last) {
        refuse(text, "value '" + std::string(text.substr(equals + 1)) + "' is not a number");
    }
    if (!std::isfinite(assignment.value)) {
        refuse(text, "value " + std::string(value_text) + " is not finite");
    }
    return assignment;
}

std::vector<RegisterAssignment> parse_register_assignments(std::span<const std::string> texts,
                                                           const lgp::RegisterLayout& layout) {
    std::vector<RegisterAssignment> assignments;
    assignments.reserve(texts.size());
    for (const std::string& text : texts) {
        RegisterAssignment a = parse_register_assignment(text);
        if (a.reg < 1 || a.reg > layout.count) {
            refuse(a.name, "no register " + a.name + " in layout " + layout.name +
                               "; its registers are " +
                               lgp::RegisterLayout::range_text({1, layout.count}));
        }
        if (layout.constants.contains(a.reg)) {
            const double constant =
                layout.constant_values.at(static_cast<std::size_t>(a.reg - layout.constants.first));
            refuse(a.name, a.name + " is a constant register (" + shortest_text(constant) +
                               ") in layout " + layout.name +
                               "; --set takes I/O, sensor and calculation registers");
        }
        if (!layout.io.contains(a.reg) && !layout.sensors.contains(a.reg) &&
            !layout.calculation.contains(a.reg)) {
            refuse(a.name, a.name + " is an " + std::string(layout.role(a.reg)) +
                               " register in layout " + layout.name +
                               "; --set takes I/O, sensor and calculation registers");
        }
        for (const RegisterAssignment& earlier : assignments) {
            if (earlier.reg == a.reg) {
                refuse(a.name, "set twice (" + text + " after " + earlier.name + "=" +
                                   shortest_text(earlier.value) + "); give each register once");
            }
        }
        assignments.push_back(std::move(a));
    }
    return assignments;
}

void apply_assignments(std::span<const RegisterAssignment> assignments,
                       const lgp::RegisterRange& range, std::span<double> registers) {
    for (const RegisterAssignment& a : assignments) {
        if (range.contains(a.reg)) {
            registers[static_cast<std::size_t>(a.reg - 1)] = a.value;
        }
    }
}

} // namespace strider::app
