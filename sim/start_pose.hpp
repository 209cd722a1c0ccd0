// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Start poses other than upright with straight knees (model.start_knee_deg).

#include "sim/robot.hpp"

namespace strider::sim {

// Bends both legs of a robot built upright (humanoid26 or biped14): each knee flexed by
// `knee_rad`, each hip and ankle pitched by −knee_rad/2 (hip flexion, ankle
// dorsiflexion), so that the pelvis and the upper body stay upright and the feet flat;
// then the whole robot is moved down and back until the feet are exactly where they
// were built (soles on the ground, centres at their x). Every joint keeps its zero at
// the upright pose, so these are the DOFs' angles in the new start pose. Throws
// SettingError when an angle lies outside its DOF's range (model.joint_range_scale).
void bend_knees(Robot& robot, double knee_rad);

} // namespace strider::sim
