// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Statistics records: fitness and length summaries of a population, with the counters.

#include "deme/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace strider::deme {

StatsRecord make_stats(std::span<const Individual> population,
                       std::span<const std::size_t> effective_lengths, const Counters& counters,
                       double wall_seconds) {
    assert(effective_lengths.size() == population.size());
    StatsRecord s;
    s.tournament = counters.tournaments;
    s.generation = counters.generations;
    s.evaluations = counters.evaluations;
    s.simulated = counters.simulated;
    s.cache_hits = counters.cache_hits;
    s.simulated_steps = counters.simulated_steps;
    s.reused_episodes = counters.reused_episodes;
    s.reused_steps = counters.reused_steps;
    s.wall_seconds = wall_seconds;
    s.terminations = counters.terminations;
    s.blow_ups = counters.terminations[static_cast<std::size_t>(sim::Termination::blow_up)];
    s.migrants_in = counters.migrants_in;
    s.migrants_out = counters.migrants_out;
    if (population.empty()) {
        return s; // nothing to summarise; the fitness fields stay 0
    }

    const auto n = static_cast<double>(population.size());
    std::vector<double> fitness;
    fitness.reserve(population.size());
    double length_sum = 0.0;
    for (const Individual& individual : population) {
        fitness.push_back(individual.fitness());
        length_sum += static_cast<double>(individual.program.size());
    }
    double effective_sum = 0.0;
    for (std::size_t length : effective_lengths) {
        effective_sum += static_cast<double>(length);
    }
    s.mean_length = length_sum / n;
    s.mean_effective_length = effective_sum / n;

    std::ranges::sort(fitness);
    s.worst = fitness.front();
    s.best = fitness.back();
    const std::size_t mid = fitness.size() / 2;
    s.median = fitness.size() % 2 == 1 ? fitness[mid] : 0.5 * (fitness[mid - 1] + fitness[mid]);

    double sum = 0.0;
    for (double f : fitness) {
        sum += f;
    }
    s.mean = sum / n;
    // Two passes: the deviations are summed after the mean is known, which keeps
    // precision when fitness values are large and close together.
    double squares = 0.0;
    for (double f : fitness) {
        squares += (f - s.mean) * (f - s.mean);
    }
    s.std = std::sqrt(squares / n); // population standard deviation: divided by P
    return s;
}

} // namespace strider::deme
