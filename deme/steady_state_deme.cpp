// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The steady-state tournament EA of one deme (§3.1.4): the children of a tournament
// replace its two worst. Its draws are breed()'s (deme_core.cpp), and no others.

#include "deme/steady_state_deme.hpp"

#include "deme/contestant_order.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace strider::deme {

SteadyStateDeme::SteadyStateDeme(const EvolutionConfig& config, const lgp::RegisterLayout& layout,
                                 int deme_id, std::uint64_t seed, Evaluator& evaluator)
    : DemeCore(config, layout, deme_id, seed, evaluator) {
    // A generational config run by tournaments would be another EA than it says.
    if (config.replacement != ReplacementScheme::steady_state) {
        throw std::invalid_argument("evolution.replacement_scheme = \"generational\": that is "
                                    "GenerationalDeme's; SteadyStateDeme needs "
                                    "\"steady_state\"");
    }
}

TournamentOutcome SteadyStateDeme::tournament() {
    Brood brood = breed();
    TournamentOutcome outcome;
    outcome.contestants = brood.contestants;
    outcome.mutated = brood.mutated;
    outcome.crossed = brood.crossed;
    std::array<Individual, 2>& child = brood.children;
    for (Individual& c : child) {
        bring_up(c);
    }
    for (const Individual& c : child) {
        outcome.new_champion = consider_champion(c) || outcome.new_champion;
    }

    // The better child takes the second worst's place, the other the worst's.
    std::vector<Individual>& population = mutable_population();
    const std::size_t better =
        ranks_before(config().objectives, standing_of(child[1]), standing_of(child[0])) ? 1 : 0;
    population[outcome.contestants[2]] = child[better];
    population[outcome.contestants[3]] = child[1 - better];
    outcome.offspring = std::move(child);

    ++mutable_counters().tournaments;
    return outcome;
}

} // namespace strider::deme
