// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The EvoDyn-mode episode settings the control tests share.

#include "control/episode_config.hpp"

namespace strider::control::test {

// EvoDyn mode's settings (§3.2.2): dt 0.002 s, T 20 s, K 25, a 25-step filter, Eq. 8.
inline EpisodeConfig evodyn_config() {
    EpisodeConfig c;
    c.model = sim::Model::biped14;
    c.world.dt = 0.002;
    c.termination.duration_s = 20.0;
    c.control.interval_steps = 25;
    c.sensors.moving_average = 25;
    c.fitness = sim::FitnessFunction::eq8;
    return c;
}

} // namespace strider::control::test
