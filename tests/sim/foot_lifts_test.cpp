// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Foot lifts: a foot that rises 2 cm and comes back within 5 mm counts once; rattling and
// a foot left in the air do not. Each lift's step length is where it came down against
// the other foot, and its weight shift where the centre of mass was when it rose; the
// weight over a foot counts the steps with both feet down by how far it had moved.

#include "sim/foot_lifts.hpp"

#include <gtest/gtest.h>

namespace strider::sim {
namespace {

// A foot's centre at x and height z, on the robot's centre line (y = 0).
Vec3 at(double x, double z) {
    return {x, 0.0, z};
}

TEST(FootLifts, ARiseAndATouchdownIsOneLift) {
    FootLiftMeter feet(0.03, 0.03);
    for (const double z : {0.03, 0.04, 0.05, 0.065, 0.05, 0.036, 0.034, 0.03}) {
        feet.step(at(0.0, z), at(0.0, 0.03), 0.0);
    }
    EXPECT_EQ(feet.summary().lifts, 1);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.065 - 0.03);
}

TEST(FootLifts, RattlingBelowTheLiftHeightIsNoLift) {
    FootLiftMeter feet(0.03, 0.03);
    for (int i = 0; i < 100; ++i) {
        feet.step(at(0.0, i % 2 ? 0.0495 : 0.03), at(0.0, 0.03), 0.0);
    }
    EXPECT_EQ(feet.summary().lifts, 0);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.0495 - 0.03);
}

TEST(FootLifts, AFootStillInTheAirOrNotYetDownIsNotCounted) {
    FootLiftMeter feet(0.03, 0.02);
    feet.step(at(0.0, 0.06), at(0.0, 0.02), 0.0);  // left up
    feet.step(at(0.0, 0.036), at(0.0, 0.02), 0.0); // 6 mm above its start: not down yet
    EXPECT_EQ(feet.summary().lifts, 0);
    feet.step(at(0.0, 0.034), at(0.0, 0.02), 0.0); // within 5 mm: a touchdown
    EXPECT_EQ(feet.summary().lifts, 1);
}

TEST(FootLifts, EachFootCountsFromItsOwnStartHeight) {
    FootLiftMeter feet(0.03, 0.10);
    // The right foot at 0.11 is 1 cm up on its own start; the left at 0.11 is 8 cm up.
    feet.step(at(0.0, 0.11), at(0.0, 0.11), 0.0);
    feet.step(at(0.0, 0.03), at(0.0, 0.10), 0.0);
    EXPECT_EQ(feet.summary().lifts, 1);
    EXPECT_DOUBLE_EQ(feet.summary().highest_m, 0.11 - 0.03);
    // Alternate steps, left then right, count both feet.
    for (int step = 0; step < 3; ++step) {
        feet.step(at(0.0, 0.06), at(0.0, 0.10), 0.0);
        feet.step(at(0.0, 0.03), at(0.0, 0.10), 0.0);
        feet.step(at(0.0, 0.03), at(0.0, 0.13), 0.0);
        feet.step(at(0.0, 0.03), at(0.0, 0.10), 0.0);
    }
    EXPECT_EQ(feet.summary().lifts, 7);
}

TEST(FootLifts, AFootThatSinksNeverRises) {
    FootLiftMeter feet(0.03, 0.03);
    feet.step(at(0.0, 0.01), at(0.0, 0.02), 0.0);
    EXPECT_EQ(feet.summary().lifts, 0);
    EXPECT_EQ(feet.summary().highest_m, 0.0);
}

TEST(FootLifts, EachTouchdownGivesItsStepLengthAgainstTheOtherFoot) {
    FootLiftMeter feet(0.03, 0.03);
    // The left foot lifts and comes down 0.30 m ahead of the right, which stands at 0.10.
    feet.step(at(0.05, 0.06), at(0.10, 0.03), 0.0);
    feet.step(at(0.40, 0.03), at(0.10, 0.03), 0.0);
    // The right foot lifts and comes down 0.04 m ahead of the left: no step forward.
    feet.step(at(0.40, 0.03), at(0.30, 0.07), 0.0);
    feet.step(at(0.40, 0.03), at(0.44, 0.03), 0.0);
    // The left foot lifts and comes down behind the right.
    feet.step(at(0.30, 0.08), at(0.44, 0.03), 0.0);
    feet.step(at(0.20, 0.03), at(0.44, 0.03), 0.0);
    const FootLifts& s = feet.summary();
    EXPECT_EQ(s.lifts, 3);
    EXPECT_EQ(s.lifts_ahead, 1);
    ASSERT_EQ(s.step_lengths_m.size(), 3u);
    EXPECT_NEAR(s.step_lengths_m[0], 0.30, 1e-12);
    EXPECT_NEAR(s.step_lengths_m[1], 0.04, 1e-12);
    EXPECT_NEAR(s.step_lengths_m[2], -0.24, 1e-12);
}

TEST(FootLifts, TheFirstStepForwardIsTheStepOfItsTouchdown) {
    FootLiftMeter feet(0.03, 0.03);
    // Step 1: standing. Steps 2–3: the right foot up and down 0.04 m ahead (a lift, not
    // a step forward). Steps 4–5: the left foot up and down 0.30 m ahead. Steps 6–7:
    // the right foot up and down ahead again.
    feet.step(at(0.10, 0.03), at(0.10, 0.03), 0.0);
    EXPECT_EQ(feet.summary().first_ahead_step, 0);
    feet.step(at(0.10, 0.03), at(0.12, 0.06), 0.0);
    feet.step(at(0.10, 0.03), at(0.14, 0.03), 0.0);
    EXPECT_EQ(feet.summary().lifts, 1);
    EXPECT_EQ(feet.summary().first_ahead_step, 0);
    feet.step(at(0.20, 0.07), at(0.14, 0.03), 0.0);
    feet.step(at(0.44, 0.03), at(0.14, 0.03), 0.0);
    EXPECT_EQ(feet.summary().first_ahead_step, 5);
    feet.step(at(0.44, 0.03), at(0.30, 0.07), 0.0);
    feet.step(at(0.44, 0.03), at(0.60, 0.03), 0.0);
    EXPECT_EQ(feet.summary().lifts_ahead, 2);
    EXPECT_EQ(feet.summary().first_ahead_step, 5);
}

TEST(FootLifts, EachLiftGivesTheWeightShiftTowardTheStanceFootWhenItRose) {
    FootLiftMeter feet(0.03, 0.03);
    const double y = 0.083; // the left foot at +y, the right at −y
    // The left foot rises with the centre of mass 5 cm toward the right (stance) foot;
    // where the centre of mass goes in the air and at the touchdown does not count.
    feet.step({0.0, y, 0.03}, {0.0, -y, 0.03}, -0.05);
    feet.step({0.0, y, 0.06}, {0.0, -y, 0.03}, -0.05);
    feet.step({0.1, y, 0.07}, {0.0, -y, 0.03}, 0.02);
    feet.step({0.2, y, 0.03}, {0.0, -y, 0.03}, 0.03);
    // The right foot rises with the centre of mass 1 cm toward its own side: −0.01.
    feet.step({0.2, y, 0.03}, {0.0, -y, 0.05}, -0.01);
    feet.step({0.2, y, 0.03}, {0.3, -y, 0.03}, 0.0);
    // The feet 4 cm left of the origin: the midpoint moves with them.
    feet.step({0.3, y + 0.04, 0.055}, {0.3, -y + 0.04, 0.03}, 0.04);
    feet.step({0.4, y + 0.04, 0.03}, {0.3, -y + 0.04, 0.03}, 0.0);
    const FootLifts& s = feet.summary();
    ASSERT_EQ(s.lifts, 3);
    ASSERT_EQ(s.weight_shifts_m.size(), 3u);
    EXPECT_NEAR(s.weight_shifts_m[0], 0.05, 1e-12);
    EXPECT_NEAR(s.weight_shifts_m[1], -0.01, 1e-12);
    EXPECT_NEAR(s.weight_shifts_m[2], 0.0, 1e-12);
    // Feet side by side on one line (no stance side): 0.
    FootLiftMeter line(0.03, 0.03);
    line.step(at(0.0, 0.06), at(0.0, 0.03), 0.2);
    line.step(at(0.0, 0.03), at(0.0, 0.03), 0.2);
    ASSERT_EQ(line.summary().weight_shifts_m.size(), 1u);
    EXPECT_EQ(line.summary().weight_shifts_m[0], 0.0);
}

TEST(FootLifts, TheWeightOverAFootCountsEachStepWithBothFeetDownByItsShare) {
    FootLiftMeter feet(0.03, 0.03);
    const double y = 0.08; // the left foot at +y, the right at −y: half the spacing 0.08
    const Vec3 left{0.0, y, 0.03};
    const Vec3 right{0.0, -y, 0.03};
    feet.step(left, right, 0.0);   // between the feet: 0
    feet.step(left, right, 0.02);  // a quarter of the way to the left foot
    feet.step(left, right, -0.06); // three quarters of the way to the right foot
    feet.step(left, right, 0.08);  // over the left foot: 1
    feet.step(left, right, -0.2);  // beyond the right foot: still 1
    EXPECT_NEAR(feet.summary().weight_over_foot_steps, 0.25 + 0.75 + 1.0 + 1.0, 1e-12);
    // A foot in the air (or not yet back within 5 mm) adds nothing, however the weight.
    feet.step({0.0, y, 0.06}, right, -0.08);
    feet.step({0.0, y, 0.037}, right, -0.08);
    EXPECT_NEAR(feet.summary().weight_over_foot_steps, 3.0, 1e-12);
    feet.step(left, right, -0.04); // the touchdown, both feet down: half
    EXPECT_NEAR(feet.summary().weight_over_foot_steps, 3.5, 1e-12);
    feet.step({0.0, y, 0.042}, right, -0.08); // 12 mm up, never lifted 2 cm: no count
    EXPECT_NEAR(feet.summary().weight_over_foot_steps, 3.5, 1e-12);
    // The feet's midpoint and spacing are the feet's own, wherever they stand.
    // Midpoint 0.1, half spacing 0.04: 2 cm toward the left foot is half the way.
    feet.step({0.5, 0.14, 0.03}, {0.5, 0.06, 0.03}, 0.12);
    EXPECT_NEAR(feet.summary().weight_over_foot_steps, 4.0, 1e-12);
    EXPECT_EQ(feet.summary().lifts, 1);
    // Feet on one line along x have no side to lean to: nothing.
    FootLiftMeter line(0.03, 0.03);
    line.step(at(0.0, 0.03), at(0.2, 0.03), 0.1);
    EXPECT_EQ(line.summary().weight_over_foot_steps, 0.0);
}

} // namespace
} // namespace strider::sim
