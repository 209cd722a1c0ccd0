// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The human both models are built after (about 1.5 m, 45 kg): Winter's proportions,
// and the parts humanoid26 and biped14 share: pelvis, thighs, shanks, feet, the hip,
// knee, ankle and waist joints with their limits (docs/models.md).

#include "sim/model_builder.hpp"

#include <string>

namespace strider::sim {

struct HumanBodyConfig {
    double height = 1.5; // m, standing height; segment lengths scale with it (Winter)
    double mass = 45.0;  // kg; segment masses are Winter's fractions of it
    // Feet and toes get this many times the rotational inertia of their boxes (their
    // masses stay Winter's). At Winter's 0.5 kg and 0.13 kg they are the lightest links,
    // between the ground and the whole robot, which QuickStep(20) leaves rattling: with
    // their box inertia the standing robot falls within seconds, with ×20 no joint moves
    // by more than 1.5°. It plays the part of the reflected inertia of ankle and toe
    // actuators ("armature" in MuJoCo's terms).
    double foot_inertia_scale = 20.0;
    // Every DOF's range (docs/models.md) times this, about the start angle 0: 1 is the
    // human ranges of motion, less the narrower ranges of a geared or servo robot's
    // joints. The paper gives no ranges for either robot.
    double joint_range_scale = 1.0;
    // The legs' lateral distance from the middle (hips, knees, ankles and feet at ±y)
    // times this: 1 is Winter's hip width less a thigh radius (±0.083 m at H = 1.5 m),
    // less a narrower stance. The pelvis keeps its width; legs do not collide with each
    // other (only with the ground). The paper gives neither robot's stance.
    double stance_width_scale = 1.0;
    // The feet's width (and the toes') times this: 1 is Winter's foot width (0.055 H,
    // 0.0825 m at H = 1.5 m). Wider feet put the sole nearer the middle, so that less
    // of a sideways shift of the weight is needed before one foot can carry it alone;
    // at 2 the feet's inner edges meet at the middle (the feet do not collide with each
    // other). The paper gives neither robot's foot.
    double foot_width_scale = 1.0;
    // Where the model stands along x: its feet's centres (x_L, x_R of Eqs. 5 and 8) start
    // at x = start_x, m. The ground is an endless plane, so the physics is the same
    // anywhere; what changes is Eq. 5, which sums the feet's x as printed, and with it
    // what standing still earns (2·start_x per step) against Eq. 2's bound
    // (docs/episode.md, "Readings of the paper").
    double start_x = 0.0;
    // The start pose's knee flexion, degrees: 0 is upright with straight knees (Fig. 7,
    // left, as docs/models.md reads it); above 0 the knees are bent by this much and the
    // hips and ankles pitched by half of it, feet flat and upper body upright
    // (sim/start_pose.hpp). The paper shows its start pose only in a figure.
    double start_knee_deg = 0.0;
};

namespace human {

// Winter, Biomechanics and Motor Control of Human Movement (4th ed.), Fig. 4.1:
// heights and widths as fractions of the standing height H.
inline constexpr double ankle_height = 0.039, knee_height = 0.285, hip_height = 0.530;
inline constexpr double shoulder_height = 0.818, upper_arm_length = 0.186;
inline constexpr double forearm_hand_length = 0.146 + 0.108; // forearm + hand
inline constexpr double foot_length = 0.152, foot_width = 0.055;
inline constexpr double hip_width = 0.191, shoulder_width = 0.259;

// Winter, Table 4.1: segment masses as fractions of the body mass M ("leg" is the shank).
inline constexpr double pelvis_mass = 0.142, thorax_abdomen_mass = 0.355, head_neck_mass = 0.081;
inline constexpr double thigh_mass = 0.100, shank_mass = 0.0465, whole_foot_mass = 0.0145;
inline constexpr double upper_arm_mass = 0.028, forearm_hand_mass = 0.022;

// Our choices where Winter gives no figure (fractions of H). The waist is the L4/L5
// joint between pelvis and torso; the radii are those of the capsules.
inline constexpr double waist_height = 0.600, pelvis_bottom = 0.490;
inline constexpr double pelvis_depth = 0.100, torso_depth = 0.120;
inline constexpr double head_radius = 0.050, thigh_radius = 0.040, shank_radius = 0.030;
inline constexpr double upper_arm_radius = 0.025, forearm_radius = 0.020;

} // namespace human

// Where the shared parts go, in metres, for a body of height h.
struct HumanLayout {
    // HumanBodyConfig's stance_width_scale applies to hip_y, foot_width_scale to foot_w.
    explicit HumanLayout(const HumanBodyConfig& config);
    double h;
    double hip_y;      // ± y of the hip joints and legs: (hip width / 2 − thigh radius) × scale
    double torso_w;    // torso width: shoulder width less two arm diameters
    double shoulder_y; // ± y of the shoulder joints and arms
    double elbow_z;    // elbow joint height
    double foot_h;     // foot box height: the ankle's height
    double foot_w;     // foot box width
};

// The pelvis: a box from pelvis_bottom to the waist, Winter's pelvis mass.
std::size_t add_pelvis(ModelBuilder& b, const HumanBodyConfig& config);

struct LegBodies {
    std::size_t thigh, shank, foot;
};
// Thigh and shank capsules from hip to ankle at lateral position y, then a foot box of
// `foot_length` (m) and `foot_mass` (kg) standing on the ground, centred under the ankle.
LegBodies add_leg(ModelBuilder& b, const HumanBodyConfig& config, const std::string& side, double y,
                  Role foot_role, double foot_length, double foot_mass);

// The hip (ball_euler), knee (hinge) and ankle (universal) of one leg, DOFs in that
// order; limits are written for the left side and mirrored when `right`.
void add_leg_joints(ModelBuilder& b, const HumanBodyConfig& config, std::size_t pelvis,
                    const LegBodies& leg, const std::string& side, double y, bool right);

// The waist (universal: pitch, then roll) between the pelvis and the body above it.
void add_waist(ModelBuilder& b, const HumanBodyConfig& config, std::size_t pelvis,
               std::size_t torso);

} // namespace strider::sim
