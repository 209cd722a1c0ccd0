// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Differential proof of effective code: on 100,000 branch-rich random programs the
// effective program leaves every output register bit-identical to the full one.

#include "branch_rich_programs.hpp"
#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/vrm.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace strider::lgp {
namespace {

bool same_outputs(const RegisterLayout& layout, const std::vector<double>& a,
                  const std::vector<double>& b) {
    for (int k = layout.outputs.first; k <= layout.outputs.last; ++k) {
        const auto i = static_cast<std::size_t>(k - 1);
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) {
            return false;
        }
    }
    return true;
}

// The mistake this test exists to catch: ending liveness at a write that a branch guards.
Program effective_program_ignoring_guards(const Program& p, const RegisterLayout& layout) {
    std::array<bool, 256> live{};
    for (int r = layout.outputs.first; r <= layout.outputs.last; ++r) {
        live[static_cast<std::size_t>(r)] = true;
    }
    std::vector<bool> keep(p.size());
    for (std::size_t k = p.size(); k-- > 0;) {
        if (is_branch(p[k])) {
            keep[k] = k + 1 < p.size() && keep[k + 1];
        } else if (live[p[k].dst]) {
            keep[k] = true;
            live[p[k].dst] = false;
        }
        if (keep[k]) {
            live[p[k].src1] = true;
            live[p[k].src2] = live[p[k].src2] || reads_src2(p[k]);
        }
    }
    Program e;
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (keep[k]) {
            e.push_back(p[k]);
        }
    }
    return e;
}

struct Tally {
    std::size_t programs = 0;
    std::size_t mismatches = 0;
    std::size_t instructions = 0;
    std::size_t effective_instructions = 0;
};

template <typename Eliminate>
Tally differential_run(const RegisterLayout& layout, std::uint64_t seed, std::size_t programs,
                       Eliminate eliminate) {
    Rng rng(seed);
    Tally t;
    for (std::size_t n = 0; n < programs; ++n) {
        const Program full = branch_rich_program(layout, rng);
        const Program effective = eliminate(full, layout);
        const DecodedProgram full_vm(full, layout);
        const DecodedProgram effective_vm(effective, layout);
        ++t.programs;
        t.instructions += full.size();
        t.effective_instructions += effective.size();
        for (int trial = 0; trial < 3; ++trial) {
            std::vector<double> a = random_inputs(layout, rng);
            std::vector<double> b = a;
            run(full_vm, a);
            run(effective_vm, b);
            if (!same_outputs(layout, a, b)) {
                ++t.mismatches;
                break;
            }
        }
    }
    return t;
}

TEST(EffectiveCodeDifferential, EffectiveProgramsComputeTheSameOutputsBitForBit) {
    for (const RegisterLayout* layout : {&ode_layout(), &evodyn_layout()}) {
        const Tally t = differential_run(*layout, 2007, 50'000, effective_program);
        EXPECT_EQ(t.mismatches, 0u) << layout->name;
        EXPECT_EQ(t.programs, 50'000u);
        // Elimination must really remove code, or the comparison proves nothing.
        EXPECT_LT(t.effective_instructions * 10, t.instructions * 9) << layout->name;
    }
}

TEST(EffectiveCodeDifferential, CatchesEliminationThatIgnoresGuardedWrites) {
    const Tally t = differential_run(ode_layout(), 2007, 20'000, effective_program_ignoring_guards);
    EXPECT_GT(t.mismatches, 100u);
}

} // namespace
} // namespace strider::lgp
