// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The torso support annealed over a run (deme/support_schedule.hpp): its stages, the
// population evaluated again at each under its share of the support, with real episodes.

#include "deme/generational_deme.hpp"
#include "deme/steady_state_deme.hpp"
#include "deme/support_schedule.hpp"
#include "deme_support.hpp"
#include "lgp/effective.hpp"

#include <gtest/gtest.h>

namespace strider::deme {
namespace {

using test_support::evolution_hash;

TEST(SupportSchedule, StagesAreEqualSharesOfTheAnnealTournamentsAndEndAtZero) {
    const SupportSchedule schedule{.anneal_tournaments = 1000, .stages = 4};
    ASSERT_TRUE(schedule.active());
    EXPECT_EQ(schedule.stage(0), 0);
    EXPECT_EQ(schedule.stage(249), 0);
    EXPECT_EQ(schedule.stage(250), 1);
    EXPECT_EQ(schedule.stage(999), 3);
    EXPECT_EQ(schedule.stage(1000), 4);
    EXPECT_EQ(schedule.stage(25000), 4); // after the anneal: none, for the rest of the run
    EXPECT_EQ(schedule.scale(0), 1.0);
    EXPECT_EQ(schedule.scale(500), 0.5);
    EXPECT_EQ(schedule.scale(750), 0.25);
    EXPECT_EQ(schedule.scale(1000), 0.0);

    const SupportSchedule none; // the default: the support stays as configured
    EXPECT_FALSE(none.active());
    EXPECT_EQ(none.stage(1000000), 0);
    EXPECT_EQ(none.scale(1000000), 1.0);
}

TEST(SupportSchedule, HalvingHoldsTwoToTheMinusSThenNone) {
    const SupportSchedule schedule{
        .anneal_tournaments = 800, .stages = 8, .shape = AnnealShape::halving};
    EXPECT_EQ(schedule.stage(100), 1);
    EXPECT_EQ(schedule.scale(0), 1.0);
    EXPECT_EQ(schedule.scale(100), 0.5);
    EXPECT_EQ(schedule.scale(350), 0.125);
    EXPECT_EQ(schedule.scale(799), 1.0 / 128.0);
    EXPECT_EQ(schedule.scale(800), 0.0); // the last stage: none
    EXPECT_EQ(schedule.scale(5000), 0.0);
}

// Screen 11's harness (docs/results.md) on short episodes.
control::EpisodeConfig supported_episodes() {
    control::EpisodeConfig config = test_support::short_episodes();
    config.torso_support = {.stiffness = 300.0, .damping = 10.0, .weight_share = 0.8};
    return config;
}

EvolutionConfig annealed(std::int64_t over, int stages) {
    EvolutionConfig config;
    config.population_size = 8;
    config.initial_length = 32;
    config.tournaments = 12;
    config.support_schedule = {.anneal_tournaments = over, .stages = stages};
    return config;
}

// An individual's episode under `factor` of screen 11's harness, with its own evaluator.
control::EpisodeResult episode_at(const Individual& individual, double factor) {
    OdeEvaluator fresh(supported_episodes());
    fresh.set_support_scale(factor);
    return fresh.evaluate(lgp::effective_program(individual.program, lgp::ode_layout()),
                          individual.reals);
}

void expect_evaluated_at(const DemeCore& deme, double factor) {
    for (const Individual& individual : deme.population()) {
        const control::EpisodeResult r = episode_at(individual, factor);
        EXPECT_EQ(individual.result.state_hash, r.state_hash) << "id " << individual.id;
        EXPECT_EQ(individual.fitness(), r.fitness) << "id " << individual.id;
    }
}

TEST(SupportAnnealing, EachStageEvaluatesThePopulationAgainUnderItsShareOfTheSupport) {
    OdeEvaluator evaluator(supported_episodes());
    SteadyStateDeme deme(annealed(8, 2), lgp::ode_layout(), 0, 5, evaluator);
    deme.initialise();
    expect_evaluated_at(deme, 1.0);
    // The support matters to these episodes, so the checks below can fail.
    int changed = 0;
    for (const Individual& individual : deme.population()) {
        changed += episode_at(individual, 0.0).state_hash != individual.result.state_hash ? 1 : 0;
    }
    EXPECT_GT(changed, 0);

    std::vector<bool> champion_news;
    for (int t = 1; t <= 12; ++t) {
        const bool stage_change = t == 4 || t == 8;
        const std::uint64_t before = deme.champion().id;
        const std::int64_t evaluations = deme.counters().evaluations;
        const bool new_champion = deme.step().new_champion;
        EXPECT_EQ(deme.counters().evaluations - evaluations, stage_change ? 2 + 8 : 2)
            << "tournament " << t;
        if (stage_change) {
            EXPECT_TRUE(new_champion) << "tournament " << t;
            expect_evaluated_at(deme, t == 4 ? 0.5 : 0.0);
            // The champion is the best of the population just evaluated.
            double best = deme.population().front().fitness();
            for (const Individual& i : deme.population()) {
                best = std::max(best, i.fitness());
            }
            EXPECT_EQ(deme.champion().fitness(), best);
        } else {
            EXPECT_EQ(new_champion, deme.champion().id != before) << "tournament " << t;
        }
    }
    // After the anneal every result, the champion's too, is without any support.
    expect_evaluated_at(deme, 0.0);
    EXPECT_EQ(deme.champion().result.state_hash, episode_at(deme.champion(), 0.0).state_hash);
    EXPECT_EQ(deme.counters().evaluations, 8 + 2 * 12 + 2 * 8);
}

TEST(SupportAnnealing, ARestoredDemeContinuesUnderItsStagesSupportExactly) {
    OdeEvaluator whole_evaluator(supported_episodes());
    SteadyStateDeme whole(annealed(8, 2), lgp::ode_layout(), 0, 9, whole_evaluator);
    whole.initialise();
    std::vector<DemeState> saved(13);
    for (int t = 1; t <= 12; ++t) {
        whole.step();
        saved[static_cast<std::size_t>(t)] = whole.state();
    }
    // Restored at a stage's first tournament, inside a stage, and after the anneal.
    for (const int at : {4, 6, 9}) {
        OdeEvaluator evaluator(supported_episodes());
        SteadyStateDeme resumed(annealed(8, 2), lgp::ode_layout(), 0, 9, evaluator);
        resumed.restore(saved[static_cast<std::size_t>(at)]);
        for (int t = at + 1; t <= 12; ++t) {
            resumed.step();
        }
        EXPECT_EQ(evolution_hash(resumed), evolution_hash(whole)) << "restored at " << at;
    }
}

TEST(SupportAnnealing, AnArrivalIsEvaluatedAgainUnderTheDemesStage) {
    OdeEvaluator evaluator(supported_episodes());
    SteadyStateDeme deme(annealed(4, 1), lgp::ode_layout(), 0, 3, evaluator);
    deme.initialise();
    Individual arrival = deme.population()[2]; // evaluated under the whole support
    arrival.id = 12345;
    for (int t = 1; t <= 4; ++t) {
        deme.step();
    }
    const std::int64_t evaluations = deme.counters().evaluations;
    deme.replace(0, arrival);
    EXPECT_EQ(deme.counters().evaluations, evaluations + 1);
    EXPECT_EQ(deme.population()[0].result.state_hash, episode_at(arrival, 0.0).state_hash);
    EXPECT_EQ(deme.population()[0].id, 12345u);
}

TEST(SupportAnnealing, AGenerationalDemeEntersEachStageAfterTheGenerationThatReachesIt) {
    OdeEvaluator evaluator(supported_episodes());
    EvolutionConfig config = annealed(8, 2);
    config.replacement = ReplacementScheme::generational;
    config.generations = 4; // 4 tournaments each (P − E = 7 children)
    GenerationalDeme deme(config, lgp::ode_layout(), 0, 4, evaluator);
    deme.initialise();
    EXPECT_TRUE(deme.step().new_champion); // tournaments 0 → 4: stage 1
    expect_evaluated_at(deme, 0.5);
    EXPECT_EQ(deme.counters().evaluations, 8 + 7 + 8);
    EXPECT_TRUE(deme.step().new_champion); // 4 → 8: stage 2, no support
    expect_evaluated_at(deme, 0.0);
    deme.step();
    EXPECT_EQ(deme.counters().evaluations, 8 + 3 * 7 + 2 * 8);
}

TEST(SupportAnnealing, WithoutASchedulePopulationAndCountersAreAsBefore) {
    OdeEvaluator plain_evaluator(supported_episodes());
    EvolutionConfig plain_config = annealed(0, 2);
    ASSERT_FALSE(plain_config.support_schedule.active());
    SteadyStateDeme plain(plain_config, lgp::ode_layout(), 0, 5, plain_evaluator);
    plain.initialise();
    for (int t = 1; t <= 12; ++t) {
        plain.step();
    }
    expect_evaluated_at(plain, 1.0);
    EXPECT_EQ(plain.counters().evaluations, 8 + 2 * 12);
}

} // namespace
} // namespace strider::deme
