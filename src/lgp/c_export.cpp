// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// C99 export of a program: one statement per instruction, skip-next branches as gotos.

#include "lgp/c_export.hpp"

#include "lgp/errors.hpp"
#include "lgp/listing.hpp"
#include "lgp/validate.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace strider::lgp {

namespace {

// C99 keywords, plus names the generated file itself defines or uses.
constexpr std::array<std::string_view, 40> unusable_names = {
    "auto",     "break",  "case",   "char",     "const",      "continue", "default",  "do",
    "double",   "else",   "enum",   "extern",   "float",      "for",      "goto",     "if",
    "inline",   "int",    "long",   "register", "restrict",   "return",   "short",    "signed",
    "sizeof",   "static", "struct", "switch",   "typedef",    "union",    "unsigned", "void",
    "volatile", "while",  "_Bool",  "_Complex", "_Imaginary", "main",     "sin",      "r",
};

bool is_c_identifier(std::string_view name) {
    const auto letter = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (name.empty() || !letter(name.front())) {
        return false;
    }
    return std::all_of(name.begin(), name.end(), [&](char c) { return letter(c) || digit(c); });
}

void check_function_name(std::string_view name) {
    if (!is_c_identifier(name)) {
        throw ProgramError("C function name '" + std::string(name) +
                           "' is not a C identifier (letters, digits and '_', not starting "
                           "with a digit)");
    }
    // Names starting with "__" or "_X" belong to the C implementation.
    const bool reserved = name.size() >= 2 && name[0] == '_' &&
                          (name[1] == '_' || (name[1] >= 'A' && name[1] <= 'Z'));
    if (reserved ||
        std::find(unusable_names.begin(), unusable_names.end(), name) != unusable_names.end()) {
        throw ProgramError("C function name '" + std::string(name) +
                           "' is reserved in C or used by the generated code");
    }
}

// The generated text spells the protected-division constant out.
static_assert(division_by_zero_value == 1e8);

// r[i - 1] holds the paper's ri.
std::string reg(int r) {
    return "r[" + std::to_string(r - 1) + "]";
}

std::string label(std::size_t target) {
    return "skip_" + std::to_string(target + 1);
}

} // namespace

std::string export_c(const Program& program, const RegisterLayout& layout,
                     std::string_view function_name) {
    check_function_name(function_name);
    validate(program, layout);

    const std::size_t n = program.size();
    // target[k]: some false branch jumps to just before instruction k (k == n: the end).
    std::vector<bool> target(n + 1, false);
    for (std::size_t i = 0; i < n; ++i) {
        if (is_branch(program[i])) {
            target[std::min(i + 2, n)] = true;
        }
    }

    const std::string name(function_name);
    const std::string count = std::to_string(layout.count);
    std::string c;
    c += "/* Strider program for layout " + layout.name + ": " + std::to_string(n) +
         " instructions on " + count + " registers.\n";
    c += " * r[i-1] holds ri (the paper's 1-based register names).\n";
    c += " * Division is protected: a denominator exactly 0.0 (or -0.0) gives 1e8.\n";
    c += " * A false branch skips exactly the next instruction (goto skip_K).\n";
    c += " * Compile with -ffp-contract=off to get the same bits as Strider's VRM. */\n";
    c += "#include <math.h>\n\n";
    c += "void " + name + "(double r[" + count + "]);\n\n";
    c += "void " + name + "(double r[" + count + "])\n{\n";
    if (n == 0) {
        c += "    (void)r; /* the empty program changes nothing */\n";
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (target[i]) {
            c += label(i) + ": ;\n";
        }
        const Instruction& ins = program[i];
        const std::string a = reg(ins.src1);
        const std::string b = reg(ins.src2);
        const std::string d = reg(ins.dst);
        std::string statement;
        // One assignment reads its operands before it writes, so dst may alias a source.
        switch (static_cast<Op>(ins.op)) {
        case Op::add:
            statement = d + " = " + a + " + " + b + ";";
            break;
        case Op::sub:
            statement = d + " = " + a + " - " + b + ";";
            break;
        case Op::mul:
            statement = d + " = " + a + " * " + b + ";";
            break;
        case Op::div:
            statement = d + " = (" + b + " == 0.0) ? 1e8 : " + a + " / " + b + ";";
            break;
        case Op::sin:
            statement = d + " = sin(" + a + ");";
            break;
        case Op::if_greater:
            statement = "if (!(" + a + " > " + b + ")) goto " + label(std::min(i + 2, n)) + ";";
            break;
        case Op::if_less_equal:
            statement = "if (!(" + a + " <= " + b + ")) goto " + label(std::min(i + 2, n)) + ";";
            break;
        }
        c += "    " + statement + " /* " + std::to_string(i + 1) + ": " + instruction_text(ins) +
             " */\n";
    }
    if (target[n]) {
        c += label(n) + ": ;\n";
    }
    c += "}\n";
    return c;
}

} // namespace strider::lgp
