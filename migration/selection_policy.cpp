// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The best, tournament-winner and random migrant selection policies.

#include "migration/selection_policy.hpp"

#include "migration/index_draws.hpp"
#include "migration/unknown_name.hpp"

#include <cassert>
#include <stdexcept>

namespace strider::migration {

std::vector<std::size_t> SelectionPolicy::select(std::span<const deme::Individual> population,
                                                 std::size_t count, lgp::Rng& rng) const {
    detail::check_count(count, population.size());
    std::vector<std::size_t> picks = pick(population, count, rng);
    assert(picks.size() == count);
    return picks;
}

std::vector<std::size_t> BestSelection::pick(std::span<const deme::Individual> population,
                                             std::size_t count, lgp::Rng& /*rng*/) const {
    return detail::first_in_order(population.size(), count, detail::fitter_first(population));
}

TournamentSelection::TournamentSelection(std::size_t size) : size_(size) {
    if (size == 0) {
        throw std::invalid_argument("a migrant selection tournament needs at least 1 contestant");
    }
}

std::vector<std::size_t> TournamentSelection::pick(std::span<const deme::Individual> population,
                                                   std::size_t count, lgp::Rng& rng) const {
    return detail::tournament_picks(population.size(), count, size_, rng,
                                    detail::fitter_first(population));
}

std::vector<std::size_t> RandomSelection::pick(std::span<const deme::Individual> population,
                                               std::size_t count, lgp::Rng& rng) const {
    return detail::uniform_distinct(population.size(), count, rng);
}

std::unique_ptr<SelectionPolicy> make_selection_policy(std::string_view name) {
    if (name == "best") {
        return std::make_unique<BestSelection>();
    }
    if (name == "tournament") {
        return std::make_unique<TournamentSelection>();
    }
    if (name == "random") {
        return std::make_unique<RandomSelection>();
    }
    throw detail::unknown_name("selection policy", name, selection_policy_names);
}

} // namespace strider::migration
