// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A program: the linear list of instructions that is an LGP individual's genome.

#include "lgp/instruction.hpp"

#include <vector>

namespace strider::lgp {

using Program = std::vector<Instruction>;

} // namespace strider::lgp
