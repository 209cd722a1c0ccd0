// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Eq. 4 from joint feedback or applied torques and joint angle changes.

#include "sim/energy.hpp"

#include <cmath>

namespace strider::sim {

EnergyMeter::EnergyMeter(const Robot& robot, bool count_holding, TorqueSource source)
    : angles_(robot.dof_count()), count_holding_(count_holding), source_(source) {
    for (std::size_t d = 0; d < angles_.size(); ++d) {
        angles_[d] = robot.angle(d);
    }
}

double EnergyMeter::step(const Robot& robot) {
    double energy = 0.0;
    for (std::size_t d = 0; d < angles_.size(); ++d) {
        const double angle = robot.angle(d);
        // The torque is constant during the step (§3.1.3), so its work is |M|·|Δφ|.
        if (source_ == TorqueSource::applied) {
            energy += std::fabs(robot.torques[d]) * std::fabs(angle - angles_[d]);
        } else if (count_holding_ || robot.motors[d].velocity != 0.0) {
            energy += std::fabs(robot.motor_torque(d)) * std::fabs(angle - angles_[d]);
        }
        angles_[d] = angle;
    }
    total_ += energy;
    return energy;
}

} // namespace strider::sim
