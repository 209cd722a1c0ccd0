// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// control.symmetry = "mirrored" in EvoDyn mode (not in the paper; docs/episode.md): the
// right leg's sinusoids of Eq. 6 are the left leg's, reflected through the sagittal
// plane and half a period on, so that one set of parameters drives both legs in turn.

#include "control/evodyn_genome.hpp"

#include <array>
#include <cstddef>
#include <span>

namespace strider::control {

// The legs' DOFs in register order: the right leg's r1–r6, the left leg's r7–r12 (hip
// pitch, roll, yaw, knee, ankle pitch, ankle roll; docs/models.md). A pitch keeps its
// sign in the mirror image; a roll or a yaw changes it (both legs' axes are the same
// world axes, so the left leg's adduction is the right one's negative angle).
inline constexpr std::size_t evodyn_leg_dofs = 6;
inline constexpr std::size_t evodyn_right_leg = 0;
inline constexpr std::size_t evodyn_left_leg = 6;
inline constexpr std::array<double, evodyn_leg_dofs> evodyn_mirror_signs = {1.0, -1.0, -1.0,
                                                                            1.0, 1.0,  -1.0};

// Sets the right leg's A, k, δ (of the 42 parameters, evodyn_reals order) from the left
// leg's: A_R = σ A_L, k_R = k_L, δ_R = δ_L + π, σ from evodyn_mirror_signs. Then
// τ_R(t) = σ A_L sin(k_L t + δ_L + π): the mirror image of the left leg's torque half of
// its period later (for a pitch, the opposite torque at the same instant: the legs swing
// in turn; for a roll, the same torque about the world axis: the legs sway together).
// The waist's two DOFs keep their own parameters.
void mirror_left_leg_sinusoids(std::span<double> parameters);

} // namespace strider::control
