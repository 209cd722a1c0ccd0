// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fig. 4's loop between the robot and the register machine.

#include "control/ode_controller.hpp"

#include "control/motor_signal.hpp"
#include "sim/errors.hpp"

#include <algorithm>
#include <string>

namespace strider::control {

const lgp::RegisterLayout& ode_layout_for(const EpisodeConfig& config) {
    return lgp::ode_layout_with(
        {config.sensors.touch, config.sensors.tilt, config.sensors.clock_period_s.has_value()});
}

OdeController::OdeController(const lgp::DecodedProgram& program, const lgp::RegisterLayout& layout,
                             const EpisodeConfig& config, std::size_t dofs)
    : program_(program), layout_(layout), config_(config.control),
      registers_(static_cast<std::size_t>(layout_.count), 0.0), signals_(dofs, 0),
      angles_(dofs, 0.0) {
    if (dofs != static_cast<std::size_t>(layout_.io.size())) {
        throw sim::SettingError("model: the ode layout drives " +
                                std::to_string(layout_.io.size()) +
                                " DOFs (r1–r26), the model has " + std::to_string(dofs));
    }
    if (config_.symmetry == Symmetry::mirrored) {
        SagittalMirror mirror(config.sensors);
        const std::size_t channels = mirror.sensor_channels();
        mirrored_.emplace(MirroredRun{std::move(mirror), registers_, angles_,
                                      std::vector<double>(channels, 0.0), signals_, signals_});
    }
}

void OdeController::update(sim::Robot& robot, std::span<const double> sensors) {
    for (std::size_t d = 0; d < angles_.size(); ++d) {
        angles_[d] = robot.angle(d);
    }
    compute(angles_, sensors);
    // (4) to the motors.
    drive_motors(robot, signals_, config_);
}

std::span<const std::int8_t> OdeController::compute(std::span<const double> angles,
                                                    std::span<const double> sensors) {
    run_program(angles, sensors, registers_, signals_);
    if (!mirrored_) {
        return signals_;
    }
    MirroredRun& m = *mirrored_;
    m.mirror.angles(angles, m.angles);
    m.mirror.sensors(sensors, m.sensors);
    run_program(m.angles, m.sensors, m.registers, m.signals);
    m.mirror.signals(m.signals, m.reflected);
    for (std::size_t d = 0; d < signals_.size(); ++d) {
        switch (m.mirror.side(d)) {
        case BodySide::left:
            break;
        case BodySide::right:
            signals_[d] = m.reflected[d];
            break;
        case BodySide::centre: {
            const int vote = signals_[d] + m.reflected[d];
            signals_[d] = static_cast<std::int8_t>((vote > 0) - (vote < 0));
            break;
        }
        }
    }
    return signals_;
}

void OdeController::run_program(std::span<const double> angles, std::span<const double> sensors,
                                std::vector<double>& registers,
                                std::span<std::int8_t> signals) const {
    double* const r = registers.data();
    // (1) inputs: joint angles in the I/O registers, filtered sensors after the constants.
    for (std::size_t d = 0; d < signals.size(); ++d) {
        r[layout_.io.first - 1 + static_cast<int>(d)] = angles[d];
    }
    const std::size_t sensor_count =
        std::min(sensors.size(), static_cast<std::size_t>(layout_.sensors.size()));
    std::copy_n(sensors.begin(), sensor_count, r + (layout_.sensors.first - 1));
    lgp::load_registers(layout_, registers);
    // (2) the program.
    lgp::run(program_, registers);
    // (3) motor signal generation from the output (calculation) registers into I/O.
    for (std::size_t d = 0; d < signals.size(); ++d) {
        const double x = r[layout_.outputs.first - 1 + static_cast<int>(d)];
        signals[d] = motor_signal(x, config_.kappa, config_.motor_signal);
        r[layout_.io.first - 1 + static_cast<int>(d)] = signals[d];
    }
}

void drive_motors(sim::Robot& robot, std::span<const std::int8_t> signals,
                  const ControlConfig& config) {
    const double speed = config.motor_direction == MotorDirection::restoring ? -config.motor_speed
                                                                             : config.motor_speed;
    const double hold = config.hold_torque.value_or(config.max_torque);
    for (std::size_t d = 0; d < signals.size(); ++d) {
        robot.set_motor(d, signals[d] * speed, signals[d] == 0 ? hold : config.max_torque);
    }
}

} // namespace strider::control
