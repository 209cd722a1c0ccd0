// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The ODE-mode sensor extensions (touch, tilt, a phase clock after r67): a program that
// reads none of their registers runs as under the paper's layout, bit for bit; one that
// reads them is driven by them.

#include "control/episode.hpp"
#include "control/ode_controller.hpp"

#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

namespace strider::control {
namespace {

EpisodeConfig extended() {
    EpisodeConfig config;
    config.sensors.touch = true;
    config.sensors.tilt = true;
    config.sensors.clock_period_s = 1.0;
    return config;
}

TEST(SensorExtensions, TheConfigChoosesTheLayout) {
    EXPECT_EQ(&ode_layout_for(EpisodeConfig{}), &lgp::ode_layout());
    EXPECT_EQ(ode_layout_for(extended()).name, "ode+touch+tilt+clock");
    EpisodeConfig clock;
    clock.sensors.clock_period_s = 0.5;
    EXPECT_EQ(ode_layout_for(clock).name, "ode+clock");
}

TEST(SensorExtensions, AProgramThatReadsNoneOfThemRunsAsUnderTheOdeLayout) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program p = lgp::random_program(lgp::ode_layout(), 128, rng);
        const EpisodeResult paper = evaluate(p, EpisodeConfig{});
        const EpisodeResult more = evaluate(p, extended());
        EXPECT_EQ(paper.state_hash, more.state_hash) << seed;
        EXPECT_EQ(paper.fitness, more.fitness) << seed;
        EXPECT_EQ(paper.steps, more.steps) << seed;
    }
}

TEST(SensorExtensions, TheClockDrivesAJointThatCopiesIt) {
    // r48 (the left elbow's output, DOF 22) := sin φ + sin φ: ε follows the clock, so the
    // elbow swings forth and back once per period while the robot stands.
    EpisodeConfig config = extended();
    config.termination.duration_s = 12.0;
    config.termination.energy_limit = false;
    config.termination.early_stop = false;
    const int sin_phase = 80; // r56–r67 accelerations, r68–r75 touch, r76–r79 tilt, r80–r81
    lgp::Program swing = {
        {static_cast<std::uint8_t>(sin_phase), static_cast<std::uint8_t>(sin_phase), 1, 48}};
    EpisodeOptions options;
    std::vector<std::int8_t> signals;
    options.signals = &signals;
    const EpisodeResult r = evaluate(swing, config, options);
    EXPECT_EQ(r.termination, sim::Termination::time_limit);
    // DOF 22's signal is +1 for the first half of each period and −1 for the second
    // (|2 sin φ| > κ = 0.12 outside a few updates around 0 and π).
    const std::size_t dofs = 26;
    const std::size_t updates = signals.size() / dofs;
    ASSERT_EQ(updates, 167u); // 12 s / (8 · 0.009 s), rounded up
    int plus = 0, minus = 0;
    for (std::size_t u = 0; u < updates; ++u) {
        plus += signals[u * dofs + 21] == 1 ? 1 : 0;
        minus += signals[u * dofs + 21] == -1 ? 1 : 0;
    }
    EXPECT_GT(plus, static_cast<int>(updates) / 3);
    EXPECT_GT(minus, static_cast<int>(updates) / 3);
    // Under the paper's layout the same instruction reads a register that does not exist.
    EXPECT_THROW(evaluate(swing, EpisodeConfig{}), lgp::ProgramError);
}

} // namespace
} // namespace strider::control
