// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Settings of one ODE world, with the paper's values (Table 2) as defaults.

#include <optional>

namespace strider::sim {

enum class Stepper {
    quick, // dWorldQuickStep: iterative, O(n), what the paper-scale runs use
    world, // dWorldStep: direct (big matrix), slower and stiffer
};

// Contact between a robot body and the ground.
struct ContactConfig {
    double friction = 1.0; // Coulomb μ (dContactApprox1 friction pyramid)
    // Softness given physically: a spring kp (N/m) and damper kd (N·s/m) per
    // contact, turned into ERP/CFM for the step size, so that changing dt keeps
    // the same contact physics. Without them, erp/cfm below are used as they are.
    std::optional<double> spring_kp = 5.0e5;
    std::optional<double> damper_kd = 5.0e3;
    double erp = 0.2;   // used only when spring_kp/damper_kd are not both given
    double cfm = 1e-5;  // likewise
    int max_points = 4; // contact points per body–ground pair
    // m: depth a contact may sink before ERP pushes back (dWorldSetContactSurfaceLayer).
    // A resting foot then keeps all its corners in contact instead of rattling between
    // 1 and 4 of them under QuickStep, which would make touch sensors flicker.
    double surface_layer = 0.001;
};

// The shortest step ODE is given: 1 µs. Positive steps far below it (a subnormal dt)
// overflow ODE's 1/dt and abort it inside a step on the NaN that follows.
inline constexpr double min_dt = 1e-6;

struct WorldConfig {
    Stepper stepper = Stepper::quick;
    int quick_iterations = 20; // QuickStep iterations
    double dt = 0.009;         // s, time step length (Table 2), in [min_dt, 0.1]
    double gravity = -9.81;    // m/s² along z
    double erp = 0.2;          // global error reduction parameter (joints)
    double cfm = 1e-9;         // global constraint force mixing (joints)
    // Drift correction of the velocity motors (Robot::step): the share of a motor's
    // accumulated creep taken back per step, and how far (rad) the reference may lead or
    // trail the angle, i.e. how much lost ground an overpowered motor may win back.
    double motor_erp = 0.2;
    double motor_slack = 0.05;
    ContactConfig contact;
    unsigned long random_seed = 0; // dRandSetSeed before each episode (QuickStep shuffles rows)
};

// ERP and CFM that make a constraint behave as a spring kp with damper kd at step
// dt (ODE manual, "How do I make a spring with ERP and CFM?"):
// ERP = dt·kp / (dt·kp + kd), CFM = 1 / (dt·kp + kd).
struct ErpCfm {
    double erp;
    double cfm;
};
ErpCfm erp_cfm_from_spring(double kp, double kd, double dt);

// The ERP/CFM a contact uses under `config` at its dt.
ErpCfm contact_erp_cfm(const WorldConfig& config);

// Throws SettingError naming the key ("world.dt", "world.contact.friction", ...),
// the value and the allowed range, e.g. "world.dt = -0.01: must be in [1e-06, 0.1] s".
// Ranges: dt [min_dt, 0.1] s; quick_iterations 1…1000; gravity finite; erp, motor_erp,
// contact.erp [0, 1]; cfm, contact.cfm finite ≥ 0; motor_slack [0, 1] rad;
// contact.friction finite ≥ 0; contact.spring_kp finite > 0 and contact.damper_kd
// finite ≥ 0, both given or neither; contact.surface_layer [0, 0.1] m;
// contact.max_points 1…64. NaN fails every check.
void validate(const WorldConfig& config);

} // namespace strider::sim
