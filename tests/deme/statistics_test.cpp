// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Statistics records of hand-made populations: fitness summaries, lengths, counters.

#include "deme/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace strider::deme {
namespace {

// An individual of the given fitness and program length (the instructions do not matter).
Individual individual(double fitness, std::size_t length) {
    Individual i;
    i.program.assign(length, lgp::Instruction{55, 55, 1, 27});
    i.result.fitness = fitness;
    return i;
}

TEST(Statistics, EvenPopulationHasTheMeanOfTheTwoMiddleValuesAsMedian) {
    const std::vector<Individual> population = {individual(4.0, 1), individual(1.0, 2),
                                                individual(3.0, 3), individual(2.0, 6)};
    const std::vector<std::size_t> effective = {0, 1, 2, 1};
    const StatsRecord s = make_stats(population, effective, Counters{}, 0.0);
    EXPECT_DOUBLE_EQ(s.best, 4.0);
    EXPECT_DOUBLE_EQ(s.worst, 1.0);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_DOUBLE_EQ(s.median, 2.5);
    // Population standard deviation: sqrt((2.25 + 0.25 + 0.25 + 2.25) / 4).
    EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(s.mean_length, 3.0);
    EXPECT_DOUBLE_EQ(s.mean_effective_length, 1.0);
}

TEST(Statistics, OddPopulationHasTheMiddleValueAsMedian) {
    const std::vector<Individual> population = {individual(5.0, 4), individual(-1.0, 4),
                                                individual(2.0, 1)};
    const std::vector<std::size_t> effective = {4, 0, 1};
    const StatsRecord s = make_stats(population, effective, Counters{}, 0.0);
    EXPECT_DOUBLE_EQ(s.median, 2.0);
    EXPECT_DOUBLE_EQ(s.mean, 2.0);
    EXPECT_DOUBLE_EQ(s.std, std::sqrt(6.0)); // (9 + 9 + 0) / 3
    EXPECT_DOUBLE_EQ(s.best, 5.0);
    EXPECT_DOUBLE_EQ(s.worst, -1.0);
    EXPECT_DOUBLE_EQ(s.mean_length, 3.0);
    EXPECT_DOUBLE_EQ(s.mean_effective_length, 5.0 / 3.0);
}

TEST(Statistics, MedianIgnoresOneOutlierThatMovesTheMean) {
    const std::vector<Individual> population = {individual(1.0, 1), individual(2.0, 1),
                                                individual(3.0, 1), individual(-1.0e6, 1),
                                                individual(4.0, 1)};
    const std::vector<std::size_t> effective(5, 1);
    const StatsRecord s = make_stats(population, effective, Counters{}, 0.0);
    EXPECT_DOUBLE_EQ(s.median, 2.0);
    EXPECT_DOUBLE_EQ(s.mean, (10.0 - 1.0e6) / 5.0);
    EXPECT_DOUBLE_EQ(s.worst, -1.0e6);
}

TEST(Statistics, OneIndividualHasNoSpread) {
    const std::vector<Individual> population = {individual(7.5, 2)};
    const std::vector<std::size_t> effective = {2};
    const StatsRecord s = make_stats(population, effective, Counters{}, 0.0);
    EXPECT_DOUBLE_EQ(s.best, 7.5);
    EXPECT_DOUBLE_EQ(s.worst, 7.5);
    EXPECT_DOUBLE_EQ(s.median, 7.5);
    EXPECT_DOUBLE_EQ(s.std, 0.0);
}

TEST(Statistics, EqualLargeFitnessHasZeroSpreadNotRoundingNoise) {
    const std::vector<Individual> population(8, individual(8958.123456789, 1));
    const std::vector<std::size_t> effective(8, 1);
    const StatsRecord s = make_stats(population, effective, Counters{}, 0.0);
    EXPECT_EQ(s.std, 0.0);
    EXPECT_DOUBLE_EQ(s.mean, 8958.123456789);
}

TEST(Statistics, CountersAndWallTimeAreCopiedAndBlowUpsAreTheirTerminations) {
    Counters c;
    c.tournaments = 25000;
    c.evaluations = 50128;
    c.simulated = 40000;
    c.cache_hits = 10128;
    c.simulated_steps = 123456789;
    c.terminations = {11, 22, 33, 44, 55};
    c.migrants_in = 6;
    c.migrants_out = 7;
    c.generations = 195;
    const std::vector<Individual> population = {individual(1.0, 1)};
    const std::vector<std::size_t> effective = {1};
    const StatsRecord s = make_stats(population, effective, c, 12.5);
    EXPECT_EQ(s.tournament, 25000);
    EXPECT_EQ(s.generation, 195);
    EXPECT_EQ(s.evaluations, 50128);
    EXPECT_EQ(s.simulated, 40000);
    EXPECT_EQ(s.cache_hits, 10128);
    EXPECT_EQ(s.simulated_steps, 123456789);
    EXPECT_EQ(s.terminations, c.terminations);
    EXPECT_EQ(s.blow_ups, 55); // terminations[blow_up]
    EXPECT_EQ(s.migrants_in, 6);
    EXPECT_EQ(s.migrants_out, 7);
    EXPECT_DOUBLE_EQ(s.wall_seconds, 12.5);
}

TEST(Statistics, EmptyPopulationKeepsTheCountersAndZeroFitness) {
    Counters c;
    c.tournaments = 3;
    const StatsRecord s = make_stats({}, {}, c, 1.0);
    EXPECT_EQ(s.tournament, 3);
    EXPECT_EQ(s.best, 0.0);
    EXPECT_EQ(s.mean_length, 0.0);
}

} // namespace
} // namespace strider::deme
