// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// A program replayed on a recorded episode's inputs (control/episode_recording.hpp):
// when it sets the recorded signals at every update, its own episode is the recorded one.

#include "control/episode.hpp"
#include "control/episode_recording.hpp"
#include "control/ode_controller.hpp"
#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/humanoid26.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strider::control {
namespace {

EpisodeConfig short_episodes() {
    EpisodeConfig config;
    config.termination.duration_s = 3.0;
    return config;
}

struct Recorded {
    EpisodeRecording recording;
    EpisodeResult result;
};

Recorded record(const lgp::Program& program, const EpisodeConfig& config) {
    Recorded r;
    EpisodeOptions options;
    options.recording = &r.recording;
    r.result = evaluate(program, config, options);
    return r;
}

bool alike(const lgp::Program& program, const EpisodeConfig& config, const Recorded& recorded) {
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    return replays_alike(lgp::DecodedProgram(lgp::effective_program(program, layout), layout),
                         config, recorded.recording);
}

TEST(EpisodeRecording, HoldsEveryUpdatesAnglesSensorsAndSignals) {
    const EpisodeConfig config = short_episodes();
    lgp::Rng rng(3);
    const lgp::Program program = lgp::random_program(lgp::ode_layout(), 64, rng);
    std::vector<std::int8_t> signals;
    EpisodeOptions options;
    options.signals = &signals;
    const Recorded r = record(program, config);
    evaluate(program, config, options);
    const std::size_t updates = r.recording.updates();
    EXPECT_EQ(r.recording.angles, sim::humanoid26_dofs);
    EXPECT_EQ(r.recording.sensors, lgp::ode_layout().sensors.size());
    EXPECT_EQ(r.recording.signals, signals); // the same episode, recorded or not
    EXPECT_EQ(r.recording.inputs.size(), updates * (26 + r.recording.sensors));
    // One update every K steps, the first before step 1.
    const auto k = control_interval_steps(config);
    EXPECT_EQ(static_cast<std::int64_t>(updates), (r.result.steps + k - 1) / k);
    EXPECT_TRUE(alike(program, config, r));
}

// The claim reuse rests on, over many real mutants: whenever a child replays its
// parent's recording alike, its own episode is the parent's, bit for bit. Both answers
// occur, so either half could fail.
TEST(EpisodeRecording, AChildThatReplaysAlikeHasItsParentsEpisodeBitForBit) {
    const EpisodeConfig config = short_episodes();
    int same = 0;
    int different = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program parent = lgp::random_program(lgp::ode_layout(), 48, rng);
        const Recorded recorded = record(parent, config);
        for (int m = 0; m < 6; ++m) {
            lgp::Program child = parent;
            lgp::mutate(child, lgp::ode_layout(), 1.0, rng);
            const EpisodeResult own = evaluate(child, config);
            if (alike(child, config, recorded)) {
                ++same;
                EXPECT_EQ(own.state_hash, recorded.result.state_hash) << seed << "/" << m;
                EXPECT_EQ(own.fitness, recorded.result.fitness) << seed << "/" << m;
                EXPECT_EQ(own.steps, recorded.result.steps) << seed << "/" << m;
                EXPECT_EQ(own.energy_j, recorded.result.energy_j) << seed << "/" << m;
            } else {
                ++different;
                // Said to differ: its signals do differ somewhere in the episode.
                std::vector<std::int8_t> signals;
                EpisodeOptions options;
                options.signals = &signals;
                evaluate(child, config, options);
                EXPECT_NE(signals, recorded.recording.signals) << seed << "/" << m;
            }
        }
    }
    EXPECT_GT(same, 0);
    EXPECT_GT(different, 0);
}

TEST(EpisodeRecording, AnEmptyOrTruncatedRecordingReplaysAlikeNothing) {
    const EpisodeConfig config = short_episodes();
    lgp::Rng rng(5);
    const lgp::Program program = lgp::random_program(lgp::ode_layout(), 32, rng);
    Recorded r = record(program, config);
    ASSERT_TRUE(alike(program, config, r));
    r.recording.inputs.pop_back();
    EXPECT_FALSE(alike(program, config, r));
    EXPECT_FALSE(alike(program, config, Recorded{}));
}

} // namespace
} // namespace strider::control
