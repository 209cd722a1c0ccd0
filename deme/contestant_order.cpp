// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tournament ranking by fitness, or by Pareto dominance on fitness and time upright.

#include "deme/contestant_order.hpp"

#include <algorithm>

namespace strider::deme {
namespace {

bool dominates(const Individual& a, const Individual& b) {
    const double fa = a.fitness(), fb = b.fitness();
    const double ta = time_upright(a), tb = time_upright(b);
    return fa >= fb && ta >= tb && (fa > fb || ta > tb);
}

} // namespace

double time_upright(const Individual& individual) {
    return individual.result.blew_up ? 0.0 : individual.result.duration_s;
}

void order_contestants(Objectives objectives, std::span<const Individual> population,
                       std::span<std::size_t> contestants) {
    if (objectives == Objectives::fitness) {
        std::ranges::stable_sort(contestants, [&](std::size_t a, std::size_t b) {
            return population[a].fitness() > population[b].fitness();
        });
        return;
    }
    std::vector<int> dominated_by(population.size(), 0);
    for (const std::size_t a : contestants) {
        for (const std::size_t b : contestants) {
            dominated_by[a] += dominates(population[b], population[a]) ? 1 : 0;
        }
    }
    std::ranges::stable_sort(contestants, [&](std::size_t a, std::size_t b) {
        if (dominated_by[a] != dominated_by[b]) {
            return dominated_by[a] < dominated_by[b];
        }
        return population[a].fitness() > population[b].fitness();
    });
}

bool ranks_before(Objectives objectives, const Individual& a, const Individual& b) {
    if (objectives == Objectives::fitness_and_time && (dominates(a, b) || dominates(b, a))) {
        return dominates(a, b);
    }
    return a.fitness() > b.fitness();
}

} // namespace strider::deme
