// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// evolution.prefix_reuse: a child whose signals on a parent's recorded inputs equal the
// parent's gets the parent's result unsimulated; the run is the same, bit for bit.

#include "deme/generational_deme.hpp"
#include "deme/steady_state_deme.hpp"
#include "deme_support.hpp"

#include <gtest/gtest.h>

namespace strider::deme {
namespace {

using test_support::evolution_hash;

EvolutionConfig small(bool reuse, bool cache) {
    EvolutionConfig config;
    config.population_size = 8;
    config.initial_length = 32;
    config.tournaments = 40;
    config.prefix_reuse = reuse;
    config.cache = cache;
    return config;
}

struct Outcome {
    std::uint64_t hash = 0;
    Counters counters;
    std::int64_t reused = 0;
    std::int64_t reused_steps = 0;
};

Outcome run(const EvolutionConfig& config, std::uint64_t seed) {
    OdeEvaluator evaluator(test_support::short_episodes());
    SteadyStateDeme deme(config, lgp::ode_layout(), 0, seed, evaluator);
    deme.initialise();
    while (!deme.budget_spent()) {
        deme.step();
    }
    return {evolution_hash(deme), deme.counters(), deme.counters().reused_episodes,
            deme.counters().reused_steps};
}

TEST(PrefixReuse, GivesTheSameRunWithFewerEpisodesSimulated) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const Outcome off = run(small(false, false), seed);
        const Outcome on = run(small(true, false), seed);
        EXPECT_EQ(on.hash, off.hash) << "seed " << seed;
        EXPECT_EQ(on.counters.evaluations, off.counters.evaluations);
        EXPECT_EQ(on.counters.terminations, off.counters.terminations);
        EXPECT_GT(on.reused, 0) << "seed " << seed; // so the run above tested something
        // Every evaluation is simulated or reused; reused ones count as answered.
        EXPECT_EQ(on.counters.simulated + on.reused, off.counters.simulated);
        EXPECT_EQ(on.counters.cache_hits, on.reused);
        EXPECT_EQ(on.counters.simulated_steps + on.reused_steps, off.counters.simulated_steps);
        EXPECT_EQ(off.reused, 0);
        EXPECT_EQ(off.reused_steps, 0);
        // The steps of the reused episodes are those of the episodes they stand for.
        EXPECT_GT(on.reused_steps, on.reused);
    }
}

TEST(PrefixReuse, WithTheCacheTooTheRunIsTheSame) {
    const Outcome plain = run(small(false, true), 4);
    const Outcome reuse = run(small(true, true), 4);
    EXPECT_EQ(reuse.hash, plain.hash);
    EXPECT_LE(reuse.counters.simulated, plain.counters.simulated);
}

TEST(PrefixReuse, AnEvaluatorThatCannotRecordSimulatesAsBefore) {
    // EvoDyn mode's evaluator (here the reals fake) records nothing: the key is inert.
    const auto genes = test_support::real_genes(6);
    EvolutionConfig config = small(true, false);
    config.real_genes = genes;
    test_support::RealsEvaluator evaluator(genes);
    SteadyStateDeme deme(config, lgp::ode_layout(), 0, 9, evaluator);
    deme.initialise();
    for (int t = 0; t < 10; ++t) {
        deme.step();
    }
    EXPECT_EQ(deme.counters().reused_episodes, 0);
    EXPECT_EQ(evaluator.calls, 8 + 2 * 10);
}

} // namespace
} // namespace strider::deme
