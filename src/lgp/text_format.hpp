// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The program text format (docs/program-format.md): one instruction per line as
// the paper's four integers "src1 src2 op dst", '#' comments, and the layout named
// in a header comment "# layout: ode".

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace strider::lgp {

// A program as read from text, before it is checked against a layout.
struct ProgramText {
    Program program;
    std::string layout;     // from the "# layout: NAME" header; empty when absent
    std::vector<int> lines; // 1-based source line of each instruction
};

// Parses the syntax: four integers 0…255 per instruction line, comments, blank
// lines, at most one layout header. Throws ProgramError "SOURCE:LINE: what".
ProgramText parse_program_text(std::string_view text, std::string_view source);

// A program validated for its layout.
struct LoadedProgram {
    Program program;
    const RegisterLayout* layout = nullptr; // a built-in layout, never null
};

// Parses and validates. The layout is `layout_name` when not empty, else the
// header's, else `fallback_layout` (when not empty); when `layout_name` and a
// header are both given they must agree. Throws ProgramError
// "SOURCE:LINE: field ... allowed ..." or LayoutError.
LoadedProgram load_program_text(std::string_view text, std::string_view source,
                                std::string_view layout_name = {},
                                std::string_view fallback_layout = {});
// Reads the file (ProgramError "cannot read FILE: reason" when it cannot) and loads it.
LoadedProgram load_program_file(const std::filesystem::path& path,
                                std::string_view layout_name = {},
                                std::string_view fallback_layout = {});

// The canonical text of a program: a header naming the layout, then one line per
// instruction "src1 src2 op dst". parse_program_text(format_program_text(p)) gives p.
std::string format_program_text(const Program& program, const RegisterLayout& layout);

} // namespace strider::lgp
