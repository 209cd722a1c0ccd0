// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Energy of Eq. 4: zero without motion, growing with it.

#include "sim/biped14.hpp"
#include "sim/energy.hpp"
#include "sim/humanoid26.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::sim {
namespace {

void hold_all(Robot& robot) {
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        robot.set_motor(d, 0.0, 10.0);
    }
}

TEST(Energy, IsZeroWhenNothingMoves) {
    WorldConfig config;
    config.gravity = 0.0; // nothing loads the joints, so no angle changes at all
    World world(config);
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    EnergyMeter energy(robot);
    for (int step = 0; step < 200; ++step) {
        robot.step(world);
        EXPECT_EQ(energy.step(robot), 0.0);
    }
    EXPECT_EQ(energy.total(), 0.0);
}

TEST(Energy, IsSmallWhileStandingAndGrowsWithMotion) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    EnergyMeter energy(robot);
    for (int step = 0; step < 400; ++step) {
        robot.step(world);
        energy.step(robot);
    }
    const double standing = energy.total();
    EXPECT_EQ(standing, 0.0); // holding motors perform no work

    // Now swing every DOF at 1 rad/s against its load for 0.45 s.
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        robot.set_motor(d, 1.0, 10.0);
    }
    double last = energy.total();
    for (int step = 0; step < 50; ++step) {
        robot.step(world);
        const double e = energy.step(robot);
        EXPECT_GE(e, 0.0);
        EXPECT_GE(energy.total(), last);
        last = energy.total();
    }
    EXPECT_GT(energy.total() - standing, 1.0);
    // No more than every motor at τ_max through 1 rad/s for 0.45 s: 26 · 10 N·m · 0.45 rad.
    EXPECT_LT(energy.total() - standing, 26 * 10.0 * 0.45 * 1.05);
}

TEST(Energy, CountsTheSolversJitterOfHoldingMotorsOnlyWhenAsked) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    EnergyMeter held(robot, false);
    EnergyMeter all(robot, true);
    for (int step = 0; step < 400; ++step) {
        robot.step(world);
        held.step(robot);
        all.step(robot);
    }
    EXPECT_EQ(held.total(), 0.0);
    EXPECT_GT(all.total(), 0.0); // QuickStep(20) leaves joints jittering
}

TEST(Energy, OfAppliedTorquesIsTheHeldTorqueTimesTheAngleTurned) {
    WorldConfig config;
    config.dt = 0.002;
    World world(config);
    Robot robot = build_biped14(world);
    EnergyMeter energy(robot, false, TorqueSource::applied);
    // The knees buckle under gravity with no torque: no work is done.
    for (int step = 0; step < 50; ++step) {
        robot.step(world);
        EXPECT_EQ(energy.step(robot), 0.0);
    }
    // Torques on two DOFs, one of each sign: Eq. 4 by hand, step by step.
    robot.set_torque(3, 8.0, 70.0);   // right knee
    robot.set_torque(12, -5.0, 70.0); // waist pitch
    double expected = 0.0;
    for (int step = 0; step < 100; ++step) {
        const double knee = robot.angle(3);
        const double waist = robot.angle(12);
        robot.step(world);
        expected +=
            8.0 * std::fabs(robot.angle(3) - knee) + 5.0 * std::fabs(robot.angle(12) - waist);
        energy.step(robot);
    }
    EXPECT_GT(energy.total(), 0.01);
    EXPECT_NEAR(energy.total(), expected, 1e-12);
}

} // namespace
} // namespace strider::sim
