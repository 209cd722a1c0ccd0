// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The real chromosome of EvoDyn mode (§3.2.3): 84 numbers, the initial values of the
// 42 parameters A_i, k_i, δ_i of Eq. 6 and the 42 rate constants c of Eq. 7, in one
// fixed order, with the ranges random ones are drawn from.

#include "control/real_range.hpp"
#include "lgp/random.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace strider::control {

// Joints driven by Eq. 6, i = 1 … 14: biped14's DOFs in register order (r1–r14).
inline constexpr std::size_t evodyn_joints = 14;

// Where each group of 14 starts in the chromosome; joint i (1-based) of a group is at
// offset + i − 1. The parameters (A, k, δ) come first, then their rate constants in
// the same order, so that parameter p's c is at p + evodyn_rates.
namespace evodyn_reals {
inline constexpr std::size_t amplitude = 0;       // A_i, N·m
inline constexpr std::size_t frequency = 14;      // k_i, rad/s
inline constexpr std::size_t phase = 28;          // δ_i, rad
inline constexpr std::size_t amplitude_rate = 42; // c of A_i, N·m/s
inline constexpr std::size_t frequency_rate = 56; // c of k_i, rad/s²
inline constexpr std::size_t phase_rate = 70;     // c of δ_i, rad/s
inline constexpr std::size_t parameters = 42;     // A, k, δ; also the offset of the rates
inline constexpr std::size_t count = 84;
} // namespace evodyn_reals

// The initialisation ranges of the 84 reals, in chromosome order, for torques limited
// to ±max_torque (evodyn.max_torque), amplitudes within ±amplitude_share·max_torque
// (evodyn.amplitude_share) and rates whose fastest crosses a parameter's range in
// rate_crossing_s seconds (evodyn.rate_crossing_s). The paper gives none; these are
// Strider's:
//   A_i ∈ ±amplitude_share·max_torque, by default ±max_torque/2: Winter's peak joint
//     moments in walking are about 1–1.5 N·m/kg (45–70 N·m here), so half the limit
//     spans gait-sized torques without starting every joint at its limit; the sign is
//     free (A sin x = −A sin(x+π)).
//   k_i ∈ [0, 4π] rad/s, 0–2 Hz: a human stride is about 1 Hz (each joint oscillates
//     once per stride), a step 2 Hz; 0 is a constant torque A_i sin δ_i.
//   δ_i ∈ [−π, π]: every phase once.
//   c ∈ [0, width / rate_crossing_s], width being the parameter's range above (at the
//     default 4 s, c of A_i: max_torque/4 N·m/s; of k_i: π rad/s²; of δ_i: π/2 rad/s):
//     at its fastest a parameter crosses its whole range in rate_crossing_s, by default
//     a fifth of T = 20 s. "Allowed to vary slowly" (§3.2.2), since |dz/dt| ≤ c; c ≥ 0
//     because tanh r gives the direction.
std::array<RealRange, evodyn_reals::count>
evodyn_real_ranges(double max_torque, double amplitude_share, double rate_crossing_s);

// 84 reals drawn uniformly from evodyn_real_ranges(...), in chromosome order, one draw of
// `rng` (uniform01) each.
std::vector<double> random_evodyn_reals(lgp::Rng& rng, double max_torque, double amplitude_share,
                                        double rate_crossing_s);

// The paper's name of real j (0-based): "A_1", "k_14", "δ_3", "c(A_1)", "c(δ_14)".
std::string evodyn_real_name(std::size_t j);

// Throws std::invalid_argument unless `reals` holds 84 finite numbers, naming the
// count or the first non-finite real: "EvoDyn mode needs 84 reals (A_i, k_i, δ_i and
// their rate constants c, i = 1 … 14), got 42", "real 3 (A_4) is nan: must be finite".
void check_evodyn_reals(std::span<const double> reals);

} // namespace strider::control
