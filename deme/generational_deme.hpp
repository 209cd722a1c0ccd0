// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One deme evolved by generational replacement (§3.2.4, the EvoDyn mode's EA).

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "deme/evolution_config.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace strider::deme {

struct GenerationOutcome {
    // The E individuals copied unchanged: their indices in the previous population,
    // best first. They stand first in the new population, in this order.
    std::vector<std::size_t> elite;
    // Per tournament of the generation, its contestants (indices in the previous
    // population, best first) and whether it crossed; tournament k's children are the
    // new population's members E + 2k and E + 2k + 1 (the last one only when P − E is
    // even).
    std::vector<std::array<std::size_t, 4>> contestants;
    std::vector<bool> crossed;
    bool new_champion = false; // an offspring beat the champion
};

class GenerationalDeme final : public DemeCore {
public:
    // The deme's generator is Rng(seed, deme_id): one stream per deme. Throws
    // std::invalid_argument for a config DemeCore refuses (deme_core.hpp), one whose
    // replacement scheme is not generational, elitism below 0 or not below P (a
    // generation must make at least one child), or a deme id outside 0 … 65535.
    GenerationalDeme(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
                     std::uint64_t seed, Evaluator& evaluator);

    // One generation: ⌈(P − E)/2⌉ tournaments, each bred as in the steady state (4
    // distinct individuals of the previous population, the best two the parents,
    // crossover of both chromosomes with p_c, mutation with r_mut and of the reals), give
    // P − E children, all evaluated; then the new population is the E best of the
    // previous one (elitism, unchanged: same ids, same results), followed by the
    // children in order of birth. The generator's draws, in their fixed order, are
    // listed in generational_deme.cpp. Arrived ancestors are inherited as in the steady
    // state; elites keep theirs. Counts the tournaments and one generation.
    GenerationOutcome generation();

    // Tournaments of one generation: ⌈(P − E)/2⌉.
    std::int64_t tournaments_per_generation() const;

    // A generation, then end_step(): the next support stage when it is due.
    StepOutcome step() override {
        const bool new_champion = generation().new_champion;
        return {end_step() || new_champion};
    }
    bool budget_spent() const override { return counters().generations >= config().generations; }
    std::int64_t budget_tournaments() const override { return deme::budget_tournaments(config()); }
};

} // namespace strider::deme
