// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The elite: the E fittest, or the fittest of each niche of time upright and first step
// forward, so that a statue among fitter lunges survives a generation.

#include "deme/elite_choice.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace strider::deme {
namespace {

Individual with(double fitness, double seconds, std::optional<double> stepped_at = std::nullopt,
                bool blew_up = false) {
    Individual i;
    i.result.fitness = fitness;
    i.result.duration_s = seconds;
    i.result.first_step_ahead_s = stepped_at;
    i.result.blew_up = blew_up;
    return i;
}

TEST(EliteChoice, TheNicheIsTheTimeUprightIn4SecondBinsAndWhetherItSteppedAhead) {
    EXPECT_EQ(time_and_step_niche(with(0.0, 0.0)), 0u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 3.99)), 0u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 4.0)), 2u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 9.0, 2.5)), 5u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 16.0)), 8u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 20.0, 7.5)), 9u);
    EXPECT_EQ(time_and_step_niche(with(0.0, 36.0)), 8u); // ODE mode's T is in the last bin
    // A blow-up has neither time nor step.
    EXPECT_EQ(time_and_step_niche(with(0.0, 20.0, 7.5, true)), 0u);
}

// The shapes of an EvoDyn run at screen E18's reading (docs/results.md): forfeited
// lunges lead by F, a statue and a step held to T trail them.
const std::vector<Individual> population = {
    with(30.0, 6.0, 1.0),  // 0: a lunge that stepped and fell at 6 s (niche 3)
    with(45.0, 7.0, 2.0),  // 1: a fitter one (niche 3)
    with(-2.0, 20.0),      // 2: a statue (niche 8)
    with(12.0, 20.0, 9.0), // 3: a step held to T (niche 9)
    with(40.0, 5.0, 1.5),  // 4: another lunge (niche 3)
    with(0.0, 20.0),       // 5: a fitter statue (niche 8)
    with(20.0, 1.0),       // 6: an early fall without a step (niche 0)
};

TEST(EliteChoice, WithoutNichesTheFittestAreKept) {
    EXPECT_EQ(choose_elite(population, 3, EliteNiches::none), (std::vector<std::size_t>{1, 4, 0}));
    EXPECT_EQ(choose_elite(population, 1, EliteNiches::none), (std::vector<std::size_t>{1}));
    EXPECT_TRUE(choose_elite(population, 0, EliteNiches::none).empty());
}

TEST(EliteChoice, WithNichesEachNichesFittestIsKeptInTheOrderOfTheirFitness) {
    // Four niches are filled: the lunges' (best 1), the early fall's (6), the held
    // step's (3) and the statues' (best 5).
    EXPECT_EQ(choose_elite(population, 4, EliteNiches::time_and_step),
              (std::vector<std::size_t>{1, 6, 3, 5}));
    // Fewer places than niches: the fittest niches' bests.
    EXPECT_EQ(choose_elite(population, 2, EliteNiches::time_and_step),
              (std::vector<std::size_t>{1, 6}));
    // More places than niches: then the fittest not yet kept.
    EXPECT_EQ(choose_elite(population, 6, EliteNiches::time_and_step),
              (std::vector<std::size_t>{1, 6, 3, 5, 4, 0}));
    EXPECT_EQ(choose_elite(population, 7, EliteNiches::time_and_step).size(), 7u);
}

TEST(EliteChoice, EqualFitnessKeepsTheLowerIndex) {
    const std::vector<Individual> twins = {with(5.0, 20.0), with(5.0, 20.0), with(5.0, 2.0)};
    EXPECT_EQ(choose_elite(twins, 2, EliteNiches::time_and_step), (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(choose_elite(twins, 2, EliteNiches::none), (std::vector<std::size_t>{0, 1}));
}

} // namespace
} // namespace strider::deme
