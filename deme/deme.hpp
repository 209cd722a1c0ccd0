// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One deme: a population evolved by the paper's steady-state tournament EA (§3.1.4).

#include "deme/evaluation_cache.hpp"
#include "deme/evaluator.hpp"
#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"
#include "deme/statistics.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace strider::deme {

// Everything that defines a deme's future: what a checkpoint stores. The cache is
// not part of it: it only saves time, since episodes are deterministic.
struct DemeState {
    int deme_id = 0;
    std::vector<Individual> population;
    lgp::Rng::State rng{};
    Counters counters;
    std::uint64_t next_serial = 1; // the next individual's serial (see Deme::make_id)
    Individual champion;           // the best individual this deme has seen
};

struct TournamentOutcome {
    std::array<std::size_t, 4> contestants{}; // population indices, best first
    // Child k as it entered the population: crossover's k-th offspring of (parent 0,
    // parent 1), or the copy of parent k; the better one now sits at contestants[2].
    std::array<Individual, 2> offspring;
    std::array<bool, 2> mutated{}; // child k had an instruction replaced (r_mut)
    bool crossed = false;          // two-point crossover applied (p_c)
    bool new_champion = false;     // an offspring beat the champion
};

class Deme {
public:
    // The deme's generator is Rng(seed, deme_id): one stream per deme. Throws
    // std::invalid_argument for a config it cannot run (P < 4, a tournament size
    // other than 4, ⟨L_i⟩ or the maximum length below 1, p_c or r_mut outside [0, 1])
    // or a deme id outside 0 … 65535.
    Deme(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
         std::uint64_t seed, Evaluator& evaluator);

    // The initial population: P random programs (expected length ⟨L_i⟩), all evaluated
    // (P evaluations in the counters); the champion is the first of the best. Call once.
    void initialise();

    // One tournament: 4 distinct individuals drawn uniformly; the best two are the
    // parents; with probability p_c two-point crossover, else copies; each child
    // mutated with probability r_mut; both evaluated; they replace the two worst of
    // the four: the better child the second worst, the other the worst (on equal
    // fitness child 0 counts as the better). Ties in fitness keep draw order. The
    // generator's draws, in their fixed order, are listed in deme.cpp. A child of
    // crossover holds the union of both parents' arrived_ancestors, a copy its
    // parent's; mutation does not change them.
    TournamentOutcome tournament();

    const std::vector<Individual>& population() const { return state_.population; }
    const Individual& champion() const { return state_.champion; }
    const Counters& counters() const { return state_.counters; }
    int id() const { return state_.deme_id; }
    lgp::Rng& rng() { return rng_; }

    // A statistics record of the population now.
    StatsRecord stats(double wall_seconds) const;

    // The whole state, and a deme continued from one (same config and layout): it
    // then draws and evolves exactly as the deme that saved it. The cache starts
    // empty, which changes only the counters of simulated episodes and cache hits.
    // restore() throws std::invalid_argument when the state belongs to another deme
    // id, holds other than P individuals, or has an all-zero generator state.
    DemeState state() const;
    void restore(const DemeState& state);

    // Puts `arrival` (already evaluated) in place of population[index], for migration;
    // it keeps its id and origin, and becomes the champion when strictly better. Its
    // arrived_ancestors become {arrival.id}: the arrivals it carried from other demes
    // are dropped, since only arrivals into this deme matter for this deme's records.
    // Counts it in migrants_in.
    void replace(std::size_t index, const Individual& arrival);

    // Counts `count` copies sent away to other demes in migrants_out (the island
    // driver calls it when it sends them). Throws std::invalid_argument for a
    // negative count.
    void note_emigrants(std::int64_t count);

    // A fresh id: (deme id << 48) | serial, unique in a run of up to 65,536 demes.
    std::uint64_t make_id();

    const EvaluationCache& cache() const { return cache_; }

private:
    // Fills in the result, through the cache when it is on, and counts the evaluation.
    void evaluate(Individual& individual);
    // Makes `candidate` the champion when it is strictly better (or there is none yet).
    bool consider_champion(const Individual& candidate);

    EvolutionConfig config_;
    const lgp::RegisterLayout& layout_;
    Evaluator& evaluator_;
    lgp::Rng rng_;
    DemeState state_;
    EvaluationCache cache_;
};

} // namespace strider::deme
