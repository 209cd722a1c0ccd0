// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// §3.2.3's termination criteria, each in a pose built for it: a fall of the centre of
// mass, the upper body below the waist, sideways deviation, a long first step.

#include "sim/evodyn_termination.hpp"

#include "robot_helpers.hpp"
#include "sim/biped14.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace strider::sim {
namespace {

using namespace test; // robot_helpers.hpp

// Both feet on the ground with every corner, and with none.
constexpr std::array<double, 8> on_ground = {1, 1, 1, 1, 1, 1, 1, 1};
constexpr std::array<double, 8> left_in_air = {0, 0, 0, 0, 1, 1, 1, 1};

void move(const Body& body, double dx, double dy, double dz) {
    const dReal* p = dBodyGetPosition(body.id);
    dBodySetPosition(body.id, p[0] + dx, p[1] + dy, p[2] + dz);
}

void move_all(Robot& robot, double dx, double dy, double dz) {
    for (const Body& b : robot.bodies) {
        move(b, dx, dy, dz);
    }
    robot.state_changed();
}

class EvoDynTerminationTest : public ::testing::Test {
protected:
    World world_{WorldConfig{}};
    Robot robot_ = build_biped14(world_);
};

TEST_F(EvoDynTerminationTest, NothingFiresInTheStartPose) {
    EvoDynLimits limits;
    limits.max_lateral_deviation = 0.01;
    limits.max_first_step = 0.01;
    EvoDynTermination check(robot_, limits);
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt);
}

TEST_F(EvoDynTerminationTest, FallWhenTheCentreOfMassDropsBelowItsHeight) {
    EvoDynTermination check(robot_, EvoDynLimits{}); // 0.5 m; standing 0.844 m
    move_all(robot_, 0.0, 0.0, -0.34);
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt); // 0.504 m
    move_all(robot_, 0.0, 0.0, -0.01);
    EXPECT_EQ(check.check(robot_, on_ground), Termination::fall);
}

TEST_F(EvoDynTerminationTest, UpperBodyBelowTheWaistWhenItsCentreIsBelowThePelviss) {
    EvoDynTermination check(robot_, EvoDynLimits{});
    const Body& upper = body_named(robot_, "upper_body");
    const double pelvis_z = dBodyGetPosition(robot_.body(Role::pelvis).id)[2];
    // Down to just above the pelvis's centre: the centre of mass stays above 0.5 m.
    move(upper, 0.3, 0.0, pelvis_z + 0.001 - dBodyGetPosition(upper.id)[2]);
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt);
    move(upper, 0.0, 0.0, -0.002);
    ASSERT_GT(robot_.centre_of_mass()[2], 0.5);
    EXPECT_EQ(check.check(robot_, on_ground), Termination::upper_body_below_waist);
    // Off, the same pose goes on.
    EvoDynLimits off;
    off.upper_body_below_waist = false;
    EXPECT_EQ(EvoDynTermination(robot_, off).check(robot_, on_ground), std::nullopt);
}

TEST_F(EvoDynTerminationTest, LateralDeviationOfTheCentreOfMassFromItsStart) {
    EvoDynLimits limits;
    limits.max_lateral_deviation = 0.25;
    EvoDynTermination check(robot_, limits);
    EvoDynTermination unlimited(robot_, EvoDynLimits{});
    move_all(robot_, 1.0, -0.24, 0.0); // forward does not count
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt);
    move_all(robot_, 0.0, -0.02, 0.0);
    EXPECT_EQ(check.check(robot_, on_ground), Termination::lateral_deviation);
    EXPECT_EQ(unlimited.check(robot_, on_ground), std::nullopt); // none: no limit
}

TEST_F(EvoDynTerminationTest, LongFirstStepWhenTheFeetAreFarApartBeforeItEnds) {
    EvoDynLimits limits;
    limits.max_first_step = 0.4;
    EvoDynTermination check(robot_, limits);
    const Body& left_foot = body_named(robot_, "left_foot");
    move(left_foot, 0.39, 0.0, 0.0);
    EXPECT_EQ(check.check(robot_, left_in_air), std::nullopt);
    move(left_foot, 0.02, 0.0, 0.0);
    EXPECT_EQ(check.check(robot_, left_in_air), Termination::long_first_step);
    EXPECT_EQ(EvoDynTermination(robot_, EvoDynLimits{}).check(robot_, on_ground), std::nullopt);
}

TEST_F(EvoDynTerminationTest, TheFirstStepEndsWhenAFootInTheAirTouchesDown) {
    EvoDynLimits limits;
    limits.max_first_step = 0.4;
    EvoDynTermination check(robot_, limits);
    // Feet that never leave the ground take no step.
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt);
    EXPECT_FALSE(check.first_step_ended());
    // A corner flickering off and on is not a step: one foot must be wholly in the air.
    std::array<double, 8> flicker = on_ground;
    flicker[0] = 0.0;
    EXPECT_EQ(check.check(robot_, flicker), std::nullopt);
    EXPECT_EQ(check.check(robot_, on_ground), std::nullopt);
    EXPECT_FALSE(check.first_step_ended());
    // The left foot swings and lands (one corner is enough): the first step has ended,
    // and later steps may be as long as they like.
    EXPECT_EQ(check.check(robot_, left_in_air), std::nullopt);
    std::array<double, 8> landing = left_in_air;
    landing[2] = 0.04; // one step of 25 with its toe-outer corner down
    EXPECT_EQ(check.check(robot_, landing), std::nullopt);
    EXPECT_TRUE(check.first_step_ended());
    move(body_named(robot_, "left_foot"), 0.8, 0.0, 0.0);
    EXPECT_EQ(check.check(robot_, left_in_air), std::nullopt);
}

TEST_F(EvoDynTerminationTest, FallComesFirstWhenSeveralHold) {
    EvoDynLimits limits;
    limits.max_lateral_deviation = 0.1;
    limits.max_first_step = 0.1;
    EvoDynTermination check(robot_, limits);
    move_all(robot_, 0.0, 0.5, -0.6);
    move(body_named(robot_, "left_foot"), 0.5, 0.0, 0.0);
    EXPECT_EQ(check.check(robot_, on_ground), Termination::fall);
}

TEST(Termination, EveryCodeHasItsOwnNameAndTheNumbersStay) {
    EXPECT_EQ(termination_name(Termination::time_limit), "time_limit");
    EXPECT_EQ(termination_name(Termination::blow_up), "blow_up");
    EXPECT_EQ(static_cast<int>(Termination::blow_up), 4);
    EXPECT_EQ(termination_name(Termination::upper_body_below_waist), "upper_body_below_waist");
    EXPECT_EQ(termination_name(Termination::lateral_deviation), "lateral_deviation");
    EXPECT_EQ(termination_name(Termination::long_first_step), "long_first_step");
    EXPECT_EQ(static_cast<int>(Termination::long_first_step), termination_count - 1);
    for (int a = 0; a < termination_count; ++a) {
        EXPECT_NE(termination_name(static_cast<Termination>(a)), "unknown") << a;
        for (int b = a + 1; b < termination_count; ++b) {
            EXPECT_NE(termination_name(static_cast<Termination>(a)),
                      termination_name(static_cast<Termination>(b)));
        }
    }
}

} // namespace
} // namespace strider::sim
