// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The elite of a generation: the fittest, or the fittest of each niche of behaviour.

#include "deme/elite_choice.hpp"

#include "deme/contestant_order.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace strider::deme {

std::size_t time_and_step_niche(const Individual& individual) {
    const auto bin = static_cast<std::size_t>(std::clamp(time_upright(individual) / 4.0, 0.0, 4.0));
    const bool stepped = !individual.result.blew_up && individual.result.first_step_ahead_s;
    return 2 * bin + (stepped ? 1 : 0);
}

std::vector<std::size_t> choose_elite(std::span<const Individual> population, std::size_t e,
                                      EliteNiches niches) {
    assert(e <= population.size());
    std::vector<std::size_t> by_fitness(population.size());
    std::iota(by_fitness.begin(), by_fitness.end(), std::size_t{0});
    std::ranges::stable_sort(by_fitness, [&](std::size_t a, std::size_t b) {
        return population[a].fitness() > population[b].fitness();
    });
    if (niches == EliteNiches::none) {
        by_fitness.resize(e);
        return by_fitness;
    }
    // Walking the population fittest first, the first met in each niche is its best, and
    // the niches' bests come out in the order of their fitness.
    std::vector<bool> niche_filled(time_and_step_niches, false);
    std::vector<bool> kept(population.size(), false);
    std::vector<std::size_t> elite;
    for (const std::size_t i : by_fitness) {
        const std::size_t niche = time_and_step_niche(population[i]);
        if (elite.size() < e && !niche_filled[niche]) {
            niche_filled[niche] = true;
            kept[i] = true;
            elite.push_back(i);
        }
    }
    for (const std::size_t i : by_fitness) {
        if (elite.size() == e) {
            break;
        }
        if (!kept[i]) {
            elite.push_back(i);
        }
    }
    return elite;
}

} // namespace strider::deme
