// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// biped14: the paper's second robot (§3.2, Fig. 3 right), 9 bodies and 14 DOFs driven
// by torques; the same human as humanoid26 (docs/models.md).

#include "sim/human_body.hpp"
#include "sim/robot.hpp"

namespace strider::sim {

// The 14 DOFs in register order, r1 … r14 of the evodyn layout: right hip pitch, roll,
// yaw, knee, ankle pitch, roll; the left leg likewise; waist pitch, roll.
inline constexpr std::size_t biped14_dofs = 14;

// Height, mass and foot inertia of the human it is built after (sim/human_body.hpp).
using Biped14Config = HumanBodyConfig;

class World;

// Builds the robot in its start pose (Fig. 7, left): upright, feet side by side on the
// ground (z = 0), facing +x, sagittal plane parallel to the x–z plane, every joint
// angle 0. No DOF has a motor: the torques of Robot::set_torque drive it.
Robot build_biped14(World& world, const Biped14Config& config = {});

} // namespace strider::sim
