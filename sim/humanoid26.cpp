// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The humanoid26 model: Winter's segment lengths and masses, 15 bodies, 26 DOFs.

#include "sim/humanoid26.hpp"

#include "sim/world.hpp"

#include <string>

namespace strider::sim {

namespace {

using namespace human;

// Our choices where Winter gives no figure (all fractions of H unless said otherwise).
constexpr double toe_mass_share = 0.2;    // of Winter's foot: the toe segment
constexpr double toe_length_share = 0.25; // of the foot length: toes ahead of the toe joint
constexpr double toe_height_share = 0.5;  // of the foot box height

} // namespace

Robot build_humanoid26(World& world, const Humanoid26Config& config) {
    const double h = config.height;
    const double m = config.mass;
    Robot robot;
    robot.model = "humanoid26";
    ModelBuilder b(world, robot, config.foot_inertia_scale);
    const HumanLayout at(h);

    // Feet: the foot box (heel to the toe joint) carries the ankle above its centre, so
    // that the foot centres (x_L, x_R of Eq. 5) start at x = 0 under the centre of mass.
    const double foot_l = (1.0 - toe_length_share) * foot_length * h;
    const double toe_l = toe_length_share * foot_length * h;
    const double toe_h = toe_height_share * at.foot_h;

    const std::size_t pelvis = add_pelvis(b, config);
    const std::size_t torso =
        b.box("torso", thorax_abdomen_mass * m,
              {torso_depth * h, at.torso_w, (shoulder_height - waist_height) * h},
              {0.0, 0.0, 0.5 * (waist_height + shoulder_height) * h}, Role::torso);
    const std::size_t head =
        b.capsule("head", head_neck_mass * m, head_radius * h, (1.0 - shoulder_height) * h,
                  {0.0, 0.0, 0.5 * (1.0 + shoulder_height) * h}, Role::head);

    struct Leg {
        LegBodies bodies;
        std::size_t toe;
    };
    auto build_leg = [&](const std::string& side, double y, Role foot_role) {
        Leg leg;
        leg.bodies = add_leg(b, config, side, y, foot_role, foot_l,
                             (1.0 - toe_mass_share) * whole_foot_mass * m);
        leg.toe =
            b.box(side + "_toe", toe_mass_share * whole_foot_mass * m, {toe_l, at.foot_w, toe_h},
                  {0.5 * (foot_l + toe_l), y, 0.5 * toe_h}, Role::other, true);
        return leg;
    };
    struct Arm {
        std::size_t upper, fore;
    };
    auto build_arm = [&](const std::string& side, double y) {
        Arm arm;
        arm.upper = b.capsule(side + "_upper_arm", upper_arm_mass * m, upper_arm_radius * h,
                              upper_arm_length * h,
                              {0.0, y, shoulder_height * h - 0.5 * upper_arm_length * h});
        arm.fore = b.capsule(side + "_forearm", forearm_hand_mass * m, forearm_radius * h,
                             forearm_hand_length * h,
                             {0.0, y, at.elbow_z - 0.5 * forearm_hand_length * h});
        return arm;
    };

    const Leg right_leg = build_leg("right", -at.hip_y, Role::right_foot);
    const Leg left_leg = build_leg("left", at.hip_y, Role::left_foot);
    const Arm right_arm = build_arm("right", -at.shoulder_y);
    const Arm left_arm = build_arm("left", at.shoulder_y);

    // Joints in register order: right leg, left leg, waist, neck, right arm, left arm.
    // Limits are written for the left side (roll and yaw mirrored on the right) and
    // follow human ranges, except where the Euler singularity (middle angle ±90°) needs
    // a margin: docs/models.md lists them all.
    auto leg_joints = [&](const std::string& side, const Leg& leg, double y, bool right) {
        add_leg_joints(b, config, pelvis, leg.bodies, side, y, right);
        b.hinge(side + "_toe", leg.bodies.foot, leg.toe, {0.5 * foot_l, y, 0.5 * toe_h}, y_axis,
                side + "_", {"toe_pitch", -60.0, 40.0});
    };
    auto arm_joints = [&](const std::string& side, const Arm& arm, double y, bool right) {
        auto side_spec = [right](DofSpec d) { return right ? mirror(d) : d; };
        const std::string p = side + "_";
        b.ball(p + "shoulder", torso, arm.upper, {0.0, y, shoulder_height * h}, y_axis, z_axis, p,
               {"shoulder_pitch", -160.0, 60.0}, side_spec({"shoulder_roll", -10.0, 70.0}),
               side_spec({"shoulder_yaw", -70.0, 80.0}));
        b.hinge(p + "elbow", arm.upper, arm.fore, {0.0, y, at.elbow_z}, y_axis, p,
                {"elbow_pitch", -145.0, 5.0});
    };

    leg_joints("right", right_leg, -at.hip_y, true);
    leg_joints("left", left_leg, at.hip_y, false);
    add_waist(b, config, pelvis, torso);
    b.universal("neck", torso, head, {0.0, 0.0, shoulder_height * h}, y_axis, z_axis, "",
                {"neck_pitch", -50.0, 60.0}, {"neck_yaw", -70.0, 70.0});
    arm_joints("right", right_arm, -at.shoulder_y, true);
    arm_joints("left", left_arm, at.shoulder_y, false);
    if (config.start_x != 0.0) {
        robot.move_along_x(config.start_x); // (0.0 leaves every coordinate's bits as built)
    }
    return robot;
}

} // namespace strider::sim
