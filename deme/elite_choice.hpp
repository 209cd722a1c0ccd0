// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which individuals a generation keeps unchanged (evolution.elitism, §3.2.4's
// generational replacement): the E fittest, or the fittest of each niche of behaviour
// (evolution.elite_niches), so that a kind of individual that is not the fittest (a
// statue among lunges, a held step among statues) is not bred out in one generation.

#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace strider::deme {

// The niche of `individual` under EliteNiches::time_and_step: its time upright in 4 s
// bins (0–4, 4–8, 8–12, 12–16, and 16 s or more: EvoDyn's T = 20 s is the last), times
// two for whether it set a foot down ahead (EpisodeResult::first_step_ahead_s). A
// blow-up counts as 0 s and no step. Niches are 0 … time_and_step_niches − 1.
inline constexpr std::size_t time_and_step_niches = 10;
std::size_t time_and_step_niche(const Individual& individual);

// The indices of the `e` individuals a generation keeps, best first. EliteNiches::none:
// the e fittest (a stable sort by fitness: on equal fitness the lower index first).
// time_and_step: the fittest of each niche (on equal fitness the lower index), the
// niches in the order of their fittest; when e is more than the niches filled, the rest
// are the fittest of those not yet kept, and when fewer, the fittest niches' bests.
// Requires e ≤ population.size().
std::vector<std::size_t> choose_elite(std::span<const Individual> population, std::size_t e,
                                      EliteNiches niches);

} // namespace strider::deme
