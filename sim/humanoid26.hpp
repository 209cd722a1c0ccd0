// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// humanoid26: a small human (about 1.5 m, 45 kg) of 15 bodies and 26 DOFs, the
// paper's ODE model (§3.1.1, Fig. 3); bodies, joints and limits in docs/models.md.

#include "sim/human_body.hpp"
#include "sim/robot.hpp"

namespace strider::sim {

class World;

// Height, mass and foot inertia of the human it is built after (sim/human_body.hpp).
using Humanoid26Config = HumanBodyConfig;

// The 26 DOFs in register order, r1 … r26 of the ODE layout.
inline constexpr std::size_t humanoid26_dofs = 26;

// Builds the robot in its start pose: upright, standing on the ground (z = 0),
// facing +x, sagittal plane parallel to the x–z plane, every joint angle 0.
Robot build_humanoid26(World& world, const Humanoid26Config& config = {});

} // namespace strider::sim
