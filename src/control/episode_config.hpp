// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Everything that defines one ODE-mode episode (§3.1), with the paper's values
// (Table 2) as defaults. Config files set these under the keys named in comments.

#include "sim/fitness.hpp"
#include "sim/humanoid26.hpp"
#include "sim/world_config.hpp"

#include <optional>
#include <string>

namespace strider::control {

// The modified signum of Eq. 1 that turns r27–r52 into motor signals in r1–r26.
enum class MotorSignal {
    dead_band, // −1 if x < −κ, +1 if x > κ, 0 otherwise (default: the sensible reading)
    literal,   // as printed: −1 if x < κ, +1 if x > κ, 0 only when x == κ
};

struct SensorConfig {
    int moving_average = 10; // sensors.moving_average: window of the sensor filter, steps
    bool touch = false;      // sensors.touch: 4 touch sensors per foot (§5 extension)
    bool tilt = false;       // sensors.tilt: tilt of torso and head from the vertical (§5)
};

struct ControlConfig {
    int interval_steps = 8;           // control.interval_steps: K, steps between updates
    std::optional<double> interval_s; // control.interval_s: K given in seconds instead
    double kappa = 0.12;              // control.kappa: κ, MSG threshold
    MotorSignal motor_signal = MotorSignal::dead_band; // control.motor_signal
    double motor_speed = 1.0;                          // control.motor_speed: rad/s of a signal ±1
    double max_torque = 10.0;                          // control.max_torque: τ_max, N·m
};

struct TerminationConfig {
    double duration_s = 36.0;     // termination.duration_s: T
    bool energy_limit = true;     // termination.energy_limit
    double energy_budget = 256.0; // termination.energy_budget: E_i, J
    // termination.energy_of_holding_motors: Eq. 4 also for motors holding still
    // (signal 0). Off: their joints only jitter with QuickStep's residual, which is
    // solver noise, not work (standing 36 s would otherwise "use" about 130 J).
    bool energy_of_holding_motors = false;
    bool early_stop = true;           // termination.early_stop: Eq. 2
    double early_stop_fc = 20.0;      // termination.early_stop_fc: F_c
    int early_stop_ic = 1000;         // termination.early_stop_ic: i_c, steps
    double fall_pelvis_height = 0.5;  // termination.fall_pelvis_height: m (standing: about 0.8)
    double fall_head_height = 0.8;    // termination.fall_head_height: m (standing: about 1.4)
    bool fall_on_body_contact = true; // termination.fall_on_body_contact: a body other than
                                      // the feet touching the ground is a fall
    double speed_cap = 50.0;          // termination.speed_cap: m/s and rad/s; above is a blow-up
};

struct EpisodeConfig {
    sim::WorldConfig world;           // world.*
    std::string model = "humanoid26"; // model.name
    sim::Humanoid26Config humanoid;   // model.height, model.mass
    SensorConfig sensors;
    ControlConfig control;
    TerminationConfig termination;
    sim::FitnessFunction fitness = sim::FitnessFunction::eq5; // fitness.function: "eq5"|"eq8"
};

} // namespace strider::control
