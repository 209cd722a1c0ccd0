// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// fitness.balanced_end's geometry: the extrapolated centre of mass (Hof 2005), the
// signed margin of a point in the convex hull of the support's contacts, and the
// centre of mass's velocity they take.

#include "sim/balance.hpp"
#include "sim/biped14.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace strider::sim {
namespace {

// The unit square with its corners in a shuffled order, a point inside, a repeat and
// points on its edges: the hull is the square whatever else the contacts hold.
std::vector<PlanePoint> square_contacts() {
    return {{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0}, {0, 0.25}};
}

TEST(SupportMargin, InsideIsTheDistanceToTheNearestEdge) {
    EXPECT_DOUBLE_EQ(support_margin(square_contacts(), {0.5, 0.5}), 0.5);
    EXPECT_DOUBLE_EQ(support_margin(square_contacts(), {0.9, 0.5}), 0.1);
    EXPECT_NEAR(support_margin(square_contacts(), {0.3, 0.05}), 0.05, 1e-15);
    // A triangle's inside: the point (0.25, 0.25) is 0.25 from both legs and
    // (1 − 0.5)/√2 from the hypotenuse x + y = 1.
    EXPECT_NEAR(support_margin({{0, 0}, {1, 0}, {0, 1}}, {0.25, 0.25}), 0.25, 1e-15);
    EXPECT_NEAR(support_margin({{0, 0}, {1, 0}, {0, 1}}, {0.4, 0.4}), 0.2 / std::sqrt(2.0), 1e-15);
}

TEST(SupportMargin, OutsideIsMinusTheDistanceToTheHull) {
    EXPECT_DOUBLE_EQ(support_margin(square_contacts(), {1.5, 0.5}), -0.5);
    EXPECT_DOUBLE_EQ(support_margin(square_contacts(), {0.5, -0.2}), -0.2);
    EXPECT_NEAR(support_margin(square_contacts(), {2, 2}), -std::sqrt(2.0), 1e-15); // a corner
    // On the edge it could not stop: not inside.
    EXPECT_EQ(support_margin(square_contacts(), {1, 0.5}), 0.0);
}

TEST(SupportMargin, AHullWithoutAreaHasNoInside) {
    // Contacts along one line (a foot on its edge): minus the distance to the segment.
    const std::vector<PlanePoint> line = {{0, 0}, {0.5, 0}, {1, 0}};
    EXPECT_DOUBLE_EQ(support_margin(line, {0.5, 0.3}), -0.3);
    EXPECT_DOUBLE_EQ(support_margin(line, {1.4, 0.3}), -0.5);
    EXPECT_EQ(support_margin(line, {0.5, 0}), 0.0);
    EXPECT_DOUBLE_EQ(support_margin({{1, 1}, {1, 1}}, {1, 3}), -2.0); // one point
    EXPECT_EQ(support_margin({}, {0, 0}), -std::numeric_limits<double>::infinity());
}

TEST(ExtrapolatedCom, AddsTheHorizontalVelocityOverOmegaZero) {
    // z = 0.81 m under g = 9.81 m/s²: ω₀ = √(9.81 / 0.81) = 3.48 s⁻¹.
    const Vec3 com(0.1, -0.2, 0.81);
    const Vec3 velocity(0.9, -0.3, 5.0); // the vertical velocity plays no part
    const double omega0 = std::sqrt(9.81 / 0.81);
    const PlanePoint x = extrapolated_com(com, velocity, -9.81);
    EXPECT_NEAR(x.x(), 0.1 + 0.9 / omega0, 1e-15);
    EXPECT_NEAR(x.y(), -0.2 - 0.3 / omega0, 1e-15);
    EXPECT_NEAR(x.x(), 0.3586, 1e-4);
    EXPECT_EQ(extrapolated_com(com, velocity, 9.81), x); // gravity's sign does not matter
    // Still, it is the projection; without height or gravity too.
    EXPECT_EQ(extrapolated_com(com, Vec3::Zero(), -9.81), PlanePoint(0.1, -0.2));
    EXPECT_EQ(extrapolated_com(Vec3(0.1, -0.2, 0.0), velocity, -9.81), PlanePoint(0.1, -0.2));
    EXPECT_EQ(extrapolated_com(com, velocity, 0.0), PlanePoint(0.1, -0.2));
}

TEST(CentreOfMassVelocity, WeighsTheBodiesByTheirMasses) {
    World world(WorldConfig{});
    Robot robot = build_biped14(world);
    EXPECT_EQ(robot.centre_of_mass_velocity(), Vec3::Zero());
    for (const Body& b : robot.bodies) {
        dBodySetLinearVel(b.id, 1.0, -2.0, 0.5);
    }
    EXPECT_NEAR((robot.centre_of_mass_velocity() - Vec3(1.0, -2.0, 0.5)).norm(), 0.0, 1e-14);
    // One body moving: its share of the mass times its velocity.
    for (const Body& b : robot.bodies) {
        dBodySetLinearVel(b.id, 0.0, 0.0, 0.0);
    }
    const Body& pelvis = robot.body(Role::pelvis);
    dBodySetLinearVel(pelvis.id, 3.0, 0.0, 0.0);
    EXPECT_NEAR(robot.centre_of_mass_velocity().x(), 3.0 * pelvis.mass / robot.total_mass(), 1e-14);
    EXPECT_GT(pelvis.mass / robot.total_mass(), 0.05); // a share that could be missed
}

} // namespace
} // namespace strider::sim
