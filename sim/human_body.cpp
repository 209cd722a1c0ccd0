// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The parts humanoid26 and biped14 share: pelvis, legs, hip, knee, ankle and waist.

#include "sim/human_body.hpp"

namespace strider::sim {

using namespace human;

HumanLayout::HumanLayout(const HumanBodyConfig& config)
    : h(config.height), hip_y((0.5 * hip_width * h - thigh_radius * h) * config.stance_width_scale),
      torso_w(shoulder_width * h - 4.0 * upper_arm_radius * h),
      shoulder_y(0.5 * torso_w + upper_arm_radius * h),
      elbow_z((shoulder_height - upper_arm_length) * h), foot_h(ankle_height * h),
      foot_w(foot_width * h * config.foot_width_scale) {}

std::size_t add_pelvis(ModelBuilder& b, const HumanBodyConfig& config) {
    const double h = config.height;
    return b.box("pelvis", pelvis_mass * config.mass,
                 {pelvis_depth * h, hip_width * h, (waist_height - pelvis_bottom) * h},
                 {0.0, 0.0, 0.5 * (pelvis_bottom + waist_height) * h}, Role::pelvis);
}

LegBodies add_leg(ModelBuilder& b, const HumanBodyConfig& config, const std::string& side, double y,
                  Role foot_role, double foot_length, double foot_mass) {
    const double h = config.height;
    const double m = config.mass;
    const HumanLayout at(config);
    LegBodies leg;
    leg.thigh =
        b.capsule(side + "_thigh", thigh_mass * m, thigh_radius * h, (hip_height - knee_height) * h,
                  {0.0, y, 0.5 * (hip_height + knee_height) * h});
    leg.shank = b.capsule(side + "_shank", shank_mass * m, shank_radius * h,
                          (knee_height - ankle_height) * h,
                          {0.0, y, 0.5 * (knee_height + ankle_height) * h});
    leg.foot = b.box(side + "_foot", foot_mass, {foot_length, at.foot_w, at.foot_h},
                     {0.0, y, 0.5 * at.foot_h}, foot_role, true);
    return leg;
}

void add_leg_joints(ModelBuilder& b, const HumanBodyConfig& config, std::size_t pelvis,
                    const LegBodies& leg, const std::string& side, double y, bool right) {
    const double h = config.height;
    auto side_spec = [right](DofSpec d) { return right ? mirror(d) : d; };
    const std::string p = side + "_";
    b.ball(p + "hip", pelvis, leg.thigh, {0.0, y, hip_height * h}, y_axis, z_axis, p,
           {"hip_pitch", -120.0, 30.0}, side_spec({"hip_roll", -30.0, 45.0}),
           side_spec({"hip_yaw", -40.0, 45.0}));
    b.hinge(p + "knee", leg.thigh, leg.shank, {0.0, y, knee_height * h}, y_axis, p,
            {"knee_pitch", -5.0, 130.0});
    b.universal(p + "ankle", leg.shank, leg.foot, {0.0, y, ankle_height * h}, y_axis, x_axis, p,
                {"ankle_pitch", -20.0, 50.0}, side_spec({"ankle_roll", -35.0, 20.0}));
}

void add_waist(ModelBuilder& b, const HumanBodyConfig& config, std::size_t pelvis,
               std::size_t torso) {
    b.universal("waist", pelvis, torso, {0.0, 0.0, waist_height * config.height}, y_axis, x_axis,
                "", {"waist_pitch", -30.0, 60.0}, {"waist_roll", -30.0, 30.0});
}

} // namespace strider::sim
