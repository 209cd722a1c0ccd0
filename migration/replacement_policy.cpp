// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The worst, tournament-loser and random replacement policies, and receive().

#include "migration/replacement_policy.hpp"

#include "migration/index_draws.hpp"
#include "migration/unknown_name.hpp"

#include <cassert>
#include <stdexcept>

namespace strider::migration {

std::vector<std::size_t> ReplacementPolicy::choose(std::span<const deme::Individual> population,
                                                   std::size_t count, lgp::Rng& rng) const {
    detail::check_count(count, population.size());
    std::vector<std::size_t> places = pick(population, count, rng);
    assert(places.size() == count);
    return places;
}

std::vector<std::size_t> WorstReplacement::pick(std::span<const deme::Individual> population,
                                                std::size_t count, lgp::Rng& /*rng*/) const {
    return detail::first_in_order(population.size(), count, detail::less_fit_first(population));
}

TournamentReplacement::TournamentReplacement(std::size_t size) : size_(size) {
    if (size == 0) {
        throw std::invalid_argument("a replacement tournament needs at least 1 contestant");
    }
}

std::vector<std::size_t> TournamentReplacement::pick(std::span<const deme::Individual> population,
                                                     std::size_t count, lgp::Rng& rng) const {
    // The tournament's "winner" in the order least fit first is its loser.
    return detail::tournament_picks(population.size(), count, size_, rng,
                                    detail::less_fit_first(population));
}

std::vector<std::size_t> RandomReplacement::pick(std::span<const deme::Individual> population,
                                                 std::size_t count, lgp::Rng& rng) const {
    return detail::uniform_distinct(population.size(), count, rng);
}

std::unique_ptr<ReplacementPolicy> make_replacement_policy(std::string_view name) {
    if (name == "worst") {
        return std::make_unique<WorstReplacement>();
    }
    if (name == "tournament") {
        return std::make_unique<TournamentReplacement>();
    }
    if (name == "random") {
        return std::make_unique<RandomReplacement>();
    }
    throw detail::unknown_name("replacement policy", name, replacement_policy_names);
}

void receive(deme::DemeCore& deme, const std::vector<deme::Individual>& arrivals,
             const ReplacementPolicy& policy) {
    // All places are chosen against the population as it stands before any arrival,
    // so that an arrival is never itself replaced by the next one.
    const std::vector<std::size_t> places =
        policy.choose(deme.population(), arrivals.size(), deme.rng());
    for (std::size_t k = 0; k < arrivals.size(); ++k) {
        deme.replace(places[k], arrivals[k]);
    }
}

} // namespace strider::migration
