// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Validation names the instruction and the field that is wrong.

#include "lgp/errors.hpp"
#include "lgp/validate.hpp"

#include <gtest/gtest.h>

namespace strider::lgp {
namespace {

TEST(Validate, AcceptsThePapersExampleInstruction) {
    EXPECT_EQ(instruction_error({55, 51, 3, 42}, ode_layout()), "");
}

TEST(Validate, RefusesAnOpOutsideTable1) {
    EXPECT_NE(instruction_error({1, 2, 8, 30}, ode_layout()).find("op 8"), std::string::npos);
    EXPECT_NE(instruction_error({1, 2, 0, 30}, ode_layout()).find("op 0"), std::string::npos);
}

TEST(Validate, RefusesRegistersOutsideTheLayout) {
    EXPECT_EQ(instruction_error({68, 2, 1, 30}, ode_layout()),
              "src1 r68 is outside r1–r67 (layout ode)");
    EXPECT_EQ(instruction_error({1, 0, 1, 30}, ode_layout()),
              "src2 r0 is outside r1–r67 (layout ode)");
    EXPECT_EQ(instruction_error({1, 2, 1, 71}, evodyn_layout()),
              "dst r71 is outside r1–r70 (layout evodyn)");
    EXPECT_EQ(instruction_error({70, 70, 1, 15}, evodyn_layout()), "");
}

TEST(Validate, RefusesWritesOutsideTheCalculationRegisters) {
    EXPECT_EQ(instruction_error({1, 2, 1, 60}, ode_layout()),
              "dst r60 (sensor) is not a calculation register (layout ode writes r27–r52)");
    EXPECT_EQ(instruction_error({1, 2, 5, 53}, ode_layout()),
              "dst r53 (constant) is not a calculation register (layout ode writes r27–r52)");
    EXPECT_EQ(instruction_error({1, 2, 1, 14}, evodyn_layout()),
              "dst r14 (I/O) is not a calculation register (layout evodyn writes r15–r59)");
}

TEST(Validate, IgnoresTheDestinationOfABranchButNotItsRange) {
    EXPECT_EQ(instruction_error({1, 2, 6, 1}, ode_layout()), "");
    EXPECT_EQ(instruction_error({1, 2, 7, 60}, ode_layout()), "");
    EXPECT_NE(instruction_error({1, 2, 7, 0}, ode_layout()), "");
}

TEST(Validate, NamesTheFirstInvalidInstructionOfAProgram) {
    const Program p = {{55, 51, 3, 42}, {1, 2, 1, 30}, {1, 2, 1, 60}, {1, 2, 9, 30}};
    try {
        validate(p, ode_layout());
        FAIL() << "no error";
    } catch (const ProgramError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("instruction 3: dst r60", 0), 0u) << e.what();
    }
}

} // namespace
} // namespace strider::lgp
