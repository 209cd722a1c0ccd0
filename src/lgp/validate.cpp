// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Checks of instructions against a register layout.

#include "lgp/validate.hpp"

#include "lgp/errors.hpp"

#include <string>

namespace strider::lgp {

namespace {

std::string register_error(const char* field, int r, const RegisterLayout& layout) {
    if (r >= 1 && r <= layout.count) {
        return {};
    }
    return std::string(field) + " " + register_name(r) + " is outside r1–" +
           register_name(layout.count) + " (layout " + layout.name + ")";
}

} // namespace

std::string instruction_error(const Instruction& ins, const RegisterLayout& layout) {
    if (ins.op < first_op_code || ins.op > last_op_code) {
        return "op " + std::to_string(ins.op) + " is not an operator code (allowed 1–7: 1 add, " +
               "2 sub, 3 mul, 4 div, 5 sin, 6 if >, 7 if <=)";
    }
    if (std::string e = register_error("src1", ins.src1, layout); !e.empty()) {
        return e;
    }
    // Sine ignores src2 and branches ignore dst, but both must still name real
    // registers: a genome stays valid whatever its op later mutates into.
    if (std::string e = register_error("src2", ins.src2, layout); !e.empty()) {
        return e;
    }
    if (std::string e = register_error("dst", ins.dst, layout); !e.empty()) {
        return e;
    }
    if (writes_dst(ins) && !layout.writable(ins.dst)) {
        return "dst " + register_name(ins.dst) + " (" + std::string(layout.role(ins.dst)) +
               ") is not a calculation register (layout " + layout.name + " writes " +
               RegisterLayout::range_text(layout.calculation) + ")";
    }
    return {};
}

void validate(const Program& program, const RegisterLayout& layout) {
    for (std::size_t i = 0; i < program.size(); ++i) {
        if (std::string e = instruction_error(program[i], layout); !e.empty()) {
            throw ProgramError("instruction " + std::to_string(i + 1) + ": " + e);
        }
    }
}

} // namespace strider::lgp
