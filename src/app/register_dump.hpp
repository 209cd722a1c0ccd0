// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A register file as text: one JSON line for programs, or a table for people.

#include "lgp/register_layout.hpp"

#include <span>
#include <string>

namespace strider::app {

// {"registers": {"r1": V, …, "rN": V}} on one line with a newline, every register of
// the layout in order. A finite V is printf's %.17g, so it reads back as the same
// double (a negative zero as -0.0, to keep its sign); non-finite values are NaN,
// Infinity and -Infinity, as JavaScript and Python's json module write them.
std::string registers_json(std::span<const double> registers, const lgp::RegisterLayout& layout);

// One register a line: its name, its value (%.17g) and its role in the layout.
std::string registers_table(std::span<const double> registers, const lgp::RegisterLayout& layout);

} // namespace strider::app
