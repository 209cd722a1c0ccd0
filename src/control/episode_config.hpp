// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Everything that defines one episode, ODE mode (§3.1) or EvoDyn mode (§3.2), with the
// paper's ODE-mode values (Table 2) as defaults. Config files set these under the keys
// named in comments; run.mode = "evodyn" starts from EvoDyn mode's values instead
// (src/io/config.cpp: dt 0.002 s, T 20 s, K 25, a 25-step filter, biped14, Eq. 8).

#include "sim/evodyn_termination.hpp"
#include "sim/fitness.hpp"
#include "sim/humanoid26.hpp"
#include "sim/model.hpp"
#include "sim/torso_support.hpp"
#include "sim/world_config.hpp"

#include <optional>
#include <string>

namespace strider::control {

// The modified signum of Eq. 1 that turns r27–r52 into motor signals in r1–r26.
enum class MotorSignal {
    dead_band, // −1 if x < −κ, +1 if x > κ, 0 otherwise (default: the sensible reading)
    literal,   // as printed: −1 if x < κ, +1 if x > κ, 0 only when x == κ
};

// Which way a motor signal of +1 turns its joint (§3.1.2 says "(+) or (-)" only).
enum class MotorDirection {
    with_angle, // +1 drives the joint angle up (default): a register left holding its
                // joint angle pushes the joint on, away from the dead band
    restoring,  // +1 drives the angle down: a register left holding its joint angle pulls
                // the joint back into the dead band |angle| ≤ κ
};

// Whether one program drives both sides of the body (not in the paper; docs/episode.md,
// "Beyond the paper").
enum class Symmetry {
    none,     // the program's 26 outputs drive the 26 DOFs (the paper)
    mirrored, // the program drives the left side; run again on the sagittally mirrored
              // state (control/sagittal_mirror.hpp, the clock half a period on) it drives
              // the right; the trunk takes both runs' vote
};

// How Eq. 4 sums the work of the motors.
enum class EnergyMeasure {
    absolute, // Σ |M|·|Δφ| (default): every turn of a joint costs, forth and back alike
    net,      // Σ |M|·(φ_b − φ_a), as Eq. 4 is printed: a turn back pays a turn forth back
};

struct SensorConfig {
    int moving_average = 10; // sensors.moving_average: window of the sensor filter, steps
    bool touch = false;      // sensors.touch: 4 touch sensors per foot (§5 extension)
    bool tilt = false;       // sensors.tilt: tilt of torso and head from the vertical (§5)
    // sensors.clock_period_s: a phase clock (sin φ, cos φ) of this period, reset at heel
    // strike (sim/sensors.hpp); none: no clock, as in the paper.
    std::optional<double> clock_period_s;
};

struct ControlConfig {
    int interval_steps = 8;           // control.interval_steps: K, steps between updates
    std::optional<double> interval_s; // control.interval_s: K given in seconds instead
    double kappa = 0.12;              // control.kappa: κ, MSG threshold
    MotorSignal motor_signal = MotorSignal::dead_band; // control.motor_signal
    double motor_speed = 1.0;                          // control.motor_speed: rad/s of a signal ±1
    MotorDirection motor_direction = MotorDirection::with_angle; // control.motor_direction
    double max_torque = 10.0;                                    // control.max_torque: τ_max, N·m
    // control.hold_torque: the most a holding motor (signal 0) resists with, N·m; unset:
    // τ_max, as the paper's motors hold. Less makes standing itself a control problem.
    std::optional<double> hold_torque;
    Symmetry symmetry = Symmetry::none; // control.symmetry
};

struct TerminationConfig {
    double duration_s = 36.0;     // termination.duration_s: T
    bool energy_limit = true;     // termination.energy_limit
    double energy_budget = 256.0; // termination.energy_budget: E_i, J
    // termination.energy_of_holding_motors: Eq. 4 also for motors holding still
    // (signal 0). Off: their joints only jitter with QuickStep's residual, which is
    // solver noise, not work (standing 36 s would otherwise "use" about 130 J).
    bool energy_of_holding_motors = false;
    EnergyMeasure energy_measure = EnergyMeasure::absolute; // termination.energy_measure
    bool early_stop = true;                                 // termination.early_stop: Eq. 2
    double early_stop_fc = 20.0;                            // termination.early_stop_fc: F_c
    int early_stop_ic = 1000;                               // termination.early_stop_ic: i_c, steps
    double fall_pelvis_height = 0.5;  // termination.fall_pelvis_height: m (standing: about 0.8)
    double fall_head_height = 0.8;    // termination.fall_head_height: m (standing: about 1.4)
    bool fall_on_body_contact = true; // termination.fall_on_body_contact: a body other than
                                      // the feet touching the ground is a fall
    // termination.fall_pelvis_share, termination.fall_head_share: when given, the fall
    // heights are these shares of the pelvis's and head's heights in the start pose
    // instead of the metres above, so that a scaled model (model.height) keeps its rule.
    std::optional<double> fall_pelvis_share;
    std::optional<double> fall_head_share;
    double speed_cap = 50.0; // termination.speed_cap: m/s and rad/s; above is a blow-up
};

// EvoDyn mode (§3.2): torques applied directly, and §3.2.3's termination criteria.
// T (termination.duration_s), K (control.interval_steps), the touch filter
// (sensors.moving_average) and the speed cap are shared with ODE mode; the energy
// budget and Eq. 2 are ODE mode's and do not apply.
struct EvoDynConfig {
    // evodyn.max_torque: every torque of Eq. 6 is clamped to ±this, N·m. The paper gives
    // none. Winter's peak joint moments in normal walking are about 1.5 N·m/kg at the
    // ankle and 1 N·m/kg at hip and knee, 68 and 45 N·m for 45 kg. From biped14's masses:
    // one ankle holding the whole body (44.3 kg) with the centre of mass over the toes
    // (0.114 m ahead) needs 50 N·m; a hip lifting the straight leg to horizontal 24 N·m;
    // the waist holding the upper body (24.1 kg, 0.186 m above it) leaning 30° 22 N·m.
    // 70 N·m covers standing on one leg and swinging the other with a margin, as a
    // human's joints do, and no more (the larger the torque, the sooner a light foot in
    // the air is flung against its stops).
    double max_torque = 70.0;
    // evodyn.joint_friction: each DOF resists being turned with up to this torque, N·m,
    // as a geared joint's friction does (an ODE velocity motor held at 0 with this
    // limit, world.motor_erp and world.motor_slack as in ODE mode). The paper does not
    // describe EvoDyn's joints; 0 (the default) leaves them free but for their stops.
    double joint_friction = 0.0;
    // evodyn.roll_friction: the friction of the roll DOFs (hips, ankles and waist, about
    // the x axis) instead of joint_friction, N·m; unset (the default), joint_friction.
    // A sideways sway of the pelvis over one foot turns all four leg rolls at once, each
    // against its friction, while a step turns pitch joints: this prices the two apart.
    std::optional<double> roll_friction;
    // evodyn.joint_return_s: joints that come back. Unset (the default), the friction's
    // motors are held at 0 and keep whatever pose the torques left. Set, at every update
    // each motor drives its DOF back toward the start pose's angle at (θ₀ − θ)/this rad/s,
    // still with at most joint_friction N·m, as a position servo whose torque is limited:
    // a torque above the friction bends the joint, and the joint returns once the torque
    // drops below it. Needs joint_friction > 0 (src/io/config.cpp).
    std::optional<double> joint_return_s;
    // evodyn.amplitude_share: the amplitudes A_i are drawn from, and mutated within,
    // ±this·max_torque (control/evodyn_genome.hpp). The paper gives no range; 0.5 is
    // Strider's. With joint_friction at least this·max_torque (35 N·m at the defaults),
    // no sinusoid of the chromosome passes a joint's friction by itself: a joint turns
    // only where the program grows A_i by Eq. 7, or where the body's weight adds to it.
    double amplitude_share = 0.5;
    // evodyn.rate_crossing_s: how slowly Eq. 7 lets a parameter vary. The rate constants c
    // are drawn from, and mutated within, [0, width / this], width being the parameter's
    // initial range (control/evodyn_genome.hpp): at its fastest a parameter crosses that
    // range in this many seconds. The paper says only that the parameters "were allowed
    // to vary slowly" and that c must be "sufficiently small"; 4 s is Strider's default.
    double rate_crossing_s = 4.0;
    // evodyn.fall_com_height, evodyn.upper_body_below_waist, evodyn.max_lateral_deviation,
    // evodyn.max_first_step (sim/evodyn_termination.hpp)
    sim::EvoDynLimits limits;
};

// What an episode's behaviour samples (EpisodeResult::behaviour), each from where it
// started: the centre of mass's x and y, or both feet's (x_L, y_L, x_R, y_R).
enum class Behaviour {
    centre_of_mass,
    feet,
};

// The numbers of one behaviour sample.
constexpr std::size_t behaviour_width(Behaviour behaviour) {
    return behaviour == Behaviour::feet ? 4 : 2;
}

// A horizontal force on the torso (N, world x forward and y left) for push_seconds
// from `at_s`: a kick to test a gait's balance with.
struct Push {
    double at_s = 0.0;
    double fx = 0.0;
    double fy = 0.0;
};
inline constexpr double push_seconds = 0.1;

struct EpisodeConfig {
    sim::WorldConfig world; // world.*
    // model.name: "humanoid26" (ODE mode), "biped14" (EvoDyn mode)
    sim::Model model = sim::Model::humanoid26;
    sim::HumanBodyConfig humanoid; // model.height, model.mass, model.foot_inertia_scale,
                                   // model.joint_range_scale,
                                   // model.stance_width_scale, model.start_x
    SensorConfig sensors;
    ControlConfig control;
    TerminationConfig termination;
    // fitness.function: "eq5" | "eq8" | "gated_speed"
    sim::FitnessFunction fitness = sim::FitnessFunction::eq5;
    // fitness.target_speed_mps, fitness.max_tilt_rad, fitness.min_head_share,
    // fitness.slide_penalty, fitness.min_foot_lift_m, fitness.graded_lift, fitness.bank_after_s,
    // fitness.credit_on_touchdown, fitness.fall_forfeit, fitness.fall_watch_s
    sim::GatedSpeed gated_speed;
    // shaping.torso_stiffness, shaping.torso_damping, shaping.weight_share: a hand holding
    // the torso upright and a body-weight support (not in the paper; none by default)
    sim::TorsoSupport torso_support;
    EvoDynConfig evodyn; // evodyn.*
    // What an episode records as its behaviour, for novelty search: `behaviour`'s
    // positions every behaviour_sample_s seconds (EpisodeResult::behaviour); nothing
    // when unset. Not keys: novelty.sample_s and novelty.behaviour, when
    // evolution.objectives ranks by novelty.
    std::optional<double> behaviour_sample_s;
    Behaviour behaviour = Behaviour::centre_of_mass;
    // Pushes during the episode (`strider replay --push`, robust evaluation's trials);
    // none from a config file.
    std::vector<Push> pushes;
};

} // namespace strider::control
