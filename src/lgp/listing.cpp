// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The readable listing of a program, with branch nesting and introns.

#include "lgp/listing.hpp"

#include "lgp/effective.hpp"
#include "lgp/validate.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace strider::lgp {

std::string instruction_text(const Instruction& ins) {
    const std::string a = register_name(ins.src1);
    const std::string b = register_name(ins.src2);
    const std::string d = register_name(ins.dst);
    switch (static_cast<Op>(ins.op)) {
    case Op::add:
        return d + " = " + a + " + " + b;
    case Op::sub:
        return d + " = " + a + " - " + b;
    case Op::mul:
        return d + " = " + a + " * " + b;
    case Op::div:
        return d + " = " + a + " / " + b;
    case Op::sin:
        return d + " = sin(" + a + ")";
    case Op::if_greater:
        return "if (" + a + " > " + b + ")";
    case Op::if_less_equal:
        return "if (" + a + " <= " + b + ")";
    }
    // Not an operator code: show the raw genome item rather than guess.
    return "invalid op " + std::to_string(ins.op) + " {" + std::to_string(ins.src1) + ", " +
           std::to_string(ins.src2) + ", " + std::to_string(ins.op) + ", " +
           std::to_string(ins.dst) + "}";
}

std::string format_listing(const Program& program, const RegisterLayout& layout, Introns introns) {
    // The intron analysis indexes registers by number, so only valid programs are listed.
    validate(program, layout);
    const std::vector<bool> effective = effective_mask(program, layout);
    const auto effective_count = std::count(effective.begin(), effective.end(), true);

    std::string text = "# layout " + layout.name + ": " + std::to_string(program.size()) +
                       " instructions, " + std::to_string(effective_count) + " effective\n";
    const std::size_t width = std::max<std::size_t>(3, std::to_string(program.size()).size());
    std::size_t depth = 0; // branches directly before the current instruction
    for (std::size_t i = 0; i < program.size(); ++i) {
        const Instruction& ins = program[i];
        const std::size_t indent = depth;
        depth = is_branch(ins) ? depth + 1 : 0;
        if (!effective[i] && introns == Introns::omit) {
            continue; // the numbers of the others keep their positions in the program
        }
        const std::string number = std::to_string(i + 1);
        text += std::string(width - number.size(), ' ') + number + "  ";
        text += std::string(2 * indent, ' ') + instruction_text(ins);
        if (!effective[i]) {
            text += "  # intron";
        }
        text += '\n';
    }
    return text;
}

} // namespace strider::lgp
