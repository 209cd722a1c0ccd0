// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The humanoid26 model: structure, Winter's masses, start pose, standing, falling, motor signs.

#include "sim/humanoid26.hpp"

#include "robot_helpers.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace strider::sim {
namespace {

using namespace test; // robot_helpers.hpp

void hold_all(Robot& robot, double max_torque = 10.0) {
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        robot.set_motor(d, 0.0, max_torque);
    }
}

TEST(Humanoid26, HasFifteenBodiesAndTwentySixUniquelyNamedDofs) {
    World world(WorldConfig{});
    const Robot robot = build_humanoid26(world);
    EXPECT_EQ(robot.model, "humanoid26");
    EXPECT_EQ(robot.bodies.size(), 15u);
    ASSERT_EQ(robot.dof_count(), humanoid26_dofs);
    EXPECT_EQ(robot.motors.size(), humanoid26_dofs);
    std::set<std::string> names;
    for (const Dof& d : robot.dofs) {
        names.insert(d.name);
        EXPECT_LT(d.lower, 0.0 + 1e-12) << d.name;
        EXPECT_GT(d.upper, 0.0) << d.name;
    }
    EXPECT_EQ(names.size(), humanoid26_dofs);
    // Register order: right leg, left leg, waist, neck, right arm, left arm.
    EXPECT_EQ(robot.dofs[0].name, "right_hip_pitch");
    EXPECT_EQ(robot.dofs[6].name, "right_toe_pitch");
    EXPECT_EQ(robot.dofs[7].name, "left_hip_pitch");
    EXPECT_EQ(robot.dofs[14].name, "waist_pitch");
    EXPECT_EQ(robot.dofs[16].name, "neck_pitch");
    EXPECT_EQ(robot.dofs[18].name, "right_shoulder_pitch");
    EXPECT_EQ(robot.dofs[25].name, "left_elbow_pitch");
}

TEST(Humanoid26, JointTypesGiveTheDocumentedDofCounts) {
    World world(WorldConfig{});
    const Robot robot = build_humanoid26(world);
    std::map<JointType, int> joints;
    for (const Joint& j : robot.joints) {
        ++joints[j.type];
    }
    EXPECT_EQ(joints[JointType::ball_euler], 4); // hips, shoulders
    EXPECT_EQ(joints[JointType::universal], 4);  // ankles, waist, neck
    EXPECT_EQ(joints[JointType::hinge], 6);      // knees, toes, elbows
}

TEST(Humanoid26, MassesAreWintersFractionsOfTheBodyMass) {
    World world(WorldConfig{});
    Humanoid26Config config;
    config.mass = 45.0;
    const Robot robot = build_humanoid26(world, config);
    // Winter's Table 4.1; the foot's 0.0145 split 80/20 between foot and toe.
    const std::map<std::string, double> fraction = {
        {"pelvis", 0.142},         {"torso", 0.355},         {"head", 0.081},
        {"right_thigh", 0.100},    {"left_thigh", 0.100},    {"right_shank", 0.0465},
        {"left_shank", 0.0465},    {"right_foot", 0.0116},   {"left_foot", 0.0116},
        {"right_toe", 0.0029},     {"left_toe", 0.0029},     {"right_upper_arm", 0.028},
        {"left_upper_arm", 0.028}, {"right_forearm", 0.022}, {"left_forearm", 0.022},
    };
    expect_masses(robot, fraction, 45.0);
}

TEST(Humanoid26, ScalesWithHeightAndMass) {
    World world(WorldConfig{});
    Humanoid26Config config;
    config.height = 1.8;
    config.mass = 70.0;
    const Robot robot = build_humanoid26(world, config);
    EXPECT_NEAR(robot.total_mass(), 70.0, 70.0 * 1e-9);
    EXPECT_NEAR(lowest_geom_point(robot), 0.0, 1e-9);
    // Top of the head at the standing height: centre + half the capsule (Winter: head 0.182 H).
    EXPECT_NEAR(dBodyGetPosition(robot.body(Role::head).id)[2], (1.0 - 0.5 * 0.182) * 1.8, 1e-9);
}

TEST(Humanoid26, JointRangeScaleNarrowsEveryRange) {
    World full_world(WorldConfig{});
    const Robot full = build_humanoid26(full_world);
    Humanoid26Config config;
    config.joint_range_scale = 0.25;
    World world(WorldConfig{});
    const Robot narrow = build_humanoid26(world, config);
    ASSERT_EQ(narrow.dof_count(), full.dof_count());
    for (std::size_t d = 0; d < full.dof_count(); ++d) {
        EXPECT_DOUBLE_EQ(narrow.dofs[d].lower, 0.25 * full.dofs[d].lower) << full.dofs[d].name;
        EXPECT_DOUBLE_EQ(narrow.dofs[d].upper, 0.25 * full.dofs[d].upper) << full.dofs[d].name;
        EXPECT_LT(narrow.dofs[d].upper - narrow.dofs[d].lower,
                  full.dofs[d].upper - full.dofs[d].lower); // not a zero range left as it was
    }
}

TEST(Humanoid26, StartsUprightWithEveryAngleZero) {
    World world(WorldConfig{});
    const Robot robot = build_humanoid26(world);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        EXPECT_NEAR(robot.angle(d), 0.0, 1e-12) << robot.dofs[d].name;
    }
    for (const Body& b : robot.bodies) {
        const dReal* q = dBodyGetQuaternion(b.id);
        EXPECT_EQ(q[0], 1.0) << b.name; // unrotated: facing +x, sagittal plane x–z
    }
    EXPECT_NEAR(dBodyGetPosition(robot.body(Role::pelvis).id)[2], 0.8175, 1e-3);
    EXPECT_NEAR(dBodyGetPosition(robot.body(Role::head).id)[2], 1.3635, 1e-3);
}

TEST(Humanoid26, StandsOnTheGroundWithFootCentresAtXZero) {
    World world(WorldConfig{});
    const Robot robot = build_humanoid26(world);
    EXPECT_NEAR(lowest_geom_point(robot), 0.0, 1e-3);
    const dReal* left = dBodyGetPosition(robot.body(Role::left_foot).id);
    const dReal* right = dBodyGetPosition(robot.body(Role::right_foot).id);
    EXPECT_EQ(left[0], 0.0);
    EXPECT_EQ(right[0], 0.0);
    EXPECT_GT(left[1], 0.0);
    EXPECT_EQ(left[1], -right[1]);
    // Only feet and toes reach down to the ground.
    for (const Body& b : robot.bodies) {
        dReal aabb[6];
        dGeomGetAABB(b.geoms.front(), aabb);
        if (!b.touches_ground_allowed) {
            EXPECT_GT(aabb[4], 0.03) << b.name;
        } else {
            EXPECT_NEAR(aabb[4], 0.0, 1e-12) << b.name;
        }
    }
    // Centre of mass over the feet.
    const auto com = robot.centre_of_mass();
    EXPECT_NEAR(com[0], 0.0, 0.002);
    EXPECT_NEAR(com[1], 0.0, 1e-12);
}

struct StandResult {
    double lowest_pelvis = 1e9;
    double lowest_head = 1e9;
    std::string other_body_on_ground;
};

// `steps` steps with every motor at velocity 0 and 10 N·m, checking every step.
StandResult stand(const WorldConfig& config, int steps) {
    World world(config);
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    StandResult r;
    for (int i = 0; i < steps; ++i) {
        robot.step(world);
        r.lowest_pelvis =
            std::min(r.lowest_pelvis, double(dBodyGetPosition(robot.body(Role::pelvis).id)[2]));
        r.lowest_head =
            std::min(r.lowest_head, double(dBodyGetPosition(robot.body(Role::head).id)[2]));
        for (const World::GroundContact& c : world.ground_contacts()) {
            const Body& b = robot.bodies[robot.body_of(c.geom)];
            if (!b.touches_ground_allowed && r.other_body_on_ground.empty()) {
                r.other_body_on_ground = b.name;
            }
        }
    }
    return r;
}

// The fall thresholds of src/control/episode_config.hpp, with a margin of 0.25 m.
void expect_stood(const StandResult& r) {
    EXPECT_GT(r.lowest_pelvis, 0.75);
    EXPECT_GT(r.lowest_head, 1.3);
    EXPECT_EQ(r.other_body_on_ground, "");
}

TEST(Humanoid26, StandsFor36sWithQuickStep) {
    const WorldConfig config; // QuickStep(20), dt = 0.009
    expect_stood(stand(config, 4000));
}

TEST(Humanoid26, StandsFor36sWithDWorldStep) {
    WorldConfig config;
    config.stepper = Stepper::world;
    expect_stood(stand(config, 4000));
}

TEST(Humanoid26, StandsFor36sAtHalfTheStep) {
    WorldConfig config;
    config.dt = 0.0045;
    expect_stood(stand(config, 8000));
}

TEST(Humanoid26, StandsWhateverQuickStepsRowOrder) {
    for (unsigned long seed : {1ul, 2ul, 3ul}) {
        WorldConfig config;
        config.random_seed = seed;
        expect_stood(stand(config, 1500));
    }
}

TEST(Humanoid26, FallsAfterAPushOnTheTorso) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    bool fell = false;
    for (int i = 0; i < 445 && !fell; ++i) { // 4 s
        if (world.time() < 0.1) {
            dBodyAddForce(robot.body(Role::torso).id, 400.0, 0.0, 0.0); // 40 N·s along +x
        }
        robot.step(world);
        fell = dBodyGetPosition(robot.body(Role::pelvis).id)[2] < 0.5;
        for (const World::GroundContact& c : world.ground_contacts()) {
            fell = fell || !robot.bodies[robot.body_of(c.geom)].touches_ground_allowed;
        }
    }
    EXPECT_TRUE(fell);
}

// Angle after 0.18 s with only `dof` driven at `velocity` in the hanging robot.
double angle_after_driving(const std::string& dof, double velocity) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hang(world, robot);
    hold_all(robot);
    const std::size_t d = dof_index(robot, dof);
    robot.set_motor(d, velocity, 10.0);
    for (int i = 0; i < 20; ++i) {
        robot.step(world);
    }
    return robot.angle(d);
}

TEST(Humanoid26, PositiveMotorVelocityIncreasesTheAngleOfEveryJointType) {
    for (const char* dof : {"right_knee_pitch", "left_toe_pitch",                       // hinge
                            "waist_pitch", "waist_roll", "neck_yaw", "left_ankle_roll", // universal
                            "left_hip_yaw", "right_shoulder_pitch", "left_shoulder_roll",
                            "right_shoulder_yaw"}) { // ball_euler, axes 0–2
        // At most 1 rad/s × 0.18 s; less where 10 N·m accelerate a heavy limb (the waist
        // moves the whole upper body) or a stop ends the range (knee −5°, shoulder roll −10°).
        const double up = angle_after_driving(dof, 1.0);
        EXPECT_GT(up, 0.05) << dof;
        EXPECT_LT(up, 0.19) << dof;
        const double down = angle_after_driving(dof, -1.0);
        EXPECT_LT(down, -0.05) << dof;
        EXPECT_GT(down, -0.19) << dof;
    }
}

// Drives `dof` at `velocity` for `steps` and returns the change of a body's position.
Vec3 body_shift(const std::string& dof, double velocity, const std::string& body, int steps = 20) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hang(world, robot);
    hold_all(robot);
    const dReal* p = dBodyGetPosition(body_named(robot, body).id);
    const Vec3 before(p[0], p[1], p[2]);
    robot.set_motor(dof_index(robot, dof), velocity, 10.0);
    for (int i = 0; i < steps; ++i) {
        robot.step(world);
    }
    p = dBodyGetPosition(body_named(robot, body).id);
    return Vec3(p[0], p[1], p[2]) - before;
}

TEST(Humanoid26, PositiveAnglesMeanWhatDocsModelsMdSays) {
    // Pitch about +y: a hanging segment's far end swings back (knee flexion, hip extension).
    EXPECT_LT(body_shift("right_knee_pitch", 1.0, "right_foot")[0], -0.02);
    EXPECT_LT(body_shift("left_hip_pitch", 1.0, "left_foot")[0], -0.02);
    // Elbow flexion brings the hand forward: negative.
    EXPECT_GT(body_shift("left_elbow_pitch", -1.0, "left_forearm")[0], 0.02);
    // Ankle pitch about +y: toes down (plantarflexion).
    EXPECT_LT(body_shift("right_ankle_pitch", 1.0, "right_toe")[2], -0.005);
    // Roll about +x: a hanging limb swings to +y (left abduction, right adduction).
    EXPECT_GT(body_shift("left_hip_roll", 1.0, "left_foot")[1], 0.02);
    EXPECT_GT(body_shift("right_shoulder_roll", 1.0, "right_forearm")[1], 0.02);
    // Waist pitch about +y: the upper body leans forward.
    EXPECT_GT(body_shift("waist_pitch", 1.0, "head")[0], 0.02);
    // Yaw about +z: the toes turn toward +y.
    EXPECT_GT(body_shift("right_hip_yaw", 1.0, "right_toe")[1], 0.005);
}

TEST(Humanoid26, BallEulerAnglesAreOdesAMotorAnglesOneStepEarlier) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hang(world, robot);
    hold_all(robot);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        if (robot.joints[robot.dofs[d].joint].type == JointType::ball_euler) {
            robot.set_motor(d, 0.4 * (robot.dofs[d].axis + 1) * (d % 2 == 0 ? 1.0 : -1.0), 10.0);
        }
    }
    for (int i = 0; i < 100; ++i) {
        std::vector<double> before(robot.dof_count());
        for (std::size_t d = 0; d < robot.dof_count(); ++d) {
            before[d] = robot.angle(d);
        }
        robot.step(world);
        for (std::size_t d = 0; d < robot.dof_count(); ++d) {
            const Joint& j = robot.joints[robot.dofs[d].joint];
            if (j.type == JointType::ball_euler) {
                // ODE computes its AMotor angles at the start of a step.
                ASSERT_NEAR(dJointGetAMotorAngle(j.motor, robot.dofs[d].axis), before[d], 1e-12)
                    << robot.dofs[d].name << " step " << i;
            }
        }
    }
}

// The torque gravity exerts about `axis` through `anchor` on the listed bodies.
double gravity_torque(const Robot& robot, const std::vector<std::string>& bodies,
                      const dVector3 anchor, const Vec3& axis) {
    double torque = 0.0;
    for (const std::string& name : bodies) {
        const Body& b = body_named(robot, name);
        const dReal* p = dBodyGetPosition(b.id);
        const Vec3 r(p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2]);
        const Vec3 f(0.0, 0.0, -9.81 * b.mass);
        torque += r.cross(f).dot(axis);
    }
    return torque;
}

TEST(Humanoid26, MotorTorqueIsZeroBeforeTheFirstStep) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hold_all(robot);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        EXPECT_EQ(robot.motor_torque(d), 0.0) << robot.dofs[d].name;
    }
}

TEST(Humanoid26, MotorTorqueBalancesGravityOnAHeldArm) {
    WorldConfig config;
    config.stepper = Stepper::world; // exact, so that the balance holds to a few per cent
    World world(config);
    Robot robot = build_humanoid26(world);
    hang(world, robot);
    hold_all(robot);
    // Raise the right arm forward (negative shoulder pitch) and bend the left elbow.
    const std::size_t shoulder = dof_index(robot, "right_shoulder_pitch");
    const std::size_t elbow = dof_index(robot, "left_elbow_pitch");
    robot.set_motor(shoulder, -1.0, 10.0);
    robot.set_motor(elbow, -1.0, 10.0);
    for (int i = 0; i < 60; ++i) {
        robot.step(world);
    }
    robot.set_motor(shoulder, 0.0, 10.0);
    robot.set_motor(elbow, 0.0, 10.0);
    for (int i = 0; i < 60; ++i) {
        robot.step(world);
    }
    ASSERT_LT(robot.angle(shoulder), -0.4);
    ASSERT_LT(robot.angle(elbow), -0.4);

    const Joint& sj = robot.joints[robot.dofs[shoulder].joint];
    dVector3 shoulder_anchor;
    dJointGetBallAnchor(sj.id, shoulder_anchor);
    const double arm_gravity = gravity_torque(robot, {"right_upper_arm", "right_forearm"},
                                              shoulder_anchor, {0.0, 1.0, 0.0});
    // Gravity pulls the raised arm back down (positive pitch); the motor pushes the other way.
    EXPECT_GT(arm_gravity, 1.0);
    EXPECT_NEAR(robot.motor_torque(shoulder), -arm_gravity, 0.05 * arm_gravity);

    const Joint& ej = robot.joints[robot.dofs[elbow].joint];
    dVector3 elbow_anchor;
    dJointGetHingeAnchor(ej.id, elbow_anchor);
    const double forearm_gravity =
        gravity_torque(robot, {"left_forearm"}, elbow_anchor, {0.0, 1.0, 0.0});
    EXPECT_GT(forearm_gravity, 0.5);
    EXPECT_NEAR(robot.motor_torque(elbow), -forearm_gravity, 0.05 * forearm_gravity);
}

TEST(Humanoid26, MotorTorqueIsNonzeroWhileHoldingAgainstGravityWithQuickStep) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    hang(world, robot);
    hold_all(robot);
    const std::size_t waist = dof_index(robot, "waist_pitch");
    robot.set_motor(waist, 1.0, 10.0);
    for (int i = 0; i < 5; ++i) {
        robot.step(world);
    }
    robot.set_motor(waist, 0.0, 10.0);
    for (int i = 0; i < 50; ++i) { // settle
        robot.step(world);
    }
    // QuickStep's torques scatter by about ±15 % from step to step: average them.
    double torque = 0.0;
    for (int i = 0; i < 50; ++i) {
        robot.step(world);
        torque += robot.motor_torque(waist) / 50.0;
    }
    // The upper body leans forward; gravity pulls it further (positive), the motor resists.
    ASSERT_GT(robot.angle(waist), 0.02);
    dVector3 anchor;
    dJointGetUniversalAnchor(robot.joints[robot.dofs[waist].joint].id, anchor);
    const double gravity = gravity_torque(
        robot,
        {"torso", "head", "right_upper_arm", "right_forearm", "left_upper_arm", "left_forearm"},
        anchor, {0.0, 1.0, 0.0});
    EXPECT_GT(gravity, 0.5);
    EXPECT_NEAR(torque, -gravity, 0.15 * gravity);
}

} // namespace
} // namespace strider::sim
