// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Eq. 4 from joint feedback or applied torques and joint angle changes.

#include "sim/energy.hpp"

#include <cmath>

namespace strider::sim {

EnergyMeter::EnergyMeter(const Robot& robot, bool count_holding, TorqueSource source,
                         bool signed_sum)
    : angles_(robot.dof_count()), count_holding_(count_holding), source_(source),
      signed_sum_(signed_sum) {
    for (std::size_t d = 0; d < angles_.size(); ++d) {
        angles_[d] = robot.angle(d);
    }
}

double EnergyMeter::step(const Robot& robot) {
    double energy = 0.0;
    for (std::size_t d = 0; d < angles_.size(); ++d) {
        const double angle = robot.angle(d);
        // The torque is constant during the step (§3.1.3), so its work is |M|·|Δφ|
        // (or |M|·Δφ, signed, as Eq. 4 is printed).
        const double turn = signed_sum_ ? angle - angles_[d] : std::fabs(angle - angles_[d]);
        if (source_ == TorqueSource::applied) {
            energy += std::fabs(robot.torques[d]) * turn;
        } else if (count_holding_ || robot.motors[d].velocity != 0.0) {
            energy += std::fabs(robot.motor_torque(d)) * turn;
        }
        angles_[d] = angle;
    }
    total_ += energy;
    return energy;
}

} // namespace strider::sim
