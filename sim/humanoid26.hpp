// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// humanoid26: a small human (about 1.5 m, 45 kg) of 15 bodies and 26 DOFs, the
// paper's ODE model (§3.1.1, Fig. 3); bodies, joints and limits in docs/models.md.

#include "sim/robot.hpp"

namespace strider::sim {

class World;

struct Humanoid26Config {
    double height = 1.5; // m, standing height; segment lengths scale with it (Winter)
    double mass = 45.0;  // kg; segment masses are Winter's fractions of it
    // Feet and toes get this many times the rotational inertia of their boxes (their
    // masses stay Winter's). At Winter's 0.5 kg and 0.13 kg they are the lightest links,
    // between the ground and the whole robot, which QuickStep(20) leaves rattling: with
    // their box inertia the standing robot falls within seconds, with ×20 no joint moves
    // by more than 1.5°. It plays the part of the reflected inertia of ankle and toe
    // actuators ("armature" in MuJoCo's terms).
    double foot_inertia_scale = 20.0;
};

// The 26 DOFs in register order, r1 … r26 of the ODE layout.
inline constexpr std::size_t humanoid26_dofs = 26;

// Builds the robot in its start pose: upright, standing on the ground (z = 0),
// facing +x, sagittal plane parallel to the x–z plane, every joint angle 0.
Robot build_humanoid26(World& world, const Humanoid26Config& config = {});

} // namespace strider::sim
