// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Distinct population indices by rank, by tournament or uniformly: what both the
// selection and the replacement policies are made of.
//
// Every draw is rng.below(m) for a pool of m indices, made in the order described at
// each function, so that a seed and a population give the same indices everywhere.

#include "deme/individual.hpp"
#include "lgp/random.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::migration::detail {

using Population = std::span<const deme::Individual>;

// Throws std::invalid_argument unless `count` distinct individuals can be had.
inline void check_count(std::size_t count, std::size_t population_size) {
    if (count > population_size) {
        throw std::invalid_argument("cannot choose " + std::to_string(count) +
                                    " distinct individuals from a deme of " +
                                    std::to_string(population_size) +
                                    " (migration.migrants must not exceed population.size)");
    }
}

// The order "fitter first, and on equal fitness the lower index first": a strict total
// order on indices (for fitness that is not NaN), so sorting by it needs no stability.
inline auto fitter_first(Population population) {
    return [population](std::size_t a, std::size_t b) {
        const double fa = population[a].fitness();
        const double fb = population[b].fitness();
        return fa > fb || (fa == fb && a < b);
    };
}

// Exactly the reverse of fitter_first: less fit first, and on equal fitness the higher
// index first. The worst of a population is thus the last of its best, so on a flat
// population best and worst pick opposite ends.
inline auto less_fit_first(Population population) {
    return [population](std::size_t a, std::size_t b) { return fitter_first(population)(b, a); };
}

// 0, 1, …, n − 1.
inline std::vector<std::size_t> all_indices(std::size_t n) {
    std::vector<std::size_t> indices(n);
    std::iota(indices.begin(), indices.end(), std::size_t{0});
    return indices;
}

// The first `count` indices in the order `before`, in that order. Draws nothing.
template <class Before>
std::vector<std::size_t> first_in_order(std::size_t n, std::size_t count, Before before) {
    std::vector<std::size_t> indices = all_indices(n);
    std::partial_sort(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(count),
                      indices.end(), before);
    indices.resize(count);
    return indices;
}

// `count` distinct indices uniformly, in draw order, by a partial Fisher–Yates shuffle
// of 0 … n − 1 (the deme's contestant draw): for k = 0 … count − 1,
// j = k + below(n − k), swap(index[k], index[j]), pick k is index[k]. count draws.
inline std::vector<std::size_t> uniform_distinct(std::size_t n, std::size_t count, lgp::Rng& rng) {
    std::vector<std::size_t> indices = all_indices(n);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t j = k + static_cast<std::size_t>(rng.below(n - k));
        std::swap(indices[k], indices[j]);
    }
    indices.resize(count);
    return indices;
}

// `count` tournaments, each among individuals not picked before, each picking the
// first of its contestants in the order `before`. The pool starts as 0 … n − 1; for
// each pick, with m the pool's size and t = min(size, m):
//   contestants: for j = 0 … t − 1, r = j + below(m − j), swap(pool[j], pool[r]),
//   contestant j is pool[j] (t draws, also when t = m);
//   the pick leaves the pool: the pool's last index takes its place.
// So count · t draws in all while the pool holds at least `size`.
template <class Before>
std::vector<std::size_t> tournament_picks(std::size_t n, std::size_t count, std::size_t size,
                                          lgp::Rng& rng, Before before) {
    std::vector<std::size_t> pool = all_indices(n);
    std::vector<std::size_t> picks;
    picks.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t m = pool.size();
        const std::size_t t = std::min(size, m);
        std::size_t pick = 0; // a position in the pool
        for (std::size_t j = 0; j < t; ++j) {
            const std::size_t r = j + static_cast<std::size_t>(rng.below(m - j));
            std::swap(pool[j], pool[r]);
            if (before(pool[j], pool[pick])) {
                pick = j;
            }
        }
        picks.push_back(pool[pick]);
        pool[pick] = pool.back();
        pool.pop_back();
    }
    return picks;
}

} // namespace strider::migration::detail
