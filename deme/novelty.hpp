// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Novelty search (Lehman & Stanley 2011, "Abandoning objectives"): a tournament may rank
// its contestants by how far their behaviour, the path of the centre of mass
// (control::EpisodeResult::behaviour), lies from what the deme has seen, instead of by
// how far they got. Not in the paper; evolution.objectives = "novelty" or
// "fitness_and_novelty" (deme/contestant_order.hpp).

#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace strider::deme {

// The most values a loaded behaviour, and the most behaviours a loaded archive, may
// hold: far above what a run makes (T / sample_s pairs; the capacity's key allows
// 100,000), low enough that a forged count is cheap to refuse.
inline constexpr std::size_t max_behaviour_values = std::size_t{1} << 20;
inline constexpr std::size_t max_archive_size = std::size_t{1} << 20;

// One behaviour of the archive (a struct, so that checkpoints can bound its length).
struct ArchivedBehaviour {
    std::vector<double> values;
};

// The behaviours a deme has set aside, so that what was once novel stays known after it
// has left the population: each child enters with novelty.archive_probability (a draw
// of the deme's generator); when full, the newest takes the oldest's place. Part of
// the deme's state, in checkpoints.
struct NoveltyArchive {
    std::vector<ArchivedBehaviour> behaviours;
    std::uint64_t added = 0; // behaviours ever added: the next goes to added % capacity

    void add(const std::vector<double>& behaviour, std::size_t capacity);
};

// ρ: the mean Euclidean distance of `individual`'s behaviour to its k nearest among
// the population's members other than population[self] (self ≥ its size: none skipped)
// and the archive's; fewer when there are fewer. A blow-up's is 0 and a blow-up is
// nobody's neighbour: its path before the blow-up says nothing about a gait, and
// would otherwise be the most novel of all. Behaviours of unequal length are compared
// over the shorter.
double novelty(const Individual& individual, std::span<const Individual> population,
               std::size_t self, const NoveltyArchive& archive, int k);

} // namespace strider::deme
