// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Real ODE-mode episodes (§3.1): standing, falling, Eq. 2, energy, blow-ups, determinism.

#include "control/episode.hpp"

#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/errors.hpp"
#include "sim/humanoid26.hpp"
#include "sim/trajectory.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <vector>

namespace strider::control {
namespace {

// No instruction: r27–r52 keep the joint angles (≈ 0), so ε gives 0 and every motor holds.
const lgp::Program idle = {};

// r27 … r52 = 0.1 + 0.1 = 0.2 > κ: every joint driven in its positive direction.
lgp::Program all_joints_positive() {
    lgp::Program p;
    for (int r = 27; r <= 52; ++r) {
        p.push_back({55, 55, 1, static_cast<std::uint8_t>(r)});
    }
    return p;
}

lgp::Program random_program(std::uint64_t seed) {
    lgp::Rng rng(seed);
    return lgp::random_program(lgp::ode_layout(), 128, rng);
}

TEST(Episode, IdleControllerIsStoppedByEquation2AtStepIc) {
    // F stays near 0 while the robot stands, so (F + i_c) / i < (F_c + i_c) / i_c at i = i_c.
    const EpisodeResult r = evaluate(idle, EpisodeConfig{});
    EXPECT_EQ(r.termination, sim::Termination::early_stop);
    EXPECT_EQ(r.steps, 1000);
    EXPECT_FALSE(r.fell);
    EXPECT_LT(std::fabs(r.fitness), 20.0);
}

TEST(Episode, IdleControllerStandsForTheWholeEvaluationTime) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    const EpisodeResult r = evaluate(idle, config);
    EXPECT_EQ(r.termination, sim::Termination::time_limit);
    EXPECT_EQ(r.steps, 4000); // T / dt = 36 s / 0.009 s
    EXPECT_DOUBLE_EQ(r.duration_s, 36.0);
    EXPECT_FALSE(r.fell);
    EXPECT_LT(std::fabs(r.distance_m), 0.05);
    EXPECT_LT(r.energy_j, 1.0);
}

TEST(Episode, APushMakesTheRobotFallAndTheFallIsDetected) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    EpisodeOptions options;
    options.before_step = [](std::int64_t step, sim::Robot& robot) {
        if (step < 12) { // about 0.1 s of 400 N forward on the torso
            dBodyAddForce(robot.body(sim::Role::torso).id, 400.0, 0.0, 0.0);
        }
    };
    const EpisodeResult r = evaluate(idle, config, options);
    EXPECT_EQ(r.termination, sim::Termination::fall);
    EXPECT_TRUE(r.fell);
    EXPECT_LT(r.steps, 4000);
}

TEST(Episode, APushInTheConfigActsForATenthOfASecondFromItsTime) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.pushes = {{0.5, 400.0, 0.0}}; // about the force of the test above
    const EpisodeResult pushed = evaluate(idle, config);
    EXPECT_TRUE(pushed.fell);
    EXPECT_GT(pushed.steps, 55); // not before 0.5 s
    // The same push sideways, or one that comes after T, is another episode.
    config.pushes = {{0.5, 0.0, 400.0}};
    EXPECT_NE(evaluate(idle, config).state_hash, pushed.state_hash);
    config.pushes = {{40.0, 400.0, 0.0}};
    const EpisodeResult late = evaluate(idle, config);
    EXPECT_FALSE(late.fell);
    config.pushes.clear();
    EXPECT_EQ(evaluate(idle, config).state_hash, late.state_hash);
}

// fitness.balanced_end's reading in ODE mode (the humanoid's feet and toes): inside the
// support while it stands, well outside 0.1 s after APushInTheConfig…'s push, before the
// fall.
TEST(Episode, TheXcomMarginAtTheEndReadsTheHumanoidsFeet) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.pushes = {{0.5, 400.0, 0.0}};
    std::optional<double> margin;
    EpisodeOptions options;
    options.xcom_margin_at_end_m = &margin;
    config.termination.duration_s = 0.45;
    ASSERT_EQ(evaluate(idle, config, options).termination, sim::Termination::time_limit);
    ASSERT_TRUE(margin.has_value());
    EXPECT_GT(*margin, 0.05);
    config.termination.duration_s = 0.6;
    ASSERT_EQ(evaluate(idle, config, options).termination, sim::Termination::time_limit);
    ASSERT_TRUE(margin.has_value());
    EXPECT_LT(*margin, -0.1);
}

TEST(Episode, EnergyGrowsWithMotion) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.termination.energy_limit = false;
    const EpisodeResult rest = evaluate(idle, config);
    const EpisodeResult moving = evaluate(all_joints_positive(), config);
    EXPECT_GT(moving.energy_j, 1.0);
    EXPECT_GT(moving.energy_j, 100.0 * rest.energy_j);
}

TEST(Episode, EnergyBudgetEndsTheEpisode) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.termination.energy_budget = 2.0;
    config.termination.fall_on_body_contact = false;
    config.termination.fall_pelvis_height = 0.0;
    config.termination.fall_head_height = 0.0;
    const EpisodeResult r = evaluate(all_joints_positive(), config);
    EXPECT_EQ(r.termination, sim::Termination::energy);
    EXPECT_GE(r.energy_j, 2.0);
}

TEST(Episode, BlowUpEndsWithAFiniteWorstFitnessAndAFlag) {
    EpisodeOptions options;
    options.before_step = [](std::int64_t step, sim::Robot& robot) {
        if (step == 100) {
            dBodySetLinearVel(robot.body(sim::Role::head).id, 1e9, 0.0, 0.0);
        }
    };
    const EpisodeResult r = evaluate(idle, EpisodeConfig{}, options);
    EXPECT_EQ(r.termination, sim::Termination::blow_up);
    EXPECT_TRUE(r.blew_up);
    EXPECT_EQ(r.fitness, blow_up_fitness);
    EXPECT_TRUE(std::isfinite(r.fitness));
    EXPECT_TRUE(std::isfinite(r.energy_j));
    EXPECT_EQ(r.steps, 101);
}

TEST(Episode, SameProgramAndConfigGiveTheSameStateHash) {
    const lgp::Program p = random_program(3);
    const EpisodeResult a = evaluate(p, EpisodeConfig{});
    const EpisodeResult b = evaluate(p, EpisodeConfig{});
    EXPECT_EQ(a.state_hash, b.state_hash);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.fitness), std::bit_cast<std::uint64_t>(b.fitness));
    const EpisodeResult other = evaluate(all_joints_positive(), EpisodeConfig{});
    EXPECT_NE(other.state_hash, a.state_hash);
}

TEST(Episode, OpenLoopDrivingOfTheSameSignalsReachesTheSameState) {
    for (std::uint64_t seed : {1, 2, 3}) {
        std::vector<std::int8_t> signals;
        EpisodeOptions options;
        options.signals = &signals;
        const EpisodeResult r = evaluate(random_program(seed), EpisodeConfig{}, options);
        EXPECT_EQ(signals.size() % 26, 0u);
        EXPECT_EQ(drive_open_loop(signals, r.steps, EpisodeConfig{}), r.state_hash) << seed;
    }
}

TEST(Episode, SidewaysPenaltyOfEquation8NeverRaisesFitness) {
    EpisodeConfig eq5;
    EpisodeConfig eq8;
    eq8.fitness = sim::FitnessFunction::eq8;
    for (std::uint64_t seed : {4, 5}) {
        const EpisodeResult a = evaluate(random_program(seed), eq5);
        const EpisodeResult b = evaluate(random_program(seed), eq8);
        EXPECT_EQ(a.state_hash, b.state_hash); // fitness does not act on the robot
        EXPECT_LE(b.fitness, a.fitness);
    }
}

TEST(Episode, GatedSpeedIsTheUprightCappedGainOfTheRecordedCentreOfMass) {
    EpisodeConfig config;
    config.fitness = sim::FitnessFunction::gated_speed;
    config.termination.early_stop = false;
    const sim::GatedSpeed& gate = config.gated_speed;
    // The start state, from the same model in a fresh world.
    sim::World world(config.world);
    const sim::Robot start = sim::build_humanoid26(world, config.humanoid);
    const auto index_of = [&](sim::Role role) {
        return static_cast<std::size_t>(
            std::find_if(start.bodies.begin(), start.bodies.end(),
                         [&](const sim::Body& b) { return b.role == role; }) -
            start.bodies.begin());
    };
    const std::size_t torso = index_of(sim::Role::torso);
    const std::size_t head = index_of(sim::Role::head);
    const double head_z0 = dBodyGetPosition(start.bodies[head].id)[2];
    int closed_steps = 0;
    for (std::uint64_t seed : {1, 2, 3, 4}) {
        sim::Trajectory trajectory;
        EpisodeOptions options;
        options.record = &trajectory;
        const EpisodeResult r = evaluate(random_program(seed), config, options);
        ASSERT_EQ(trajectory.samples.size(), static_cast<std::size_t>(r.steps));
        double expected = 0.0;
        double last_x = start.centre_of_mass()[0];
        for (const sim::TrajectorySample& sample : trajectory.samples) {
            // The torso's up axis's z component, from its quaternion as ODE computes it.
            const std::array<double, 4>& q = sample.body_orientations[torso];
            const double up_z = 1.0 - 2.0 * q[1] * q[1] - 2.0 * q[2] * q[2];
            const bool upright = up_z >= std::cos(gate.max_tilt_rad) &&
                                 sample.body_positions[head][2] >= gate.min_head_share * head_z0;
            const double cap = gate.target_speed_mps * config.world.dt;
            if (upright) {
                expected += std::clamp(sample.centre_of_mass[0] - last_x, -cap, cap);
            } else {
                ++closed_steps;
            }
            last_x = sample.centre_of_mass[0];
        }
        EXPECT_NEAR(r.fitness, expected, 1e-9) << seed;
        EXPECT_LT(std::fabs(r.fitness), gate.target_speed_mps * r.duration_s + 1e-9) << seed;
    }
    EXPECT_GT(closed_steps, 0); // the gate closed in some step, so it was tested
}

TEST(Episode, BehaviourIsTheCentreOfMassPathSampledOverTheWholeOfT) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    const EpisodeResult plain = evaluate(random_program(1), config);
    EXPECT_TRUE(plain.behaviour.empty()); // not asked for
    config.behaviour_sample_s = 0.9;      // every 100 steps: 40 samples in 4,000 steps
    sim::Trajectory trajectory;
    EpisodeOptions options;
    options.record = &trajectory;
    const EpisodeResult r = evaluate(random_program(1), config, options);
    // Recording the behaviour changes nothing else.
    EXPECT_EQ(r.state_hash, plain.state_hash);
    EXPECT_EQ(r.fitness, plain.fitness);
    ASSERT_TRUE(r.fell);
    ASSERT_GT(r.steps, 100);
    ASSERT_EQ(r.behaviour.size(), 80u);
    sim::World world(config.world);
    const sim::Vec3 start = sim::build_humanoid26(world, config.humanoid).centre_of_mass();
    const std::size_t last = static_cast<std::size_t>(r.steps / 100); // samples taken
    for (std::size_t k = 0; k < 40; ++k) {
        // Sample k is step 100 (k + 1) (trajectory sample 100 (k + 1) − 1), or, after
        // the fall, the last one taken.
        const sim::Vec3& com = trajectory.samples[100 * std::min(k + 1, last) - 1].centre_of_mass;
        EXPECT_EQ(r.behaviour[2 * k], com[0] - start[0]) << k;
        EXPECT_EQ(r.behaviour[2 * k + 1], com[1] - start[1]) << k;
    }
}

TEST(Episode, FeetBehaviourIsBothFeetsPathFromWhereTheyStood) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.behaviour_sample_s = 0.9;
    config.behaviour = Behaviour::feet;
    sim::Trajectory trajectory;
    EpisodeOptions options;
    options.record = &trajectory;
    const EpisodeResult r = evaluate(random_program(2), config, options);
    ASSERT_GT(r.steps, 100);
    ASSERT_EQ(r.behaviour.size(), 160u); // 40 samples of x_L, y_L, x_R, y_R
    sim::World world(config.world);
    const sim::Robot start = sim::build_humanoid26(world, config.humanoid);
    const auto at = [&](sim::Role role) {
        const dReal* p = dBodyGetPosition(start.body(role).id);
        return sim::Vec3{p[0], p[1], p[2]};
    };
    const sim::Vec3 left = at(sim::Role::left_foot), right = at(sim::Role::right_foot);
    const std::size_t last = static_cast<std::size_t>(r.steps / 100);
    for (std::size_t k = 0; k < 40; ++k) {
        const sim::TrajectorySample& s = trajectory.samples[100 * std::min(k + 1, last) - 1];
        EXPECT_EQ(r.behaviour[4 * k], s.left_foot[0] - left[0]) << k;
        EXPECT_EQ(r.behaviour[4 * k + 1], s.left_foot[1] - left[1]) << k;
        EXPECT_EQ(r.behaviour[4 * k + 2], s.right_foot[0] - right[0]) << k;
        EXPECT_EQ(r.behaviour[4 * k + 3], s.right_foot[1] - right[1]) << k;
    }
}

TEST(Episode, TorsoSupportKeepsALeaningRobotUp) {
    // r41 = r55 + r55; r41 = r41 − r15: lean the waist forward to about 0.08 rad and hold.
    const lgp::Program lean = {{55, 55, 1, 41}, {41, 15, 2, 41}};
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.termination.energy_limit = false;
    const EpisodeResult alone = evaluate(lean, config);
    EXPECT_TRUE(alone.fell); // the 45 kg robot topples within 2 s
    EXPECT_LT(alone.duration_s, 2.0);
    config.torso_support = {300.0, 10.0, 0.5}; // torso held, half the weight carried
    const EpisodeResult held = evaluate(lean, config);
    EXPECT_EQ(held.termination, sim::Termination::time_limit);
    EXPECT_EQ(held.steps, 4000);
}

TEST(Episode, LiteralMotorSignalDrivesAnIdleControllersJoints) {
    EpisodeConfig config;
    config.termination.early_stop = false;
    config.control.motor_signal = MotorSignal::literal; // ε(0) = −1
    const EpisodeResult r = evaluate(idle, config);
    EXPECT_GT(r.energy_j, 1.0);
}

TEST(Episode, ControlIntervalInSecondsBecomesSteps) {
    EpisodeConfig config;
    EXPECT_EQ(control_interval_steps(config), 8);
    config.control.interval_s = 0.072;
    config.world.dt = 0.0045;
    EXPECT_EQ(control_interval_steps(config), 16);
    EXPECT_EQ(steps_for(36.0, config), 8000);
}

TEST(Episode, RefusesAProgramForAnotherLayout) {
    const lgp::Program writes_r53 = {{1, 2, 1, 53}};
    EXPECT_THROW(evaluate(writes_r53, EpisodeConfig{}), lgp::ProgramError);
}

TEST(Episode, RefusesAnUnknownModel) {
    EpisodeConfig config;
    config.model = static_cast<sim::Model>(99); // as no config can name it
    EXPECT_THROW(evaluate(idle, config), sim::SettingError);
}

} // namespace
} // namespace strider::control
