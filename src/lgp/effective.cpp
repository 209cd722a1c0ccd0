// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Structural-intron elimination with skip-next branches.

#include "lgp/effective.hpp"

#include <array>

namespace strider::lgp {

std::vector<bool> effective_mask(const Program& program, std::span<const int> output_registers) {
    // Indexed by the paper's register number; registers never exceed 255.
    std::array<bool, 256> live{};
    for (int r : output_registers) {
        live[static_cast<std::size_t>(r) & 0xff] = true;
    }
    const std::size_t n = program.size();
    std::vector<bool> mask(n, false);
    for (std::size_t k = n; k-- > 0;) {
        const Instruction& ins = program[k];
        if (is_branch(ins)) {
            // A branch matters exactly when the instruction it may skip matters;
            // walking backwards, this marks whole chains of branches.
            if (k + 1 < n && mask[k + 1]) {
                mask[k] = true;
                live[ins.src1] = true;
                live[ins.src2] = true;
            }
            continue;
        }
        if (!live[ins.dst]) {
            continue;
        }
        mask[k] = true;
        // A write that a branch may skip does not end its destination's
        // liveness: the value from before may still reach the outputs.
        const bool guarded = k > 0 && is_branch(program[k - 1]);
        if (!guarded) {
            live[ins.dst] = false;
        }
        live[ins.src1] = true;
        if (reads_src2(ins)) {
            live[ins.src2] = true;
        }
    }
    return mask;
}

std::vector<bool> effective_mask(const Program& program, const RegisterLayout& layout) {
    std::vector<int> outputs;
    for (int r = layout.outputs.first; r <= layout.outputs.last; ++r) {
        outputs.push_back(r);
    }
    return effective_mask(program, outputs);
}

Program effective_program(const Program& program, const RegisterLayout& layout) {
    // Removing an intron never changes which instruction follows an effective
    // branch: a branch is effective only when its successor is.
    const std::vector<bool> mask = effective_mask(program, layout);
    Program effective;
    for (std::size_t k = 0; k < program.size(); ++k) {
        if (mask[k]) {
            effective.push_back(program[k]);
        }
    }
    return effective;
}

} // namespace strider::lgp
