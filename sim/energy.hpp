// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Energy used by the motors, Eqs. 3–4: per step and joint, the torque the motor
// applied times the angle it turned, E_tot = Σ_{j,t} |M_jt| · |φ_b,jt − φ_a,jt|.

#include "sim/robot.hpp"

#include <vector>

namespace strider::sim {

// Which torque M of Eq. 4 a DOF applies.
enum class TorqueSource {
    motor_feedback, // velocity motors (ODE mode): the torque ODE's joint feedback reports
    applied,        // torques applied directly (EvoDyn mode): Robot::torques, held per step
};

class EnergyMeter {
public:
    // Reads the start angles. With `count_holding` false, a DOF whose motor is
    // commanded to hold (velocity 0) adds nothing: what its angle does then is the
    // iterative solver's residual jitter, not work the motor performs. With applied
    // torques every DOF counts (`count_holding` is about motors and does not apply): a
    // torque that is held while the joint jitters still does that work.
    // With `signed_sum`, Eq. 4 as printed: |M|·(φ_b − φ_a), so that turning back undoes
    // the energy of turning forth and E_tot measures net drift rather than motion.
    explicit EnergyMeter(const Robot& robot, bool count_holding = false,
                         TorqueSource source = TorqueSource::motor_feedback,
                         bool signed_sum = false);

    // After each world step: adds this step's energy and returns it (J).
    double step(const Robot& robot);

    double total() const { return total_; }

private:
    std::vector<double> angles_;
    bool count_holding_;
    TorqueSource source_;
    bool signed_sum_;
    double total_ = 0.0;
};

} // namespace strider::sim
