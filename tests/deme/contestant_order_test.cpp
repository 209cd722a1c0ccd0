// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// evolution.objectives: a tournament ranks by fitness (§3.1.4), or by Pareto dominance on
// fitness and time upright (or the time upright after the first step forward); a run
// under either is one run per seed.

#include "deme/contestant_order.hpp"
#include "deme/steady_state_deme.hpp"
#include "deme_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace strider::deme {
namespace {

Individual with(double fitness, double seconds, bool blew_up = false) {
    Individual i;
    i.result.fitness = fitness;
    i.result.duration_s = seconds;
    i.result.blew_up = blew_up;
    return i;
}

// A lunge, a stander, a shorter lunge, a blow-up that "lasted" 36 s, and two copies of
// the lunge: the shapes of the populations in docs/results.md's screens.
const std::vector<Individual> population = {with(0.4, 2.0), with(0.0, 36.0),
                                            with(0.3, 1.5), with(-1e6, 36.0, true),
                                            with(0.4, 2.0), with(0.4, 2.0)};

TEST(ContestantOrder, ByFitnessAsThePaperRanks) {
    std::array<std::size_t, 4> c{3, 1, 2, 0};
    order_contestants(Objectives::fitness, population, c);
    EXPECT_EQ(c, (std::array<std::size_t, 4>{0, 2, 1, 3}));
}

TEST(ContestantOrder, ByParetoRankOnFitnessAndTimeThenFitness) {
    // Neither the lunge nor the stander is dominated: both are parents. The short lunge
    // is dominated by the lunge, the blow-up (time 0) by all three.
    std::array<std::size_t, 4> c{3, 2, 1, 0};
    order_contestants(Objectives::fitness_and_time, population, c);
    EXPECT_EQ(c, (std::array<std::size_t, 4>{0, 1, 2, 3}));
    EXPECT_EQ(time_upright(population[3]), 0.0);
    // Equals keep their draw order: the two lunges, 4 drawn before 0.
    std::array<std::size_t, 4> twins{4, 2, 0, 1};
    order_contestants(Objectives::fitness_and_time, population, twins);
    EXPECT_EQ(twins, (std::array<std::size_t, 4>{4, 1, 0, 2}));
}

TEST(ContestantOrder, AStanderAmongLungesIsAParent) {
    // Three copies of a lunge and a stander, none dominated: the stander and the first
    // drawn lunge are the front's extremes and breed; two copies of the lunge make way.
    std::array<std::size_t, 4> c{0, 4, 5, 1};
    order_contestants(Objectives::fitness_and_time, population, c);
    EXPECT_EQ(c[0], 0u);
    EXPECT_EQ(c[1], 1u);
    EXPECT_EQ(std::min(c[2], c[3]), 4u);
    EXPECT_EQ(std::max(c[2], c[3]), 5u);
    // By fitness alone the stander would be replaced.
    order_contestants(Objectives::fitness, population, c);
    EXPECT_EQ(c[3], 1u);
}

TEST(ContestantOrder, TwoChildrenRankByDominanceThenFitness) {
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_time, population[0], population[2]));
    EXPECT_FALSE(ranks_before(Objectives::fitness_and_time, population[2], population[0]));
    // Neither dominates: the fitter first, as under fitness alone.
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_time, population[0], population[1]));
    EXPECT_TRUE(ranks_before(Objectives::fitness, population[0], population[1]));
    // A stander and a blow-up of higher "duration": the stander dominates on time alone.
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_time, with(0.0, 36.0), with(0.0, 36.0, true)));
    EXPECT_FALSE(ranks_before(Objectives::fitness, with(0.0, 36.0), with(0.0, 36.0, true)));
}

// An EvoDyn-length episode (T = 20 s) that set a foot down ahead at `stepped_at` s.
Individual stepped(double fitness, double seconds, std::optional<double> stepped_at,
                   bool blew_up = false) {
    Individual i = with(fitness, seconds, blew_up);
    i.result.first_step_ahead_s = stepped_at;
    return i;
}

TEST(ContestantOrder, TimeAfterTheStepIsZeroForAStatueAndABlowUp) {
    EXPECT_EQ(time_upright_after_step(stepped(50.0, 20.0, std::nullopt)), 0.0);
    EXPECT_EQ(time_upright_after_step(stepped(50.0, 20.0, 7.5, true)), 0.0);
    EXPECT_DOUBLE_EQ(time_upright_after_step(stepped(50.0, 20.0, 7.5)), 12.5);
    EXPECT_DOUBLE_EQ(time_upright_after_step(stepped(50.0, 1.2, 0.3)), 0.9);
}

TEST(ContestantOrder, AStepHeldLongOutranksAStatueAndAStepJustBeforeT) {
    // A statue (F 60, never steps), a late move (F 90, a step at 17.9 s), a step and
    // stand (F 40, a step at 7.5 s, held to T), and a lunge (F 30, a step at 0.3 s, a
    // fall at 1.2 s): the shapes of the paper-scale EvoDyn runs in docs/results.md.
    const std::vector<Individual> evodyn = {stepped(60.0, 20.0, std::nullopt),
                                            stepped(90.0, 20.0, 17.9), stepped(40.0, 20.0, 7.5),
                                            stepped(30.0, 1.2, 0.3)};
    // By time upright the statue and the late move dominate the step and stand ...
    std::array<std::size_t, 4> c{2, 3, 1, 0};
    order_contestants(Objectives::fitness_and_time, evodyn, c);
    EXPECT_EQ(c[0], 1u);
    EXPECT_EQ(c[1], 0u);
    // ... by time upright after the step the statue and the lunge are dominated, and the
    // step and stand is on the front with the late move.
    order_contestants(Objectives::fitness_and_time_after_step, evodyn, c);
    EXPECT_EQ(std::min(c[0], c[1]), 1u);
    EXPECT_EQ(std::max(c[0], c[1]), 2u);
    // Two children of equal F and time: the one that stepped at 5 s dominates the statue.
    const Individual held = stepped(60.0, 20.0, 5.0);
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_time_after_step, held, evodyn[0]));
    EXPECT_FALSE(ranks_before(Objectives::fitness_and_time_after_step, evodyn[0], held));
    EXPECT_FALSE(ranks_before(Objectives::fitness_and_time, held, evodyn[0]));
}

TEST(ContestantOrder, StepWeightedTimeRanksAHeldStepAboveAStatueAboveALunge) {
    EXPECT_DOUBLE_EQ(
        standing(Objectives::fitness_and_step_weighted_time, stepped(40.0, 20.0, 7.5)).second,
        32.5);
    EXPECT_DOUBLE_EQ(
        standing(Objectives::fitness_and_step_weighted_time, stepped(60.0, 20.0, std::nullopt))
            .second,
        20.0);
    EXPECT_EQ(
        standing(Objectives::fitness_and_step_weighted_time, stepped(1.0, 20.0, 3.0, true)).second,
        0.0);
    // All of F 50: a step held from 7.5 s, a statue, a step at 13 s that falls at 16 s.
    const std::vector<Individual> evodyn = {
        stepped(50.0, 16.0, 13.0), stepped(50.0, 20.0, std::nullopt), stepped(50.0, 20.0, 7.5)};
    std::array<std::size_t, 3> c{0, 1, 2};
    order_contestants(Objectives::fitness_and_step_weighted_time, evodyn, c);
    EXPECT_EQ(c, (std::array<std::size_t, 3>{2, 1, 0}));
    // By the time after the step alone, the falling step ranks above the statue.
    c = {0, 1, 2};
    order_contestants(Objectives::fitness_and_time_after_step, evodyn, c);
    EXPECT_EQ(c, (std::array<std::size_t, 3>{2, 0, 1}));
}

std::uint64_t run_hash(Objectives objectives, std::uint64_t seed) {
    EvolutionConfig config;
    config.population_size = 8;
    config.initial_length = 32;
    config.tournaments = 30;
    config.objectives = objectives;
    OdeEvaluator evaluator(test_support::short_episodes());
    SteadyStateDeme deme(config, lgp::ode_layout(), 0, seed, evaluator);
    deme.initialise();
    while (!deme.budget_spent()) {
        deme.step();
    }
    return test_support::evolution_hash(deme);
}

TEST(ContestantOrder, ARunUnderEitherIsOneRunPerSeed) {
    const std::uint64_t pareto = run_hash(Objectives::fitness_and_time, 3);
    EXPECT_EQ(run_hash(Objectives::fitness_and_time, 3), pareto);
    EXPECT_NE(run_hash(Objectives::fitness, 3), pareto); // the ranking changed the run
}

// An EvoDyn-length episode that spent `over_foot` s with its weight over a foot.
Individual leaning(double fitness, double seconds, double over_foot, bool blew_up = false) {
    Individual i = with(fitness, seconds, blew_up);
    i.result.weight_over_foot_s = over_foot;
    return i;
}

TEST(ContestantOrder, TheWeightOverAFootRanksALeanHeldAboveAStatueAndASideFall) {
    EXPECT_EQ(time_with_weight_over_foot(leaning(0.0, 20.0, 4.0, true)), 0.0);
    EXPECT_DOUBLE_EQ(time_with_weight_over_foot(leaning(0.0, 20.0, 4.0)), 4.0);
    EXPECT_DOUBLE_EQ(
        standing(Objectives::fitness_and_weight_shifted_time, leaning(0.0, 20.0, 12.5)).second,
        32.5);
    EXPECT_EQ(standing(Objectives::fitness_and_weight_shifted_time, leaning(0.0, 20.0, 12.5, true))
                  .second,
              0.0);
    // All of F 0 (Eq. 8 with the slide charge: none lifts a foot): a statue, a robot that
    // leans over a foot for 12 s of its 20, and one that leans and falls sideways at 9 s.
    const std::vector<Individual> evodyn = {leaning(0.0, 20.0, 0.0), leaning(0.0, 9.0, 1.5),
                                            leaning(0.0, 20.0, 12.0)};
    std::array<std::size_t, 3> c{0, 1, 2};
    order_contestants(Objectives::fitness_and_weight_shifted_time, evodyn, c);
    EXPECT_EQ(c, (std::array<std::size_t, 3>{2, 0, 1}));
    // By time upright alone the lean and the statue are one: the first drawn first.
    c = {0, 1, 2};
    order_contestants(Objectives::fitness_and_time, evodyn, c);
    EXPECT_EQ(c[2], 1u);
    EXPECT_FALSE(ranks_before(Objectives::fitness_and_time, evodyn[2], evodyn[0]));
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_weight_shifted_time, evodyn[2], evodyn[0]));
    // By the weight over a foot alone, the side fall's 1.5 s outranks the statue's 0.
    c = {0, 1, 2};
    order_contestants(Objectives::fitness_and_weight_over_foot, evodyn, c);
    EXPECT_EQ(c, (std::array<std::size_t, 3>{2, 1, 0}));
    EXPECT_DOUBLE_EQ(
        standing(Objectives::fitness_and_weight_over_foot, leaning(0.0, 20.0, 12.5)).second, 12.5);
    EXPECT_EQ(
        standing(Objectives::fitness_and_weight_over_foot, leaning(0.0, 20.0, 12.5, true)).second,
        0.0);
    // A fitter lunge is not dominated by the lean: both stay on the front.
    EXPECT_TRUE(ranks_before(Objectives::fitness_and_weight_shifted_time, leaning(30.0, 2.0, 0.5),
                             evodyn[2]));
}

} // namespace
} // namespace strider::deme
