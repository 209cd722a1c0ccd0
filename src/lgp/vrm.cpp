// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The VRM: decoding (with validation, once) and the instruction loop (without).

#include "lgp/vrm.hpp"

#include "lgp/validate.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::lgp {

DecodedProgram::DecodedProgram(const Program& program, const RegisterLayout& layout)
    : register_count_(layout.count) {
    validate(program, layout);
    steps_.reserve(program.size());
    for (std::size_t k = 0; k < program.size(); ++k) {
        const Instruction& ins = program[k];
        const bool guarded = !is_branch(ins) && k > 0 && is_branch(program[k - 1]);
        // Paper's 1-based names to 0-based indices, here and nowhere else.
        steps_.push_back({static_cast<std::uint8_t>(ins.op + (guarded ? guarded_offset : 0)),
                          static_cast<std::uint8_t>(ins.dst - 1),
                          static_cast<std::uint8_t>(ins.src1 - 1),
                          static_cast<std::uint8_t>(ins.src2 - 1)});
    }
}

namespace {

constexpr double divide(double numerator, double denominator) {
    return denominator == 0.0 ? division_by_zero_value : numerator / denominator;
}

// `skip ? old : value` without a branch on `skip`.
inline double select_unless(bool skip, double old, double value) {
    const std::uint64_t keep_old = 0 - static_cast<std::uint64_t>(skip);
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(old) & keep_old) |
                                 (std::bit_cast<std::uint64_t>(value) & ~keep_old));
}

constexpr std::uint8_t guarded(Op op) {
    return static_cast<std::uint8_t>(static_cast<int>(op) + 8);
}

} // namespace

std::size_t run(const DecodedProgram& program, std::span<double> registers) {
    if (registers.size() < static_cast<std::size_t>(program.register_count_)) {
        throw std::invalid_argument("register file of " + std::to_string(registers.size()) +
                                    " values for a program of " +
                                    std::to_string(program.register_count_) + " registers");
    }
    static_assert(DecodedProgram::guarded_offset == 8);
    double* const r = registers.data();
    bool skip = false;       // the previous instruction was a false branch
    std::size_t skipped = 0; // instructions not executed because of it
    for (const DecodedProgram::Step& s : program.steps_) {
        switch (s.kind) {
        // Unguarded arithmetic: no branch before it, so `skip` is false here.
        case static_cast<std::uint8_t>(Op::add):
            r[s.dst] = r[s.a] + r[s.b];
            break;
        case static_cast<std::uint8_t>(Op::sub):
            r[s.dst] = r[s.a] - r[s.b];
            break;
        case static_cast<std::uint8_t>(Op::mul):
            r[s.dst] = r[s.a] * r[s.b];
            break;
        case static_cast<std::uint8_t>(Op::div):
            r[s.dst] = divide(r[s.a], r[s.b]);
            break;
        case static_cast<std::uint8_t>(Op::sin):
            r[s.dst] = std::sin(r[s.a]);
            break;
        // A branch that is itself skipped is not evaluated, and lets the next one run.
        case static_cast<std::uint8_t>(Op::if_greater): {
            const bool holds = r[s.a] > r[s.b];
            skipped += skip;
            skip = !skip & !holds;
            break;
        }
        case static_cast<std::uint8_t>(Op::if_less_equal): {
            const bool holds = r[s.a] <= r[s.b];
            skipped += skip;
            skip = !skip & !holds;
            break;
        }
        // Guarded arithmetic: computed always, written only when not skipped.
        case guarded(Op::add):
            r[s.dst] = select_unless(skip, r[s.dst], r[s.a] + r[s.b]);
            skipped += skip;
            skip = false;
            break;
        case guarded(Op::sub):
            r[s.dst] = select_unless(skip, r[s.dst], r[s.a] - r[s.b]);
            skipped += skip;
            skip = false;
            break;
        case guarded(Op::mul):
            r[s.dst] = select_unless(skip, r[s.dst], r[s.a] * r[s.b]);
            skipped += skip;
            skip = false;
            break;
        case guarded(Op::div):
            r[s.dst] = select_unless(skip, r[s.dst], divide(r[s.a], r[s.b]));
            skipped += skip;
            skip = false;
            break;
        case guarded(Op::sin):
            if (!skip) { // a sine costs more than a mispredicted branch
                r[s.dst] = std::sin(r[s.a]);
            }
            skipped += skip;
            skip = false;
            break;
        default:
            __builtin_unreachable(); // decoding made kinds 1–7 and 9–13 only
        }
    }
    return program.steps_.size() - skipped;
}

} // namespace strider::lgp
