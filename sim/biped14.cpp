// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The biped14 model: humanoid26's pelvis and legs with one-piece feet, one upper body.

#include "sim/biped14.hpp"

#include "sim/start_pose.hpp"
#include "sim/world.hpp"

#include <array>
#include <numbers>
#include <string>

namespace strider::sim {

using namespace human;

Robot build_biped14(World& world, const Biped14Config& config) {
    Robot robot;
    robot.model = "biped14";
    ModelBuilder b(world, robot, config.foot_inertia_scale, config.joint_range_scale);
    const HumanLayout at(config);
    const double h = at.h;
    const double m = config.mass;

    const std::size_t pelvis = add_pelvis(b, config);
    // Torso, head and arms hanging at the sides, rigidly one body: the model has no neck,
    // shoulder or elbow DOFs. Each part keeps humanoid26's shape, place and Winter mass.
    using Shape = BodyPart::Shape;
    auto arm = [&](double y) {
        return std::array<BodyPart, 2>{
            BodyPart{Shape::capsule,
                     upper_arm_mass * m,
                     {upper_arm_radius * h, upper_arm_length * h, 0.0},
                     {0.0, y, shoulder_height * h - 0.5 * upper_arm_length * h}},
            BodyPart{Shape::capsule,
                     forearm_hand_mass * m,
                     {forearm_radius * h, forearm_hand_length * h, 0.0},
                     {0.0, y, at.elbow_z - 0.5 * forearm_hand_length * h}}};
    };
    const auto right_arm = arm(-at.shoulder_y);
    const auto left_arm = arm(at.shoulder_y);
    const std::array<BodyPart, 6> upper_parts = {
        BodyPart{Shape::box,
                 thorax_abdomen_mass * m,
                 {torso_depth * h, at.torso_w, (shoulder_height - waist_height) * h},
                 {0.0, 0.0, 0.5 * (waist_height + shoulder_height) * h}},
        BodyPart{Shape::capsule,
                 head_neck_mass * m,
                 {head_radius * h, (1.0 - shoulder_height) * h, 0.0},
                 {0.0, 0.0, 0.5 * (1.0 + shoulder_height) * h}},
        right_arm[0],
        right_arm[1],
        left_arm[0],
        left_arm[1]};
    const std::size_t upper_body = b.compound("upper_body", upper_parts, Role::torso);

    // Feet: one box of Winter's whole foot length and mass, the ankle above its centre,
    // so that the foot centres (x_L, x_R of Eq. 8) start at x = 0.
    const LegBodies right = add_leg(b, config, "right", -at.hip_y, Role::right_foot,
                                    foot_length * h, whole_foot_mass * m);
    const LegBodies left =
        add_leg(b, config, "left", at.hip_y, Role::left_foot, foot_length * h, whole_foot_mass * m);

    // Joints in register order: right leg, left leg, waist.
    add_leg_joints(b, config, pelvis, right, "right", -at.hip_y, true);
    add_leg_joints(b, config, pelvis, left, "left", at.hip_y, false);
    add_waist(b, config, pelvis, upper_body);
    if (config.start_knee_deg != 0.0) {
        bend_knees(robot, config.start_knee_deg * std::numbers::pi / 180.0);
    }
    if (config.start_x != 0.0) {
        robot.move_along_x(config.start_x); // (0.0 leaves every coordinate's bits as built)
    }
    return robot;
}

} // namespace strider::sim
