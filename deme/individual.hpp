// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// An individual: its genome, what its episode gave, and where it came from.

#include "control/episode.hpp"
#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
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

// A number of an individual that is not finite: its name ("fitness", "real 2") and value.
struct NonFinite {
    std::string name;
    double value = 0.0;
};

// The first of the episode's real metrics, then of the reals, that is not finite.
std::optional<NonFinite> first_non_finite(const Individual& individual);

// What is wrong with an individual's numbers, or "" when nothing is: a number not
// finite ("fitness is not finite", "real 2 is not finite") or a termination code out
// of range ("termination code 9 is not one of 0…4"). For writers without a layout.
std::string numbers_problem(const Individual& individual);

// The same, then its program checked for `layout` ("program: instruction N: ...", see
// lgp::validate): the gate for every individual read from outside (checkpoints, run
// files, migrants) before it is evaluated or enters a population.
std::string individual_problem(const Individual& individual, const lgp::RegisterLayout& layout);

} // namespace strider::deme
