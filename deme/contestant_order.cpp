// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tournament ranking by fitness, by novelty, or by Pareto dominance on fitness and one
// or two more objectives.

#include "deme/contestant_order.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <numeric>

namespace strider::deme {
namespace {

// How many objectives a Pareto ranking compares (0: not a Pareto ranking).
int pareto_objectives(Objectives objectives) {
    switch (objectives) {
    case Objectives::fitness_and_time:
    case Objectives::fitness_and_novelty:
    case Objectives::fitness_and_time_after_step:
    case Objectives::fitness_and_step_weighted_time:
    case Objectives::fitness_and_weight_shifted_time:
    case Objectives::fitness_and_weight_over_foot:
        return 2;
    case Objectives::fitness_time_and_novelty:
        return 3;
    case Objectives::fitness:
    case Objectives::novelty:
        return 0;
    }
    return 0;
}

// Contestant k's value of objective `which` (0: fitness, 1: the second, 2: the third).
double objective(const Standing& s, int which) {
    return which == 0 ? s.fitness : which == 1 ? s.second : s.third;
}

// Whether `a` dominates `b` on the first `objectives` objectives: at least as good on
// each, better on one.
bool dominates(const Standing& a, const Standing& b, int objectives) {
    bool better = false;
    for (int which = 0; which < objectives; ++which) {
        if (!(objective(a, which) >= objective(b, which))) {
            return false;
        }
        better = better || objective(a, which) > objective(b, which);
    }
    return better;
}

// Each contestant's crowding distance within its front (NSGA-II's, over these few): a
// front's extremes on any of the `objectives` are infinitely crowded-free, so a stander
// among lunges (or a lunge among standers) is kept.
std::vector<double> crowding(std::span<const Standing> standings,
                             const std::vector<int>& dominated_by, int objectives) {
    const std::size_t n = standings.size();
    std::vector<double> crowding(n, 0.0);
    std::vector<bool> done(n, false);
    std::vector<std::size_t> front;
    for (std::size_t first = 0; first < n; ++first) {
        if (done[first]) {
            continue;
        }
        front.clear();
        for (std::size_t j = 0; j < n; ++j) {
            if (dominated_by[j] == dominated_by[first]) {
                front.push_back(j);
                done[j] = true;
            }
        }
        for (int which = 0; which < objectives; ++which) {
            std::vector<std::size_t> sorted = front;
            std::ranges::stable_sort(sorted, [&](std::size_t x, std::size_t y) {
                return objective(standings[x], which) < objective(standings[y], which);
            });
            // The extremes: the first drawn of the lowest and of the highest, so that
            // copies of one behaviour do not all count as extremes.
            const double lowest = objective(standings[sorted.front()], which);
            const double highest = objective(standings[sorted.back()], which);
            const std::size_t top = *std::ranges::find_if(
                sorted, [&](std::size_t j) { return objective(standings[j], which) == highest; });
            const double range = highest - lowest;
            for (std::size_t at = 0; at < sorted.size(); ++at) {
                const std::size_t k = sorted[at];
                if (at == 0 || k == top) {
                    crowding[k] = std::numeric_limits<double>::infinity();
                } else if (range > 0) {
                    // A copy of the highest after its first is interior: it has no next.
                    const std::size_t next = std::min(at + 1, sorted.size() - 1);
                    crowding[k] += (objective(standings[sorted[next]], which) -
                                    objective(standings[sorted[at - 1]], which)) /
                                   range;
                }
            }
        }
    }
    return crowding;
}

} // namespace

double time_upright(const Individual& individual) {
    return individual.result.blew_up ? 0.0 : individual.result.duration_s;
}

double time_upright_after_step(const Individual& individual) {
    const control::EpisodeResult& r = individual.result;
    if (r.blew_up || !r.first_step_ahead_s) {
        return 0.0;
    }
    return std::max(0.0, r.duration_s - *r.first_step_ahead_s);
}

double time_with_weight_over_foot(const Individual& individual) {
    return individual.result.blew_up ? 0.0 : individual.result.weight_over_foot_s;
}

Standing standing(Objectives objectives, const Individual& individual, double novelty) {
    switch (objectives) {
    case Objectives::fitness:
        return {individual.fitness(), 0.0};
    case Objectives::fitness_and_time:
        return {individual.fitness(), time_upright(individual)};
    case Objectives::novelty:
    case Objectives::fitness_and_novelty:
        return {individual.fitness(), novelty};
    case Objectives::fitness_time_and_novelty:
        return {individual.fitness(), time_upright(individual), novelty};
    case Objectives::fitness_and_time_after_step:
        return {individual.fitness(), time_upright_after_step(individual)};
    case Objectives::fitness_and_step_weighted_time:
        return {individual.fitness(),
                time_upright(individual) + time_upright_after_step(individual)};
    case Objectives::fitness_and_weight_shifted_time:
        return {individual.fitness(),
                time_upright(individual) + time_with_weight_over_foot(individual)};
    case Objectives::fitness_and_weight_over_foot:
        return {individual.fitness(), time_with_weight_over_foot(individual)};
    }
    return {individual.fitness(), 0.0};
}

void order_contestants(Objectives objectives, std::span<const Standing> standings,
                       std::span<std::size_t> contestants) {
    assert(standings.size() == contestants.size());
    const std::size_t n = contestants.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (objectives == Objectives::fitness) {
        std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
            return standings[a].fitness > standings[b].fitness;
        });
    } else if (objectives == Objectives::novelty) {
        std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
            return ranks_before(objectives, standings[a], standings[b]);
        });
    } else {
        const int compared = pareto_objectives(objectives);
        std::vector<int> dominated_by(n, 0);
        for (std::size_t a = 0; a < n; ++a) {
            for (std::size_t b = 0; b < n; ++b) {
                dominated_by[a] += dominates(standings[b], standings[a], compared);
            }
        }
        const std::vector<double> crowded = crowding(standings, dominated_by, compared);
        std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
            if (dominated_by[a] != dominated_by[b]) {
                return dominated_by[a] < dominated_by[b];
            }
            if (crowded[a] != crowded[b]) {
                return crowded[a] > crowded[b];
            }
            return standings[a].fitness > standings[b].fitness;
        });
    }
    std::vector<std::size_t> ranked(n);
    for (std::size_t k = 0; k < n; ++k) {
        ranked[k] = contestants[order[k]];
    }
    std::ranges::copy(ranked, contestants.begin());
}

void order_contestants(Objectives objectives, std::span<const Individual> population,
                       std::span<std::size_t> contestants) {
    assert(!uses_novelty(objectives));
    std::vector<Standing> standings;
    standings.reserve(contestants.size());
    for (const std::size_t c : contestants) {
        standings.push_back(standing(objectives, population[c]));
    }
    order_contestants(objectives, standings, contestants);
}

bool ranks_before(Objectives objectives, const Standing& a, const Standing& b) {
    if (objectives == Objectives::novelty && a.second != b.second) {
        return a.second > b.second;
    }
    const int compared = pareto_objectives(objectives);
    if (compared > 0 && (dominates(a, b, compared) || dominates(b, a, compared))) {
        return dominates(a, b, compared);
    }
    return a.fitness > b.fitness;
}

bool ranks_before(Objectives objectives, const Individual& a, const Individual& b) {
    assert(!uses_novelty(objectives));
    return ranks_before(objectives, standing(objectives, a), standing(objectives, b));
}

} // namespace strider::deme
