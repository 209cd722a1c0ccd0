// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Generational replacement (§3.2.4): a generation's children replace all but its elite.
//
// generation() draws from the deme's generator in this order, and nowhere else: for
// each of its ⌈(P − E)/2⌉ tournaments in turn, breed()'s draws (deme_core.cpp), all
// against the previous population, which stays as it is until the generation ends,
// then bring_up()'s of its children (under novelty objectives, the archive's draw).
// When P − E is odd, the last tournament's child 1 is dropped after its draws, before
// it has an id or is evaluated, so that every tournament draws alike. The choice of
// the elite (deme/elite_choice.hpp), ids and evaluation draw nothing.

#include "deme/generational_deme.hpp"

#include "deme/elite_choice.hpp"

#include <algorithm>
#include <cassert>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace strider::deme {

namespace {

void check(const EvolutionConfig& config) {
    if (config.replacement != ReplacementScheme::generational) {
        throw std::invalid_argument(
            "evolution.replacement_scheme = \"steady_state\": that is "
            "SteadyStateDeme's; a generational deme needs \"generational\"");
    }
    if (config.elitism < 0 || config.elitism >= config.population_size) {
        throw std::invalid_argument(
            "evolution.elitism = " + std::to_string(config.elitism) +
            ": must lie in 0 … P − 1 = " + std::to_string(config.population_size - 1) +
            " (a generation needs at least one child)");
    }
}

} // namespace

GenerationalDeme::GenerationalDeme(const EvolutionConfig& config, const lgp::RegisterLayout& layout,
                                   int deme_id, std::uint64_t seed, Evaluator& evaluator)
    : DemeCore(config, layout, deme_id, seed, evaluator) {
    check(config);
}

std::int64_t GenerationalDeme::tournaments_per_generation() const {
    return deme::tournaments_per_generation(config());
}

GenerationOutcome GenerationalDeme::generation() {
    const auto p = static_cast<std::size_t>(config().population_size);
    const auto e = static_cast<std::size_t>(config().elitism);
    assert(population().size() == p);
    GenerationOutcome outcome;

    // The children, bred from the previous population only.
    std::vector<Individual> next;
    next.reserve(p);
    const std::int64_t tournaments = tournaments_per_generation();
    std::vector<Individual> children;
    children.reserve(p - e);
    for (std::int64_t t = 0; t < tournaments; ++t) {
        Brood brood = breed();
        outcome.contestants.push_back(brood.contestants);
        outcome.crossed.push_back(brood.crossed);
        for (Individual& child : brood.children) {
            if (children.size() < p - e) { // an odd P − E drops the last child 1
                bring_up(child);
                children.push_back(std::move(child));
            }
        }
        ++mutable_counters().tournaments;
    }
    assert(children.size() == p - e);
    for (const Individual& child : children) {
        outcome.new_champion = consider_champion(child) || outcome.new_champion;
    }

    // The elite of the previous population (deme/elite_choice.hpp), best first, then the
    // children in order of birth.
    std::vector<Individual>& population = mutable_population();
    outcome.elite = choose_elite(population, e, config().elite_niches);
    for (const std::size_t i : outcome.elite) {
        next.push_back(std::move(population[i]));
    }
    std::ranges::move(children, std::back_inserter(next));
    population = std::move(next);

    ++mutable_counters().generations;
    return outcome;
}

} // namespace strider::deme
