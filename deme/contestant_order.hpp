// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// How a tournament ranks its contestants: by fitness (the paper, §3.1.4), or by two
// objectives at once, fitness and the time the episode lasted (evolution.objectives).

#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace strider::deme {

// The time an episode lasted before it ended, the second objective: its duration, or 0
// for a blow-up (whose duration says nothing about standing).
double time_upright(const Individual& individual);

// Orders `contestants` (indices into `population`) best first. With Objectives::fitness
// by fitness; with fitness_and_time by the number of other contestants that dominate
// each one on (F, time upright) — at least as good on both, better on one — fewest
// first, then, within a front, by crowding distance (NSGA-II's, over the contestants:
// a front's extremes on either objective first, the first drawn of equal extremes
// only), then by fitness. Both are stable: equal contestants keep their order.
void order_contestants(Objectives objectives, std::span<const Individual> population,
                       std::span<std::size_t> contestants);

// Whether `a` ranks before `b` when they are the only two (a tournament's children).
bool ranks_before(Objectives objectives, const Individual& a, const Individual& b);

} // namespace strider::deme
