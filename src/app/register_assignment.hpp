// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Register values given on the command line as "rN=VALUE" (--set), checked against a layout.

#include "lgp/register_layout.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strider::app {

struct RegisterAssignment {
    std::string name; // as the user wrote it, e.g. "r27", for messages
    int reg = 0;      // the paper's 1-based number; 0 when the digits overflow an int
    double value = 0.0;
};

// Parses "rN=VALUE": N decimal digits, VALUE a finite decimal number that fits a
// double (an optional sign, e.g. "-0.5", "1e-3"). Throws UsageError "--set TEXT: why".
RegisterAssignment parse_register_assignment(std::string_view text);

// Parses every text and checks it against the layout: the register exists
// (r1…r<count>), is I/O, sensor or calculation (constants are not settable) and is
// set at most once. Throws UsageError naming the register and what is allowed.
std::vector<RegisterAssignment> parse_register_assignments(std::span<const std::string> texts,
                                                           const lgp::RegisterLayout& layout);

// Writes the assignments whose register is in `range` into the register file
// (0-based, r1 at index 0).
void apply_assignments(std::span<const RegisterAssignment> assignments,
                       const lgp::RegisterRange& range, std::span<double> registers);

} // namespace strider::app
