// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A readable listing of a program: "r42 = r55 * r51", "if (r3 > r7)", introns marked or left out.

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <string>

namespace strider::lgp {

enum class Introns { mark, omit };

// One line per instruction, numbered from 1 as in the program text; an instruction
// guarded by a branch is indented under it.
std::string format_listing(const Program& program, const RegisterLayout& layout, Introns introns);

// The readable form of one instruction, e.g. "r42 = r55 * r51" or "if (r3 <= r7)".
std::string instruction_text(const Instruction& ins);

} // namespace strider::lgp
