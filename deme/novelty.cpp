// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Novelty: the sparseness of a behaviour among the population's and the archive's.

#include "deme/novelty.hpp"

#include <algorithm>
#include <cmath>

namespace strider::deme {
namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = a[i] - b[i];
        sum += d * d;
    }
    return std::sqrt(sum);
}

} // namespace

void NoveltyArchive::add(const std::vector<double>& behaviour, std::size_t capacity) {
    if (capacity == 0) {
        return;
    }
    if (behaviours.size() < capacity) {
        behaviours.push_back({behaviour});
    } else {
        behaviours[static_cast<std::size_t>(added % capacity)] = {behaviour};
    }
    ++added;
}

double novelty(const Individual& individual, std::span<const Individual> population,
               std::size_t self, const NoveltyArchive& archive, int k) {
    if (individual.result.blew_up || k < 1) {
        return 0.0;
    }
    const std::vector<double>& behaviour = individual.result.behaviour;
    std::vector<double> distances;
    distances.reserve(population.size() + archive.behaviours.size());
    for (std::size_t i = 0; i < population.size(); ++i) {
        if (i != self && !population[i].result.blew_up) {
            distances.push_back(distance(behaviour, population[i].result.behaviour));
        }
    }
    for (const ArchivedBehaviour& archived : archive.behaviours) {
        distances.push_back(distance(behaviour, archived.values));
    }
    if (distances.empty()) {
        return 0.0;
    }
    const std::size_t nearest = std::min(distances.size(), static_cast<std::size_t>(k));
    std::nth_element(distances.begin(),
                     distances.begin() + static_cast<std::ptrdiff_t>(nearest - 1), distances.end());
    // Summed in ascending order, so that the sum does not depend on how nth_element
    // left the nearest.
    std::sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(nearest));
    double sum = 0.0;
    for (std::size_t i = 0; i < nearest; ++i) {
        sum += distances[i];
    }
    return sum / static_cast<double>(nearest);
}

} // namespace strider::deme
