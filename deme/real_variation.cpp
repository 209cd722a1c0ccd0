// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Random real chromosomes, one-point crossover and Gaussian mutation, with their draw order.

#include "deme/real_variation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::deme {

namespace {

double clamp_to(double x, const RealGene& gene) {
    return std::clamp(x, gene.lower, gene.upper);
}

} // namespace

std::vector<double> random_reals(std::span<const RealGene> genes, lgp::Rng& rng) {
    std::vector<double> reals;
    reals.reserve(genes.size());
    for (const RealGene& gene : genes) {
        assert(std::isfinite(gene.lower) && std::isfinite(gene.upper) && gene.lower <= gene.upper);
        // lower + span·u can round up to upper itself: the clamp keeps it in range.
        const double u = rng.uniform01();
        reals.push_back(clamp_to(gene.lower + (gene.upper - gene.lower) * u, gene));
    }
    return reals;
}

std::pair<std::vector<double>, std::vector<double>>
one_point_crossover(const std::vector<double>& mother, const std::vector<double>& father,
                    lgp::Rng& rng) {
    if (mother.size() != father.size()) {
        throw std::invalid_argument("one-point crossover of real chromosomes of " +
                                    std::to_string(mother.size()) + " and " +
                                    std::to_string(father.size()) + " genes");
    }
    const std::size_t n = mother.size();
    if (n < 2) {
        return {mother, father};
    }
    const auto cut = static_cast<std::ptrdiff_t>(1 + rng.below(n - 1));
    std::vector<double> first(mother.begin(), mother.begin() + cut);
    first.insert(first.end(), father.begin() + cut, father.end());
    std::vector<double> second(father.begin(), father.begin() + cut);
    second.insert(second.end(), mother.begin() + cut, mother.end());
    return {std::move(first), std::move(second)};
}

std::size_t mutate_reals(std::vector<double>& reals, std::span<const RealGene> genes, double p,
                         double sigma, lgp::Rng& rng) {
    if (reals.size() != genes.size()) {
        throw std::invalid_argument("a real chromosome of " + std::to_string(reals.size()) +
                                    " genes mutated with " + std::to_string(genes.size()) +
                                    " gene ranges");
    }
    std::size_t hits = 0;
    for (std::size_t i = 0; i < reals.size(); ++i) {
        // The Bernoulli draw comes first and always, so that the stream does not
        // depend on which genes were hit before.
        if (!rng.bernoulli(p)) {
            continue;
        }
        const RealGene& gene = genes[i];
        reals[i] = clamp_to(reals[i] + sigma * (gene.upper - gene.lower) * rng.normal(), gene);
        ++hits;
    }
    return hits;
}

} // namespace strider::deme
