// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One ODE-mode episode: a program drives the humanoid from the start pose until a
// termination criterion (§3.1.3) ends it; the result is its fitness and metrics.

#include "control/episode_config.hpp"
#include "control/episode_recording.hpp"
#include "lgp/program.hpp"
#include "lgp/vrm.hpp"
#include "sim/foot_lifts.hpp"
#include "sim/robot.hpp"
#include "sim/termination.hpp"
#include "sim/trajectory.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace strider::control {

// The fitness of an episode that blew up: finite, and below any that an episode
// can reach (4000 steps with both feet 125 m behind the start).
inline constexpr double blow_up_fitness = -1.0e6;

struct EpisodeResult {
    double fitness = 0.0;        // Eq. 5 or Eq. 8 (blow_up_fitness after a blow-up)
    std::int64_t steps = 0;      // steps simulated
    double duration_s = 0.0;     // steps · dt
    double distance_m = 0.0;     // centre-of-mass displacement along x (0 after a blow-up)
    double mean_speed_mps = 0.0; // distance / duration
    double energy_j = 0.0;       // E_tot of Eq. 4
    sim::Termination termination = sim::Termination::time_limit;
    bool fell = false;
    bool blew_up = false;
    std::uint64_t state_hash = 0; // of the final state (sim/state_hash.hpp)
    // When the first step forward touched down (sim::FootLifts: a lift set down more than
    // 5 cm in front of the other foot), s from the start; nothing without one before the
    // episode ended (the steps of fitness.fall_watch_s's watch do not count).
    std::optional<double> first_step_ahead_s;
    // The seconds spent with the weight over a foot while both feet were down
    // (sim::FootLifts::weight_over_foot_steps · dt), up to the episode's end (the watch's
    // steps do not count): 0 for a robot that keeps its weight between its feet.
    double weight_over_foot_s = 0.0;
    // Novelty search's descriptor (EpisodeConfig::behaviour_sample_s): x₁, y₁, x₂, y₂, …
    // of the centre of mass (or x_L, y_L, x_R, y_R of the feet) every sample period,
    // from where it started, for the whole of T: after an early end the last sample
    // repeats. Empty unless asked for.
    std::vector<double> behaviour;
};

// The real-valued metrics of a result with their names (each must be finite to be stored).
inline std::array<std::pair<const char*, double>, 6> real_metrics(const EpisodeResult& r) {
    return {{{"fitness", r.fitness},
             {"duration_s", r.duration_s},
             {"distance_m", r.distance_m},
             {"mean_speed_mps", r.mean_speed_mps},
             {"energy_j", r.energy_j},
             {"weight_over_foot_s", r.weight_over_foot_s}}};
}

struct EpisodeOptions {
    std::optional<double> seconds;     // run this long instead of T (may be far longer)
    bool no_budget = false;            // no energy and no Eq. 2 termination (long replays)
    sim::Trajectory* record = nullptr; // when set, filled with a sample every record_every steps
    std::int64_t record_every = 1;
    std::vector<std::int8_t>* signals = nullptr; // when set, every update's motor signals appended
    // ODE mode: when set, filled with every update's inputs and signals (replays_alike).
    EpisodeRecording* recording = nullptr;
    std::vector<double>* torques = nullptr; // EvoDyn mode: every update's held torques appended
    std::vector<double>* fitness_trace = nullptr; // when set, F(i) after every step i appended
    sim::FootLifts* foot_lifts = nullptr;         // when set, how often and how high the feet rose
    // When set, fitness.fall_watch_s's finding: the time of a fall (or blow-up) in the
    // seconds watched after T, s, or nothing (no fall, no watch, or the episode ended
    // before T). The result is the episode's at T, its F less fitness.fall_forfeit.
    std::optional<double>* fell_after_t_s = nullptr;
    // When set, how far inside its feet's support the robot's extrapolated centre of mass
    // was at the episode's end (T, or the watch's end), m (sim::support_margin: negative
    // outside), what fitness.balanced_end reads; nothing when the episode ended before T
    // or fell in the watch.
    std::optional<double>* xcom_margin_at_end_m = nullptr;
    // Called before each step with the step number; tests push the robot with it.
    std::function<void(std::int64_t step, sim::Robot& robot)> before_step;
};

// K in steps: control.interval_s / dt rounded when given, else control.interval_steps.
int control_interval_steps(const EpisodeConfig& config);
// Sets world.dt to `dt` (> 0) and keeps what it should: the control interval in
// seconds (K·dt), and the contact as the same spring and damper (kp, kd; derived from
// the old ERP/CFM when the contact was given that way).
void change_step_length(EpisodeConfig& config, double dt);
// The number of steps of `seconds` at the config's dt (rounded, at least 1).
std::int64_t steps_for(double seconds, const EpisodeConfig& config);

// Runs the effective code of `program` (a program for the ode layout); throws
// lgp::ProgramError for an invalid program and sim::SettingError for a bad config.
EpisodeResult evaluate(const lgp::Program& program, const EpisodeConfig& config,
                       const EpisodeOptions& options = {});
// The same with a program already decoded for the ode layout (the deme's fast path).
EpisodeResult evaluate(const lgp::DecodedProgram& program, const EpisodeConfig& config,
                       const EpisodeOptions& options = {});

// Open loop: the same robot and world driven by recorded motor signals (one vector
// of DOF directions per update), with nothing else: no VRM, sensors, fitness or
// termination checks. Steps `steps` times and returns the final state hash. The
// physics benchmark compares it with evaluate() on the same signals.
std::uint64_t drive_open_loop(const std::vector<std::int8_t>& signals, std::int64_t steps,
                              const EpisodeConfig& config);

} // namespace strider::control
