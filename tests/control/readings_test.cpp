// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The readings of the paper that are keys (docs/episode.md, "Readings of the paper"):
// where the feet start along x, the motor direction, Eq. 4's sign, fall heights as shares.

#include "control/episode.hpp"

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::control {
namespace {

const lgp::Program idle = {};

lgp::Program random_program(std::uint64_t seed) {
    lgp::Rng rng(seed);
    return lgp::random_program(lgp::ode_layout(), 128, rng);
}

EpisodeConfig starting_at(double x0) {
    EpisodeConfig config;
    config.humanoid.start_x = x0;
    return config;
}

TEST(StartX, TheFeetStartAtStartXAndTheRecordedPoseIsTheSameShiftedAlongX) {
    EpisodeOptions options;
    options.seconds = 0.009; // one step
    sim::Trajectory at0, at05;
    options.record = &at0;
    evaluate(idle, starting_at(0.0), options);
    options.record = &at05;
    evaluate(idle, starting_at(0.5), options);
    const sim::TrajectorySample& a = at0.samples.at(0);
    const sim::TrajectorySample& b = at05.samples.at(0);
    EXPECT_NEAR(b.left_foot[0], 0.5, 1e-3);
    EXPECT_NEAR(b.right_foot[0], 0.5, 1e-3);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b.centre_of_mass[k] - a.centre_of_mass[k], k == 0 ? 0.5 : 0.0, 1e-9);
    }
    ASSERT_EQ(a.joint_angles.size(), b.joint_angles.size());
    for (std::size_t d = 0; d < a.joint_angles.size(); ++d) {
        EXPECT_NEAR(a.joint_angles[d], b.joint_angles[d], 1e-9) << "DOF " << d;
    }
}

TEST(StartX, ZeroIsTheModelAsBuiltBitForBit) {
    const lgp::Program p = random_program(5);
    EXPECT_EQ(evaluate(p, EpisodeConfig{}).state_hash, evaluate(p, starting_at(0.0)).state_hash);
}

TEST(StartX, ThePhysicsDoesNotDependOnWhereTheRobotStands) {
    // The ground is an endless plane: the same program falls at the same step anywhere
    // (Eq. 2 aside, which is what start_x is about).
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const lgp::Program p = random_program(seed);
        EpisodeConfig here_config = starting_at(0.0);
        EpisodeConfig there_config = starting_at(0.5);
        here_config.termination.early_stop = there_config.termination.early_stop = false;
        const EpisodeResult here = evaluate(p, here_config);
        const EpisodeResult there = evaluate(p, there_config);
        EXPECT_EQ(here.termination, there.termination) << "seed " << seed;
        EXPECT_NEAR(static_cast<double>(here.steps), static_cast<double>(there.steps), 2.0);
        // Rounding differs in the last bits (x ≈ 0.5 against 0), which 36 s of a standing
        // robot's contacts carry to millimetres, not more.
        EXPECT_NEAR(here.distance_m, there.distance_m, 5e-3) << "seed " << seed;
    }
}

TEST(StartX, StandingStillEarnsTwoStartXPerStepAndLastsTWhenThatBeatsEquation2) {
    // F(i) ≈ 2·x0·i; Eq. 2 stops when F(i) < 1.02·i − 1000, never within 4000 steps
    // for x0 ≥ 0.385. (The idle robot's feet settle back by about a centimetre: 2.5 %.)
    const EpisodeResult r = evaluate(idle, starting_at(0.5));
    EXPECT_EQ(r.termination, sim::Termination::time_limit);
    EXPECT_EQ(r.steps, 4000);
    EXPECT_NEAR(r.fitness, 4000.0, 100.0);
}

TEST(StartX, EquationTwoStopsAStanderAtStepIcOverTheMarginOfStartX) {
    // x0 = 0.3: 0.6·i ≥ 1.02·i − 1000 holds up to i = 1000 / 0.42 ≈ 2381.
    const EpisodeResult r = evaluate(idle, starting_at(0.3));
    EXPECT_EQ(r.termination, sim::Termination::early_stop);
    EXPECT_NEAR(static_cast<double>(r.steps), 1000.0 / (1.02 - 0.6), 60.0);
}

TEST(MotorDirection, RestoringTurnsAJointTheOtherWay) {
    // r45 = 0.1 + 0.1 = 0.2 > κ: a signal of +1 for r19, the right shoulder's pitch (an
    // arm hangs free, so the motor's 1 rad/s shows in 0.2 s).
    const lgp::Program drive_shoulder = {{55, 55, 1, 45}};
    EpisodeOptions options;
    options.seconds = 0.2;
    auto first_angle = [&](MotorDirection direction) {
        EpisodeConfig config;
        config.control.motor_direction = direction;
        sim::Trajectory trajectory;
        options.record = &trajectory;
        evaluate(drive_shoulder, config, options);
        return trajectory.samples.back().joint_angles.at(18);
    };
    EXPECT_GT(first_angle(MotorDirection::with_angle), 0.1);
    EXPECT_LT(first_angle(MotorDirection::restoring), -0.1);
}

TEST(HoldTorque, AWeakHoldLetsTheIdleRobotFallWhereTheFullHoldStands) {
    EpisodeConfig config = starting_at(0.7); // so that Eq. 2 lets a stander go on
    EpisodeOptions options;
    options.seconds = 5.0;
    const EpisodeResult held = evaluate(idle, config, options);
    EXPECT_EQ(held.termination, sim::Termination::time_limit);
    // τ_max given as the hold is the paper's motor, bit for bit.
    config.control.hold_torque = config.control.max_torque;
    EXPECT_EQ(evaluate(idle, config, options).state_hash, held.state_hash);
    // No hold: every joint gives, and the robot falls within a second or two.
    config.control.hold_torque = 0.0;
    const EpisodeResult free = evaluate(idle, config, options);
    EXPECT_EQ(free.termination, sim::Termination::fall);
    EXPECT_LT(free.duration_s, 2.0);
}

TEST(EnergyMeasure, TheSignedSumOfEquation4IsSmallerThanTheAbsoluteSum) {
    EpisodeConfig config;
    config.termination.energy_limit = false;
    const lgp::Program p = random_program(2);
    const double absolute = evaluate(p, config).energy_j;
    config.termination.energy_measure = EnergyMeasure::net;
    const double net = evaluate(p, config).energy_j;
    EXPECT_GT(absolute, 1.0);
    EXPECT_LT(std::fabs(net), absolute);
    EXPECT_NE(net, absolute);
}

TEST(FallShares, AHalfSizedModelHasFallenAtOnceByMetresButNotByShares) {
    // At 0.75 m the pelvis stands at about 0.4 m, below the 0.5 m of the paper-sized rule.
    EpisodeConfig config;
    config.humanoid.height = 0.75;
    config.humanoid.mass = 10.0;
    config.termination.early_stop = false;
    const EpisodeResult metres = evaluate(idle, config);
    EXPECT_EQ(metres.termination, sim::Termination::fall);
    EXPECT_EQ(metres.steps, 1);
    config.termination.fall_pelvis_share = 0.6;
    config.termination.fall_head_share = 0.6;
    const EpisodeResult shares = evaluate(idle, config);
    EXPECT_NE(shares.termination, sim::Termination::fall);
    EXPECT_EQ(shares.steps, 4000);
}

} // namespace
} // namespace strider::control
