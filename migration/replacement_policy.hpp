// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which residents the arrivals replace: the island model's replacement policy, and
// receive(), the one place where arrivals enter a deme.

#include "deme/deme_core.hpp"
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

class ReplacementPolicy {
public:
    virtual ~ReplacementPolicy() = default;

    // The population indices of `count` distinct residents to replace, in the order
    // the policy picks them. Reads only fitness (never NaN); draws from `rng` only as
    // the policy documents. Throws std::invalid_argument when count exceeds the population.
    std::vector<std::size_t> choose(std::span<const deme::Individual> population, std::size_t count,
                                    lgp::Rng& rng) const;

    // The factory's name for it ("worst", "tournament", "random").
    virtual std::string name() const = 0;

private:
    // Called with count ≤ population.size().
    virtual std::vector<std::size_t> pick(std::span<const deme::Individual> population,
                                          std::size_t count, lgp::Rng& rng) const = 0;
};

// The `count` least fit, least fit first; on equal fitness the higher index first (the
// exact reverse of BestSelection's order, so that on a flat population the migrant
// leaves from one end and the arrival lands at the other). Draws nothing.
class WorstReplacement final : public ReplacementPolicy {
public:
    std::string name() const override { return "worst"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
};

// Each place is the loser of a tournament of `size` distinct residents drawn uniformly
// from those not yet chosen (all of them when fewer remain); the least fit contestant
// loses, on equal fitness the higher index. Draws, in order, per place: rng.below(m − j)
// for j = 0 … t − 1 (m residents left, t = min(size, m)) — see detail::tournament_picks.
class TournamentReplacement final : public ReplacementPolicy {
public:
    // Throws std::invalid_argument for a size of 0.
    explicit TournamentReplacement(std::size_t size = 4);
    std::size_t size() const { return size_; }
    std::string name() const override { return "tournament"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
    std::size_t size_;
};

// `count` distinct residents uniformly, fitness unread. Draws, in order,
// rng.below(P − k) for k = 0 … count − 1: a partial Fisher–Yates shuffle.
class RandomReplacement final : public ReplacementPolicy {
public:
    std::string name() const override { return "random"; }

private:
    std::vector<std::size_t> pick(std::span<const deme::Individual> population, std::size_t count,
                                  lgp::Rng& rng) const override;
};

// The names make_replacement_policy() knows (the values of migration.replacement).
inline constexpr std::array<std::string_view, 3> replacement_policy_names{"worst", "tournament",
                                                                          "random"};

// The policy called `name` ("tournament" with tournaments of 4). Throws
// std::invalid_argument for an unknown name; the message lists the allowed ones.
std::unique_ptr<ReplacementPolicy> make_replacement_policy(std::string_view name);

// Puts the arrivals (already evaluated) into `deme`: the policy chooses the places
// with the deme's own generator, then arrival k replaces the k-th place chosen (with
// "worst", the first arrival takes the least fit resident's place) through
// DemeCore::replace, which counts it in migrants_in; a steady-state or a generational
// deme alike (the latter between generations). Throws std::invalid_argument, before
// changing anything, when there are more arrivals than residents.
void receive(deme::DemeCore& deme, const std::vector<deme::Individual>& arrivals,
             const ReplacementPolicy& policy);

} // namespace strider::migration
