// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// EvoDyn mode's sensor extensions (tilt of the upper body and the pelvis, a phase clock,
// after r70): a program that reads none of their registers runs as under the paper's
// evodyn layout, bit for bit; one that reads them is driven by them.

#include "control/evodyn_controller.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "evodyn_test_config.hpp"

#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/biped14.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace strider::control {
namespace {

using test::evodyn_config;

EpisodeConfig extended() {
    EpisodeConfig c = evodyn_config();
    c.sensors.tilt = true;
    c.sensors.clock_period_s = 1.0;
    return c;
}

TEST(EvoDynSensorExtensions, TheConfigChoosesTheLayout) {
    EXPECT_EQ(&evodyn_layout_for(evodyn_config()), &lgp::evodyn_layout());
    EXPECT_EQ(evodyn_layout_for(extended()).name, "evodyn+tilt+clock");
    EpisodeConfig clock = evodyn_config();
    clock.sensors.clock_period_s = 0.5;
    EXPECT_EQ(evodyn_layout_for(clock).name, "evodyn+clock");
    EpisodeConfig tilt = evodyn_config();
    tilt.sensors.tilt = true;
    EXPECT_EQ(evodyn_layout_for(tilt).name, "evodyn+tilt");
}

TEST(EvoDynSensorExtensions, AProgramThatReadsNoneOfThemRunsAsUnderTheEvodynLayout) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program p = lgp::random_program(lgp::evodyn_layout(), 128, rng);
        const std::vector<double> reals = random_evodyn_reals(rng, 70.0, 0.5, 4.0);
        const EpisodeResult paper = evaluate_evodyn(p, reals, evodyn_config());
        const EpisodeResult more = evaluate_evodyn(p, reals, extended());
        EXPECT_EQ(paper.state_hash, more.state_hash) << seed;
        EXPECT_EQ(paper.fitness, more.fitness) << seed;
        EXPECT_EQ(paper.steps, more.steps) << seed;
    }
}

TEST(EvoDynSensorExtensions, TiltReadsTheUpperBodyThenThePelvis) {
    // The torque-free biped collapses (docs/models.md): its upper body and pelvis lean
    // differently, and each tilt channel must follow its own body's up axis.
    sim::WorldConfig world_config;
    world_config.dt = 0.002;
    sim::World world(world_config);
    sim::Robot robot = sim::build_biped14(world);
    sim::SensorSettings settings;
    settings.moving_average = 1; // unfiltered: each reading is the last step's
    settings.accelerations = false;
    settings.touch = true;
    settings.tilt = true;
    sim::Sensors sensors(robot, settings, 0.002);
    ASSERT_EQ(sensors.channels(), sim::touch_channels + sim::tilt_channels);
    const auto lean = [](const sim::Body& body, int column_row) {
        const dReal* r = dBodyGetRotation(body.id);
        return std::atan2(r[column_row], r[10]); // the up axis's x (row 0) or y (row 1) over z
    };
    double largest_difference = 0.0;
    for (int step = 0; step < 400; ++step) {
        robot.step(world);
        sensors.step(robot, world);
        const std::span<const double> tilt = sensors.filtered().subspan(sim::touch_channels);
        const sim::Body& upper = robot.body(sim::Role::torso);
        const sim::Body& pelvis = robot.body(sim::Role::pelvis);
        EXPECT_DOUBLE_EQ(tilt[0], lean(upper, 2));
        EXPECT_DOUBLE_EQ(tilt[1], lean(upper, 6));
        EXPECT_DOUBLE_EQ(tilt[2], lean(pelvis, 2));
        EXPECT_DOUBLE_EQ(tilt[3], lean(pelvis, 6));
        largest_difference = std::max(largest_difference, std::abs(tilt[0] - tilt[2]));
    }
    // Collapsing, the two bodies do lean apart: the channels are not one body twice.
    EXPECT_GT(largest_difference, 0.05);
}

TEST(EvoDynSensorExtensions, AProgramThatReadsTheTiltIsDrivenByIt) {
    // r15, the rate of A_1 (the right hip's pitch amplitude), := 64 · r71: the upper
    // body's forward lean. With every other parameter 0 and c(A_1) = 10 N·m/s the hip's
    // torque grows only once the body leans, so the episode differs from the empty
    // program's, which stands still with no torque at all until it collapses.
    EpisodeConfig config = extended();
    std::vector<double> reals(evodyn_reals::count, 0.0);
    reals[evodyn_reals::amplitude_rate] = 10.0;
    reals[evodyn_reals::frequency] = 0.0; // sin(δ) with δ = π/2: the torque is A_1 itself
    reals[evodyn_reals::phase] = std::acos(0.0);
    // r16 := r71 + r71, doubled four times, then r15 := r16 + r16.
    lgp::Program reads_tilt = {{71, 71, 1, 16}, {16, 16, 1, 16}, {16, 16, 1, 16},
                               {16, 16, 1, 16}, {16, 16, 1, 16}, {16, 16, 1, 15}};
    const EpisodeResult driven = evaluate_evodyn(reads_tilt, reals, config);
    const EpisodeResult idle = evaluate_evodyn(lgp::Program{}, reals, config);
    EXPECT_NE(driven.state_hash, idle.state_hash);
    // Under the paper's layout r71 does not exist.
    EXPECT_THROW(evaluate_evodyn(reads_tilt, reals, evodyn_config()), lgp::ProgramError);
}

} // namespace
} // namespace strider::control
