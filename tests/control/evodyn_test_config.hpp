// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The EvoDyn-mode episode settings and random individuals the control tests share.

#include "control/episode_config.hpp"
#include "control/evodyn_genome.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <cstdint>
#include <vector>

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

// The 84 reals of one random individual at the default ranges (τ_max 70 N·m, share 0.5,
// crossing 4 s), drawn from `seed`.
inline std::vector<double> random_reals(std::uint64_t seed) {
    lgp::Rng rng(seed);
    return random_evodyn_reals(rng, 70.0, 0.5, 4.0);
}

// A random program of 128 instructions for the evodyn layout, drawn from `seed`.
inline lgp::Program random_program(std::uint64_t seed) {
    lgp::Rng rng(seed);
    return lgp::random_program(lgp::evodyn_layout(), 128, rng);
}

} // namespace strider::control::test
