// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT

#include "sim/torso_support.hpp"

#include <cmath>

namespace strider::sim {

void apply_torso_support(const Robot& robot, const TorsoSupport& support, double gravity) {
    const dBodyID torso = robot.body(Role::torso).id;
    // The up axis u is the third column of the rotation; u × ẑ = (u_y, −u_x, 0) turns
    // u towards ẑ, and its length is sin θ.
    const dReal* r = dBodyGetRotation(torso);
    const double ax = r[6];
    const double ay = -r[2];
    const double sin_tilt = std::hypot(ax, ay);
    const double tilt = std::atan2(sin_tilt, r[10]);
    const double spring = sin_tilt > 0.0 ? support.stiffness * tilt / sin_tilt : 0.0;
    const dReal* w = dBodyGetAngularVel(torso);
    dBodyAddTorque(torso, spring * ax - support.damping * w[0],
                   spring * ay - support.damping * w[1], 0.0);
    if (support.weight_share > 0.0) {
        dBodyAddForce(torso, 0.0, 0.0,
                      support.weight_share * robot.total_mass() * std::fabs(gravity));
    }
}

} // namespace strider::sim
