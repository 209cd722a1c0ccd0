// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The loop that both modes' episodes run (docs/episode.md): a control update every K
// steps, one world step, the blow-up check, then sensors, energy, fitness, the
// recording and the mode's own termination checks. Internal to src/control.

#include "control/episode.hpp"
#include "sim/energy.hpp"
#include "sim/fitness.hpp"
#include "sim/foot_lifts.hpp"
#include "sim/model.hpp"
#include "sim/robot.hpp"
#include "sim/sensors.hpp"
#include "sim/termination.hpp"
#include "sim/torso_support.hpp"
#include "sim/world.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace strider::control::detail {

sim::Vec3 position(dBodyID body);

// The robot a mode drives, in its start pose: `config.model` must be `model`, else
// sim::SettingError "model.name = "biped14": ODE mode has the model humanoid26".
sim::Robot build_robot(sim::World& world, const EpisodeConfig& config, const std::string& mode,
                       sim::Model model);

// What one mode's loop is made of.
struct LoopSettings {
    sim::SensorSettings sensors;
    bool energy_of_holding_motors = false;
    bool signed_energy = false; // Eq. 4 as printed, Σ |M|·(φ_b − φ_a)
    sim::TorqueSource torques = sim::TorqueSource::motor_feedback;
    sim::FitnessFunction fitness = sim::FitnessFunction::eq5;
    sim::GatedSpeed gate;       // the gated speed fitness's
    sim::TorsoSupport support;  // shaping: none unless active()
    int interval = 1;           // K, steps between control updates
    std::int64_t max_steps = 1; // T / dt, or the replay's --seconds
    double speed_cap = 50.0;    // m/s and rad/s; faster is a blow-up
    // Steps between two behaviour samples (EpisodeResult::behaviour); 0 for none.
    std::int64_t behaviour_every = 0;
    Behaviour behaviour = Behaviour::centre_of_mass; // what each sample holds
    std::vector<Push> pushes;                        // EpisodeConfig::pushes
    double dt = 0.0;                                 // the step length, for the pushes' times
    // fitness.fall_watch_s in steps: how long an episode that reached max_steps is
    // watched for a fall after it (0: not at all).
    std::int64_t watch_steps = 0;
};

// The settings that do not depend on the mode, from the config: the torso support,
// the fitness, K, the speed cap, the pushes, the behaviour's samples, and the steps of
// T (or of `seconds`).
void set_common(LoopSettings& settings, const EpisodeConfig& config, std::optional<double> seconds);

// The episode's world, robot and meters, as the loop and the mode's checks see them.
struct LoopState {
    // Reads the start state: sensors' velocities, energy's angles, the fitness's start
    // (sim::FitnessMeter), the centre of mass for the distance.
    LoopState(sim::World& world, sim::Robot& robot, const LoopSettings& settings);

    sim::World& world;
    sim::Robot& robot;
    dBodyID pelvis;
    dBodyID left;
    dBodyID right;
    sim::Sensors sensors;
    sim::EnergyMeter energy;
    sim::FitnessMeter fitness;
    sim::FootLiftMeter feet; // for EpisodeOptions::foot_lifts and the first step forward
    sim::Vec3 com_start;
    std::int64_t behaviour_every;   // LoopSettings::behaviour_every
    std::int64_t behaviour_samples; // samples in the whole episode: max_steps / every
    Behaviour behaviour_kind;       // LoopSettings::behaviour
    sim::Vec3 left_start;           // the feet where they started
    sim::Vec3 right_start;
    std::vector<double> behaviour; // the samples so far
};

// A numerical blow-up: a body whose position is not finite or that moves faster
// than the cap (m/s, rad/s). Comparisons are written so that NaN counts as too fast.
bool blown_up(const sim::Robot& robot, double speed_cap);
// Whether every held torque (set_torque) is finite. ODE aborts on the NaN a non-finite
// torque makes inside a step, before any check after it could see the state.
bool torques_finite(const sim::Robot& robot);

// The pushes (LoopSettings::pushes) that act in step `step`: step i runs from i·dt to
// (i + 1)·dt, and a push acts on the steps whose middle it covers.
void push(sim::Robot& robot, const LoopSettings& settings, std::int64_t step);

// The trajectory's header (model, dt, DOF names) when the options ask for one.
void start_recording(const EpisodeOptions& options, const LoopState& s);
// After a world step that did not blow up: sensors, energy, fitness, the recording.
void measure(LoopState& s, const EpisodeOptions& options, std::int64_t step);
// sim::state_hash, for the header's templates.
std::uint64_t final_hash(const sim::Robot& robot);
// Steps, duration, final hash, energy, behaviour, and fitness, distance, speed (or the
// blow-up's).
EpisodeResult finish(const LoopState& s, EpisodeResult result, std::int64_t steps);

// fitness.balanced_end's reading now: sim::support_margin of the extrapolated centre of
// mass in the hull of the feet's (and toes') ground contacts, m (the contacts ODE found
// for the last step, one step older than the state: 2 ms at EvoDyn's dt).
double xcom_margin(const LoopState& s);

// One step of the loop: `update(LoopState&)` when `step` is a multiple of K, the
// support, the pushes and the world step; `step` is then the steps taken. Whether the
// physics blew up, before the step (non-finite torques) or in it.
template <class Update>
bool advance(LoopState& s, const LoopSettings& settings, const EpisodeOptions& options,
             Update& update, std::int64_t& step) {
    if (step % settings.interval == 0) {
        update(s);
        // Eq. 6 of overflowed parameters (∞ − ∞, sin ∞) is a blow-up before the step.
        if (!torques_finite(s.robot)) {
            return true;
        }
    }
    if (settings.support.active()) {
        sim::apply_torso_support(s.robot, settings.support, s.world.config().gravity);
    }
    push(s.robot, settings, step);
    if (options.before_step) {
        options.before_step(step, s.robot);
    }
    s.robot.step(s.world);
    ++step;
    return blown_up(s.robot, settings.speed_cap);
}

// fitness.fall_watch_s: the watch_steps after an episode that reached its end, the
// controller still on and nothing scored (only the sensors it reads are stepped). The
// time of the first fall or blow-up (or, under fitness.cutoffs_forfeit, cut-off: what
// FitnessMeter::forfeits), s, or nothing when it stood.
template <class Update, class Check>
std::optional<double> watch_for_fall(LoopState& s, const LoopSettings& settings,
                                     const EpisodeOptions& options, Update& update, Check& check,
                                     std::int64_t step) {
    const std::int64_t end = step + settings.watch_steps;
    while (step < end) {
        if (advance(s, settings, options, update, step)) {
            return s.world.time();
        }
        s.sensors.step(s.robot, s.world);
        // Falls come first in both modes' checks, so a budget or limit cannot hide one.
        if (const std::optional<sim::Termination> reason = check(s, step);
            reason && s.fitness.forfeits(*reason)) {
            return s.world.time();
        }
    }
    return std::nullopt;
}

// `update(LoopState&)` runs when (step − 1) is a multiple of K, before that step;
// `check(LoopState&, step) -> std::optional<sim::Termination>` after each one (it may
// read the filtered sensors, which computes their means).
template <class Update, class Check>
EpisodeResult run_loop(LoopState& s, const LoopSettings& settings, const EpisodeOptions& options,
                       Update&& update, Check&& check) {
    start_recording(options, s);
    EpisodeResult result;
    std::int64_t step = 0;
    bool ended_early = false;
    while (step < settings.max_steps) {
        if (advance(s, settings, options, update, step)) {
            result.termination = sim::Termination::blow_up;
            result.blew_up = true;
            ended_early = true;
            break;
        }
        measure(s, options, step);
        if (const std::optional<sim::Termination> reason = check(s, step)) {
            result.termination = *reason;
            result.fell = *reason == sim::Termination::fall;
            ended_early = true;
            break;
        }
    }
    if (options.foot_lifts != nullptr) {
        *options.foot_lifts = s.feet.summary();
    }
    result = finish(s, result, step);
    if (options.fell_after_t_s != nullptr) {
        options.fell_after_t_s->reset();
    }
    if (options.xcom_margin_at_end_m != nullptr) {
        options.xcom_margin_at_end_m->reset();
    }
    if (ended_early) {
        return result;
    }
    if (settings.watch_steps > 0) {
        if (const std::optional<double> fell_at =
                watch_for_fall(s, settings, options, update, check, step)) {
            result.fitness = s.fitness.final_value(true);
            if (options.fell_after_t_s != nullptr) {
                *options.fell_after_t_s = fell_at;
            }
            return result;
        }
    }
    if (settings.gate.balanced_end || options.xcom_margin_at_end_m != nullptr) {
        const double margin = xcom_margin(s);
        if (options.xcom_margin_at_end_m != nullptr) {
            *options.xcom_margin_at_end_m = margin;
        }
        if (settings.gate.balanced_end && !(margin > 0.0)) {
            result.fitness = s.fitness.final_value(true);
        }
    }
    return result;
}

// Open loop: a fresh world and robot of the mode, `apply(robot, update)` before the
// step of each of the first `updates` control updates (every K steps), nothing else;
// `steps` steps, then the final state's hash.
template <class Apply>
std::uint64_t drive_recorded(const EpisodeConfig& config, const std::string& mode, sim::Model model,
                             std::size_t updates, std::int64_t steps, Apply&& apply) {
    sim::World world(config.world);
    sim::Robot robot = build_robot(world, config, mode, model);
    const int interval = control_interval_steps(config);
    std::size_t update = 0;
    for (std::int64_t step = 0; step < steps; ++step) {
        if (step % interval == 0 && update < updates) {
            apply(robot, update);
            ++update;
        }
        robot.step(world);
    }
    return final_hash(robot);
}

} // namespace strider::control::detail
