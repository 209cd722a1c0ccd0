// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The torso support of shaping.*: the torque that turns the torso back to upright, its
// damping, and the body-weight support's force, read from ODE's force accumulators.

#include "sim/humanoid26.hpp"
#include "sim/torso_support.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::sim {
namespace {

struct Torso {
    Torso()
        : world(config), robot(build_humanoid26(world, HumanBodyConfig{})),
          id(robot.body(Role::torso).id) {}

    WorldConfig config;
    World world;
    Robot robot;
    dBodyID id;

    // The torso tilted by `angle` about the horizontal axis (x, y, 0).
    void tilt(double x, double y, double angle) {
        dMatrix3 r;
        dRFromAxisAndAngle(r, x, y, 0.0, angle);
        dBodySetRotation(id, r);
    }
    const dReal* torque() const { return dBodyGetTorque(id); }
};

TEST(TorsoSupport, IsOffByDefault) {
    EXPECT_FALSE(TorsoSupport{}.active());
    EXPECT_TRUE((TorsoSupport{0.0, 0.0, 0.1}.active()));
    EXPECT_TRUE((TorsoSupport{1.0, 0.0, 0.0}.active()));
}

TEST(TorsoSupport, TurnsATiltedTorsoBackWithStiffnessTimesTheTilt) {
    Torso t;
    t.tilt(0.0, 1.0, 0.3); // about +y: the up axis leans towards +x
    apply_torso_support(t.robot, TorsoSupport{200.0, 0.0, 0.0}, -9.81);
    EXPECT_NEAR(t.torque()[0], 0.0, 1e-12);
    EXPECT_NEAR(t.torque()[1], -200.0 * 0.3, 1e-9); // back about −y
    EXPECT_EQ(t.torque()[2], 0.0);

    Torso u;
    u.tilt(1.0, 0.0, -0.2); // about −x: the up axis leans towards +y
    apply_torso_support(u.robot, TorsoSupport{50.0, 0.0, 0.0}, -9.81);
    EXPECT_NEAR(u.torque()[0], 50.0 * 0.2, 1e-9); // back about +x
    EXPECT_NEAR(u.torque()[1], 0.0, 1e-12);
}

TEST(TorsoSupport, UprightItOnlyDampsTheHorizontalTurning) {
    Torso t;
    t.tilt(0.0, 1.0, 0.0);
    dBodySetAngularVel(t.id, 1.0, -2.0, 3.0);
    apply_torso_support(t.robot, TorsoSupport{200.0, 4.0, 0.0}, -9.81);
    EXPECT_EQ(t.torque()[0], -4.0);
    EXPECT_EQ(t.torque()[1], 8.0);
    EXPECT_EQ(t.torque()[2], 0.0); // turning about the vertical is free
    EXPECT_EQ(dBodyGetForce(t.id)[2], 0.0);
}

TEST(TorsoSupport, CarriesItsShareOfTheRobotsWeight) {
    Torso t;
    apply_torso_support(t.robot, TorsoSupport{0.0, 0.0, 0.4}, -9.81);
    EXPECT_NEAR(dBodyGetForce(t.id)[2], 0.4 * t.robot.total_mass() * 9.81, 1e-9);
    EXPECT_EQ(dBodyGetForce(t.id)[0], 0.0);
}

} // namespace
} // namespace strider::sim
