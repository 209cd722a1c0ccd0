// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The paper's EvoDyn-mode control loop (§3.2.2): joint angles and touch sensors into
// the registers, the program run by the VRM, its outputs as the rates of Eq. 7 of the
// parameters of the sinusoidal torques of Eq. 6, torques out.

#include "control/episode_config.hpp"
#include "control/evodyn_genome.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/vrm.hpp"
#include "sim/robot.hpp"

#include <array>
#include <span>
#include <vector>

namespace strider::control {

// Eq. 6: the torque r_i(t) = A_i sin(k_i t + δ_i).
double sinusoid_torque(double amplitude, double frequency, double phase, double t);

// Eq. 7, dz/dt = c tanh r, integrated by explicit Euler over `interval` seconds:
// z + interval · c · tanh r. A NaN output register (0/0 cannot happen, but ∞ − ∞ can)
// gives the rate 0, as a NaN motor signal gives 0 in ODE mode.
double parameter_step(double z, double c, double r, double interval);

// The layout an EvoDyn-mode episode runs its programs under: evodyn, or with the tilt
// and clock sensors the configuration asks for (sensors.tilt, sensors.clock_period_s)
// as registers after r70 (lgp::evodyn_layout_with).
const lgp::RegisterLayout& evodyn_layout_for(const EpisodeConfig& config);

class EvoDynController {
public:
    // `program` must be decoded for `layout` (evodyn_layout_for(config)); `reals` are
    // the 84 of evodyn_genome.hpp (checked: std::invalid_argument). Updates come every
    // `interval_s` = K·dt seconds; torques are clamped to ±max_torque. With `symmetry`
    // mirrored the right leg's parameters follow the left leg's (evodyn_mirror.hpp),
    // from the chromosome's initial values on: the right leg's own reals and rate
    // registers (r15–r20, r29–r34, r43–r48) are not used.
    EvoDynController(const lgp::DecodedProgram& program, const lgp::RegisterLayout& layout,
                     std::span<const double> reals, double interval_s, double max_torque,
                     Symmetry symmetry = Symmetry::none);

    // One update at time t (s since the start), every K steps:
    //   (1) the 14 joint angles go to r1–r14, the filtered sensor readings (the 8 touch
    //       sensors, then tilt and clock where the layout has them) to r63 on;
    //       the constants 0.1, 0.01, 0.001 to r60–r62; r15–r59 are zeroed;
    //   (2) the VRM runs the program;
    //   (3) each DOF i gets the torque A_i sin(k_i t + δ_i) of the parameters as they
    //       are at t, clamped, and holds it until the next update;
    //   (4) each parameter z moves on by Eq. 7 over the coming interval K·dt with the
    //       rate c_z tanh r_z, r_z its output register: r15–r28 for A_i, r29–r42 for
    //       k_i, r43–r56 for δ_i; mirrored, the right leg's then follow the left's.
    // At t = 0 the torques are those of the chromosome's initial values.
    void update(sim::Robot& robot, std::span<const double> sensors, double t);

    // A_1…A_14, k_1…k_14, δ_1…δ_14 now: after an update, those of the next one.
    std::span<const double> parameters() const { return parameters_; }
    std::span<const double> registers() const { return registers_; }

private:
    const lgp::DecodedProgram& program_;
    const lgp::RegisterLayout& layout_;
    double interval_s_;
    double max_torque_;
    bool mirrored_;
    std::vector<double> registers_;
    std::array<double, evodyn_reals::parameters> parameters_{};
    std::array<double, evodyn_reals::parameters> rates_{}; // the c of each parameter
};

} // namespace strider::control
