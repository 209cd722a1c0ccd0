// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Foot lifts: a foot that rises 2 cm and comes back within 5 mm counts once; rattling and
// a foot left in the air do not.

#include "sim/foot_lifts.hpp"

#include <gtest/gtest.h>

namespace strider::sim {
namespace {

TEST(FootLifts, ARiseAndATouchdownIsOneLift) {
    FootLiftMeter feet(0.03, 0.03);
    for (const double z : {0.03, 0.04, 0.05, 0.065, 0.05, 0.036, 0.034, 0.03}) {
        feet.step(z, 0.03);
    }
    EXPECT_EQ(feet.summary().lifts, 1);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.065 - 0.03);
}

TEST(FootLifts, RattlingBelowTheLiftHeightIsNoLift) {
    FootLiftMeter feet(0.03, 0.03);
    for (int i = 0; i < 100; ++i) {
        feet.step(i % 2 ? 0.0495 : 0.03, 0.03);
    }
    EXPECT_EQ(feet.summary().lifts, 0);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.0495 - 0.03);
}

TEST(FootLifts, AFootStillInTheAirOrNotYetDownIsNotCounted) {
    FootLiftMeter feet(0.03, 0.02);
    feet.step(0.06, 0.02);  // left up
    feet.step(0.036, 0.02); // 6 mm above its start: not down yet
    EXPECT_EQ(feet.summary().lifts, 0);
    feet.step(0.034, 0.02); // within 5 mm: a touchdown
    EXPECT_EQ(feet.summary().lifts, 1);
}

TEST(FootLifts, EachFootCountsFromItsOwnStartHeight) {
    FootLiftMeter feet(0.03, 0.10);
    // The right foot at 0.11 is 1 cm up on its own start; the left at 0.11 is 8 cm up.
    feet.step(0.11, 0.11);
    feet.step(0.03, 0.10);
    EXPECT_EQ(feet.summary().lifts, 1);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.11 - 0.03);
    // Alternate steps, left then right, count both feet.
    for (int step = 0; step < 3; ++step) {
        feet.step(0.06, 0.10);
        feet.step(0.03, 0.10);
        feet.step(0.03, 0.13);
        feet.step(0.03, 0.10);
    }
    EXPECT_EQ(feet.summary().lifts, 7);
}

TEST(FootLifts, AFootThatSinksNeverRises) {
    FootLiftMeter feet(0.03, 0.03);
    feet.step(0.01, 0.02);
    EXPECT_EQ(feet.summary().lifts, 0);
    EXPECT_EQ(feet.summary().highest_m, 0.0);
}

} // namespace
} // namespace strider::sim
