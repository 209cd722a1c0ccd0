// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// §3.2.2's loop between the biped and the register machine: Eqs. 6 and 7.

#include "control/evodyn_controller.hpp"

#include "control/evodyn_mirror.hpp"
#include "sim/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace strider::control {

double sinusoid_torque(double amplitude, double frequency, double phase, double t) {
    return amplitude * std::sin(frequency * t + phase);
}

double parameter_step(double z, double c, double r, double interval) {
    const double rate = std::isnan(r) ? 0.0 : c * std::tanh(r);
    return z + interval * rate;
}

const lgp::RegisterLayout& evodyn_layout_for(const EpisodeConfig& config) {
    return lgp::evodyn_layout_with(
        {config.sensors.tilt, config.sensors.clock_period_s.has_value()});
}

EvoDynController::EvoDynController(const lgp::DecodedProgram& program,
                                   const lgp::RegisterLayout& layout, std::span<const double> reals,
                                   double interval_s, double max_torque, Symmetry symmetry)
    : program_(program), layout_(layout), interval_s_(interval_s), max_torque_(max_torque),
      mirrored_(symmetry == Symmetry::mirrored),
      registers_(static_cast<std::size_t>(layout_.count), 0.0) {
    check_evodyn_reals(reals);
    // The layout's outputs are exactly the 42 rate registers, in parameter order.
    if (static_cast<std::size_t>(layout_.outputs.size()) != evodyn_reals::parameters ||
        static_cast<std::size_t>(layout_.io.size()) != evodyn_joints) {
        throw sim::SettingError("layout " + layout_.name + " does not have EvoDyn's registers");
    }
    std::copy_n(reals.begin(), evodyn_reals::parameters, parameters_.begin());
    std::copy_n(reals.begin() + evodyn_reals::parameters, evodyn_reals::parameters, rates_.begin());
    if (mirrored_) {
        mirror_left_leg_sinusoids(parameters_);
    }
}

void EvoDynController::update(sim::Robot& robot, std::span<const double> sensors, double t) {
    double* const r = registers_.data();
    // (1) inputs: joint angles in r1–r14, the sensors from r63 on (touch r63–r70).
    const std::span<const double> angles = robot.angles();
    std::copy_n(angles.begin(), evodyn_joints, r + (layout_.io.first - 1));
    std::copy_n(sensors.begin(), std::min<std::size_t>(sensors.size(), layout_.sensors.size()),
                r + (layout_.sensors.first - 1));
    lgp::load_registers(layout_, registers_); // constants; r15–r59 zeroed
    // (2) the program.
    lgp::run(program_, registers_);
    // (3) Eq. 6 with the parameters at t, held until the next update.
    using namespace evodyn_reals;
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        robot.set_torque(i,
                         sinusoid_torque(parameters_[amplitude + i], parameters_[frequency + i],
                                         parameters_[phase + i], t),
                         max_torque_);
    }
    // (4) Eq. 7 over the coming interval, from the output registers.
    const double* output = r + (layout_.outputs.first - 1);
    for (std::size_t p = 0; p < parameters_.size(); ++p) {
        parameters_[p] = parameter_step(parameters_[p], rates_[p], output[p], interval_s_);
    }
    if (mirrored_) {
        mirror_left_leg_sinusoids(parameters_);
    }
}

} // namespace strider::control
