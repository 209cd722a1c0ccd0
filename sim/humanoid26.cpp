// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The humanoid26 model: Winter's segment lengths and masses, 15 bodies, 26 DOFs.

#include "sim/humanoid26.hpp"

#include "sim/start_pose.hpp"
#include "sim/world.hpp"

#include <numbers>
#include <string>

namespace strider::sim {

namespace {

using namespace human;

// Our choices where Winter gives no figure (all fractions of H unless said otherwise).
constexpr double toe_mass_share = 0.2;    // of Winter's foot: the toe segment
constexpr double toe_length_share = 0.25; // of the foot length: toes ahead of the toe joint
constexpr double toe_height_share = 0.5;  // of the foot box height

// What every part of the model is sized from: the builder, the config and the layout
// of Winter's fractions at height H.
struct Parts {
    ModelBuilder& b;
    const Humanoid26Config& config;
    const HumanLayout& at;
    double h;      // H, m
    double m;      // M, kg
    double foot_l; // the foot box, heel to the toe joint, m
    double toe_l;  // the toes ahead of the toe joint, m
    double toe_h;  // the toe box's height, m
};

struct Leg {
    LegBodies bodies;
    std::size_t toe;
};

struct Arm {
    std::size_t upper, fore;
};

// A leg's thigh, shank and foot (add_leg), then its toe box ahead of the foot.
Leg build_leg(const Parts& p, const std::string& side, double y, Role foot_role) {
    Leg leg;
    leg.bodies = add_leg(p.b, p.config, side, y, foot_role, p.foot_l,
                         (1.0 - toe_mass_share) * whole_foot_mass * p.m);
    leg.toe = p.b.box(side + "_toe", toe_mass_share * whole_foot_mass * p.m,
                      {p.toe_l, p.at.foot_w, p.toe_h},
                      {0.5 * (p.foot_l + p.toe_l), y, 0.5 * p.toe_h}, Role::other, true);
    return leg;
}

Arm build_arm(const Parts& p, const std::string& side, double y) {
    Arm arm;
    arm.upper = p.b.capsule(side + "_upper_arm", upper_arm_mass * p.m, upper_arm_radius * p.h,
                            upper_arm_length * p.h,
                            {0.0, y, shoulder_height * p.h - 0.5 * upper_arm_length * p.h});
    arm.fore = p.b.capsule(side + "_forearm", forearm_hand_mass * p.m, forearm_radius * p.h,
                           forearm_hand_length * p.h,
                           {0.0, y, p.at.elbow_z - 0.5 * forearm_hand_length * p.h});
    return arm;
}

// Limits are written for the left side (roll and yaw mirrored on the right) and follow
// human ranges, except where the Euler singularity (middle angle ±90°) needs a margin:
// docs/models.md lists them all.
void join_leg(const Parts& p, std::size_t pelvis, const std::string& side, const Leg& leg, double y,
              bool right) {
    add_leg_joints(p.b, p.config, pelvis, leg.bodies, side, y, right);
    p.b.hinge(side + "_toe", leg.bodies.foot, leg.toe, {0.5 * p.foot_l, y, 0.5 * p.toe_h}, y_axis,
              side + "_", {"toe_pitch", -60.0, 40.0});
}

void join_arm(const Parts& p, std::size_t torso, const std::string& side, const Arm& arm, double y,
              bool right) {
    auto side_spec = [right](DofSpec d) { return right ? mirror(d) : d; };
    const std::string n = side + "_";
    p.b.ball(n + "shoulder", torso, arm.upper, {0.0, y, shoulder_height * p.h}, y_axis, z_axis, n,
             {"shoulder_pitch", -160.0, 60.0}, side_spec({"shoulder_roll", -10.0, 70.0}),
             side_spec({"shoulder_yaw", -70.0, 80.0}));
    p.b.hinge(n + "elbow", arm.upper, arm.fore, {0.0, y, p.at.elbow_z}, y_axis, n,
              {"elbow_pitch", -145.0, 5.0});
}

} // namespace

Robot build_humanoid26(World& world, const Humanoid26Config& config) {
    const double h = config.height;
    const double m = config.mass;
    Robot robot;
    robot.model = "humanoid26";
    ModelBuilder b(world, robot, config.foot_inertia_scale, config.joint_range_scale);
    const HumanLayout at(config);
    // Feet: the foot box (heel to the toe joint) carries the ankle above its centre, so
    // that the foot centres (x_L, x_R of Eq. 5) start at x = 0 under the centre of mass.
    const Parts p{b,
                  config,
                  at,
                  h,
                  m,
                  (1.0 - toe_length_share) * foot_length * h,
                  toe_length_share * foot_length * h,
                  toe_height_share * at.foot_h};

    const std::size_t pelvis = add_pelvis(b, config);
    const std::size_t torso =
        b.box("torso", thorax_abdomen_mass * m,
              {torso_depth * h, at.torso_w, (shoulder_height - waist_height) * h},
              {0.0, 0.0, 0.5 * (waist_height + shoulder_height) * h}, Role::torso);
    const std::size_t head =
        b.capsule("head", head_neck_mass * m, head_radius * h, (1.0 - shoulder_height) * h,
                  {0.0, 0.0, 0.5 * (1.0 + shoulder_height) * h}, Role::head);
    const Leg right_leg = build_leg(p, "right", -at.hip_y, Role::right_foot);
    const Leg left_leg = build_leg(p, "left", at.hip_y, Role::left_foot);
    const Arm right_arm = build_arm(p, "right", -at.shoulder_y);
    const Arm left_arm = build_arm(p, "left", at.shoulder_y);

    // Joints in register order: right leg, left leg, waist, neck, right arm, left arm.
    join_leg(p, pelvis, "right", right_leg, -at.hip_y, true);
    join_leg(p, pelvis, "left", left_leg, at.hip_y, false);
    add_waist(b, config, pelvis, torso);
    b.universal("neck", torso, head, {0.0, 0.0, shoulder_height * h}, y_axis, z_axis, "",
                {"neck_pitch", -50.0, 60.0}, {"neck_yaw", -70.0, 70.0});
    join_arm(p, torso, "right", right_arm, -at.shoulder_y, true);
    join_arm(p, torso, "left", left_arm, at.shoulder_y, false);
    if (config.start_knee_deg != 0.0) {
        bend_knees(robot, config.start_knee_deg * std::numbers::pi / 180.0);
    }
    if (config.start_x != 0.0) {
        robot.move_along_x(config.start_x); // (0.0 leaves every coordinate's bits as built)
    }
    return robot;
}

} // namespace strider::sim
