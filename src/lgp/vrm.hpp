// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The virtual register machine (VRM): runs a validated, pre-decoded program on a
// register file, with no checks inside the instruction loop.
//
// Skip-next branches are executed as predication: a branch sets a skip flag, and
// the instruction after it (decoded as "guarded") writes its result only when the
// flag is clear. The sequence of dispatched steps is then the same on every run of
// a program, whatever its inputs, which the processor's branch predictor learns
// within an episode; only a guarded sine still branches on the flag.

#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace strider::lgp {

// A program in executable form: 0-based register indices, validated for one layout.
// The only way to build one is from a Program that passes validate(), so no
// DecodedProgram can make run() read or write outside its register file.
class DecodedProgram {
public:
    // Throws ProgramError when the program is invalid for the layout.
    DecodedProgram(const Program& program, const RegisterLayout& layout);

    std::size_t size() const { return steps_.size(); }
    int register_count() const { return register_count_; }

    friend std::size_t run(const DecodedProgram& program, std::span<double> registers);

private:
    // Step kinds: the paper's op codes 1–7, and op + guarded_offset for an
    // arithmetic instruction directly after a branch.
    static constexpr std::uint8_t guarded_offset = 8;

    struct Step {
        std::uint8_t kind;
        std::uint8_t dst; // 0-based
        std::uint8_t a;   // 0-based src1
        std::uint8_t b;   // 0-based src2
    };
    std::vector<Step> steps_;
    int register_count_ = 0;
};

// Runs the program once from its first instruction to its last. A false branch
// skips exactly the next instruction, whatever it is. `registers` (r1 at index 0)
// must hold at least register_count() values; this is checked once per run and
// throws std::invalid_argument. Returns the number of instructions executed.
std::size_t run(const DecodedProgram& program, std::span<double> registers);

} // namespace strider::lgp
