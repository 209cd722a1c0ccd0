// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The real chromosome's operators: random genes in their ranges, one-point crossover as
// prefix/suffix swaps, Gaussian mutation at its rate and within its ranges.

#include "deme/real_variation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <vector>

namespace strider::deme {
namespace {

// Ranges of different widths and signs, one of them a single point.
std::vector<RealGene> genes(std::size_t n) {
    std::vector<RealGene> out;
    for (std::size_t i = 0; i < n; ++i) {
        const double lower = -1.0 - static_cast<double>(i % 5);
        const double upper = i % 7 == 3 ? lower : 0.5 + 2.0 * static_cast<double>(i % 3);
        out.push_back({lower, upper});
    }
    return out;
}

// Parents whose genes tell which parent and position they came from.
std::vector<double> tagged(double parent, std::size_t n) {
    std::vector<double> reals;
    for (std::size_t i = 0; i < n; ++i) {
        reals.push_back(parent * 1000.0 + static_cast<double>(i));
    }
    return reals;
}

TEST(RandomReals, EachGeneIsDrawnFromItsRangeInGeneOrderWithOneWordEach) {
    const std::vector<RealGene> g = genes(84);
    lgp::Rng rng(3);
    for (int k = 0; k < 200; ++k) {
        lgp::Rng replay = rng;
        const std::vector<double> reals = random_reals(g, rng);
        ASSERT_EQ(reals.size(), g.size());
        for (std::size_t i = 0; i < g.size(); ++i) {
            const double u = replay.uniform01();
            EXPECT_EQ(reals[i], g[i].lower + (g[i].upper - g[i].lower) * u);
            EXPECT_GE(reals[i], g[i].lower);
            EXPECT_LE(reals[i], g[i].upper);
        }
        ASSERT_EQ(rng.state(), replay.state());
    }
}

TEST(RandomReals, SpreadOverTheWholeRange) {
    const std::vector<RealGene> g(1, RealGene{-2.0, 6.0});
    lgp::Rng rng(4);
    double sum = 0.0;
    double lowest = 6.0;
    double highest = -2.0;
    constexpr int draws = 20'000;
    for (int k = 0; k < draws; ++k) {
        const double x = random_reals(g, rng)[0];
        sum += x;
        lowest = std::min(lowest, x);
        highest = std::max(highest, x);
    }
    // Uniform on [−2, 6): mean 2, standard error 8/√12/√20000 ≈ 0.016.
    EXPECT_NEAR(sum / draws, 2.0, 0.07);
    EXPECT_LT(lowest, -1.99);
    EXPECT_GT(highest, 5.99);
}

TEST(RandomReals, NoGenesDrawNothing) {
    lgp::Rng rng(5);
    const lgp::Rng before = rng;
    EXPECT_TRUE(random_reals({}, rng).empty());
    EXPECT_EQ(rng, before);
}

TEST(OnePointCrossover, ChildrenSwapAPrefixAndKeepTheLength) {
    constexpr std::size_t n = 84;
    const std::vector<double> mother = tagged(1, n);
    const std::vector<double> father = tagged(2, n);
    lgp::Rng rng(6);
    std::set<std::size_t> cuts;
    for (int k = 0; k < 5000; ++k) {
        lgp::Rng replay = rng;
        const auto [first, second] = one_point_crossover(mother, father, rng);
        const std::size_t cut = 1 + replay.below(n - 1);
        ASSERT_EQ(rng.state(), replay.state()); // one draw: the cut
        ASSERT_EQ(first.size(), n);
        ASSERT_EQ(second.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
            // Gene i stays at position i; it comes from the mother before the cut.
            ASSERT_EQ(first[i], i < cut ? mother[i] : father[i]) << "gene " << i;
            ASSERT_EQ(second[i], i < cut ? father[i] : mother[i]) << "gene " << i;
        }
        cuts.insert(cut);
    }
    // Every cut 1 … n − 1 occurs (each has chance 1/83 per draw), and only those.
    EXPECT_EQ(cuts.size(), n - 1);
    EXPECT_EQ(*cuts.begin(), 1u);
    EXPECT_EQ(*cuts.rbegin(), n - 1);
}

TEST(OnePointCrossover, TwoGenesCutBetweenThem) {
    lgp::Rng rng(7);
    const auto [first, second] = one_point_crossover({1.0, 2.0}, {3.0, 4.0}, rng);
    EXPECT_EQ(first, (std::vector<double>{1.0, 4.0}));
    EXPECT_EQ(second, (std::vector<double>{3.0, 2.0}));
}

TEST(OnePointCrossover, FewerThanTwoGenesAreCopiedWithoutADraw) {
    lgp::Rng rng(8);
    const lgp::Rng before = rng;
    const auto [none_0, none_1] = one_point_crossover({}, {}, rng);
    EXPECT_TRUE(none_0.empty() && none_1.empty());
    const auto [one_0, one_1] = one_point_crossover({1.5}, {2.5}, rng);
    EXPECT_EQ(one_0, std::vector<double>{1.5});
    EXPECT_EQ(one_1, std::vector<double>{2.5});
    EXPECT_EQ(rng, before);
}

TEST(OnePointCrossover, RefusesParentsOfDifferentLengths) {
    lgp::Rng rng(9);
    EXPECT_THROW(one_point_crossover({1.0, 2.0}, {1.0}, rng), std::invalid_argument);
}

TEST(MutateReals, DrawsABernoulliPerGeneAndANormalPerHitInGeneOrder) {
    const std::vector<RealGene> g = genes(84);
    lgp::Rng rng(10);
    lgp::Rng init(11);
    for (int k = 0; k < 200; ++k) {
        std::vector<double> reals = random_reals(g, init);
        std::vector<double> expected = reals;
        lgp::Rng replay = rng;
        std::size_t expected_hits = 0;
        for (std::size_t i = 0; i < g.size(); ++i) {
            if (replay.bernoulli(0.3)) {
                const double step = 0.1 * (g[i].upper - g[i].lower) * replay.normal();
                expected[i] = std::clamp(expected[i] + step, g[i].lower, g[i].upper);
                ++expected_hits;
            }
        }
        ASSERT_EQ(mutate_reals(reals, g, 0.3, 0.1, rng), expected_hits);
        ASSERT_EQ(reals, expected);
        ASSERT_EQ(rng.state(), replay.state());
    }
}

TEST(MutateReals, StaysWithinTheRangesEvenWithLargeSteps) {
    const std::vector<RealGene> g = genes(84);
    lgp::Rng rng(12);
    std::vector<double> reals = random_reals(g, rng);
    int at_a_bound = 0;
    for (int k = 0; k < 2000; ++k) {
        // σ of twice the range: most hits run past a bound and are clamped.
        mutate_reals(reals, g, 0.5, 2.0, rng);
        for (std::size_t i = 0; i < g.size(); ++i) {
            ASSERT_GE(reals[i], g[i].lower) << "gene " << i;
            ASSERT_LE(reals[i], g[i].upper) << "gene " << i;
            at_a_bound += reals[i] == g[i].lower || reals[i] == g[i].upper ? 1 : 0;
        }
    }
    EXPECT_GT(at_a_bound, 0); // the clamp was needed, so the check meant something
}

TEST(MutateReals, HitsGenesAtItsRateWithStepsOfSigmaTimesTheRange) {
    // Wide ranges and values in their middle, so that no step is clamped.
    const std::vector<RealGene> g(84, RealGene{-1000.0, 1000.0});
    constexpr double p = 0.05;
    constexpr double sigma = 0.001; // steps of σ · 2000 = 2
    lgp::Rng rng(13);
    constexpr int offspring = 4000;
    std::size_t hits = 0;
    std::size_t changed = 0;
    double step_sum = 0.0;
    for (int k = 0; k < offspring; ++k) {
        std::vector<double> reals(g.size(), 0.0);
        hits += mutate_reals(reals, g, p, sigma, rng);
        for (const double x : reals) {
            changed += x != 0.0 ? 1 : 0;
            step_sum += std::abs(x);
        }
    }
    EXPECT_EQ(changed, hits);
    // Fixed seed, so one sample: 336,000 genes, expected 16,800 hits, standard
    // deviation √(336000 · 0.05 · 0.95) ≈ 126; the bound is about 4 of them.
    const double draws = 84.0 * offspring;
    EXPECT_NEAR(static_cast<double>(hits) / draws, p, 500.0 / draws);
    // E|N(0, 2²)| = 2 √(2/π) ≈ 1.596; its standard error over ~16,800 hits is ≈ 0.009.
    EXPECT_NEAR(step_sum / static_cast<double>(hits), 2.0 * std::sqrt(2.0 / std::numbers::pi),
                0.04);
}

TEST(MutateReals, RateZeroChangesNothingButStillDrawsOncePerGene) {
    const std::vector<RealGene> g = genes(10);
    lgp::Rng rng(14);
    std::vector<double> reals = random_reals(g, rng);
    const std::vector<double> before = reals;
    lgp::Rng replay = rng;
    for (std::size_t i = 0; i < g.size(); ++i) {
        replay.uniform01();
    }
    EXPECT_EQ(mutate_reals(reals, g, 0.0, 0.1, rng), 0u);
    EXPECT_EQ(reals, before);
    EXPECT_EQ(rng.state(), replay.state());
    EXPECT_EQ(mutate_reals(reals, g, 1.0, 0.1, rng), g.size());
}

TEST(MutateReals, RefusesAChromosomeOfAnotherLengthThanItsRanges) {
    lgp::Rng rng(15);
    std::vector<double> reals{1.0, 2.0};
    EXPECT_THROW(mutate_reals(reals, genes(3), 0.5, 0.1, rng), std::invalid_argument);
}

} // namespace
} // namespace strider::deme
