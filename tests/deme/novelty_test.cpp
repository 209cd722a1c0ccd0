// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Novelty search (deme/novelty.hpp): ρ as the mean distance to the k nearest
// behaviours, the archive as a ring, tournaments ranked by novelty or by Pareto
// dominance on fitness and novelty, and a novelty run that is one run per seed and
// continues exactly from its state.

#include "deme/contestant_order.hpp"
#include "deme/novelty.hpp"
#include "deme/steady_state_deme.hpp"
#include "deme_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <vector>

namespace strider::deme {
namespace {

Individual walked(std::vector<double> behaviour, double fitness = 0.0, bool blew_up = false) {
    Individual i;
    i.result.behaviour = std::move(behaviour);
    i.result.fitness = fitness;
    i.result.blew_up = blew_up;
    return i;
}

// Paths of one sample (x, y): at the start, 5 m and 10 m along a 3-4-5 diagonal.
const std::vector<Individual> population = {walked({0, 0}), walked({3, 4}), walked({6, 8})};

TEST(Novelty, IsTheMeanDistanceToTheKNearestOthers) {
    const NoveltyArchive none;
    EXPECT_DOUBLE_EQ(novelty(population[0], population, 0, none, 1), 5.0);
    EXPECT_DOUBLE_EQ(novelty(population[0], population, 0, none, 2), 7.5);
    // Fewer neighbours than k: the mean over those there are.
    EXPECT_DOUBLE_EQ(novelty(population[0], population, 0, none, 15), 7.5);
    EXPECT_DOUBLE_EQ(novelty(population[1], population, 1, none, 2), 5.0);
    // Not skipping itself, the nearest is itself at 0.
    EXPECT_DOUBLE_EQ(novelty(population[1], population, population.size(), none, 1), 0.0);
    // An archived behaviour near it is a neighbour too.
    NoveltyArchive archive;
    archive.add({0, 1}, 10);
    EXPECT_DOUBLE_EQ(novelty(population[0], population, 0, archive, 1), 1.0);
    EXPECT_DOUBLE_EQ(novelty(population[0], population, 0, archive, 3), (1.0 + 5.0 + 10.0) / 3);
}

TEST(Novelty, ABlowUpIsNeitherNovelNorANeighbour) {
    const NoveltyArchive none;
    std::vector<Individual> with_blow_up = population;
    with_blow_up.push_back(walked({0, 0.5}, -1e6, true));
    EXPECT_DOUBLE_EQ(novelty(with_blow_up[0], with_blow_up, 0, none, 1), 5.0);
    EXPECT_EQ(novelty(with_blow_up[3], with_blow_up, 3, none, 1), 0.0);
}

TEST(Novelty, PathsOfUnequalLengthCompareOverTheShorter) {
    const NoveltyArchive none;
    const std::vector<Individual> two = {walked({3, 4, 100, 100}), walked({0, 0})};
    EXPECT_DOUBLE_EQ(novelty(two[0], two, 0, none, 1), 5.0);
}

TEST(Novelty, TheArchiveIsARingOfItsCapacity) {
    NoveltyArchive archive;
    archive.add({1}, 2);
    archive.add({2}, 2);
    archive.add({3}, 2); // takes the oldest's place
    ASSERT_EQ(archive.behaviours.size(), 2u);
    EXPECT_EQ(archive.behaviours[0].values, std::vector<double>{3});
    EXPECT_EQ(archive.behaviours[1].values, std::vector<double>{2});
    EXPECT_EQ(archive.added, 3u);
    archive.add({4}, 0); // no capacity, no archive
    EXPECT_EQ(archive.added, 3u);
}

TEST(Novelty, ContestantsRankByNoveltyThenFitness) {
    // Fitness 9, 1, 5, 5; novelty 0.1, 3.0, 0.5, 0.5.
    const std::array<Standing, 4> standings{{{9, 0.1}, {1, 3.0}, {5, 0.5}, {5, 0.5}}};
    std::array<std::size_t, 4> c{10, 11, 12, 13};
    order_contestants(Objectives::novelty, standings, c);
    EXPECT_EQ(c, (std::array<std::size_t, 4>{11, 12, 13, 10}));
    c = {10, 11, 12, 13};
    order_contestants(Objectives::fitness, standings, c);
    EXPECT_EQ(c, (std::array<std::size_t, 4>{10, 12, 13, 11}));
    EXPECT_TRUE(ranks_before(Objectives::novelty, standings[1], standings[0]));
    EXPECT_TRUE(ranks_before(Objectives::novelty, Standing{2, 1}, Standing{1, 1}));
}

TEST(Novelty, FitnessAndNoveltyKeepsTheFittestAndTheMostNovel) {
    // The fittest lunge and a novel stander are the front; a copy of the lunge and a
    // dull faller are dominated.
    const std::array<Standing, 4> standings{{{0.2, 0.1}, {0.5, 0.3}, {0.0, 2.0}, {0.5, 0.3}}};
    std::array<std::size_t, 4> c{0, 1, 2, 3};
    order_contestants(Objectives::fitness_and_novelty, standings, c);
    EXPECT_EQ(c[0], 1u); // the first drawn copy is the front's extreme on fitness
    EXPECT_EQ(c[1], 2u);
    EXPECT_EQ(c[2], 3u);
    EXPECT_EQ(c[3], 0u);
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_novelty, standings[1], standings[0]));
}

// Four contestants drawn in order 0–3, as `objectives` ranks them, best first.
std::array<std::size_t, 4> ranked(Objectives objectives, const std::array<Standing, 4>& standings) {
    std::array<std::size_t, 4> c{0, 1, 2, 3};
    order_contestants(objectives, standings, c);
    return c;
}

TEST(Novelty, FitnessTimeAndNoveltyKeepsAMoverThatTimeAloneWouldReplace) {
    // (F, time upright, novelty): a lunge, an idle stander with the population's one
    // behaviour, a stander that stepped ahead, and a mover that fell a second earlier
    // but went where no one else did.
    const std::array<Standing, 4> standings{
        {{10.0, 5.0, 0.1}, {1.0, 20.0, 0.1}, {5.0, 20.0, 0.5}, {0.5, 19.0, 0.9}}};
    const std::array<std::size_t, 4> c = ranked(Objectives::fitness_time_and_novelty, standings);
    // The idle stander is dominated by the stepper on all three; the mover by no one.
    EXPECT_EQ(c[3], 1u);
    EXPECT_EQ(std::ranges::count(std::span(c).first(3), 3u), 1);
    // On (F, time) alone (the third not read) both standers dominate the mover: it
    // makes way.
    EXPECT_EQ(ranked(Objectives::fitness_and_time, standings)[3], 3u);
    // Two children: dominance on all three first, then F; on two, the third is not read.
    const Standing novel{2.0, 20.0, 0.9};
    const Standing dull{2.0, 20.0, 0.1};
    EXPECT_TRUE(ranks_before(Objectives::fitness_time_and_novelty, novel, dull));
    EXPECT_FALSE(ranks_before(Objectives::fitness_and_time, novel, dull));
    EXPECT_TRUE(ranks_before(Objectives::fitness_time_and_novelty, standings[0], standings[3]));
}

TEST(Novelty, FitnessTimeAndNoveltyCrowdsOnAllThree) {
    // One front of four: the fittest, the longest up, and two between them on F and
    // time. On (F, time) the one at 5 is the less crowded; the third objective makes
    // both extremes (the least and the most novel), and F decides between them.
    const std::array<Standing, 4> standings{
        {{10.0, 1.0, 0.2}, {0.0, 20.0, 0.3}, {5.0, 10.0, 0.1}, {6.0, 8.0, 0.9}}};
    EXPECT_EQ(ranked(Objectives::fitness_time_and_novelty, standings),
              (std::array<std::size_t, 4>{0, 3, 2, 1}));
    EXPECT_EQ(ranked(Objectives::fitness_and_time, standings),
              (std::array<std::size_t, 4>{0, 1, 2, 3}));
}

EvolutionConfig novelty_config(Objectives objectives) {
    EvolutionConfig config;
    config.population_size = 8;
    config.initial_length = 32;
    config.tournaments = 30;
    config.objectives = objectives;
    config.novelty.neighbours = 3;
    config.novelty.archive_probability = 0.5;
    config.novelty.archive_capacity = 10;
    return config;
}

control::EpisodeConfig sampled_episodes() {
    control::EpisodeConfig episode = test_support::short_episodes();
    episode.behaviour_sample_s = 0.45; // 50 steps of 0.009 s: 4 in T = 2 s (222 steps)
    return episode;
}

std::uint64_t archive_hash(const DemeState& s) {
    test_support::Fnv h;
    h.word(s.novelty.added);
    for (const ArchivedBehaviour& b : s.novelty.behaviours) {
        h.word(b.values.size());
        for (const double x : b.values) {
            h.real(x);
        }
    }
    return h.value();
}

struct NoveltyRun {
    std::uint64_t evolution = 0;
    std::uint64_t archive = 0;
    DemeState state;
};

NoveltyRun run(Objectives objectives, std::uint64_t seed) {
    OdeEvaluator evaluator(sampled_episodes());
    SteadyStateDeme deme(novelty_config(objectives), lgp::ode_layout(), 0, seed, evaluator);
    deme.initialise();
    while (!deme.budget_spent()) {
        deme.step();
    }
    return {test_support::evolution_hash(deme), archive_hash(deme.state()), deme.state()};
}

TEST(Novelty, ARunUnderNoveltyIsOneRunPerSeed) {
    const NoveltyRun first = run(Objectives::novelty, 5);
    const NoveltyRun again = run(Objectives::novelty, 5);
    EXPECT_EQ(again.evolution, first.evolution);
    EXPECT_EQ(again.archive, first.archive);
    EXPECT_NE(run(Objectives::fitness, 5).evolution, first.evolution);
    EXPECT_NE(run(Objectives::fitness_and_novelty, 5).evolution, first.evolution);
    const NoveltyRun three = run(Objectives::fitness_time_and_novelty, 5);
    EXPECT_EQ(run(Objectives::fitness_time_and_novelty, 5).evolution, three.evolution);
    EXPECT_NE(three.evolution, first.evolution);
    // About half of the 60 children were archived, the last 10 kept; each is a path of
    // 4 samples (x, y), at steps 50, 100, 150 and 200, and so is every individual's.
    EXPECT_GT(first.state.novelty.added, 10u);
    EXPECT_LT(first.state.novelty.added, 50u);
    ASSERT_EQ(first.state.novelty.behaviours.size(), 10u);
    for (const ArchivedBehaviour& b : first.state.novelty.behaviours) {
        EXPECT_EQ(b.values.size(), 8u);
    }
    for (const Individual& i : first.state.population) {
        EXPECT_EQ(i.result.behaviour.size(), 8u);
    }
    // The champion is still the fittest seen.
    for (const Individual& i : first.state.population) {
        EXPECT_LE(i.fitness(), first.state.champion.fitness());
    }
}

TEST(Novelty, ARestoredDemeContinuesExactly) {
    const EvolutionConfig config = novelty_config(Objectives::novelty);
    OdeEvaluator evaluator(sampled_episodes());
    SteadyStateDeme original(config, lgp::ode_layout(), 0, 9, evaluator);
    original.initialise();
    for (int t = 0; t < 15; ++t) {
        original.step();
    }
    const DemeState halfway = original.state();
    ASSERT_GT(halfway.novelty.added, 0u);
    OdeEvaluator other(sampled_episodes());
    SteadyStateDeme resumed(config, lgp::ode_layout(), 0, 9, other);
    resumed.restore(halfway);
    while (!original.budget_spent()) {
        original.step();
        resumed.step();
    }
    EXPECT_EQ(test_support::evolution_hash(resumed), test_support::evolution_hash(original));
    EXPECT_EQ(archive_hash(resumed.state()), archive_hash(original.state()));
}

TEST(Novelty, ADemeRankingByNoveltyNeedsEpisodesThatRecordABehaviour) {
    OdeEvaluator evaluator(test_support::short_episodes()); // behaviour_sample_s unset
    SteadyStateDeme deme(novelty_config(Objectives::novelty), lgp::ode_layout(), 0, 1, evaluator);
    EXPECT_THROW(deme.initialise(), std::invalid_argument);
    EvolutionConfig bad = novelty_config(Objectives::novelty);
    bad.novelty.neighbours = 0;
    EXPECT_THROW(SteadyStateDeme(bad, lgp::ode_layout(), 0, 1, evaluator), std::invalid_argument);
}

} // namespace
} // namespace strider::deme
