// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Random programs, two-point crossover and mutation keep the paper's definitions (§2.2, Fig. 2).

#include "lgp/validate.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace strider::lgp {
namespace {

// A program whose instructions are distinct and tell which parent and position they came from.
Program tagged(int parent, std::size_t length) {
    Program p;
    for (std::size_t k = 0; k < length; ++k) {
        p.push_back({static_cast<std::uint8_t>(parent), static_cast<std::uint8_t>(k), 1, 30});
    }
    return p;
}

TEST(RandomProgram, LengthIsUniformAroundTheInitialLengthExpectation) {
    Rng rng(1);
    constexpr int mean = 128; // ⟨L_i⟩ of Table 4's default
    constexpr int samples = 20'000;
    double sum = 0;
    std::size_t shortest = 1'000;
    std::size_t longest = 0;
    for (int k = 0; k < samples; ++k) {
        const std::size_t n = random_program(ode_layout(), mean, rng).size();
        sum += static_cast<double>(n);
        shortest = std::min(shortest, n);
        longest = std::max(longest, n);
    }
    EXPECT_NEAR(sum / samples, mean, 1.5);
    EXPECT_GE(shortest, 1u);
    EXPECT_LE(longest, 2u * mean - 1);
    EXPECT_GT(longest, 2u * mean - 10);
    EXPECT_LT(shortest, 10u);
}

TEST(RandomProgram, InstructionsAreValidAndUseEveryOpAndRegisterRole) {
    for (const RegisterLayout* layout : {&ode_layout(), &evodyn_layout()}) {
        Rng rng(2);
        std::array<int, 8> ops{};
        std::array<bool, 256> read{};
        const Program p = random_program(*layout, 4'000, rng);
        EXPECT_NO_THROW(validate(p, *layout));
        for (const Instruction& ins : p) {
            ++ops[ins.op];
            read[ins.src1] = read[ins.src2] = true;
            EXPECT_TRUE(layout->writable(ins.dst));
        }
        for (int op = 1; op <= 7; ++op) {
            EXPECT_GT(ops[op], 0) << "op " << op;
        }
        for (int r = 1; r <= layout->count; ++r) {
            EXPECT_TRUE(read[r]) << "r" << r << " never read";
        }
    }
}

TEST(RandomProgram, SameSeedSameProgram) {
    Rng a(9);
    Rng b(9);
    EXPECT_EQ(random_program(evodyn_layout(), 64, a), random_program(evodyn_layout(), 64, b));
}

TEST(RandomProgram, RefusesAnInitialLengthBelowOne) {
    Rng rng(1);
    EXPECT_THROW(random_program(ode_layout(), 0, rng), std::invalid_argument);
}

TEST(TwoPointCrossover, SwapsOneSegmentOfEachParent) {
    Rng rng(3);
    const Program mother = tagged(1, 20);
    const Program father = tagged(2, 30);
    for (int trial = 0; trial < 1'000; ++trial) {
        const auto [a, b] = two_point_crossover(mother, father, 1'000, rng);
        ASSERT_EQ(a.size() + b.size(), mother.size() + father.size());
        // a = mother[0, i) + father[j, j + m) + mother[i + l, 20): find the pieces.
        const auto first_from_father =
            std::find_if(a.begin(), a.end(), [](const Instruction& x) { return x.src1 == 2; });
        ASSERT_NE(first_from_father, a.end()) << "segments are at least one instruction";
        const auto i = static_cast<std::size_t>(first_from_father - a.begin());
        const auto m = static_cast<std::size_t>(
            std::count_if(a.begin(), a.end(), [](const Instruction& x) { return x.src1 == 2; }));
        const std::size_t l = mother.size() + m - a.size(); // the mother's segment length
        const std::size_t j = a[i].src2;
        for (std::size_t k = 0; k < i; ++k) {
            ASSERT_EQ(a[k], mother[k]);
        }
        for (std::size_t k = 0; k < m; ++k) {
            ASSERT_EQ(a[i + k], father[j + k]);
        }
        for (std::size_t k = i + m; k < a.size(); ++k) {
            ASSERT_EQ(a[k], mother[k - m + l]);
        }
        // b is the father with his segment replaced by the mother's.
        Program expected_b(father.begin(), father.begin() + static_cast<long>(j));
        expected_b.insert(expected_b.end(), mother.begin() + static_cast<long>(i),
                          mother.begin() + static_cast<long>(i + l));
        expected_b.insert(expected_b.end(), father.begin() + static_cast<long>(j + m),
                          father.end());
        ASSERT_EQ(b, expected_b);
    }
}

TEST(TwoPointCrossover, ProducesOffspringOfDifferentLengths) {
    Rng rng(4);
    std::size_t different = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const auto [a, b] = two_point_crossover(tagged(1, 20), tagged(2, 20), 1'000, rng);
        different += a.size() != 20 ? 1 : 0;
    }
    EXPECT_GT(different, 150u);
}

TEST(TwoPointCrossover, NeverExceedsTheMaximumLength) {
    Rng rng(5);
    for (int trial = 0; trial < 2'000; ++trial) {
        const auto [a, b] = two_point_crossover(tagged(1, 60), tagged(2, 64), 64, rng);
        ASSERT_LE(a.size(), 64u);
        ASSERT_LE(b.size(), 64u);
        ASSERT_EQ(a.size() + b.size(), 124u);
    }
}

TEST(TwoPointCrossover, IsReproducibleFromTheSeed) {
    Rng a(6);
    Rng b(6);
    EXPECT_EQ(two_point_crossover(tagged(1, 50), tagged(2, 40), 200, a),
              two_point_crossover(tagged(1, 50), tagged(2, 40), 200, b));
}

TEST(Mutation, ReplacesOneInstructionWithProbabilityRmut) {
    Rng rng(7);
    const Program parent = tagged(1, 40);
    int mutated = 0;
    constexpr int offspring = 20'000;
    for (int k = 0; k < offspring; ++k) {
        Program child = parent;
        const bool changed = mutate(child, ode_layout(), 0.2, rng); // r_mut of Table 4's default
        std::size_t differing = 0;
        for (std::size_t i = 0; i < child.size(); ++i) {
            differing += child[i] == parent[i] ? 0 : 1;
        }
        ASSERT_EQ(child.size(), parent.size());
        ASSERT_LE(differing, 1u);
        ASSERT_TRUE(changed || differing == 0);
        mutated += changed ? 1 : 0;
    }
    EXPECT_NEAR(mutated / static_cast<double>(offspring), 0.2, 0.01);
}

TEST(Mutation, KeepsProgramsValid) {
    Rng rng(8);
    Program p = random_program(evodyn_layout(), 32, rng);
    for (int k = 0; k < 1'000; ++k) {
        mutate(p, evodyn_layout(), 1.0, rng);
    }
    EXPECT_NO_THROW(validate(p, evodyn_layout()));
}

TEST(Mutation, RateZeroNeverMutates) {
    Rng rng(9);
    Program p = tagged(1, 10);
    for (int k = 0; k < 1'000; ++k) {
        ASSERT_FALSE(mutate(p, ode_layout(), 0.0, rng));
    }
    EXPECT_EQ(p, tagged(1, 10));
}

} // namespace
} // namespace strider::lgp
