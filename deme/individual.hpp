// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// An individual: its genome, what its episode gave, and where it came from.

#include "control/episode.hpp"
#include "lgp/program.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace strider::deme {

inline constexpr std::uint64_t no_parent = 0; // ids start at 1

struct Individual {
    std::uint64_t id = 0; // unique within a run (see Deme::make_id)
    std::array<std::uint64_t, 2> parents{no_parent, no_parent};
    std::int64_t birth_tournament = 0; // 0 for the initial population
    int origin_deme = 0;               // the deme it was born in
    lgp::Program program;              // the LGP chromosome
    std::vector<double> reals;         // the EvoDyn real chromosome (empty in ODE mode)
    control::EpisodeResult result;     // fitness and episode metrics

    double fitness() const { return result.fitness; }
};

} // namespace strider::deme
