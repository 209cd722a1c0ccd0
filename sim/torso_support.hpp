// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Shaping: a hand that holds the torso upright, as a torsional spring and damper
// between the torso's up axis and the vertical (turning about the vertical is left
// free), and a body-weight support, a constant upward force on the torso of a share of
// the robot's weight, as a harness over a treadmill gives. A controller can then learn
// to step before it can balance; off by default, and not in the paper.

#include "sim/robot.hpp"

namespace strider::sim {

struct TorsoSupport {
    double stiffness = 0.0;    // N·m per rad of tilt
    double damping = 0.0;      // N·m per rad/s of the torso's horizontal angular velocity
    double weight_share = 0.0; // the upward force on the torso, a share of M·g

    bool active() const { return stiffness > 0.0 || damping > 0.0 || weight_share > 0.0; }

    // Every part times `factor` (shaping annealed over a run: deme/support_schedule.hpp).
    TorsoSupport scaled(double factor) const {
        return {stiffness * factor, damping * factor, weight_share * factor};
    }
};

// Adds the support's torque to the torso for the next world step (ODE clears added
// torques after each step): stiffness · θ about the axis that turns the up axis back
// to the vertical, θ its angle from it, less damping · (ω_x, ω_y, 0); and the force
// weight_share · M · |g| upwards at the torso's centre of mass.
void apply_torso_support(const Robot& robot, const TorsoSupport& support, double gravity);

} // namespace strider::sim
