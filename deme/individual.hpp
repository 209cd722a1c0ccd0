// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// An individual: its genome, what its episode gave, and where it came from.

#include "control/episode.hpp"
#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strider::deme {

inline constexpr std::uint64_t no_parent = 0; // ids start at 1

// The most arrived ancestors an individual from outside may hold (individual_problem):
// far above what a run gathers, low enough that a forged set is cheap to refuse.
inline constexpr std::size_t max_arrived_ancestors = std::size_t{1} << 20;

struct Individual {
    std::uint64_t id = 0; // unique within a run (see DemeCore::make_id)
    std::array<std::uint64_t, 2> parents{no_parent, no_parent};
    std::int64_t birth_tournament = 0; // 0 for the initial population
    int origin_deme = 0;               // the deme it was born in
    lgp::Program program;              // the LGP chromosome
    std::vector<double> reals;         // the EvoDyn real chromosome (empty in ODE mode)
    control::EpisodeResult result;     // fitness and episode metrics
    // Ids of the migrants that arrived in this deme and that this individual descends
    // from (itself included when it is such an arrival), strictly ascending; empty when
    // its line never met an arrival. It tells whether a migrant's line later produced
    // the deme's best (the migration table's produced_best).
    std::vector<std::uint64_t> arrived_ancestors;

    double fitness() const { return result.fitness; }
};

// A number of an individual that is not finite: its name ("fitness", "real 2") and value.
struct NonFinite {
    std::string name;
    double value = 0.0;
};

// The first of the episode's real metrics, then of the reals, then of the behaviour's
// values, that is not finite.
std::optional<NonFinite> first_non_finite(const Individual& individual);

// The sorted union of two individuals' arrived ancestors: what a child of both holds.
std::vector<std::uint64_t> merged_ancestors(const Individual& a, const Individual& b);

// What is wrong with an individual's numbers, or "" when nothing is: a number not
// finite ("fitness is not finite", "real 2 is not finite"), a termination code out
// of range ("termination code 9 is not one of 0…7"), or arrived ancestors not strictly
// ascending or more than max_arrived_ancestors ("N arrived ancestors, at most M").
// For writers without a layout.
std::string numbers_problem(const Individual& individual);

// The same, then its program checked for `layout` ("program: instruction N: ...", see
// lgp::validate): the gate for every individual read from outside (checkpoints, run
// files, migrants) before it is evaluated or enters a population.
std::string individual_problem(const Individual& individual, const lgp::RegisterLayout& layout);

} // namespace strider::deme
