// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The VRM follows the paper's instruction semantics (Table 1, §2.2, §3.1.3).

#include "branch_rich_programs.hpp"
#include "lgp/errors.hpp"
#include "lgp/vrm.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace strider::lgp {
namespace {

// Runs `program` in the ode layout on registers where ri = i / 8 for the I/O,
// calculation and sensor registers, constants as the layout says.
struct Machine {
    std::vector<double> r = std::vector<double>(67);
    std::size_t executed = 0;

    explicit Machine(const Program& program) {
        for (int i = 1; i <= 67; ++i) {
            r[i - 1] = i / 8.0;
        }
        r[52] = 0.001;
        r[53] = 0.01;
        r[54] = 0.1;
        executed = run(DecodedProgram(program, ode_layout()), r);
    }
    double operator[](int paper_register) const { return r[paper_register - 1]; }
};

TEST(Vrm, ExecutesThePapersExampleAsMultiplication) {
    const Machine m({{55, 51, 3, 42}});
    EXPECT_EQ(m[42], 0.1 * (51 / 8.0));
}

TEST(Vrm, ComputesEachArithmeticOp) {
    const Machine m({{1, 2, 1, 30}, {3, 10, 2, 31}, {4, 5, 3, 32}, {7, 3, 4, 33}, {9, 1, 5, 34}});
    EXPECT_EQ(m[30], 1 / 8.0 + 2 / 8.0);
    EXPECT_EQ(m[31], 3 / 8.0 - 10 / 8.0);
    EXPECT_EQ(m[32], (4 / 8.0) * (5 / 8.0));
    EXPECT_EQ(m[33], (7 / 8.0) / (3 / 8.0));
    EXPECT_EQ(m[34], std::sin(9 / 8.0)); // sine reads src1 only
}

TEST(Vrm, DestinationMayAlsoBeASource) {
    const Machine m({{27, 27, 1, 27}, {27, 27, 3, 27}});
    EXPECT_EQ(m[27], (27 / 8.0 * 2) * (27 / 8.0 * 2));
}

TEST(Vrm, DivisionByExactlyZeroGivesOneHundredMillion) {
    // r30 = r30 - r30 = 0.0, then r32 = r2 / r30.
    const Machine m({{30, 30, 2, 30}, {2, 30, 4, 32}});
    EXPECT_EQ(m[32], 1e8);

    // A denominator that is tiny but not zero divides normally.
    std::vector<double> r(67, 0.0);
    r[0] = 1.0;
    r[26] = 1e-300;
    run(DecodedProgram({{1, 27, 4, 28}}, ode_layout()), r);
    EXPECT_EQ(r[27], 1.0 / 1e-300);
}

TEST(Vrm, DivisionByNegativeZeroIsDivisionByZero) {
    std::vector<double> r(67, 0.0);
    r[0] = 5.0;
    r[26] = -0.0;
    run(DecodedProgram({{1, 27, 4, 28}}, ode_layout()), r);
    EXPECT_EQ(r[27], 1e8);
}

TEST(Vrm, TrueBranchExecutesTheNextInstruction) {
    const Machine m({{2, 1, 6, 27}, {1, 1, 1, 30}, {3, 3, 1, 31}});
    EXPECT_EQ(m[30], 2 / 8.0);
    EXPECT_EQ(m[31], 6 / 8.0);
    EXPECT_EQ(m.executed, 3u);
}

TEST(Vrm, FalseBranchSkipsExactlyTheNextInstruction) {
    const Machine m({{1, 2, 6, 27}, {1, 1, 1, 30}, {3, 3, 1, 31}});
    EXPECT_EQ(m[30], 30 / 8.0); // untouched
    EXPECT_EQ(m[31], 6 / 8.0);  // runs
    EXPECT_EQ(m.executed, 2u);
}

TEST(Vrm, LessOrEqualIsTrueForEqualValues) {
    const Machine m({{5, 5, 7, 27}, {1, 1, 1, 30}, {5, 5, 6, 27}, {1, 1, 1, 31}});
    EXPECT_EQ(m[30], 2 / 8.0);  // 5 <= 5 holds
    EXPECT_EQ(m[31], 31 / 8.0); // 5 > 5 does not
}

TEST(Vrm, FalseBranchSkipsAFollowingBranchSoTheInstructionAfterItRuns) {
    // if (r1 > r2) false → skips "if (r1 > r3)" (which would be false too) → r30 is written.
    const Machine m({{1, 2, 6, 27}, {1, 3, 6, 27}, {4, 4, 1, 30}});
    EXPECT_EQ(m[30], 1.0);
    EXPECT_EQ(m.executed, 2u);
}

TEST(Vrm, ChainOfBranchesGuardsTheInstructionAfterIt) {
    // Both true: the write runs. Then true, false: the write is skipped.
    const Machine m(
        {{2, 1, 6, 27}, {3, 1, 6, 27}, {4, 4, 1, 30}, {2, 1, 6, 27}, {1, 3, 6, 27}, {4, 4, 1, 31}});
    EXPECT_EQ(m[30], 1.0);
    EXPECT_EQ(m[31], 31 / 8.0);
    EXPECT_EQ(m.executed, 5u);
}

TEST(Vrm, BranchAsLastInstructionEndsTheRun) {
    const Machine t({{4, 4, 1, 30}, {2, 1, 6, 27}});
    const Machine f({{4, 4, 1, 30}, {1, 2, 6, 27}});
    EXPECT_EQ(t[30], 1.0);
    EXPECT_EQ(f[30], 1.0);
    EXPECT_EQ(t.executed, 2u);
    EXPECT_EQ(f.executed, 2u);
}

TEST(Vrm, BranchesOnNaNAreFalse) {
    std::vector<double> r(67, 1.0);
    r[26] = std::nan("");
    // Both r27 > r1 and r27 <= r1 are false for NaN: both writes are skipped.
    run(DecodedProgram({{27, 1, 6, 27}, {1, 1, 1, 30}, {27, 1, 7, 27}, {1, 1, 1, 31}},
                       ode_layout()),
        r);
    EXPECT_EQ(r[29], 1.0);
    EXPECT_EQ(r[30], 1.0);
}

TEST(Vrm, EmptyProgramChangesNothing) {
    std::vector<double> r(67, 2.5);
    EXPECT_EQ(run(DecodedProgram({}, ode_layout()), r), 0u);
    EXPECT_EQ(r, std::vector<double>(67, 2.5));
}

TEST(Vrm, DecodingRefusesAnInvalidProgram) {
    EXPECT_THROW(DecodedProgram({{1, 2, 1, 53}}, ode_layout()), ProgramError);
    EXPECT_THROW(DecodedProgram({{1, 68, 1, 30}}, ode_layout()), ProgramError);
    EXPECT_THROW(DecodedProgram({{1, 2, 8, 30}}, ode_layout()), ProgramError);
}

TEST(Vrm, RefusesARegisterFileSmallerThanTheLayout) {
    std::vector<double> r(66, 0.0);
    EXPECT_THROW(run(DecodedProgram({{1, 2, 1, 30}}, ode_layout()), r), std::invalid_argument);
}

// The paper's semantics read literally: a loop over the genome that jumps over the
// instruction after a false branch. The VRM's predicated loop must agree with it.
std::size_t reference_run(const Program& p, std::vector<double>& r) {
    std::size_t executed = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Instruction& ins = p[i];
        const double a = r[ins.src1 - 1];
        const double b = r[ins.src2 - 1];
        double& d = r[ins.dst - 1];
        ++executed;
        switch (ins.op) {
        case 1:
            d = a + b;
            break;
        case 2:
            d = a - b;
            break;
        case 3:
            d = a * b;
            break;
        case 4:
            d = b == 0.0 ? 1e8 : a / b;
            break;
        case 5:
            d = std::sin(a);
            break;
        case 6:
            i += a > b ? 0 : 1;
            break;
        case 7:
            i += a <= b ? 0 : 1;
            break;
        }
    }
    return executed;
}

TEST(Vrm, AgreesWithTheLiteralSemanticsOnBranchRichRandomPrograms) {
    for (const RegisterLayout* layout : {&ode_layout(), &evodyn_layout()}) {
        Rng rng(1);
        std::size_t skipped = 0;
        for (int n = 0; n < 20'000; ++n) {
            const Program p = branch_rich_program(*layout, rng);
            const DecodedProgram decoded(p, *layout);
            std::vector<double> expected = random_inputs(*layout, rng);
            std::vector<double> actual = expected;
            const std::size_t expected_count = reference_run(p, expected);
            ASSERT_EQ(run(decoded, actual), expected_count) << layout->name << " program " << n;
            for (std::size_t k = 0; k < actual.size(); ++k) {
                ASSERT_EQ(std::bit_cast<std::uint64_t>(actual[k]),
                          std::bit_cast<std::uint64_t>(expected[k]))
                    << layout->name << " program " << n << " r" << k + 1;
            }
            skipped += p.size() - expected_count;
        }
        EXPECT_GT(skipped, 10'000u) << "branches must skip often for this test to mean much";
    }
}

} // namespace
} // namespace strider::lgp
