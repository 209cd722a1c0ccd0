// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Effective code on hand-made programs whose introns are known.

#include "lgp/effective.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strider::lgp {
namespace {

// Outputs r30 only; r31 and r32 are calculation registers nobody reads.
const std::vector<int> r30 = {30};

std::vector<bool> mask(const Program& p) {
    return effective_mask(p, r30);
}

TEST(EffectiveCode, AWriteToAnUnreadRegisterIsAnIntron) {
    EXPECT_EQ(mask({{1, 2, 1, 31}, {3, 4, 1, 30}}), (std::vector<bool>{false, true}));
}

TEST(EffectiveCode, AWriteOverwrittenBeforeUseIsAnIntron) {
    EXPECT_EQ(mask({{1, 2, 1, 30}, {3, 4, 1, 30}}), (std::vector<bool>{false, true}));
}

TEST(EffectiveCode, OperandsOfAnEffectiveWriteBecomeLive) {
    EXPECT_EQ(mask({{1, 2, 1, 31}, {31, 4, 1, 30}}), (std::vector<bool>{true, true}));
}

TEST(EffectiveCode, SineDoesNotReadItsSecondSource) {
    EXPECT_EQ(mask({{1, 2, 1, 31}, {4, 31, 5, 30}}), (std::vector<bool>{false, true}));
}

TEST(EffectiveCode, AGuardedWriteDoesNotEndItsDestinationsLiveness) {
    // The branch may skip the second write, so the first one can reach r30.
    EXPECT_EQ(mask({{1, 2, 1, 30}, {5, 6, 6, 27}, {3, 4, 1, 30}}),
              (std::vector<bool>{true, true, true}));
}

TEST(EffectiveCode, ABranchGuardingAnIntronIsAnIntron) {
    EXPECT_EQ(mask({{5, 6, 6, 27}, {1, 2, 1, 31}, {3, 4, 1, 30}}),
              (std::vector<bool>{false, false, true}));
}

TEST(EffectiveCode, ARunOfBranchesBeforeAnEffectiveWriteIsEffective) {
    EXPECT_EQ(mask({{5, 6, 6, 27}, {7, 8, 7, 27}, {9, 10, 6, 27}, {3, 4, 1, 30}}),
              (std::vector<bool>{true, true, true, true}));
}

TEST(EffectiveCode, BranchOperandsBecomeLive) {
    // r31 feeds the branch that guards the effective write, so its write counts.
    EXPECT_EQ(mask({{1, 2, 1, 31}, {31, 6, 6, 27}, {3, 4, 1, 30}}),
              (std::vector<bool>{true, true, true}));
}

TEST(EffectiveCode, ARunOfBranchesBeforeAnIntronIsIntrons) {
    EXPECT_EQ(mask({{5, 6, 6, 27}, {7, 8, 7, 27}, {1, 2, 1, 31}, {3, 4, 1, 30}}),
              (std::vector<bool>{false, false, false, true}));
}

TEST(EffectiveCode, ABranchAtTheEndIsAnIntron) {
    EXPECT_EQ(mask({{3, 4, 1, 30}, {5, 6, 6, 27}}), (std::vector<bool>{true, false}));
}

TEST(EffectiveCode, UsesTheLayoutsOutputRegisters) {
    // evodyn outputs r15–r56: r57 is calculation but no output.
    const Program p = {{1, 2, 1, 57}, {1, 2, 1, 56}, {1, 2, 1, 15}};
    EXPECT_EQ(effective_mask(p, evodyn_layout()), (std::vector<bool>{false, true, true}));
    EXPECT_EQ(effective_program(p, evodyn_layout()), (Program{{1, 2, 1, 56}, {1, 2, 1, 15}}));
}

} // namespace
} // namespace strider::lgp
