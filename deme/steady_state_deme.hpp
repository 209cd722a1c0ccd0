// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One deme: a population evolved by the paper's steady-state tournament EA (§3.1.4).

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstdint>

namespace strider::deme {

struct TournamentOutcome {
    std::array<std::size_t, 4> contestants{}; // population indices, best first
    // Child k as it entered the population: crossover's k-th offspring of (parent 0,
    // parent 1), or the copy of parent k; the better one now sits at contestants[2].
    std::array<Individual, 2> offspring;
    std::array<bool, 2> mutated{}; // child k had an instruction replaced (r_mut)
    bool crossed = false;          // crossover applied to both chromosomes (p_c)
    bool new_champion = false;     // an offspring beat the champion
};

class SteadyStateDeme final : public DemeCore {
public:
    // The deme's generator is Rng(seed, deme_id): one stream per deme. Throws
    // std::invalid_argument for a config DemeCore refuses (deme_core.hpp), one whose
    // replacement scheme is generational (GenerationalDeme's), or a deme id outside
    // 0 … 65535.
    SteadyStateDeme(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
                    std::uint64_t seed, Evaluator& evaluator);

    // One tournament: 4 distinct individuals drawn uniformly; the best two (by
    // evolution.objectives, deme/contestant_order.hpp) are the parents; with
    // probability p_c crossover (two-point on the programs, one-point on the real
    // chromosomes), else copies; each child's program mutated with probability r_mut,
    // its reals gene by gene; both evaluated; they replace the two worst of the four:
    // the better child the second worst, the other the worst (on equal fitness child 0
    // counts as the better). Ties keep draw order. The generator's draws, in their
    // fixed order, are listed in deme_core.cpp. A child of crossover holds the union of
    // both parents' arrived_ancestors, a copy its parent's; mutation does not change
    // them.
    TournamentOutcome tournament();

    // A tournament, then end_step(): the next support stage when it is due.
    StepOutcome step() override {
        const bool new_champion = tournament().new_champion;
        return {end_step() || new_champion};
    }
    bool budget_spent() const override { return counters().tournaments >= config().tournaments; }
    std::int64_t budget_tournaments() const override { return deme::budget_tournaments(config()); }
};

} // namespace strider::deme
