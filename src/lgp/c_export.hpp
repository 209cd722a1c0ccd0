// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Export of a program as a standalone C function that computes the same registers as the VRM.

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <string>
#include <string_view>

namespace strider::lgp {

// C99 source defining `void NAME(double r[COUNT])`, where r[i - 1] holds the
// paper's register ri. It includes only <math.h>, compiles with `cc -c`, and leaves
// every register exactly as run() on the same program leaves it (compiled without
// fused multiply-add). Throws ProgramError for an invalid program, or for a name
// that is not a C identifier or is reserved (C keywords, main, sin, r).
std::string export_c(const Program& program, const RegisterLayout& layout,
                     std::string_view function_name = "strider_program");

} // namespace strider::lgp
