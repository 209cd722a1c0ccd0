// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Robust evaluation (deme/robust_evaluator.hpp): the perturbed worlds in their order,
// and an individual scored by its worst trial or by the mean, on real ODE episodes.

#include "deme/robust_evaluator.hpp"
#include "deme_support.hpp"
#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

namespace strider::deme {
namespace {

RobustConfig all_trials() {
    RobustConfig robust;
    robust.trials = max_robust_trials;
    robust.mass_share = 0.05;
    robust.friction_share = 0.3;
    robust.push_n = 50.0;
    robust.push_at_s = 1.0;
    return robust;
}

TEST(RobustEvaluator, TrialsAreTheNominalWorldThenThePerturbedOnesInOrder) {
    const control::EpisodeConfig nominal = test_support::short_episodes();
    const std::vector<control::EpisodeConfig> t = robust_trials(nominal, all_trials());
    ASSERT_EQ(t.size(), 10u);
    const double mass = nominal.humanoid.mass;
    const double mu = nominal.world.contact.friction;
    EXPECT_EQ(t[0].humanoid.mass, mass);
    EXPECT_TRUE(t[0].pushes.empty());
    EXPECT_DOUBLE_EQ(t[1].humanoid.mass, 1.05 * mass);
    EXPECT_DOUBLE_EQ(t[2].humanoid.mass, 0.95 * mass);
    EXPECT_DOUBLE_EQ(t[3].world.contact.friction, 0.7 * mu);
    EXPECT_DOUBLE_EQ(t[4].world.contact.friction, 1.3 * mu);
    const auto push_of = [](const control::EpisodeConfig& c) {
        EXPECT_EQ(c.pushes.size(), 1u);
        return c.pushes.empty() ? control::Push{} : c.pushes.front();
    };
    EXPECT_EQ(push_of(t[5]).fx, 50.0);
    EXPECT_EQ(push_of(t[5]).at_s, 1.0);
    EXPECT_EQ(push_of(t[6]).fx, -50.0);
    EXPECT_EQ(push_of(t[7]).fy, 50.0);
    EXPECT_EQ(t[8].world.stepper, sim::Stepper::world);
    EXPECT_EQ(t[7].world.stepper, sim::Stepper::quick);
    // The step halved, the control interval kept in seconds (K = 8 steps of 0.009 s).
    EXPECT_DOUBLE_EQ(t[9].world.dt, 0.5 * nominal.world.dt);
    EXPECT_EQ(control::control_interval_steps(t[9]), 16);
    EXPECT_EQ(t[9].world.stepper, sim::Stepper::quick);
    // Each trial changes one thing: the mass trials keep the friction, and so on.
    EXPECT_EQ(t[1].world.contact.friction, mu);
    EXPECT_EQ(t[3].humanoid.mass, mass);
    RobustConfig three = all_trials();
    three.trials = 3;
    EXPECT_EQ(robust_trials(nominal, three).size(), 4u);
}

TEST(RobustEvaluator, FirstTrialStartsTheTrialsLaterInTheOrder) {
    const control::EpisodeConfig nominal = test_support::short_episodes();
    RobustConfig integrators = all_trials();
    integrators.first_trial = 8;
    integrators.trials = 2;
    const std::vector<control::EpisodeConfig> t = robust_trials(nominal, integrators);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].world.stepper, sim::Stepper::quick);
    EXPECT_EQ(t[1].world.stepper, sim::Stepper::world);
    EXPECT_EQ(t[1].humanoid.mass, nominal.humanoid.mass);
    EXPECT_EQ(t[1].world.dt, nominal.world.dt);
    EXPECT_DOUBLE_EQ(t[2].world.dt, 0.5 * nominal.world.dt);
    EXPECT_EQ(t[2].world.stepper, sim::Stepper::quick);
    RobustConfig push = all_trials();
    push.first_trial = 6;
    push.trials = 1;
    const std::vector<control::EpisodeConfig> back = robust_trials(nominal, push);
    ASSERT_EQ(back.size(), 2u);
    ASSERT_EQ(back[1].pushes.size(), 1u);
    EXPECT_EQ(back[1].pushes.front().fx, -50.0);
}

TEST(RobustEvaluator, RefusesTrialsItCannotMake) {
    const control::EpisodeConfig nominal = test_support::short_episodes();
    RobustConfig bad = all_trials();
    bad.trials = 10;
    EXPECT_THROW(robust_trials(nominal, bad), std::invalid_argument);
    bad = all_trials();
    bad.mass_share = 1.0; // a massless robot
    EXPECT_THROW(robust_trials(nominal, bad), std::invalid_argument);
    bad = all_trials();
    bad.push_n = -1.0;
    EXPECT_THROW(robust_trials(nominal, bad), std::invalid_argument);
    bad = all_trials();
    bad.first_trial = 9;
    bad.trials = 2; // trials 9 and 10: there is no tenth
    EXPECT_THROW(robust_trials(nominal, bad), std::invalid_argument);
}

std::unique_ptr<Evaluator> ode(const control::EpisodeConfig& episode) {
    return std::make_unique<OdeEvaluator>(episode);
}

TEST(RobustEvaluator, ScoresTheWorstTrialOrTheMeanOfAll) {
    const control::EpisodeConfig nominal = test_support::short_episodes();
    const std::vector<control::EpisodeConfig> worlds = robust_trials(nominal, all_trials());
    int differed = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        lgp::Rng rng(seed);
        const lgp::Program program = lgp::effective_program(
            lgp::random_program(lgp::ode_layout(), 64, rng), lgp::ode_layout());
        // Each trial on its own.
        std::vector<control::EpisodeResult> alone;
        for (const control::EpisodeConfig& world : worlds) {
            alone.push_back(OdeEvaluator(world).evaluate(program, {}));
        }
        const auto lowest = std::ranges::min_element(
            alone, [](const auto& a, const auto& b) { return a.fitness < b.fitness; });
        double sum = 0.0;
        for (const control::EpisodeResult& r : alone) {
            sum += r.fitness;
            differed += r.state_hash != alone.front().state_hash;
        }

        RobustEvaluator worst(nominal, all_trials(), ode);
        const control::EpisodeResult w = worst.evaluate(program, {});
        EXPECT_EQ(w.fitness, lowest->fitness) << seed;
        EXPECT_EQ(w.state_hash, lowest->state_hash) << seed;
        EXPECT_LE(w.fitness, alone.front().fitness) << seed;

        RobustConfig by_mean = all_trials();
        by_mean.score = RobustScore::mean;
        RobustEvaluator mean(nominal, by_mean, ode);
        const control::EpisodeResult m = mean.evaluate(program, {});
        EXPECT_DOUBLE_EQ(m.fitness, sum / static_cast<double>(alone.size())) << seed;
        EXPECT_EQ(m.state_hash, alone.front().state_hash) << seed;
        EXPECT_EQ(m.steps, alone.front().steps) << seed;
    }
    EXPECT_GT(differed, 0); // the perturbations changed episodes, so the scores were tested
}

} // namespace
} // namespace strider::deme
