// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Effective code: structural-intron elimination (Brameier & Banzhaf, Algorithm 3.1)
// made correct for skip-next branches.

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <span>
#include <vector>

namespace strider::lgp {

// mask[i] is true when instruction i can influence an output register.
// Walking backwards from the outputs: a write to a live register is effective and
// makes its operands live; it ends its destination's liveness only when no branch
// guards it (a guarded write may be skipped, so the older value may survive). A
// branch is effective when the instruction right after it is; so a run of branches
// directly before an effective instruction is effective, and its operands are live.
std::vector<bool> effective_mask(const Program& program, std::span<const int> output_registers);
std::vector<bool> effective_mask(const Program& program, const RegisterLayout& layout);

// The effective instructions in their order. It computes the same output
// registers as the full program, bit for bit, for every input.
Program effective_program(const Program& program, const RegisterLayout& layout);

} // namespace strider::lgp
