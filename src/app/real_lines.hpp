// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// EvoDyn mode's 84 reals as '# real NAME = VALUE' comment lines of a program file, so that
// one file holds a whole individual (docs/program-format.md).

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace strider::app {

// The block `strider export` appends to a program: a comment line saying what follows,
// then "# real A_1 = 12.5" for each real in chromosome order, each value exact (%.17g).
// The program text format reads it as comments.
std::string format_real_lines(std::span<const double> reals);

// The reals of the '# real NAME = VALUE' lines of program file `file` (whole-line
// comments whose first word is `real`; other comments are ignored), or nullopt when it
// has none. Throws UsageError "FILE:LINE: what" for a malformed line, a name that is not
// the next in chromosome order (evodyn_real_name), a value that is not a finite number,
// more than 84 such lines, or fewer ("FILE:LINE: ..." naming the last), and "cannot read
// FILE: why".
std::optional<std::vector<double>> read_real_lines(const std::string& file);

} // namespace strider::app
