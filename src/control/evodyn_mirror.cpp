// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The mirrored legs of EvoDyn mode: the right leg's sinusoids from the left leg's.

#include "control/evodyn_mirror.hpp"

#include <numbers>
#include <stdexcept>

namespace strider::control {

void mirror_left_leg_sinusoids(std::span<double> parameters) {
    if (parameters.size() != evodyn_reals::parameters) {
        throw std::invalid_argument("mirror_left_leg_sinusoids needs the 42 parameters");
    }
    using namespace evodyn_reals;
    for (std::size_t j = 0; j < evodyn_leg_dofs; ++j) {
        const std::size_t left = evodyn_left_leg + j;
        const std::size_t right = evodyn_right_leg + j;
        parameters[amplitude + right] = evodyn_mirror_signs[j] * parameters[amplitude + left];
        parameters[frequency + right] = parameters[frequency + left];
        parameters[phase + right] = parameters[phase + left] + std::numbers::pi;
    }
}

} // namespace strider::control
