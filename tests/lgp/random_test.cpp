// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The generator: the published xoshiro256** sequence, reproducible seeding and fair distributions.

#include "lgp/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>

namespace strider::lgp {
namespace {

TEST(Rng, FollowsXoshiro256StarStarFromAKnownState) {
    Rng rng(0);
    rng.set_state({1, 2, 3, 4});
    // First output: rotl(2 * 5, 7) * 9 = 1280 * 9. The state then becomes
    // {7, 0, 262146, 211106232532992}, whose output is rotl(0 * 5, 7) * 9 = 0.
    EXPECT_EQ(rng(), 11520u);
    EXPECT_EQ(rng.state(), (Rng::State{7, 0, 262146, 211106232532992ULL}));
    EXPECT_EQ(rng(), 0u);
}

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
    Rng a(42, 3);
    Rng b(42, 3);
    for (int k = 0; k < 1000; ++k) {
        ASSERT_EQ(a(), b());
    }
}

TEST(Rng, StreamsAndSeedsGiveDifferentSequences) {
    std::set<std::uint64_t> first;
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
        for (std::uint64_t stream = 0; stream < 4; ++stream) {
            first.insert(Rng(seed, stream)());
        }
    }
    EXPECT_EQ(first.size(), 16u);
}

TEST(Rng, SavedStateContinuesTheSameStream) {
    Rng a(7);
    for (int k = 0; k < 10; ++k) {
        a();
    }
    Rng b(99);
    b.set_state(a.state());
    for (int k = 0; k < 100; ++k) {
        ASSERT_EQ(a.uniform01(), b.uniform01());
    }
}

TEST(Rng, BelowStaysInRangeAndIsRoughlyUniform) {
    Rng rng(1);
    std::array<int, 7> counts{};
    constexpr int draws = 70'000;
    for (int k = 0; k < draws; ++k) {
        const auto v = rng.below(7);
        ASSERT_LT(v, 7u);
        ++counts[v];
    }
    // Chi-square with 6 degrees of freedom; 22.5 is its 0.999 quantile.
    double chi2 = 0;
    for (int c : counts) {
        chi2 += (c - draws / 7.0) * (c - draws / 7.0) / (draws / 7.0);
    }
    EXPECT_LT(chi2, 22.5);
}

TEST(Rng, UniformIntCoversBothEnds) {
    Rng rng(5);
    bool lo = false;
    bool hi = false;
    for (int k = 0; k < 1000; ++k) {
        const int v = rng.uniform_int(-3, 3);
        ASSERT_GE(v, -3);
        ASSERT_LE(v, 3);
        lo = lo || v == -3;
        hi = hi || v == 3;
    }
    EXPECT_TRUE(lo && hi);
    EXPECT_EQ(rng.uniform_int(4, 4), 4);
}

TEST(Rng, UniformRealIsInTheUnitIntervalWithTheRightMean) {
    Rng rng(11);
    double sum = 0;
    constexpr int draws = 100'000;
    for (int k = 0; k < draws; ++k) {
        const double u = rng.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    EXPECT_NEAR(sum / draws, 0.5, 0.005);
}

TEST(Rng, BernoulliHonoursItsProbability) {
    Rng rng(13);
    int hits = 0;
    for (int k = 0; k < 100'000; ++k) {
        hits += rng.bernoulli(0.2) ? 1 : 0;
    }
    EXPECT_NEAR(hits / 100'000.0, 0.2, 0.005);
    EXPECT_FALSE(rng.bernoulli(0.0));
    EXPECT_TRUE(rng.bernoulli(1.0));
}

TEST(Rng, NormalDrawsTwoWordsAndIsBoxMullerOfThem) {
    Rng rng(17);
    for (int k = 0; k < 100; ++k) {
        Rng replay = rng;
        const double u1 = 1.0 - replay.uniform01();
        const double u2 = replay.uniform01();
        const double expected =
            std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
        ASSERT_EQ(rng.normal(), expected);
        ASSERT_EQ(rng.state(), replay.state());
    }
}

TEST(Rng, NormalHasMeanZeroVarianceOneAndItsTails) {
    Rng rng(19);
    constexpr int draws = 200'000;
    double sum = 0;
    double squares = 0;
    int beyond_two = 0;
    for (int k = 0; k < draws; ++k) {
        const double z = rng.normal();
        ASSERT_TRUE(std::isfinite(z));
        sum += z;
        squares += z * z;
        beyond_two += std::abs(z) > 2.0 ? 1 : 0;
    }
    // Fixed seed: these are one sample's values, inside bounds of about 4 standard errors.
    EXPECT_NEAR(sum / draws, 0.0, 0.01);
    EXPECT_NEAR(squares / draws, 1.0, 0.015);
    EXPECT_NEAR(beyond_two / static_cast<double>(draws), 0.0455, 0.002); // P(|Z| > 2)
}

} // namespace
} // namespace strider::lgp
