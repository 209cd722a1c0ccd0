// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The evaluation cache: exact hits only, first-in first-out eviction, capacity 0.

#include "deme/evaluation_cache.hpp"

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strider::deme {
namespace {

lgp::Program program(std::uint64_t seed) {
    lgp::Rng rng(seed);
    return lgp::random_program(lgp::ode_layout(), 16, rng);
}

// A result told apart by its fitness.
control::EpisodeResult result(double fitness) {
    control::EpisodeResult r;
    r.fitness = fitness;
    r.steps = 42;
    return r;
}

const std::vector<double> no_reals;

TEST(EvaluationCache, StoredResultIsFoundForTheSameProgramAndReals) {
    EvaluationCache cache(8);
    const lgp::Program p = program(1);
    cache.insert(p, no_reals, result(3.5));
    const auto hit = cache.find(lgp::Program(p), std::vector<double>{});
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->fitness, 3.5);
    EXPECT_EQ(hit->steps, 42);
    EXPECT_EQ(cache.size(), 1u);
}

TEST(EvaluationCache, ProgramDifferingInOneInstructionMisses) {
    EvaluationCache cache(8);
    const lgp::Program p = program(1);
    cache.insert(p, no_reals, result(1.0));
    lgp::Program q = p;
    q.back().dst = static_cast<std::uint8_t>(q.back().dst == 27 ? 28 : 27);
    EXPECT_FALSE(cache.find(q, no_reals).has_value());
    lgp::Program shorter(p.begin(), p.end() - 1);
    EXPECT_FALSE(cache.find(shorter, no_reals).has_value());
}

TEST(EvaluationCache, DifferentRealsMiss) {
    EvaluationCache cache(8);
    const lgp::Program p = program(1);
    cache.insert(p, {0.5, 1.0}, result(1.0));
    EXPECT_TRUE(cache.find(p, {0.5, 1.0}).has_value());
    EXPECT_FALSE(cache.find(p, {0.5, 1.25}).has_value());
    EXPECT_FALSE(cache.find(p, {0.5}).has_value());
    EXPECT_FALSE(cache.find(p, no_reals).has_value());
}

TEST(EvaluationCache, UnknownProgramMissesAmongManyStoredOnesWhichAllHit) {
    EvaluationCache cache(4096);
    for (std::uint64_t s = 0; s < 2000; ++s) {
        cache.insert(program(s), no_reals, result(static_cast<double>(s)));
    }
    EXPECT_EQ(cache.size(), 2000u);
    for (std::uint64_t s = 2000; s < 2100; ++s) {
        EXPECT_FALSE(cache.find(program(s), no_reals).has_value());
    }
    for (std::uint64_t s = 0; s < 2000; s += 97) {
        const auto hit = cache.find(program(s), no_reals);
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(hit->fitness, static_cast<double>(s)); // its own result, not a neighbour's
    }
}

TEST(EvaluationCache, OldestEntryGoesBeyondCapacity) {
    EvaluationCache cache(3);
    for (std::uint64_t s = 1; s <= 4; ++s) {
        cache.insert(program(s), no_reals, result(static_cast<double>(s)));
    }
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_FALSE(cache.find(program(1), no_reals).has_value());
    for (std::uint64_t s = 2; s <= 4; ++s) {
        EXPECT_TRUE(cache.find(program(s), no_reals).has_value());
    }
    cache.insert(program(5), no_reals, result(5.0));
    EXPECT_FALSE(cache.find(program(2), no_reals).has_value());
    EXPECT_TRUE(cache.find(program(3), no_reals).has_value());
}

TEST(EvaluationCache, ReinsertingAnEntryKeepsItsResultAndItsPlaceInTheOrder) {
    EvaluationCache cache(2);
    cache.insert(program(1), no_reals, result(1.0));
    cache.insert(program(2), no_reals, result(2.0));
    cache.insert(program(1), no_reals, result(99.0));
    EXPECT_EQ(cache.size(), 2u);
    EXPECT_EQ(cache.find(program(1), no_reals)->fitness, 1.0);
    // Program 1 is still the oldest, so program 3 pushes it out.
    cache.insert(program(3), no_reals, result(3.0));
    EXPECT_FALSE(cache.find(program(1), no_reals).has_value());
    EXPECT_TRUE(cache.find(program(2), no_reals).has_value());
}

TEST(EvaluationCache, ClearForgetsEveryEntryAndTheOrder) {
    EvaluationCache cache(2);
    cache.insert(program(1), no_reals, result(1.0));
    cache.insert(program(2), no_reals, result(2.0));
    cache.clear();
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_FALSE(cache.find(program(1), no_reals).has_value());
    EXPECT_FALSE(cache.find(program(2), no_reals).has_value());
    // Filled again to capacity, nothing from before is evicted in its place.
    cache.insert(program(3), no_reals, result(3.0));
    cache.insert(program(4), no_reals, result(4.0));
    EXPECT_EQ(cache.size(), 2u);
    EXPECT_TRUE(cache.find(program(3), no_reals).has_value());
    EXPECT_TRUE(cache.find(program(4), no_reals).has_value());
}

TEST(EvaluationCache, CapacityZeroStoresNothing) {
    EvaluationCache cache(0);
    cache.insert(program(1), no_reals, result(1.0));
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_FALSE(cache.find(program(1), no_reals).has_value());
}

TEST(EvaluationCache, KeyChangesWithAnyInstructionFieldAndWithTheReals) {
    const lgp::Program p = program(7);
    const std::uint64_t k = EvaluationCache::key(p, no_reals);
    lgp::Program q = p;
    q.front().src2 = static_cast<std::uint8_t>(q.front().src2 % 67 + 1);
    EXPECT_NE(EvaluationCache::key(q, no_reals), k);
    q = p;
    q.front().op = static_cast<std::uint8_t>(q.front().op % 7 + 1);
    EXPECT_NE(EvaluationCache::key(q, no_reals), k);
    EXPECT_NE(EvaluationCache::key(p, {0.0}), k);
    EXPECT_NE(EvaluationCache::key(p, {-0.0}), EvaluationCache::key(p, {0.0}));
    EXPECT_EQ(EvaluationCache::key(lgp::Program(p), no_reals), k);
}

} // namespace
} // namespace strider::deme
