// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// A configuration's evaluator (island/deme_setup.hpp): the mode's episodes, and robust
// evaluation's trials when robust.trials asks for them.

#include "island/deme_setup.hpp"

#include "deme/elite_choice.hpp"
#include "deme/generational_deme.hpp"
#include "deme/real_variation.hpp"
#include "deme/robust_evaluator.hpp"
#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include <algorithm>
#include <vector>

namespace strider::island {
namespace {

io::Config short_config(int trials) {
    io::Config config = io::load_config(
        std::nullopt, {"termination.duration_s=2", "robust.trials=" + std::to_string(trials),
                       "robust.push_at_s=0.5", "robust.push_n=300"});
    return config;
}

TEST(DemeSetup, RobustTrialsMakeTheEvaluatorScoreTheWorstWorld) {
    io::Config plain = short_config(0);
    io::Config robust = short_config(7);
    const std::unique_ptr<deme::Evaluator> one = make_evaluator(plain);
    const std::unique_ptr<deme::Evaluator> seven = make_evaluator(robust);
    // Prefix reuse needs recordings, which only a single world's episodes make.
    EXPECT_TRUE(one->records());
    EXPECT_FALSE(seven->records());
    int lower = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program program = lgp::effective_program(
            lgp::random_program(lgp::ode_layout(), 64, rng), lgp::ode_layout());
        const control::EpisodeResult nominal = one->evaluate(program, {});
        double worst = nominal.fitness;
        for (const control::EpisodeConfig& world :
             deme::robust_trials(robust.episode, robust.evolution.robust)) {
            worst = std::min(worst, deme::OdeEvaluator(world).evaluate(program, {}).fitness);
        }
        const control::EpisodeResult r = seven->evaluate(program, {});
        EXPECT_EQ(r.fitness, worst) << seed;
        lower += r.fitness < nominal.fitness;
    }
    EXPECT_GT(lower, 0); // some perturbed world was worse than the nominal one
}

// The integrators' check as evolution's score (robust.first_trial = 8, trials = 2): an
// EvoDyn individual is worth its worst episode of QuickStep, dWorldStep and dt/2.
TEST(DemeSetup, TheIntegratorsTrialsScoreAnEvoDynIndividualByItsWorstStepper) {
    io::Config robust =
        io::load_config(std::nullopt, {"run.mode=evodyn", "termination.duration_s=3",
                                       "robust.first_trial=8", "robust.trials=2"});
    const std::unique_ptr<deme::Evaluator> evaluator = make_evaluator(robust);
    const std::vector<control::EpisodeConfig> worlds =
        deme::robust_trials(robust.episode, robust.evolution.robust);
    ASSERT_EQ(worlds.size(), 3u);
    EXPECT_EQ(worlds[0].world.stepper, sim::Stepper::quick);
    EXPECT_EQ(worlds[1].world.stepper, sim::Stepper::world);
    EXPECT_EQ(worlds[1].world.dt, robust.episode.world.dt);
    EXPECT_EQ(worlds[2].world.stepper, sim::Stepper::quick);
    EXPECT_EQ(worlds[2].world.dt, 0.5 * robust.episode.world.dt);
    int lower = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program program = lgp::effective_program(
            lgp::random_program(lgp::evodyn_layout(), 64, rng), lgp::evodyn_layout());
        const std::vector<double> reals = deme::random_reals(robust.evolution.real_genes, rng);
        std::vector<double> alone;
        for (const control::EpisodeConfig& world : worlds) {
            alone.push_back(deme::EvoDynEvaluator(world).evaluate(program, reals).fitness);
        }
        const control::EpisodeResult r = evaluator->evaluate(program, reals);
        EXPECT_EQ(r.fitness, *std::ranges::min_element(alone)) << seed;
        lower += r.fitness < alone.front();
    }
    EXPECT_GT(lower, 0); // some integrator gave another, lower, episode
}

TEST(DemeSetup, OddDemesGetTheirOwnRankingAndEvenDemesTheRunOne) {
    io::Config config = io::load_config(
        std::nullopt,
        {"termination.duration_s=0.5", "population.size=4", "evolution.objectives=fitness_and_time",
         "evolution.odd_deme_objectives=fitness_and_step_weighted_time"});
    const std::unique_ptr<deme::Evaluator> evaluator = make_evaluator(config);
    for (int deme = 0; deme < 3; ++deme) {
        const std::unique_ptr<deme::DemeCore> d =
            make_deme(config, lgp::ode_layout(), deme, *evaluator);
        EXPECT_EQ(d->config().objectives, deme % 2 == 1
                                              ? deme::Objectives::fitness_and_step_weighted_time
                                              : deme::Objectives::fitness_and_time)
            << deme;
        EXPECT_EQ(d->config().population_size, 4) << deme; // the rest as configured
    }
}

// evolution.elite_niches over real EvoDyn episodes at screen E18's joints, whose times
// upright and first steps differ: each generation keeps each niche's fittest
// (deme/elite_choice.hpp), unchanged and first, and some generation keeps one that the
// E fittest would not have.
TEST(DemeSetup, EliteNichesKeepEachNichesFittestOverRealEvoDynEpisodes) {
    io::Config config = io::load_config(
        std::nullopt,
        {"run.mode=evodyn", "model.name=biped14", "evolution.replacement_scheme=generational",
         "population.size=12", "evolution.elitism=4", "evolution.elite_niches=time_and_step",
         "evodyn.joint_friction=35", "model.joint_range_scale=0.25"});
    set_real_genes(config);
    const std::unique_ptr<deme::Evaluator> evaluator = make_evaluator(config);
    const std::unique_ptr<deme::DemeCore> core =
        make_deme(config, lgp::evodyn_layout(), 0, *evaluator);
    auto* d = dynamic_cast<deme::GenerationalDeme*>(core.get());
    ASSERT_NE(d, nullptr);
    d->initialise();
    bool differed = false;
    for (int g = 0; g < 3; ++g) {
        const std::vector<deme::Individual> before = d->population();
        const deme::GenerationOutcome out = d->generation();
        ASSERT_EQ(out.elite, deme::choose_elite(before, 4, deme::EliteNiches::time_and_step));
        for (std::size_t k = 0; k < 4; ++k) {
            EXPECT_EQ(d->population()[k].id, before[out.elite[k]].id) << k;
            EXPECT_EQ(d->population()[k].fitness(), before[out.elite[k]].fitness()) << k;
        }
        differed = differed || out.elite != deme::choose_elite(before, 4, deme::EliteNiches::none);
    }
    EXPECT_TRUE(differed);
}

TEST(DemeSetup, EvoDynGenesTakeTheRatesCrossingTime) {
    io::Config ode = io::load_config(std::nullopt);
    set_real_genes(ode);
    EXPECT_TRUE(ode.evolution.real_genes.empty());
    io::Config config =
        io::load_config(std::nullopt, {"run.mode=evodyn", "evodyn.rate_crossing_s=40"});
    set_real_genes(config);
    ASSERT_EQ(config.evolution.real_genes.size(), 84u);
    EXPECT_EQ(config.evolution.real_genes[0], (deme::RealGene{-35.0, 35.0})); // A_1: ±τ_max/2
    EXPECT_EQ(config.evolution.real_genes[42], (deme::RealGene{0.0, 70.0 / 40.0})); // c(A_1)
}

TEST(DemeSetup, EvoDynAmplitudeGenesTakeTheirShareOfTheTorqueLimit) {
    io::Config config =
        io::load_config(std::nullopt, {"run.mode=evodyn", "evodyn.amplitude_share=1"});
    set_real_genes(config);
    ASSERT_EQ(config.evolution.real_genes.size(), 84u);
    EXPECT_EQ(config.evolution.real_genes[13], (deme::RealGene{-70.0, 70.0})); // A_14: ±τ_max
    EXPECT_EQ(config.evolution.real_genes[55], (deme::RealGene{0.0, 140.0 / 4.0})); // c(A_14)
    EXPECT_EQ(config.evolution.real_genes[14],
              (deme::RealGene{0.0, 4.0 * std::numbers::pi})); // k_1
}

} // namespace
} // namespace strider::island
