// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tournament ranking by fitness, or by Pareto dominance on fitness and time upright.

#include "deme/contestant_order.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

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
    // Each contestant's number of dominators among the others (its front), and its
    // crowding distance within its front (NSGA-II's, over these few): a front's
    // extremes on either objective are infinitely crowded-free, so a stander among
    // lunges (or a lunge among standers) is kept.
    const std::size_t n = contestants.size();
    std::vector<int> dominated_by(n, 0);
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = 0; b < n; ++b) {
            dominated_by[a] += dominates(population[contestants[b]], population[contestants[a]]);
        }
    }
    std::vector<double> crowding(n, 0.0);
    const auto objective = [&](std::size_t k, int which) {
        const Individual& i = population[contestants[k]];
        return which == 0 ? i.fitness() : time_upright(i);
    };
    for (int which = 0; which < 2; ++which) {
        std::vector<std::size_t> front;
        for (std::size_t k = 0; k < n; ++k) {
            front.clear();
            for (std::size_t j = 0; j < n; ++j) {
                if (dominated_by[j] == dominated_by[k]) {
                    front.push_back(j);
                }
            }
            std::ranges::stable_sort(front, [&](std::size_t x, std::size_t y) {
                return objective(x, which) < objective(y, which);
            });
            // The extremes: the first drawn of the lowest and of the highest, so that
            // copies of one behaviour do not all count as extremes.
            const double highest = objective(front.back(), which);
            const std::size_t top = *std::ranges::find_if(
                front, [&](std::size_t j) { return objective(j, which) == highest; });
            if (k == front.front() || k == top) {
                crowding[k] = std::numeric_limits<double>::infinity();
                continue;
            }
            // A copy of the highest after its first is interior: it has no next.
            const auto at = static_cast<std::size_t>(std::ranges::find(front, k) - front.begin());
            const std::size_t next = std::min(at + 1, front.size() - 1);
            const double range = highest - objective(front.front(), which);
            if (range > 0) {
                crowding[k] +=
                    (objective(front[next], which) - objective(front[at - 1], which)) / range;
            }
        }
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
        if (dominated_by[a] != dominated_by[b]) {
            return dominated_by[a] < dominated_by[b];
        }
        if (crowding[a] != crowding[b]) {
            return crowding[a] > crowding[b];
        }
        return objective(a, 0) > objective(b, 0);
    });
    std::vector<std::size_t> ranked(n);
    for (std::size_t k = 0; k < n; ++k) {
        ranked[k] = contestants[order[k]];
    }
    std::ranges::copy(ranked, contestants.begin());
}

bool ranks_before(Objectives objectives, const Individual& a, const Individual& b) {
    if (objectives == Objectives::fitness_and_time && (dominates(a, b) || dominates(b, a))) {
        return dominates(a, b);
    }
    return a.fitness() > b.fitness();
}

} // namespace strider::deme
