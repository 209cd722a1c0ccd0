// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// control.symmetry = "mirrored" in EvoDyn mode: the right leg's sinusoids are the left
// leg's, mirrored and half a period on. By hand on the parameters, in the controller's
// torques, and in real biped14 episodes, where the right leg's own genes must not count.

#include "control/evodyn_controller.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "control/evodyn_mirror.hpp"
#include "evodyn_test_config.hpp"

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/biped14.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace strider::control {
namespace {

using namespace evodyn_reals;
constexpr double pi = std::numbers::pi;

using test::random_program;
using test::random_reals;

// Screen E18's joints (docs/results.md), where random controllers move without
// collapsing at once.
EpisodeConfig e18_config(Symmetry symmetry) {
    EpisodeConfig config = test::evodyn_config();
    config.evodyn.joint_friction = 35.0;
    config.humanoid.joint_range_scale = 0.25;
    config.control.symmetry = symmetry;
    return config;
}

// The right leg's own values replaced: with mirrored legs they must not matter.
std::vector<double> with_other_right_leg(std::vector<double> reals) {
    for (std::size_t j = 0; j < evodyn_leg_dofs; ++j) {
        for (std::size_t group = 0; group < count; group += evodyn_joints) {
            reals[group + evodyn_right_leg + j] = 0.5 * reals[group + evodyn_right_leg + j] + 1.0;
        }
    }
    return reals;
}

} // namespace

TEST(EvoDynMirror, PitchesKeepTheirSignRollsAndYawsChangeIt) {
    // hip pitch, roll, yaw, knee, ankle pitch, ankle roll (docs/models.md, biped14).
    EXPECT_EQ(evodyn_mirror_signs, (std::array<double, 6>{1, -1, -1, 1, 1, -1}));
    EXPECT_EQ(evodyn_left_leg - evodyn_right_leg, evodyn_leg_dofs);
}

TEST(EvoDynMirror, TheRightLegTakesTheLeftLegsParametersMirroredAndHalfAPeriodOn) {
    std::vector<double> p(parameters);
    for (std::size_t i = 0; i < parameters; ++i) {
        p[i] = 0.25 * static_cast<double>(i) - 3.0;
    }
    const std::vector<double> before = p;
    mirror_left_leg_sinusoids(p);
    for (std::size_t j = 0; j < evodyn_leg_dofs; ++j) {
        const std::size_t left = evodyn_left_leg + j;
        const std::size_t right = evodyn_right_leg + j;
        EXPECT_EQ(p[amplitude + right], evodyn_mirror_signs[j] * before[amplitude + left]) << j;
        EXPECT_EQ(p[frequency + right], before[frequency + left]) << j;
        EXPECT_EQ(p[phase + right], before[phase + left] + pi) << j;
    }
    // The left leg and the waist (r13, r14) keep theirs.
    for (std::size_t i = evodyn_left_leg; i < evodyn_joints; ++i) {
        for (std::size_t group : {amplitude, frequency, phase}) {
            EXPECT_EQ(p[group + i], before[group + i]) << group + i;
        }
    }
    std::vector<double> short_list(parameters - 1);
    EXPECT_THROW(mirror_left_leg_sinusoids(short_list), std::invalid_argument);
}

// τ_R(t) = σ A_L sin(k_L t + δ_L + π) = −σ τ_L(t) at every update, while the left leg's
// parameters move by Eq. 7 from the program's outputs; the right leg's reals do not count.
TEST(EvoDynMirror, TheControllersRightLegTorquesAreTheLeftLegsMirroredInTurn) {
    sim::World world(sim::WorldConfig{});
    sim::Robot robot = sim::build_biped14(world);
    sim::World other_world(sim::WorldConfig{});
    sim::Robot other_robot = sim::build_biped14(other_world);
    const lgp::Program program = random_program(11);
    const lgp::DecodedProgram decoded(program, lgp::evodyn_layout());
    const std::vector<double> reals = random_reals(11);
    EvoDynController mirrored(decoded, lgp::evodyn_layout(), reals, 0.05, 70.0, Symmetry::mirrored);
    EvoDynController other(decoded, lgp::evodyn_layout(), with_other_right_leg(reals), 0.05, 70.0,
                           Symmetry::mirrored);
    EvoDynController plain(decoded, lgp::evodyn_layout(), reals, 0.05, 70.0);
    const std::vector<double> touch(8, 1.0);
    int unclamped = 0;
    for (int n = 0; n < 40; ++n) {
        const double t = 0.05 * n;
        mirrored.update(robot, touch, t);
        other.update(other_robot, touch, t);
        for (std::size_t j = 0; j < evodyn_leg_dofs; ++j) {
            const double left = robot.torques[evodyn_left_leg + j];
            const double right = robot.torques[evodyn_right_leg + j];
            EXPECT_NEAR(right, -evodyn_mirror_signs[j] * left, 1e-9) << "t " << t << ", DOF " << j;
            EXPECT_EQ(other_robot.torques[evodyn_right_leg + j], right) << j;
            unclamped += std::fabs(left) < 70.0 && std::fabs(left) > 1.0;
        }
    }
    EXPECT_GT(unclamped, 40); // torques that test the relation, not only the clamp
    // Unmirrored, the same genes give the right leg torques of its own.
    plain.update(robot, touch, 0.0);
    EXPECT_NE(robot.torques[evodyn_right_leg], -robot.torques[evodyn_left_leg]);
}

// Real episodes: the recorded torques keep the relation at every update, the right
// leg's genes do not change the episode by a bit, and the episode is the paper's
// controller's no longer.
TEST(EvoDynMirror, MirroredEpisodesDriveTheLegsInTurnAndIgnoreTheRightLegsGenes) {
    const EpisodeConfig mirrored = e18_config(Symmetry::mirrored);
    const EpisodeConfig plain = e18_config(Symmetry::none);
    int moving = 0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const lgp::Program program = random_program(seed);
        const std::vector<double> reals = random_reals(seed);
        std::vector<double> torques;
        EpisodeOptions options;
        options.torques = &torques;
        const EpisodeResult a = evaluate_evodyn(program, reals, mirrored, options);
        ASSERT_EQ(torques.size() % sim::biped14_dofs, 0u);
        for (std::size_t u = 0; u < torques.size(); u += sim::biped14_dofs) {
            for (std::size_t j = 0; j < evodyn_leg_dofs; ++j) {
                const double left = torques[u + evodyn_left_leg + j];
                EXPECT_NEAR(torques[u + evodyn_right_leg + j], -evodyn_mirror_signs[j] * left, 1e-9)
                    << "seed " << seed << ", update " << u / sim::biped14_dofs << ", DOF " << j;
            }
        }
        moving += a.steps > 1000;
        const EpisodeResult b = evaluate_evodyn(program, with_other_right_leg(reals), mirrored);
        EXPECT_EQ(b.state_hash, a.state_hash) << seed;
        EXPECT_EQ(b.fitness, a.fitness) << seed;
        EXPECT_NE(evaluate_evodyn(program, reals, plain).state_hash, a.state_hash) << seed;
    }
    EXPECT_GT(moving, 0); // at least one of them lasts 2 s: the relation held in motion
}

} // namespace strider::control
