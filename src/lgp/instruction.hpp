// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One LGP instruction {src1, src2, op, dst}, encoded as in the paper (§3.1.3, Table 1).

#include <cstdint>

namespace strider::lgp {

// The paper's operator codes: add = 1, sub = 2, mul = 3, div = 4, sine = 5,
// 6 = if(r[j] > r[k]), 7 = if(r[j] <= r[k]).
enum class Op : std::uint8_t {
    add = 1,
    sub = 2,
    mul = 3,
    div = 4,
    sin = 5,
    if_greater = 6,
    if_less_equal = 7,
};

inline constexpr int first_op_code = 1;
inline constexpr int last_op_code = 7;

// Protected division: a denominator exactly equal to zero yields this constant (§3.1.3).
inline constexpr double division_by_zero_value = 1e8;

// Registers are named as in the paper, 1-based: {55, 51, 3, 42} is r42 = r55 * r51.
// An instruction is a genome item, not yet checked against a register layout;
// see validate.hpp for the checks and vrm.hpp for the executable form.
struct Instruction {
    std::uint8_t src1 = 1;
    std::uint8_t src2 = 1;
    std::uint8_t op = 1;
    std::uint8_t dst = 1;

    friend bool operator==(const Instruction&, const Instruction&) = default;
};

constexpr bool is_branch(int op) {
    return op == static_cast<int>(Op::if_greater) || op == static_cast<int>(Op::if_less_equal);
}
constexpr bool is_branch(const Instruction& ins) {
    return is_branch(ins.op);
}

// Sine reads src1 only; a branch reads both and writes nothing.
constexpr bool reads_src2(const Instruction& ins) {
    return ins.op != static_cast<int>(Op::sin);
}
constexpr bool writes_dst(const Instruction& ins) {
    return !is_branch(ins);
}

} // namespace strider::lgp
