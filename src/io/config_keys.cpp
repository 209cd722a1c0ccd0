// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The table of configuration keys; a new setting is one more row here.

#include "io/config_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <numbers>
#include <optional>
#include <system_error>
#include <type_traits>
#include <utility>

namespace strider::io {
namespace {

struct Interval {
    double min;
    double max;
    bool min_open;
    bool max_open;
};
constexpr Interval closed(double min, double max) {
    return {min, max, false, false};
}
constexpr Interval left_open(double min, double max) {
    return {min, max, true, false};
}

// Each builder takes `access`, a generic lambda `[](auto& c) -> auto& { return c.field; }`,
// so that one expression serves both get (const Config&) and set (Config&).

template <class Access>
ConfigKey number(std::string name, Interval range, std::string doc, Access access) {
    ConfigKey key{.name = std::move(name),
                  .type = KeyType::number,
                  .num_min = range.min,
                  .num_max = range.max,
                  .num_min_open = range.min_open,
                  .num_max_open = range.max_open,
                  .doc = std::move(doc)};
    key.get = [access](const Config& c) {
        return ConfigValue{std::in_place_type<double>, access(c)};
    };
    key.set = [access](Config& c, const ConfigValue& v) { access(c) = std::get<double>(v); };
    return key;
}

// A std::optional<double> field; "none" resets it.
template <class Access>
ConfigKey optional_number(std::string name, Interval range, std::string doc, Access access) {
    ConfigKey key{.name = std::move(name),
                  .type = KeyType::number,
                  .optional = true,
                  .num_min = range.min,
                  .num_max = range.max,
                  .num_min_open = range.min_open,
                  .num_max_open = range.max_open,
                  .doc = std::move(doc)};
    key.get = [access](const Config& c) {
        const std::optional<double>& field = access(c);
        return field ? ConfigValue{std::in_place_type<double>, *field} : ConfigValue{};
    };
    key.set = [access](Config& c, const ConfigValue& v) {
        if (const double* x = std::get_if<double>(&v)) {
            access(c) = *x;
        } else {
            access(c).reset();
        }
    };
    return key;
}

// Any integral field; [min, max] must fit its type.
template <class Access>
ConfigKey integer(std::string name, std::int64_t min, std::int64_t max, std::string doc,
                  Access access) {
    ConfigKey key{.name = std::move(name),
                  .type = KeyType::integer,
                  .int_min = min,
                  .int_max = max,
                  .doc = std::move(doc)};
    key.get = [access](const Config& c) {
        return ConfigValue{std::in_place_type<std::int64_t>, static_cast<std::int64_t>(access(c))};
    };
    key.set = [access](Config& c, const ConfigValue& v) {
        using Field = std::remove_cvref_t<decltype(access(c))>;
        access(c) = static_cast<Field>(std::get<std::int64_t>(v));
    };
    return key;
}

template <class Access>
ConfigKey boolean(std::string name, std::string doc, Access access) {
    ConfigKey key{.name = std::move(name), .type = KeyType::boolean, .doc = std::move(doc)};
    key.get = [access](const Config& c) {
        return ConfigValue{std::in_place_type<bool>, access(c)};
    };
    key.set = [access](Config& c, const ConfigValue& v) { access(c) = std::get<bool>(v); };
    return key;
}

// A field of type T (an enum, or a string) named by one of `names` in the file.
template <class T, class Access>
ConfigKey choice(std::string name, std::vector<std::pair<std::string, T>> names, std::string doc,
                 Access access) {
    ConfigKey key{.name = std::move(name), .type = KeyType::choice, .doc = std::move(doc)};
    for (const auto& entry : names) {
        key.choices.push_back(entry.first);
    }
    key.get = [access, names](const Config& c) {
        for (const auto& [text, value] : names) {
            if (access(c) == value) {
                return ConfigValue{text};
            }
        }
        // A value outside the table: written so that reading it back fails loudly.
        return ConfigValue{std::string("(invalid)")};
    };
    key.set = [access, names](Config& c, const ConfigValue& v) {
        for (const auto& [text, value] : names) {
            if (text == std::get<std::string>(v)) {
                access(c) = value;
            }
        }
    };
    return key;
}

// A string field taking any non-empty value, such as a path.
template <class Access>
ConfigKey text(std::string name, std::string doc, Access access) {
    ConfigKey key{.name = std::move(name), .type = KeyType::text, .doc = std::move(doc)};
    key.get = [access](const Config& c) { return ConfigValue{access(c)}; };
    key.set = [access](Config& c, const ConfigValue& v) { access(c) = std::get<std::string>(v); };
    return key;
}

// `key` whose set also runs `then`, for a key that overrides another.
template <class Then>
ConfigKey and_then(ConfigKey key, Then then) {
    key.set = [set = std::move(key.set), then](Config& c, const ConfigValue& v) {
        set(c, v);
        then(c);
    };
    return key;
}

std::vector<ConfigKey> make_keys() {
    using control::EnergyMeasure;
    using control::MotorDirection;
    using control::MotorSignal;
    using control::Symmetry;
    using sim::FitnessFunction;
    using sim::Stepper;
    std::vector<ConfigKey> keys;

    // [world]: the ODE world (sim::WorldConfig).
    keys.push_back(choice<Stepper>(
        "world.stepper", {{"quick", Stepper::quick}, {"world", Stepper::world}},
        "ODE stepper: \"quick\" (dWorldQuickStep, iterative) or \"world\" (dWorldStep, direct)",
        [](auto& c) -> auto& { return c.episode.world.stepper; }));
    keys.push_back(integer(
        "world.quick_iterations", 1, 1000, "iterations of dWorldQuickStep",
        [](auto& c) -> auto& { return c.episode.world.quick_iterations; }));
    keys.push_back(number(
        "world.dt", closed(sim::min_dt, 0.1),
        "dt, time step length, s (Table 2: 0.009; EvoDyn mode, §3.2.2: 0.002)",
        [](auto& c) -> auto& { return c.episode.world.dt; }));
    keys.push_back(number(
        "world.gravity", closed(-100.0, 100.0), "gravity along z, m/s² (negative pulls down)",
        [](auto& c) -> auto& { return c.episode.world.gravity; }));
    keys.push_back(number(
        "world.erp", closed(0.0, 1.0), "global ERP of the joints",
        [](auto& c) -> auto& { return c.episode.world.erp; }));
    keys.push_back(number(
        "world.cfm", closed(0.0, 1.0), "global CFM of the joints",
        [](auto& c) -> auto& { return c.episode.world.cfm; }));
    keys.push_back(integer(
        "world.random_seed", 0, 4294967295,
        "seed for dRandSetSeed before each episode (QuickStep shuffles its rows); 32 bits",
        [](auto& c) -> auto& { return c.episode.world.random_seed; }));
    keys.push_back(number(
        "world.motor_erp", closed(0.0, 1.0),
        "share of a motor's lag behind its commanded angle corrected per step (QuickStep creep)",
        [](auto& c) -> auto& { return c.episode.world.motor_erp; }));
    keys.push_back(number(
        "world.motor_slack", closed(0.0, 1.0),
        "rad, how far a motor's commanded angle may run ahead of an overpowered joint",
        [](auto& c) -> auto& { return c.episode.world.motor_slack; }));

    // [world.contact]: robot–ground contacts (sim::ContactConfig).
    keys.push_back(number(
        "world.contact.friction", closed(0.0, 100.0),
        "Coulomb friction coefficient μ of robot–ground contacts",
        [](auto& c) -> auto& { return c.episode.world.contact.friction; }));
    keys.push_back(optional_number(
        "world.contact.spring_kp", left_open(0.0, 1e12),
        "contact spring kp, N/m; with damper_kd it sets the contact ERP/CFM for dt (both "
        "\"none\": use erp/cfm below)",
        [](auto& c) -> auto& { return c.episode.world.contact.spring_kp; }));
    keys.push_back(optional_number(
        "world.contact.damper_kd", closed(0.0, 1e9),
        "contact damper kd, N·s/m; given with spring_kp, or both \"none\"",
        [](auto& c) -> auto& { return c.episode.world.contact.damper_kd; }));
    keys.push_back(number(
        "world.contact.erp", closed(0.0, 1.0),
        "contact ERP, used when spring_kp and damper_kd are \"none\"",
        [](auto& c) -> auto& { return c.episode.world.contact.erp; }));
    keys.push_back(number(
        "world.contact.cfm", closed(0.0, 1.0),
        "contact CFM, used when spring_kp and damper_kd are \"none\"",
        [](auto& c) -> auto& { return c.episode.world.contact.cfm; }));
    keys.push_back(integer(
        "world.contact.max_points", 1, 64, "contact points per body–ground pair",
        [](auto& c) -> auto& { return c.episode.world.contact.max_points; }));
    keys.push_back(number(
        "world.contact.surface_layer", closed(0.0, 0.1),
        "m, depth a contact may sink in before it is corrected (keeps resting feet steady)",
        [](auto& c) -> auto& { return c.episode.world.contact.surface_layer; }));

    // [model]: the robot.
    keys.push_back(choice<sim::Model>(
        "model.name", {{"humanoid26", sim::Model::humanoid26}, {"biped14", sim::Model::biped14}},
        "robot model (docs/models.md): \"humanoid26\", 26 DOFs (§3.1.1, ODE mode); "
        "\"biped14\", 14 DOFs (§3.2.1, EvoDyn mode)",
        [](auto& c) -> auto& { return c.episode.model; }));
    keys.push_back(number(
        "model.height", closed(0.5, 2.5),
        "standing height, m; segment lengths scale with it (Winter)",
        [](auto& c) -> auto& { return c.episode.humanoid.height; }));
    keys.push_back(number(
        "model.mass", closed(5.0, 500.0),
        "total mass, kg; segment masses are Winter's fractions of it",
        [](auto& c) -> auto& { return c.episode.humanoid.mass; }));
    keys.push_back(number(
        "model.foot_inertia_scale", closed(1.0, 1000.0),
        "rotational inertia of feet and toes as a multiple of their boxes' (steadies stance)",
        [](auto& c) -> auto& { return c.episode.humanoid.foot_inertia_scale; }));
    keys.push_back(number(
        "model.joint_range_scale", left_open(0.0, 1.0),
        "every joint's range of motion (docs/models.md) times this, about the start pose's "
        "angle 0: 1 the human ranges, less a geared robot's narrower ones",
        [](auto& c) -> auto& { return c.episode.humanoid.joint_range_scale; }));
    keys.push_back(number(
        "model.stance_width_scale", left_open(0.0, 2.0),
        "the legs' distance from the middle (hips to feet, ±0.083 m at H = 1.5 m) times this; "
        "below 1 a narrower stance, with less for the weight to shift before a foot lifts",
        [](auto& c) -> auto& { return c.episode.humanoid.stance_width_scale; }));
    keys.push_back(number(
        "model.foot_width_scale", left_open(0.0, 2.0),
        "the feet's width (and the toes') times this: 1 is Winter's (0.055 H); wider soles "
        "reach nearer the middle, so a foot can carry the weight after a smaller sideways "
        "shift (at 2 the inner edges meet)",
        [](auto& c) -> auto& { return c.episode.humanoid.foot_width_scale; }));
    keys.push_back(number(
        "model.start_x", closed(-100.0, 100.0),
        "m, where the feet's centres start along x; Eq. 5 sums the feet's x, so standing "
        "still earns 2·start_x per step (docs/episode.md, Readings of the paper)",
        [](auto& c) -> auto& { return c.episode.humanoid.start_x; }));
    keys.push_back(number(
        "model.start_knee_deg", closed(0.0, 90.0),
        "the start pose's knee flexion, degrees: 0 upright with straight knees; above 0 the knees "
        "bent by this much, hips and ankles pitched by half of it (feet flat, upper body "
        "upright); each angle must lie within its DOF's range (model.joint_range_scale)",
        [](auto& c) -> auto& { return c.episode.humanoid.start_knee_deg; }));

    // [evodyn]: EvoDyn mode's torques and termination criteria (§3.2.2–3.2.3).
    keys.push_back(number(
        "evodyn.max_torque", left_open(0.0, 10000.0),
        "EvoDyn mode: each torque r_i(t) = A_i sin(k_i t + δ_i) of Eq. 6 is clamped to ±this, N·m",
        [](auto& c) -> auto& { return c.episode.evodyn.max_torque; }));
    keys.push_back(number(
        "evodyn.joint_friction", closed(0.0, 10000.0),
        "EvoDyn mode: each joint resists being turned with up to this torque, N·m, as a "
        "geared joint's friction (0: free joints)",
        [](auto& c) -> auto& { return c.episode.evodyn.joint_friction; }));
    keys.push_back(optional_number(
        "evodyn.roll_friction", closed(0.0, 10000.0),
        "EvoDyn mode: the friction of the roll joints (hips, ankles, waist), N·m, in place of "
        "evodyn.joint_friction (\"none\": joint_friction)",
        [](auto& c) -> auto& { return c.episode.evodyn.roll_friction; }));
    keys.push_back(optional_number(
        "evodyn.joint_return_s", left_open(0.0, 1000.0),
        "EvoDyn mode: the joints' friction motors drive each DOF back toward its start angle "
        "at (θ₀ − θ)/this rad/s, s (\"none\": held where they are; needs evodyn.joint_friction)",
        [](auto& c) -> auto& { return c.episode.evodyn.joint_return_s; }));
    keys.push_back(number(
        "evodyn.amplitude_share", left_open(0.0, 1.0),
        "EvoDyn mode: the amplitudes A_i of Eq. 6 are drawn and mutated within ±this × "
        "evodyn.max_torque",
        [](auto& c) -> auto& { return c.episode.evodyn.amplitude_share; }));
    keys.push_back(number(
        "evodyn.rate_crossing_s", closed(0.01, 10000.0),
        "EvoDyn mode: the rate constants c of Eq. 7 are drawn and mutated within [0, width / "
        "this], so a parameter at its fastest crosses its initial range in this time, s",
        [](auto& c) -> auto& { return c.episode.evodyn.rate_crossing_s; }));
    keys.push_back(number(
        "evodyn.fall_com_height", closed(0.0, 10.0),
        "EvoDyn mode: a fall when the centre of mass is lower than this, m (standing: 0.844)",
        [](auto& c) -> auto& { return c.episode.evodyn.limits.fall_com_height; }));
    keys.push_back(boolean(
        "evodyn.upper_body_below_waist",
        "EvoDyn mode: stop when the upper body's centre of mass is below the waist's (§3.2.3)",
        [](auto& c) -> auto& { return c.episode.evodyn.limits.upper_body_below_waist; }));
    keys.push_back(optional_number(
        "evodyn.max_lateral_deviation", left_open(0.0, 100.0),
        "EvoDyn mode: stop when the centre of mass is farther than this from its start in y, m "
        "(\"none\": no limit)",
        [](auto& c) -> auto& { return c.episode.evodyn.limits.max_lateral_deviation; }));
    keys.push_back(optional_number(
        "evodyn.max_first_step", left_open(0.0, 10.0),
        "EvoDyn mode: stop when the feet are farther apart than this along x before the first "
        "step has ended, m (\"none\": no limit)",
        [](auto& c) -> auto& { return c.episode.evodyn.limits.max_first_step; }));

    // [sensors]
    keys.push_back(integer(
        "sensors.moving_average", 1, 100000,
        "window of the moving-average sensor filter, steps (§3.1.3: 10; EvoDyn mode's touch "
        "sensors, §3.2.2: 25)",
        [](auto& c) -> auto& { return c.episode.sensors.moving_average; }));
    keys.push_back(boolean(
        "sensors.touch",
        "4 touch sensors per foot (§5 extension; in ODE mode 8 sensor registers after r67; "
        "EvoDyn mode has them always, r63–r70)",
        [](auto& c) -> auto& { return c.episode.sensors.touch; }));
    keys.push_back(boolean(
        "sensors.tilt",
        "tilt of torso and head from the vertical as sensors (§5 extension; ODE mode: 4 sensor "
        "registers after r67 and the touch sensors; EvoDyn mode: upper body and pelvis, 4 after "
        "r70)",
        [](auto& c) -> auto& { return c.episode.sensors.tilt; }));
    keys.push_back(optional_number(
        "sensors.clock_period_s", left_open(0.0, 100.0),
        "a phase clock of this period, s, as two sensor registers (sin φ, cos φ) after the "
        "others, reset at heel strike (\"none\": no clock, as in the paper)",
        [](auto& c) -> auto& { return c.episode.sensors.clock_period_s; }));

    // [control]: the control loop of §3.1.2.
    // Setting K in steps drops a K in seconds given earlier, so that the last one given wins.
    keys.push_back(
        and_then(integer(
                     "control.interval_steps", 1, 1000000,
                     "K, steps between controller updates (Table 2: 8; EvoDyn mode, §3.2.2: 25)",
                     [](auto& c) -> auto& { return c.episode.control.interval_steps; }),
                 [](Config& c) { c.episode.control.interval_s.reset(); }));
    keys.push_back(optional_number(
        "control.interval_s", left_open(0.0, 1000.0),
        "K in seconds instead: K = round(interval_s / dt), at least 1 (\"none\": K as above)",
        [](auto& c) -> auto& { return c.episode.control.interval_s; }));
    keys.push_back(number(
        "control.kappa", closed(0.0, 1000.0), "κ, MSG threshold value of Eq. 1 (Table 2: 0.12)",
        [](auto& c) -> auto& { return c.episode.control.kappa; }));
    keys.push_back(choice<MotorSignal>(
        "control.motor_signal",
        {{"dead_band", MotorSignal::dead_band}, {"literal", MotorSignal::literal}},
        "ε of Eq. 1: \"dead_band\" (0 when |x| ≤ κ) or \"literal\" (as printed: −1 if x < κ)",
        [](auto& c) -> auto& { return c.episode.control.motor_signal; }));
    keys.push_back(number(
        "control.motor_speed", left_open(0.0, 1000.0),
        "joint motor speed for a motor signal of ±1, rad/s",
        [](auto& c) -> auto& { return c.episode.control.motor_speed; }));
    keys.push_back(choice<MotorDirection>(
        "control.motor_direction",
        {{"with_angle", MotorDirection::with_angle}, {"restoring", MotorDirection::restoring}},
        "which way a motor signal +1 turns its joint: \"with_angle\" (the angle goes up) or "
        "\"restoring\" (it goes down, so an output register holding its angle pulls the joint "
        "back to the dead band)",
        [](auto& c) -> auto& { return c.episode.control.motor_direction; }));
    keys.push_back(number(
        "control.max_torque", left_open(0.0, 10000.0),
        "τ_max, maximum torque of each joint motor, N·m (Table 2: 10)",
        [](auto& c) -> auto& { return c.episode.control.max_torque; }));
    keys.push_back(optional_number(
        "control.hold_torque", closed(0.0, 10000.0),
        "ODE mode: the most torque a holding motor (signal 0) resists with, N·m; 0 leaves it "
        "free (\"none\": τ_max, as the paper's motors hold)",
        [](auto& c) -> auto& { return c.episode.control.hold_torque; }));
    keys.push_back(choice<Symmetry>(
        "control.symmetry", {{"none", Symmetry::none}, {"mirrored", Symmetry::mirrored}},
        "\"none\" (the paper: every DOF its own outputs) or \"mirrored\" (one program "
        "drives both sides. ODE mode: its left side's outputs drive the left, the same "
        "program on the mirrored state, the clock half a period on, drives the right; needs "
        "sensors.clock_period_s. EvoDyn mode: the right leg's sinusoids are the left leg's, "
        "mirrored and half a period on)",
        [](auto& c) -> auto& { return c.episode.control.symmetry; }));

    // [termination]: when an episode ends (§3.1.3).
    keys.push_back(number(
        "termination.duration_s", left_open(0.0, 86400.0),
        "T, evaluation time, s (Table 2: 36; EvoDyn mode, §3.2.2: 20)",
        [](auto& c) -> auto& { return c.episode.termination.duration_s; }));
    keys.push_back(boolean(
        "termination.energy_limit", "stop when the energy used (Eq. 4) exceeds E_i",
        [](auto& c) -> auto& { return c.episode.termination.energy_limit; }));
    keys.push_back(number(
        "termination.energy_budget", left_open(0.0, 1e12),
        "E_i, initial energy level, J (Table 4: 32, 128, 256, 512)",
        [](auto& c) -> auto& { return c.episode.termination.energy_budget; }));
    keys.push_back(boolean(
        "termination.energy_of_holding_motors",
        "count Eq. 4 for motors that hold (signal 0) too: their |Δφ| is solver jitter",
        [](auto& c) -> auto& { return c.episode.termination.energy_of_holding_motors; }));
    keys.push_back(choice<EnergyMeasure>(
        "termination.energy_measure",
        {{"absolute", EnergyMeasure::absolute}, {"signed", EnergyMeasure::net}},
        "Eq. 4: \"absolute\" (Σ |M|·|Δφ|, every turn costs) or \"signed\" (Σ |M|·(φ_b − φ_a), "
        "as printed: a turn back pays a turn forth back)",
        [](auto& c) -> auto& { return c.episode.termination.energy_measure; }));
    keys.push_back(boolean(
        "termination.early_stop", "stop by Eq. 2 when fitness grows slower than linearly",
        [](auto& c) -> auto& { return c.episode.termination.early_stop; }));
    keys.push_back(number(
        "termination.early_stop_fc", closed(0.0, 1e12),
        "F_c, termination constant of Eq. 2 (Table 2: 20.0)",
        [](auto& c) -> auto& { return c.episode.termination.early_stop_fc; }));
    keys.push_back(integer(
        "termination.early_stop_ic", 1, 1000000000,
        "i_c, termination constant of Eq. 2, steps (Table 2: 1000)",
        [](auto& c) -> auto& { return c.episode.termination.early_stop_ic; }));
    keys.push_back(number(
        "termination.fall_pelvis_height", closed(0.0, 10.0),
        "a fall when the pelvis is lower than this, m",
        [](auto& c) -> auto& { return c.episode.termination.fall_pelvis_height; }));
    keys.push_back(number(
        "termination.fall_head_height", closed(0.0, 10.0),
        "a fall when the head is lower than this, m",
        [](auto& c) -> auto& { return c.episode.termination.fall_head_height; }));
    keys.push_back(optional_number(
        "termination.fall_pelvis_share", left_open(0.0, 1.0),
        "a fall when the pelvis is lower than this share of its start height, instead of "
        "fall_pelvis_height (\"none\": the metres), so that a scaled model keeps its rule",
        [](auto& c) -> auto& { return c.episode.termination.fall_pelvis_share; }));
    keys.push_back(optional_number(
        "termination.fall_head_share", left_open(0.0, 1.0),
        "a fall when the head is lower than this share of its start height, instead of "
        "fall_head_height (\"none\": the metres)",
        [](auto& c) -> auto& { return c.episode.termination.fall_head_share; }));
    keys.push_back(boolean(
        "termination.fall_on_body_contact",
        "a fall when a body other than the feet touches the ground",
        [](auto& c) -> auto& { return c.episode.termination.fall_on_body_contact; }));
    keys.push_back(number(
        "termination.speed_cap", left_open(0.0, 1e6),
        "a body faster than this (m/s, rad/s) is a numerical blow-up",
        [](auto& c) -> auto& { return c.episode.termination.speed_cap; }));

    // [fitness]
    keys.push_back(choice<FitnessFunction>(
        "fitness.function",
        {{"eq5", FitnessFunction::eq5},
         {"eq8", FitnessFunction::eq8},
         {"gated_speed", FitnessFunction::gated_speed}},
        "fitness: \"eq5\" (Σ x_R + x_L), \"eq8\" (Eq. 5 less the feet's sideways drift) or "
        "\"gated_speed\" (metres the centre of mass gains while upright, capped per step)",
        [](auto& c) -> auto& { return c.episode.fitness; }));
    keys.push_back(number(
        "fitness.target_speed_mps", left_open(0.0, 100.0),
        "gated_speed: v, m/s; a step's gain of the centre of mass counts up to v·dt",
        [](auto& c) -> auto& { return c.episode.gated_speed.target_speed_mps; }));
    keys.push_back(number(
        "fitness.max_tilt_rad", left_open(0.0, std::numbers::pi / 2.0),
        "gated_speed: upright while the torso is tilted at most this from the vertical, rad",
        [](auto& c) -> auto& { return c.episode.gated_speed.max_tilt_rad; }));
    keys.push_back(number(
        "fitness.min_head_share", closed(0.0, 1.0),
        "gated_speed: upright while the head is at least this share of its start height",
        [](auto& c) -> auto& { return c.episode.gated_speed.min_head_share; }));
    keys.push_back(number(
        "fitness.slide_penalty", closed(0.0, 100.0),
        "w: gated_speed, each step less w times how far each foot on the ground slid, per m; "
        "eq5/eq8, each foot's x less w times how far along x it moved on the ground",
        [](auto& c) -> auto& { return c.episode.gated_speed.slide_penalty; }));
    keys.push_back(number(
        "fitness.min_foot_lift_m", closed(0.0, 1.0),
        "h, m: with w > 0, a foot's flight counts as a step only once the foot has risen h "
        "above its start height; a lower flight (a skim) is charged as a slide; 0: every flight",
        [](auto& c) -> auto& { return c.episode.gated_speed.min_foot_lift_m; }));
    keys.push_back(boolean(
        "fitness.graded_lift",
        "with w > 0 and h > 0, a flight that rose p < h is credited p/h of its gain (the rest "
        "charged as a slide) instead of none, so a lift lower than h earns part of a step's pay",
        [](auto& c) -> auto& { return c.episode.gated_speed.graded_lift; }));
    keys.push_back(number(
        "fitness.bank_after_s", closed(0.0, 3600.0),
        "gated speed: L, s; a step's gain counts only once the robot has stayed upright L s "
        "after it (leaving the gate drops the gains not yet counted, and so does the end of "
        "the episode); 0: every gain at once",
        [](auto& c) -> auto& { return c.episode.gated_speed.bank_after_s; }));
    keys.push_back(boolean(
        "fitness.credit_on_touchdown",
        "with w > 0 under eq5/eq8, a flight's gain counts only once the foot has touched down: "
        "each foot is read where it last stood, so a kick still in the air at T earns nothing",
        [](auto& c) -> auto& { return c.episode.gated_speed.credit_on_touchdown; }));
    keys.push_back(number(
        "fitness.fall_forfeit", closed(0.0, 1.0),
        "s: the share of a positive F that an episode ended by a fall (or the upper body "
        "below the waist) forfeits; 1: a fall scores at most 0; 0: none",
        [](auto& c) -> auto& { return c.episode.gated_speed.fall_forfeit; }));
    keys.push_back(number(
        "fitness.fall_watch_s", closed(0.0, 3600.0),
        "g, s: an episode that reaches T runs g s more, unscored; a fall in them forfeits "
        "fitness.fall_forfeit of F as a fall before T does (a kick or step begun just before "
        "T must stand g s); 0: none",
        [](auto& c) -> auto& { return c.episode.gated_speed.fall_watch_s; }));
    keys.push_back(boolean(
        "fitness.cutoffs_forfeit",
        "an episode cut off by evodyn.max_lateral_deviation or evodyn.max_first_step (§3.2.3's "
        "additional criteria), before T or in the watch, forfeits fitness.fall_forfeit of F as "
        "a fall does (false: a cut-off keeps its F)",
        [](auto& c) -> auto& { return c.episode.gated_speed.cutoffs_forfeit; }));
    keys.push_back(boolean(
        "fitness.balanced_end",
        "an episode that reaches its end (T, and the watch of fitness.fall_watch_s) forfeits "
        "fitness.fall_forfeit of F as a fall does unless it could stop there: unless its "
        "extrapolated centre of mass (Hof 2005) lies inside its feet's support (false: "
        "not read)",
        [](auto& c) -> auto& { return c.episode.gated_speed.balanced_end; }));

    // [shaping]: help that is not in the paper.
    keys.push_back(number(
        "shaping.torso_stiffness", closed(0.0, 1e5),
        "a spring turning the torso back to upright, N·m per rad of tilt (0: none)",
        [](auto& c) -> auto& { return c.episode.torso_support.stiffness; }));
    keys.push_back(number(
        "shaping.torso_damping", closed(0.0, 1e4),
        "a damper on the torso's tilting, N·m per rad/s (0: none)",
        [](auto& c) -> auto& { return c.episode.torso_support.damping; }));
    keys.push_back(number(
        "shaping.weight_share", closed(0.0, 1.0),
        "body-weight support: an upward force on the torso, this share of the robot's weight",
        [](auto& c) -> auto& { return c.episode.torso_support.weight_share; }));
    keys.push_back(integer(
        "shaping.anneal_tournaments", 0, 1000000000,
        "the support lowered to zero over this many tournaments, in anneal_stages equal "
        "stages, the population evaluated again at each (0: kept as set for the whole run)",
        [](auto& c) -> auto& { return c.evolution.support_schedule.anneal_tournaments; }));
    keys.push_back(integer(
        "shaping.anneal_stages", 1, 1000,
        "K: the stages of the annealed support, from its setting (stage 0) to none (stage K)",
        [](auto& c) -> auto& { return c.evolution.support_schedule.stages; }));
    keys.push_back(choice<deme::AnnealShape>(
        "shaping.anneal_schedule",
        {{"linear", deme::AnnealShape::linear}, {"halving", deme::AnnealShape::halving}},
        "how the annealed support falls: \"linear\" (stage s of K holds 1 − s/K) or "
        "\"halving\" (stage s holds 2^−s, the last stage none)",
        [](auto& c) -> auto& { return c.evolution.support_schedule.shape; }));

    // [run]: how a run is driven.
    keys.push_back(integer(
        "run.seed", 0, INT64_MAX, "seed of the run; deme k draws from the stream (seed, k)",
        [](auto& c) -> auto& { return c.run.seed; }));
    keys.push_back(integer(
        "run.demes", 0, 65536,
        "D, the run's demes, dealt to the ranks (deme d on rank d mod R; 0: one per rank); "
        "the same D makes the same run on any number of ranks up to D",
        [](auto& c) -> auto& { return c.run.demes; }));
    keys.push_back(choice<CollectorRank>(
        "run.collector_rank",
        {{"shared", CollectorRank::shared}, {"dedicated", CollectorRank::dedicated}},
        "\"shared\": rank 0 evolves demes and keeps the run file; \"dedicated\": rank 0 only "
        "keeps the run file, the demes go to ranks 1 … N−1 (for many demes; needs 2 ranks)",
        [](auto& c) -> auto& { return c.run.collector_rank; }));
    keys.push_back(number(
        "run.flush_interval_s", closed(0.0, 86400.0),
        "least seconds between two writes of the run file for checkpoint commits (0: every "
        "commit); a kill resumes from the last written commit, redoing at most this much work",
        [](auto& c) -> auto& { return c.run.flush_interval_s; }));
    keys.push_back(integer(
        "run.tournaments", 1, 1000000000,
        "selection steps (tournaments) per deme of a steady-state run (§4.1: 25,000)",
        [](auto& c) -> auto& { return c.evolution.tournaments; }));
    keys.push_back(integer(
        "run.generations", 1, 1000000000,
        "generations per deme of a generational run (§3.2.4); each evaluates P − E children",
        [](auto& c) -> auto& { return c.evolution.generations; }));
    keys.push_back(choice<RunMode>(
        "run.mode", {{"ode", RunMode::ode}, {"evodyn", RunMode::evodyn}},
        "\"ode\": the 26-DOF humanoid driven by motor directions (§3.1); \"evodyn\": the "
        "14-DOF biped driven by sinusoidal torques (§3.2), with its own defaults",
        [](auto& c) -> auto& { return c.run.mode; }));
    keys.push_back(text(
        "run.output", "the HDF5 run file (strider evolve --out overrides it)",
        [](auto& c) -> auto& { return c.run.output; }));
    keys.push_back(integer(
        "run.stats_interval", 1, 1000000000, "S, tournaments between two statistics rows",
        [](auto& c) -> auto& { return c.run.stats_interval; }));
    keys.push_back(integer(
        "run.checkpoint_interval", 1, 1000000000,
        "C, tournaments between two checkpoints (the run file is flushed with each)",
        [](auto& c) -> auto& { return c.run.checkpoint_interval; }));

    // [population]: Tables 3–4.
    keys.push_back(integer(
        "population.size", 4, 1000000, "P, population size of each deme (Table 4: 8, 32, 128, 512)",
        [](auto& c) -> auto& { return c.evolution.population_size; }));
    keys.push_back(integer(
        "population.initial_length", 1, 1024,
        "⟨L_i⟩, expected initial program length (Table 4: 32, 64, 128, 256)",
        [](auto& c) -> auto& { return c.evolution.initial_length; }));
    keys.push_back(integer(
        "population.max_length", 1, 65535, "longest program crossover may make, instructions",
        [](auto& c) -> auto& { return c.evolution.max_length; }));

    // [evolution]: the tournament EAs of §3.1.4 (steady state) and §3.2.4 (generational).
    keys.push_back(choice<deme::ReplacementScheme>(
        "evolution.replacement_scheme",
        {{"steady_state", deme::ReplacementScheme::steady_state},
         {"generational", deme::ReplacementScheme::generational}},
        "\"steady_state\" (§3.1.4: a tournament's two children replace its two worst) or "
        "\"generational\" (§3.2.4: each generation's P − E children replace all but the elite)",
        [](auto& c) -> auto& { return c.evolution.replacement; }));
    const std::vector<std::pair<std::string, deme::Objectives>> objectives = {
        {"fitness", deme::Objectives::fitness},
        {"fitness_and_time", deme::Objectives::fitness_and_time},
        {"novelty", deme::Objectives::novelty},
        {"fitness_and_novelty", deme::Objectives::fitness_and_novelty},
        {"fitness_time_and_novelty", deme::Objectives::fitness_time_and_novelty},
        {"fitness_and_time_after_step", deme::Objectives::fitness_and_time_after_step},
        {"fitness_and_step_weighted_time", deme::Objectives::fitness_and_step_weighted_time},
        {"fitness_and_weight_shifted_time", deme::Objectives::fitness_and_weight_shifted_time},
        {"fitness_and_weight_over_foot", deme::Objectives::fitness_and_weight_over_foot}};
    keys.push_back(choice<deme::Objectives>(
        "evolution.objectives", objectives,
        "what a tournament ranks its contestants by: \"fitness\" (§3.1.4), "
        "\"fitness_and_time\" (Pareto dominance on F and the time the episode lasted, "
        "0 for a blow-up, then F), \"novelty\" (how far the centre of mass's path lies "
        "from the population's and the archive's, [novelty]), \"fitness_and_novelty\" "
        "(Pareto dominance on F and novelty, then F), \"fitness_time_and_novelty\" (on "
        "all three, then F), \"fitness_and_time_after_step\" (Pareto dominance on F and "
        "the time the episode lasted after its first touchdown more than 5 cm ahead of "
        "the other foot, 0 without one or for a blow-up, then F), "
        "\"fitness_and_step_weighted_time\" (on F and the time the episode lasted plus "
        "the time after that touchdown, then F), \"fitness_and_weight_shifted_time\" "
        "(on F and the time the episode lasted plus the seconds with the centre of mass "
        "over a foot while both feet were down, then F) or "
        "\"fitness_and_weight_over_foot\" (on F and those seconds alone, then F); the "
        "champion is always the fittest",
        [](auto& c) -> auto& { return c.evolution.objectives; }));
    // Those without novelty: its behaviours and settings follow evolution.objectives alone.
    std::vector<std::pair<std::string, std::optional<deme::Objectives>>> odd_objectives = {
        {"same", std::nullopt}};
    for (const auto& [name, value] : objectives) {
        if (!deme::uses_novelty(value)) {
            odd_objectives.emplace_back(name, value);
        }
    }
    keys.push_back(choice<std::optional<deme::Objectives>>(
        "evolution.odd_deme_objectives", odd_objectives,
        "what the odd-numbered demes (1, 3, …) rank by, so that the islands search under "
        "two rankings and migration mixes what each finds: \"same\" (evolution.objectives "
        "in every deme) or one of evolution.objectives' values without novelty (not in "
        "the paper)",
        [](auto& c) -> auto& { return c.evolution.odd_deme_objectives; }));

    // [novelty]: novelty search (Lehman & Stanley 2011), when evolution.objectives asks.
    keys.push_back(integer(
        "novelty.neighbours", 1, 100000,
        "k, the nearest behaviours (population and archive) whose mean distance is the "
        "novelty ρ",
        [](auto& c) -> auto& { return c.evolution.novelty.neighbours; }));
    keys.push_back(number(
        "novelty.archive_probability", closed(0.0, 1.0),
        "probability that a child's behaviour enters the archive",
        [](auto& c) -> auto& { return c.evolution.novelty.archive_probability; }));
    keys.push_back(integer(
        "novelty.archive_capacity", 0, 100000,
        "behaviours the archive keeps; when full, the newest replaces the oldest",
        [](auto& c) -> auto& { return c.evolution.novelty.archive_capacity; }));
    keys.push_back(number(
        "novelty.sample_s", left_open(0.0, 3600.0),
        "s between two samples of the behaviour (novelty.behaviour's positions), over the "
        "whole of T (an episode that ends early stays where it ended)",
        [](auto& c) -> auto& { return c.evolution.novelty.sample_s; }));
    keys.push_back(choice<control::Behaviour>(
        "novelty.behaviour",
        {{"centre_of_mass", control::Behaviour::centre_of_mass},
         {"feet", control::Behaviour::feet}},
        "what a behaviour sample holds, from where it started: \"centre_of_mass\" (its x "
        "and y, Lehman & Stanley's) or \"feet\" (both feet's x and y: a fall that leaves "
        "the feet where they stood is not novel, a step is)",
        [](auto& c) -> auto& { return c.evolution.novelty.behaviour; }));

    // [robust]: robust evaluation, each individual also tried in perturbed worlds.
    keys.push_back(integer(
        "robust.trials", 0, deme::max_robust_trials,
        "perturbed episodes beside the nominal one, in this order: mass × (1 + m), "
        "mass × (1 − m), friction × (1 − f), friction × (1 + f), a push forward, backward, "
        "to the left, the other ODE stepper, the step halved (as replay --dt); 0: none "
        "(each trial costs one more episode, and evolution.prefix_reuse is off)",
        [](auto& c) -> auto& { return c.evolution.robust.trials; }));
    keys.push_back(integer(
        "robust.first_trial", 1, deme::max_robust_trials,
        "where in robust.trials' order the trials start: 1 (the mass trials) unless set; "
        "8 with robust.trials = 2 asks for the other ODE stepper and the step halved "
        "alone, the integrators' check",
        [](auto& c) -> auto& { return c.evolution.robust.first_trial; }));
    keys.push_back(choice<deme::RobustScore>(
        "robust.score", {{"worst", deme::RobustScore::worst}, {"mean", deme::RobustScore::mean}},
        "an individual's result over its trials: \"worst\" (the trial of lowest F) or "
        "\"mean\" (the nominal trial's, with the mean F)",
        [](auto& c) -> auto& { return c.evolution.robust.score; }));
    keys.push_back(number(
        "robust.mass_share", closed(0.0, 0.9), "m, the mass trials' share more and less",
        [](auto& c) -> auto& { return c.evolution.robust.mass_share; }));
    keys.push_back(number(
        "robust.friction_share", closed(0.0, 0.9),
        "f, the friction trials' share more and less (of world.contact.friction)",
        [](auto& c) -> auto& { return c.evolution.robust.friction_share; }));
    keys.push_back(number(
        "robust.push_n", closed(0.0, 100000.0),
        "the push trials' horizontal force on the torso, N, for 0.1 s",
        [](auto& c) -> auto& { return c.evolution.robust.push_n; }));
    keys.push_back(number(
        "robust.push_at_s", closed(0.0, 3600.0), "when the push trials' pushes come, s",
        [](auto& c) -> auto& { return c.evolution.robust.push_at_s; }));
    keys.push_back(number(
        "evolution.crossover", closed(0.0, 1.0),
        "p_c, crossover probability (Table 4: 0.0, 0.2, 0.8, 1.0)",
        [](auto& c) -> auto& { return c.evolution.crossover; }));
    keys.push_back(number(
        "evolution.mutation", closed(0.0, 1.0),
        "r_mut, probability that an offspring has one instruction replaced (Table 4: 0.1–0.8)",
        [](auto& c) -> auto& { return c.evolution.mutation; }));
    keys.push_back(integer(
        "evolution.tournament_size", 4, 4, "individuals per tournament (§3.1.4: four)",
        [](auto& c) -> auto& { return c.evolution.tournament_size; }));
    keys.push_back(integer(
        "evolution.elitism", 0, 999999,
        "E, the best individuals a generation copies unchanged into the next (generational "
        "only; below P; the paper does not say whether it kept any)",
        [](auto& c) -> auto& { return c.evolution.elitism; }));
    keys.push_back(choice<deme::EliteNiches>(
        "evolution.elite_niches",
        {{"none", deme::EliteNiches::none}, {"time_and_step", deme::EliteNiches::time_and_step}},
        "which E a generation keeps: \"none\" (the E fittest) or \"time_and_step\" (the "
        "fittest of each niche of time upright, in 4 s bins up to 16 s and more, and "
        "whether a foot was set down more than 5 cm ahead, up to E of them; any places "
        "left to the fittest; generational only; not in the paper)",
        [](auto& c) -> auto& { return c.evolution.elite_niches; }));
    keys.push_back(number(
        "evolution.real_mutation", closed(0.0, 1.0),
        "p_real, probability that each gene of the real chromosome (EvoDyn) gets Gaussian "
        "noise; ≈ 1/84 hits about one gene per offspring",
        [](auto& c) -> auto& { return c.evolution.real_mutation; }));
    keys.push_back(number(
        "evolution.real_mutation_sigma", closed(0.0, 100.0),
        "σ of that noise as a share of the gene's range; the result is clamped to the range",
        [](auto& c) -> auto& { return c.evolution.real_mutation_sigma; }));
    keys.push_back(boolean(
        "evolution.cache", "reuse the episode of an equal effective program (saves time only)",
        [](auto& c) -> auto& { return c.evolution.cache; }));
    keys.push_back(integer(
        "evolution.cache_capacity", 0, 100000000, "episode results the cache keeps",
        [](auto& c) -> auto& { return c.evolution.cache_capacity; }));
    keys.push_back(boolean(
        "evolution.prefix_reuse",
        "ODE mode: a child whose motor signals on a parent's recorded inputs equal the "
        "parent's at every update gets the parent's episode unsimulated (saves time only)",
        [](auto& c) -> auto& { return c.evolution.prefix_reuse; }));

    // [migration]: the island model (§2.3).
    keys.push_back(choice<MigrationMode>(
        "migration.mode", {{"async", MigrationMode::async}, {"sync", MigrationMode::sync}},
        "\"async\": migrants sent and taken as they come; \"sync\": at fixed epochs, reproducible",
        [](auto& c) -> auto& { return c.migration.mode; }));
    keys.push_back(number(
        "migration.probability", closed(0.0, 1.0),
        "p_mig, probability per tournament that a deme sends migrants (low, §2.3)",
        [](auto& c) -> auto& { return c.migration.probability; }));
    keys.push_back(integer(
        "migration.migrants", 1, 1000, "individuals sent per migration event",
        [](auto& c) -> auto& { return c.migration.migrants; }));
    keys.push_back(choice<std::string>(
        "migration.topology", {{"ring", "ring"}, {"full", "full"}},
        "\"ring\": deme r sends to deme r + 1 mod N; \"full\": to every other deme",
        [](auto& c) -> auto& { return c.migration.topology; }));
    keys.push_back(choice<std::string>(
        "migration.selection",
        {{"best", "best"}, {"tournament", "tournament"}, {"random", "random"}},
        "which individual leaves: the best, a tournament winner, or one at random",
        [](auto& c) -> auto& { return c.migration.selection; }));
    keys.push_back(choice<std::string>(
        "migration.replacement",
        {{"worst", "worst"}, {"tournament", "tournament"}, {"random", "random"}},
        "whom an arrival replaces: the worst, a tournament loser, or one at random",
        [](auto& c) -> auto& { return c.migration.replacement; }));
    keys.push_back(integer(
        "migration.sync_interval", 1, 1000000000,
        "sync mode: tournaments between two exchange epochs",
        [](auto& c) -> auto& { return c.migration.sync_interval; }));
    return keys;
}

// Shortest text that reads back to the same double ("0.009", "1e-09", "inf").
std::string shortest(double x) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, result.ptr);
}

std::string toml_string(std::string_view text) {
    std::string out = "\"";
    for (const char ch : text) {
        const auto byte = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (byte < 0x20 || byte == 0x7f) {
            static constexpr char hex[] = "0123456789ABCDEF";
            out += "\\u00";
            out += hex[byte >> 4];
            out += hex[byte & 0xf];
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

} // namespace

const std::vector<ConfigKey>& config_keys() {
    static const std::vector<ConfigKey> keys = make_keys();
    return keys;
}

const ConfigKey* find_config_key(std::string_view name) {
    const auto& keys = config_keys();
    const auto it =
        std::find_if(keys.begin(), keys.end(), [&](const ConfigKey& k) { return k.name == name; });
    return it == keys.end() ? nullptr : &*it;
}

std::string allowed_values(const ConfigKey& key) {
    std::string text;
    switch (key.type) {
    case KeyType::boolean:
        text = "true or false";
        break;
    case KeyType::integer:
        text = "in [" + std::to_string(key.int_min) + ", " + std::to_string(key.int_max) + "]";
        break;
    case KeyType::number:
        text = std::string("in ") + (key.num_min_open ? "(" : "[") + shortest(key.num_min) + ", " +
               shortest(key.num_max) + (key.num_max_open ? ")" : "]");
        break;
    case KeyType::choice:
        text = "one of ";
        for (std::size_t i = 0; i < key.choices.size(); ++i) {
            text += (i == 0 ? "" : ", ") + toml_string(key.choices[i]);
        }
        break;
    case KeyType::text:
        text = "a non-empty string";
        break;
    }
    return key.optional ? text + " or \"none\"" : text;
}

std::string expected_type(const ConfigKey& key) {
    switch (key.type) {
    case KeyType::integer:
        return "expected an integer " + allowed_values(key);
    case KeyType::number:
        return "expected a number " + allowed_values(key);
    case KeyType::boolean:
    case KeyType::choice:
    case KeyType::text:
        break;
    }
    return "expected " + allowed_values(key);
}

std::string format_value(const ConfigValue& value) {
    struct Format {
        std::string operator()(std::monostate) const { return "\"none\""; }
        std::string operator()(bool x) const { return x ? "true" : "false"; }
        std::string operator()(std::int64_t x) const { return std::to_string(x); }
        std::string operator()(double x) const {
            std::string text = shortest(x);
            // TOML reads "9" as an integer: keep floats floats.
            if (text.find_first_of(".eEn") == std::string::npos) {
                text += ".0";
            }
            return text;
        }
        std::string operator()(const std::string& x) const { return toml_string(x); }
    };
    return std::visit(Format{}, value);
}

} // namespace strider::io
