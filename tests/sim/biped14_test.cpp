// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The biped14 model: structure, Winter's masses, start pose, free DOFs, applied torques
// (sign, clamp, hold), the collapse without torques, and the touch sensors' corners.

#include "sim/biped14.hpp"

#include "robot_helpers.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>

namespace strider::sim {
namespace {

using namespace test; // robot_helpers.hpp

// The EvoDyn mode's step (§3.2.3: 0.002 s).
WorldConfig evodyn_world() {
    WorldConfig config;
    config.dt = 0.002;
    return config;
}

TEST(Biped14, HasEightBodiesAndFourteenDofsInRegisterOrder) {
    World world(evodyn_world());
    const Robot robot = build_biped14(world);
    EXPECT_EQ(robot.model, "biped14");
    EXPECT_EQ(robot.bodies.size(), 8u);
    ASSERT_EQ(robot.dof_count(), biped14_dofs);
    EXPECT_EQ(robot.torques.size(), biped14_dofs);
    const std::array<const char*, 14> names = {
        "right_hip_pitch",   "right_hip_roll",   "right_hip_yaw",    "right_knee_pitch",
        "right_ankle_pitch", "right_ankle_roll", "left_hip_pitch",   "left_hip_roll",
        "left_hip_yaw",      "left_knee_pitch",  "left_ankle_pitch", "left_ankle_roll",
        "waist_pitch",       "waist_roll"};
    for (std::size_t d = 0; d < names.size(); ++d) {
        EXPECT_EQ(robot.dofs[d].name, names[d]) << "r" << d + 1;
        EXPECT_LT(robot.dofs[d].lower, 0.0) << names[d];
        EXPECT_GT(robot.dofs[d].upper, 0.0) << names[d];
    }
    std::map<JointType, int> joints;
    for (const Joint& j : robot.joints) {
        ++joints[j.type];
    }
    EXPECT_EQ(joints[JointType::ball_euler], 2); // hips
    EXPECT_EQ(joints[JointType::hinge], 2);      // knees
    EXPECT_EQ(joints[JointType::universal], 3);  // ankles, waist
    EXPECT_EQ(robot.body(Role::torso).name, "upper_body");
    EXPECT_EQ(robot.body(Role::left_foot).name, "left_foot");
    EXPECT_THROW(robot.body(Role::head), std::out_of_range); // part of the upper body
}

TEST(Biped14, MassesAreWintersFractionsOfTheBodyMass) {
    World world(evodyn_world());
    const Robot robot = build_biped14(world);
    // Winter's Table 4.1; the upper body is thorax + abdomen, head + neck and both arms.
    const std::map<std::string, double> fraction = {
        {"pelvis", 0.142},       {"upper_body", 0.355 + 0.081 + 2 * (0.028 + 0.022)},
        {"right_thigh", 0.100},  {"left_thigh", 0.100},
        {"right_shank", 0.0465}, {"left_shank", 0.0465},
        {"right_foot", 0.0145},  {"left_foot", 0.0145},
    };
    expect_masses(robot, fraction, 45.0);
}

TEST(Biped14, UpperBodyIsTorsoHeadAndArmsAboutTheirCommonCentre) {
    World world(evodyn_world());
    const Robot robot = build_biped14(world);
    const Body& upper = body_named(robot, "upper_body");
    EXPECT_EQ(upper.geoms.size(), 6u); // torso box, head capsule, two capsules per arm
    const dReal* p = dBodyGetPosition(upper.id);
    // Winter's masses at humanoid26's centres (docs/models.md): their weighted mean.
    const double z = (15.975 * 1.0635 + 3.645 * 1.3635 + 2 * 1.26 * 1.0875 + 2 * 0.99 * 0.7575) /
                     (15.975 + 3.645 + 2 * 1.26 + 2 * 0.99);
    EXPECT_NEAR(p[2], z, 1e-3);
    EXPECT_NEAR(p[0], 0.0, 1e-12);
    EXPECT_NEAR(p[1], 0.0, 1e-12);
    // The top of the head is at the standing height.
    dReal aabb[6];
    dGeomGetAABB(upper.geoms[1], aabb);
    EXPECT_NEAR(aabb[5], 1.5, 1e-9);
}

TEST(Biped14, StartsUprightOnFlatFeetWithEveryAngleZero) {
    World world(evodyn_world());
    const Robot robot = build_biped14(world);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        EXPECT_NEAR(robot.angle(d), 0.0, 1e-12) << robot.dofs[d].name;
    }
    for (const Body& b : robot.bodies) {
        EXPECT_EQ(dBodyGetQuaternion(b.id)[0], 1.0) << b.name;
        dReal aabb[6];
        dGeomGetAABB(b.geoms.front(), aabb);
        if (b.touches_ground_allowed) {
            EXPECT_NEAR(aabb[4], 0.0, 1e-12) << b.name;
        } else {
            EXPECT_GT(aabb[4], 0.05) << b.name; // the hands are the lowest: 0.567 m
        }
    }
    EXPECT_NEAR(lowest_geom_point(robot), 0.0, 1e-12);
    const dReal* left = dBodyGetPosition(robot.body(Role::left_foot).id);
    const dReal* right = dBodyGetPosition(robot.body(Role::right_foot).id);
    EXPECT_EQ(left[0], 0.0);
    EXPECT_EQ(right[0], 0.0);
    EXPECT_NEAR(left[1], 0.0832, 1e-4);
    EXPECT_EQ(left[1], -right[1]);
    const auto com = robot.centre_of_mass();
    EXPECT_NEAR(com[0], 0.0, 1e-12);
    EXPECT_NEAR(com[1], 0.0, 1e-12);
    EXPECT_NEAR(com[2], 0.844, 1e-3);
}

// Every velocity motor's maximum force, from ODE itself.
double largest_motor_force(const Robot& robot) {
    double largest = 0.0;
    for (const Joint& j : robot.joints) {
        switch (j.type) {
        case JointType::hinge:
            largest = std::max(largest, double(dJointGetHingeParam(j.id, dParamFMax)));
            break;
        case JointType::universal:
            largest = std::max({largest, double(dJointGetUniversalParam(j.id, dParamFMax)),
                                double(dJointGetUniversalParam(j.id, dParamFMax2))});
            break;
        case JointType::ball_euler:
            for (int k = 0; k < 3; ++k) {
                largest = std::max(
                    largest, double(dJointGetAMotorParam(j.motor, dParamFMax + dParamGroup * k)));
            }
            break;
        }
    }
    return largest;
}

TEST(Biped14, HasNoMotorsSoThatEveryDofIsFree) {
    World world(evodyn_world());
    Robot robot = build_biped14(world);
    hang(world, robot);
    EXPECT_EQ(largest_motor_force(robot), 0.0);
    // A tenth of a newton-metre turns a hanging knee: nothing holds it.
    const std::size_t knee = dof_index(robot, "left_knee_pitch");
    robot.set_torque(knee, 0.1, 100.0);
    for (int i = 0; i < 250; ++i) {
        robot.step(world);
    }
    EXPECT_EQ(largest_motor_force(robot), 0.0); // Robot::step left the motors off
    EXPECT_GT(robot.angle(knee), 0.005);
}

TEST(Biped14, StanceWidthScaleBringsTheLegsTowardTheMiddle) {
    World wide_world(evodyn_world());
    const Robot wide = build_biped14(wide_world);
    Biped14Config config;
    config.stance_width_scale = 0.5;
    World world(evodyn_world());
    Robot narrow = build_biped14(world, config);
    // Every leg body is at half its y, the rest where it was; the mass is the same.
    ASSERT_EQ(narrow.bodies.size(), wide.bodies.size());
    for (std::size_t i = 0; i < wide.bodies.size(); ++i) {
        const dReal* w = dBodyGetPosition(wide.bodies[i].id);
        const dReal* n = dBodyGetPosition(narrow.bodies[i].id);
        const bool leg = wide.bodies[i].name.find("_foot") != std::string::npos ||
                         wide.bodies[i].name.find("_thigh") != std::string::npos ||
                         wide.bodies[i].name.find("_shank") != std::string::npos;
        EXPECT_DOUBLE_EQ(n[1], leg ? 0.5 * w[1] : w[1]) << wide.bodies[i].name;
        EXPECT_DOUBLE_EQ(n[2], w[2]) << wide.bodies[i].name;
    }
    EXPECT_NEAR(narrow.total_mass(), wide.total_mass(), 1e-12);
    const double foot_y = dBodyGetPosition(narrow.body(Role::left_foot).id)[1];
    EXPECT_NEAR(foot_y, 0.5 * (0.5 * 0.191 - 0.040) * 1.5, 1e-12); // Winter's, halved
    // The hips moved with the legs: the left hip's anchor is above its foot.
    dVector3 anchor;
    dJointGetBallAnchor(narrow.joints[narrow.dofs[dof_index(narrow, "left_hip_pitch")].joint].id,
                        anchor);
    EXPECT_NEAR(anchor[1], foot_y, 1e-9);
}

// model.foot_width_scale: each foot's sole wider about its own centre line, its mass
// Winter's still, so that it reaches nearer the middle; nothing else moves.
TEST(Biped14, FootWidthScaleWidensTheSolesTowardTheMiddle) {
    World narrow_world(evodyn_world());
    const Robot narrow = build_biped14(narrow_world);
    Biped14Config config;
    config.foot_width_scale = 1.8;
    World world(evodyn_world());
    const Robot wide = build_biped14(world, config);
    const auto width = [](const Robot& r, const char* foot) {
        dVector3 lengths;
        dGeomBoxGetLengths(body_named(r, foot).geoms.front(), lengths);
        return lengths[1];
    };
    EXPECT_NEAR(width(narrow, "left_foot"), 0.055 * 1.5, 1e-12); // Winter's
    EXPECT_NEAR(width(wide, "left_foot"), 1.8 * 0.055 * 1.5, 1e-12);
    EXPECT_NEAR(width(wide, "right_foot"), 1.8 * 0.055 * 1.5, 1e-12);
    for (std::size_t i = 0; i < narrow.bodies.size(); ++i) {
        const dReal* n = dBodyGetPosition(narrow.bodies[i].id);
        const dReal* w = dBodyGetPosition(wide.bodies[i].id);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(w[k], n[k]) << narrow.bodies[i].name;
        }
        EXPECT_EQ(wide.bodies[i].mass, narrow.bodies[i].mass) << narrow.bodies[i].name;
    }
    // The left sole's inner edge 9 mm from the middle, where Winter's is 42 mm from it.
    const double foot_y = dBodyGetPosition(wide.body(Role::left_foot).id)[1];
    EXPECT_NEAR(foot_y - 0.5 * width(wide, "left_foot"), 0.0089, 0.0001);
    EXPECT_NEAR(foot_y - 0.5 * width(narrow, "left_foot"), 0.0420, 0.0001);
}

TEST(Biped14, JointRangeScaleNarrowsEveryRangeAboutTheStartPose) {
    World full_world(evodyn_world());
    const Robot full = build_biped14(full_world);
    Biped14Config config;
    config.joint_range_scale = 0.5;
    World world(evodyn_world());
    Robot narrow = build_biped14(world, config);
    ASSERT_EQ(narrow.dof_count(), full.dof_count());
    for (std::size_t d = 0; d < full.dof_count(); ++d) {
        EXPECT_DOUBLE_EQ(narrow.dofs[d].lower, 0.5 * full.dofs[d].lower) << full.dofs[d].name;
        EXPECT_DOUBLE_EQ(narrow.dofs[d].upper, 0.5 * full.dofs[d].upper) << full.dofs[d].name;
    }
    // And ODE's stops are there: a knee driven hard for 1 s stops at half its flexion
    // (65° instead of 130°).
    hang(world, narrow);
    const std::size_t knee = dof_index(narrow, "left_knee_pitch");
    narrow.set_torque(knee, 30.0, 70.0);
    for (int i = 0; i < 500; ++i) {
        narrow.step(world);
    }
    EXPECT_NEAR(narrow.angle(knee), narrow.dofs[knee].upper, 0.05);
    EXPECT_NEAR(narrow.dofs[knee].upper, 65.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(Biped14, TorquesAreClampedToTheirMaximum) {
    World world(evodyn_world());
    Robot robot = build_biped14(world);
    robot.set_torque(0, 1000.0, 70.0);
    robot.set_torque(1, -1000.0, 70.0);
    robot.set_torque(2, 12.5, 70.0);
    robot.set_torque(3, std::numeric_limits<double>::infinity(), 70.0);
    EXPECT_EQ(robot.torques[0], 70.0);
    EXPECT_EQ(robot.torques[1], -70.0);
    EXPECT_EQ(robot.torques[2], 12.5);
    EXPECT_EQ(robot.torques[3], 70.0);
    robot.set_torque(2, std::nan(""), 70.0);
    EXPECT_TRUE(std::isnan(robot.torques[2])); // left for the blow-up check to find
    EXPECT_THROW(robot.set_torque(14, 1.0, 70.0), std::out_of_range);
}

// The angle of `dof` and the shift of `body`'s point `local` (body frame) after `steps`
// steps of the hanging robot with `torque` held on that DOF alone.
struct Turn {
    double angle;
    Vec3 shift;
};
Turn turn(const std::string& dof, double torque, const std::string& body, Vec3 local = Vec3::Zero(),
          int steps = 50) {
    World world(evodyn_world());
    Robot robot = build_biped14(world);
    hang(world, robot);
    const dBodyID id = body_named(robot, body).id;
    dVector3 before;
    dBodyGetRelPointPos(id, local[0], local[1], local[2], before);
    const std::size_t d = dof_index(robot, dof);
    robot.set_torque(d, torque, 70.0);
    for (int i = 0; i < steps; ++i) {
        robot.step(world);
    }
    dVector3 after;
    dBodyGetRelPointPos(id, local[0], local[1], local[2], after);
    return {robot.angle(d), {after[0] - before[0], after[1] - before[1], after[2] - before[2]}};
}

TEST(Biped14, PositiveTorqueIncreasesTheAngleOfEveryJointType) {
    for (const char* dof : {"right_knee_pitch", "left_knee_pitch",                 // hinge
                            "left_ankle_pitch", "right_ankle_roll",                // universal
                            "waist_pitch", "waist_roll",                           // universal
                            "left_hip_pitch", "right_hip_roll", "left_hip_yaw"}) { // ball_euler
        EXPECT_GT(turn(dof, 10.0, "pelvis").angle, 0.01) << dof;
        EXPECT_LT(turn(dof, -10.0, "pelvis").angle, -0.01) << dof;
    }
}

TEST(Biped14, PositiveTorquesTurnTheChildAsDocsModelsMdSays) {
    // Pitch about +y: knee flexion and hip extension swing the hanging foot back.
    EXPECT_LT(turn("right_knee_pitch", 10.0, "right_foot").shift[0], -0.01);
    EXPECT_LT(turn("left_hip_pitch", 10.0, "left_foot").shift[0], -0.01);
    // Ankle pitch about +y: toes down (the front of the sole drops).
    EXPECT_LT(turn("left_ankle_pitch", 5.0, "left_foot", {0.114, 0.0, -0.029}).shift[2], -0.002);
    // Roll about +x: the left leg swings to +y (abduction), the right one too (adduction).
    EXPECT_GT(turn("left_hip_roll", 10.0, "left_foot").shift[1], 0.01);
    EXPECT_GT(turn("right_hip_roll", 10.0, "right_foot").shift[1], 0.01);
    // Yaw about +z: the toes turn toward +y.
    EXPECT_GT(turn("right_hip_yaw", 5.0, "right_foot", {0.114, 0.0, 0.0}).shift[1], 0.002);
    // Waist pitch about +y: the upper body leans forward; roll about +x: to the right (−y).
    EXPECT_GT(turn("waist_pitch", 20.0, "upper_body").shift[0], 0.002);
    EXPECT_LT(turn("waist_roll", 20.0, "upper_body").shift[1], -0.002);
}

TEST(Biped14, HeldTorqueActsInEveryStepUntilChanged) {
    // Twice the steps, about four times the angle: a constant torque, not one kick.
    const double short_turn = turn("right_knee_pitch", 2.0, "pelvis", Vec3::Zero(), 25).angle;
    const double long_turn = turn("right_knee_pitch", 2.0, "pelvis", Vec3::Zero(), 50).angle;
    EXPECT_GT(long_turn, 3.0 * short_turn);
    EXPECT_GT(short_turn, 0.0);
}

TEST(Biped14, CollapsesWithoutTorquesAndNothingBlowsUp) {
    World world(evodyn_world());
    Robot robot = build_biped14(world);
    double fell_at = -1.0;
    for (int i = 0; i < 1500 && fell_at < 0.0; ++i) { // 3 s
        robot.step(world);
        for (const Body& b : robot.bodies) {
            const dReal* p = dBodyGetPosition(b.id);
            const dReal* v = dBodyGetLinearVel(b.id);
            ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
            ASSERT_LT(std::hypot(v[0], v[1], v[2]), 20.0) << b.name;
        }
        if (robot.centre_of_mass()[2] < 0.5) {
            fell_at = world.time();
        }
    }
    // The knees buckle: nothing holds a joint (docs/models.md, biped14).
    EXPECT_GT(fell_at, 0.5);
    EXPECT_LT(fell_at, 1.5);
}

TEST(Biped14, StandingFeetTouchWithAllEightCorners) {
    const WorldConfig config = evodyn_world();
    World world(config);
    Robot robot = build_biped14(world);
    Sensors sensors(robot, SensorSettings{25, true, false, false}, config.dt);
    ASSERT_EQ(sensors.channels(), touch_channels);
    for (int i = 0; i < 50; ++i) { // 0.1 s: the feet settle before the knees buckle
        robot.step(world);
        sensors.step(robot, world);
    }
    for (std::size_t c = 0; c < touch_channels; ++c) {
        EXPECT_EQ(sensors.filtered()[c], 1.0) << "channel " << c;
    }
}

// Turns one foot about its ankle (a pose the ankle's two DOFs reach) by `rotation`,
// then moves the whole robot vertically so that its lowest point is `depth` below the
// ground: the robot stands on that foot's lowest corner only.
void stand_on_corner(Robot& robot, const std::string& side, const dMatrix3 rotation, double depth) {
    const dBodyID foot = body_named(robot, side + "_foot").id;
    dVector3 anchor;
    for (const Joint& j : robot.joints) {
        if (j.name == side + "_ankle") {
            dJointGetUniversalAnchor(j.id, anchor);
        }
    }
    const dReal* p = dBodyGetPosition(foot);
    const dVector3 offset = {p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2], 0.0};
    dVector3 turned;
    dMultiply0_331(turned, rotation, offset);
    dBodySetPosition(foot, anchor[0] + turned[0], anchor[1] + turned[1], anchor[2] + turned[2]);
    dBodySetRotation(foot, rotation); // the foot starts unrotated
    const double lowest = lowest_geom_point(robot);
    for (const Body& b : robot.bodies) {
        const dReal* q = dBodyGetPosition(b.id);
        dBodySetPosition(b.id, q[0], q[1], q[2] - lowest - depth);
    }
    robot.state_changed();
}

TEST(Biped14, EachTouchSensorReadsTheContactUnderItsOwnCorner) {
    // Channels (sensors.hpp): left heel-outer, heel-inner, toe-outer, toe-inner, then the
    // right foot's. Pitching about +y by +θ lowers the toes; rolling about +x by +φ lowers
    // the −y side: the right foot's outer edge, the left foot's inner one.
    struct Case {
        std::size_t channel;
        const char* side;
        double pitch;
        double roll;
    };
    const double a = 0.1;
    const std::array<Case, 8> cases = {{{0, "left", -a, -a},
                                        {1, "left", -a, a},
                                        {2, "left", a, -a},
                                        {3, "left", a, a},
                                        {4, "right", -a, a},
                                        {5, "right", -a, -a},
                                        {6, "right", a, a},
                                        {7, "right", a, -a}}};
    for (const Case& c : cases) {
        const WorldConfig config = evodyn_world();
        World world(config);
        Robot robot = build_biped14(world);
        dMatrix3 pitch, roll, r;
        dRFromAxisAndAngle(pitch, 0.0, 1.0, 0.0, c.pitch);
        dRFromAxisAndAngle(roll, 1.0, 0.0, 0.0, c.roll);
        dMultiply0_333(r, pitch, roll); // ankle pitch (in the shank), then roll (in the foot)
        stand_on_corner(robot, c.side, r, 0.0005);
        // The pose is the ankle's: its two angles, nothing else.
        const std::string ankle = std::string(c.side) + "_ankle_";
        EXPECT_NEAR(robot.angle(dof_index(robot, ankle + "pitch")), c.pitch, 1e-9);
        EXPECT_NEAR(robot.angle(dof_index(robot, ankle + "roll")), c.roll, 1e-9);
        Sensors sensors(robot, SensorSettings{1, true, false, false}, config.dt);
        robot.step(world);
        sensors.step(robot, world);
        ASSERT_EQ(world.ground_contacts().size(), 1u) << "channel " << c.channel;
        for (std::size_t k = 0; k < touch_channels; ++k) {
            EXPECT_EQ(sensors.filtered()[k], k == c.channel ? 1.0 : 0.0)
                << "corner of channel " << c.channel << ", reading of channel " << k;
        }
    }
}

} // namespace
} // namespace strider::sim
