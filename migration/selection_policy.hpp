// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which residents leave as migrants: the island model's selection policy.

#include "deme/individual.hpp"
#include "lgp/random.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strider::migration {

class SelectionPolicy {
public:
    virtual ~SelectionPolicy() = default;

    // The population indices of `count` distinct migrants, in the order the policy
    // picks them. Reads only fitness (never NaN); draws from `rng` only as the policy
    // documents. Throws std::invalid_argument when count exceeds the population.
    std::vector<std::size_t> select(std::span<const deme::Individual> population, std::size_t count,
                                    lgp::Rng& rng) const;

    // The factory's name for it ("best", "tournament", "random").
    virtual std::string name() const = 0;

private:
    // Called with count ≤ population.size().
    virtual std::vector<std::size_t> pick(std::span<const deme::Individual> population,
                                          std::size_t count, lgp::Rng& rng) const = 0;
};

// The `count` fittest, fittest first; on equal fitness the lower index first. Draws nothing.
class BestSelection final : public SelectionPolicy {
public:
    std::string name() const override { return "best"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
};

// Each migrant wins a tournament of `size` distinct individuals drawn uniformly from
// those not yet chosen (all of them when fewer remain); the fittest contestant wins,
// on equal fitness the lower index. Draws, in order, per migrant: rng.below(m − j) for
// j = 0 … t − 1 (m individuals left, t = min(size, m)) — see detail::tournament_picks.
class TournamentSelection final : public SelectionPolicy {
public:
    // Throws std::invalid_argument for a size of 0.
    explicit TournamentSelection(std::size_t size = 4);
    std::size_t size() const { return size_; }
    std::string name() const override { return "tournament"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
    std::size_t size_;
};

// `count` distinct individuals uniformly, fitness unread. Draws, in order,
// rng.below(P − k) for k = 0 … count − 1: a partial Fisher–Yates shuffle.
class RandomSelection final : public SelectionPolicy {
public:
    std::string name() const override { return "random"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
};

// The names make_selection_policy() knows (the values of migration.selection).
inline constexpr std::array<std::string_view, 3> selection_policy_names{"best", "tournament",
                                                                        "random"};

// The policy called `name` ("tournament" with tournaments of 4). Throws
// std::invalid_argument for an unknown name; the message lists the allowed ones.
std::unique_ptr<SelectionPolicy> make_selection_policy(std::string_view name);

} // namespace strider::migration
