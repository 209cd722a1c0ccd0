// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Validation of instructions against a register layout: the gate every program
// from outside (text, bytes) passes before it can run.

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <string>

namespace strider::lgp {

// Empty when the instruction is valid for the layout; otherwise a message naming
// the field, its value and the allowed range, e.g.
// "dst r60 is not a calculation register (layout ode writes r27–r52)".
std::string instruction_error(const Instruction& ins, const RegisterLayout& layout);

// Throws ProgramError "instruction N: <instruction_error>" (N 1-based) for the first
// invalid instruction.
void validate(const Program& program, const RegisterLayout& layout);

} // namespace strider::lgp
