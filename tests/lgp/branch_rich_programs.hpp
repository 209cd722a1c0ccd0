// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Test inputs that stress skip-next branches: branch-rich random programs and
// register files full of ties and zeros.

#include "lgp/program.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace strider::lgp {

// Programs that stress intron elimination: 3 in 7 instructions are branches, and
// registers come from small pools so that values flow, get overwritten and are guarded.
inline Program branch_rich_program(const RegisterLayout& layout, Rng& rng) {
    const std::array<int, 4> inputs = {layout.io.first, layout.io.first + 1, layout.constants.first,
                                       layout.sensors.first};
    const int c = layout.calculation.first;
    const int outputs_end = layout.outputs.last;
    // Some destinations are outputs, some (in evodyn) calculation registers nobody reads.
    const std::array<int, 6> writes = {c,
                                       c + 1,
                                       c + 2,
                                       outputs_end,
                                       std::min(outputs_end + 1, layout.calculation.last),
                                       layout.calculation.last};
    const auto read = [&]() -> int {
        const auto k = rng.below(10);
        return k < 4 ? inputs[k] : writes[k - 4];
    };
    Program p(static_cast<std::size_t>(rng.uniform_int(1, 48)));
    for (Instruction& ins : p) {
        const auto draw = rng.below(14);
        ins.op = static_cast<std::uint8_t>(draw < 8 ? 1 + draw % 5 : 6 + draw % 2);
        ins.src1 = static_cast<std::uint8_t>(read());
        ins.src2 = static_cast<std::uint8_t>(read());
        ins.dst = static_cast<std::uint8_t>(writes[rng.below(writes.size())]);
    }
    return p;
}

// Inputs that make branches go both ways and divisions hit zero: small integers
// (ties for <=), ±0.0 and ordinary reals.
inline std::vector<double> random_inputs(const RegisterLayout& layout, Rng& rng) {
    std::vector<double> r(static_cast<std::size_t>(layout.count));
    for (double& x : r) {
        switch (rng.below(4)) {
        case 0:
            x = static_cast<double>(rng.uniform_int(-2, 2));
            break;
        case 1:
            x = rng.bernoulli(0.5) ? 0.0 : -0.0;
            break;
        default:
            x = 4.0 * rng.uniform01() - 2.0;
        }
    }
    load_registers(layout, r);
    return r;
}

} // namespace strider::lgp
