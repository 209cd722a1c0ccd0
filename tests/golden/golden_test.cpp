// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Golden hashes: a fixed program, config and seed give these episode and evolution
// hashes, bit for bit, on every build.
//
// The constants below were measured, not derived. A change to the physics, the models,
// the VRM, the controllers, the config defaults or the EA that alters one of them must
// be a deliberate one: pin the new value here and say in its commit why it changed.
// A refactoring leaves all three as they are.

#include "control/episode.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "deme/deme_support.hpp"
#include "deme/evaluator.hpp"
#include "deme/steady_state_deme.hpp"
#include "io/config.hpp"
#include "lgp/register_layout.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace strider {
namespace {

// sim::state_hash of humanoid26 at the end of ode_program()'s episode (a fall at step 207).
constexpr std::uint64_t ode_episode_hash = 0x21bdf0fc8b0ea108ULL;
// sim::state_hash of biped14 at the end of evodyn_program()'s episode (a fall at step 195).
constexpr std::uint64_t evodyn_episode_hash = 0xc87a365c96e98952ULL;
// The deme's population, champion, generator and counters after sync_config()'s run
// (its champion's fitness is 3.2482414546024847).
constexpr std::uint64_t sync_evolution_hash = 0x632239aeddae6529ULL;

// ODE mode (§3.1): the paper's defaults, read as a run reads them.
io::Config ode_config() {
    return io::load_config_text("[run]\nmode = \"ode\"\nseed = 7\n", "golden ode");
}

// EvoDyn mode (§3.2): its own defaults (biped14, dt 0.002 s, K 25, Eq. 8).
io::Config evodyn_config() {
    return io::load_config_text("[run]\nmode = \"evodyn\"\nseed = 7\n", "golden evodyn");
}

// A short sync-mode run of one deme: 12 individuals, 16 tournaments of 4 s episodes.
// With one rank there is no neighbour and no epoch, so the run is its deme's tournaments.
io::Config sync_config() {
    return io::load_config_text("[run]\n"
                                "mode = \"ode\"\n"
                                "seed = 7\n"
                                "tournaments = 16\n"
                                "[population]\n"
                                "size = 12\n"
                                "initial_length = 48\n"
                                "[termination]\n"
                                "duration_s = 4.0\n"
                                "[migration]\n"
                                "mode = \"sync\"\n",
                                "golden sync");
}

// Reads the feet's and head's accelerations and the joint angles, multiplies and adds
// constants, takes sines and branches: every kind of instruction, writing r27–r52.
lgp::Program ode_program() {
    return {
        {56, 53, 1, 27}, {57, 55, 3, 28}, {1, 54, 2, 29}, {29, 2, 5, 30},  {62, 55, 6, 31},
        {31, 55, 1, 31}, {3, 4, 7, 32},   {4, 55, 4, 33}, {65, 67, 3, 34}, {34, 54, 1, 35},
    };
}

// Reads joint angles and touch sensors into the A, k and δ rate outputs (r15–r56).
lgp::Program evodyn_program() {
    return {
        {1, 62, 3, 15}, {63, 62, 3, 17}, {3, 3, 5, 29},  {67, 68, 6, 31}, {31, 62, 1, 31},
        {5, 6, 2, 43},  {7, 62, 3, 44},  {9, 10, 7, 47}, {47, 62, 1, 47},
    };
}

// 84 reals, each at a fixed share of its range, the share stepping with the index.
std::vector<double> evodyn_reals(double max_torque) {
    const auto ranges = control::evodyn_real_ranges(max_torque, 0.5, 4.0);
    std::vector<double> reals;
    for (std::size_t j = 0; j < ranges.size(); ++j) {
        const double share = 0.45 + static_cast<double>((j * 7) % 11) / 100.0;
        reals.push_back(ranges[j].lower + share * (ranges[j].upper - ranges[j].lower));
    }
    return reals;
}

TEST(Golden, TheOdeModeEpisodeEndsInItsPinnedState) {
    const io::Config config = ode_config();
    const control::EpisodeResult r = control::evaluate(ode_program(), config.episode);
    EXPECT_EQ(r.state_hash, ode_episode_hash)
        << std::hex << r.state_hash << std::dec << " after " << r.steps << " steps, termination "
        << static_cast<int>(r.termination);
}

TEST(Golden, TheEvoDynModeEpisodeEndsInItsPinnedState) {
    const io::Config config = evodyn_config();
    const control::EpisodeResult r = control::evaluate_evodyn(
        evodyn_program(), evodyn_reals(config.episode.evodyn.max_torque), config.episode);
    EXPECT_EQ(r.state_hash, evodyn_episode_hash)
        << std::hex << r.state_hash << std::dec << " after " << r.steps << " steps, termination "
        << static_cast<int>(r.termination);
}

TEST(Golden, AShortSyncModeRunOfOneDemeEndsInItsPinnedPopulation) {
    const io::Config config = sync_config();
    deme::OdeEvaluator evaluator(config.episode);
    deme::SteadyStateDeme deme(config.evolution, lgp::ode_layout(), 0, config.run.seed, evaluator);
    deme.initialise();
    for (std::int64_t t = 0; t < config.evolution.tournaments; ++t) {
        deme.tournament();
    }
    // The population, champion, generator and counters (tests/deme/deme_support.hpp).
    const std::uint64_t hash = deme::test_support::evolution_hash(deme);
    EXPECT_EQ(hash, sync_evolution_hash)
        << std::hex << hash << std::dec << ", champion " << deme.champion().fitness();
}

} // namespace
} // namespace strider
