// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Motor signal generation (MSG, Eq. 1): a calculation register's value to a direction in {−1, 0,
// +1}.

#include "control/episode_config.hpp"

#include <cstdint>

namespace strider::control {

// The paper prints ε(x) = −1 if x < κ, +1 if x > κ, 0 otherwise, which leaves 0
// only for x == κ exactly; the dead band |x| ≤ κ → 0 is the reading that makes κ a
// threshold, and the default. NaN gives 0 either way.
constexpr std::int8_t motor_signal(double x, double kappa, MotorSignal mode) {
    if (x > kappa) {
        return 1;
    }
    const double lower = mode == MotorSignal::dead_band ? -kappa : kappa;
    return x < lower ? -1 : 0;
}

} // namespace strider::control
