// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What every deme is, whatever its replacement scheme: a population evaluated through
// the cache, its champion, counters and checkpoint state, migration, and the breeding
// of two children from a tournament of 4.

#include "deme/contestant_order.hpp"
#include "deme/evaluation_cache.hpp"
#include "deme/evaluator.hpp"
#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"
#include "deme/novelty.hpp"
#include "deme/statistics.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace strider::deme {

// Everything that defines a deme's future: what a checkpoint stores. The cache is
// not part of it: it only saves time, since episodes are deterministic.
struct DemeState {
    int deme_id = 0;
    std::vector<Individual> population;
    lgp::Rng::State rng{};
    Counters counters;
    std::uint64_t next_serial = 1; // the next individual's serial (see DemeCore::make_id)
    Individual champion;           // the best individual this deme has seen
    NoveltyArchive novelty;        // behaviours set aside (novelty objectives only)
};

// Two children bred in one tournament, before they have ids or results.
struct Brood {
    std::array<std::size_t, 4> contestants{}; // population indices, best first
    // Child k: crossover's k-th offspring of (parent 0, parent 1), or the copy of
    // parent k; parents, real chromosome and arrived_ancestors set, id and result not.
    std::array<Individual, 2> children;
    std::array<bool, 2> mutated{};              // child k had an instruction replaced (r_mut)
    std::array<std::size_t, 2> reals_mutated{}; // genes of child k hit by real mutation
    bool crossed = false;                       // crossover applied to both chromosomes (p_c)
};

// The shared part of SteadyStateDeme (steady state, §3.1.4) and GenerationalDeme (§3.2.4); it is
// made only as one of them. Both draw from Rng(seed, deme_id), in the order listed in
// deme_core.cpp for initialisation and breeding, and in their own .cpp for the rest.
class DemeCore {
public:
    virtual ~DemeCore() = default;

    // What one step of the deme's EA did, whichever EA it is.
    struct StepOutcome {
        bool new_champion = false; // an individual of the step beat the champion
    };
    // One step of the EA: a tournament (SteadyStateDeme) or a generation
    // (GenerationalDeme).
    virtual StepOutcome step() = 0;
    // Whether the budget of the config is spent: run.tournaments tournaments, or
    // run.generations generations.
    virtual bool budget_spent() const = 0;
    // The budget in tournaments, the unit of every record: run.tournaments, or
    // run.generations × the tournaments of one generation.
    virtual std::int64_t budget_tournaments() const = 0;

    // The initial population: P random programs (expected length ⟨L_i⟩), each with a
    // random real chromosome when the config has one, all evaluated (P evaluations in
    // the counters); the champion is the first of the best. Call once.
    void initialise();

    const std::vector<Individual>& population() const { return state_.population; }
    const Individual& champion() const { return state_.champion; }
    const Counters& counters() const { return state_.counters; }
    int id() const { return state_.deme_id; }
    lgp::Rng& rng() { return rng_; }
    const EvolutionConfig& config() const { return config_; }

    // A statistics record of the population now.
    StatsRecord stats(double wall_seconds) const;

    // The whole state, and a deme continued from one (same config and layout): it
    // then draws and evolves exactly as the deme that saved it, under the support
    // stage of its tournaments done. The cache starts empty, which changes only the
    // counters of simulated episodes and cache hits.
    // restore() throws std::invalid_argument when the state belongs to another deme
    // id, holds other than P individuals, one with a real chromosome of another
    // length than the config's, or has an all-zero generator state.
    DemeState state() const;
    void restore(const DemeState& state);

    // Puts `arrival` (already evaluated) in place of population[index], for migration;
    // it keeps its id and origin, and becomes the champion when strictly better. With
    // the support annealed it is evaluated again first (its deme may be at another
    // stage), one evaluation in the counters. Its
    // arrived_ancestors become {arrival.id}: the arrivals it carried from other demes
    // are dropped, since only arrivals into this deme matter for this deme's records.
    // Counts it in migrants_in. Throws std::invalid_argument, changing nothing, when
    // its real chromosome is not as long as the config's.
    void replace(std::size_t index, const Individual& arrival);

    // Counts `count` copies sent away to other demes in migrants_out (the island
    // driver calls it when it sends them). Throws std::invalid_argument for a
    // negative count.
    void note_emigrants(std::int64_t count);

    // A fresh id: (deme id << 48) | serial, unique in a run of up to 65,536 demes.
    std::uint64_t make_id();

    const EvaluationCache& cache() const { return cache_; }

    // Episodes answered from a parent's recorded episode (evolution.prefix_reuse), and
    // their steps; they also count as cache hits. Not in checkpoints: a restored deme
    // has no recordings and counts from 0.

protected:
    // The deme's generator is Rng(seed, deme_id): one stream per deme. Throws
    // std::invalid_argument for a config it cannot run (P < 4, a tournament size
    // other than 4, ⟨L_i⟩ or the maximum length below 1, p_c, r_mut or the real
    // mutation rate outside [0, 1], a real mutation σ negative or not finite, a real
    // gene's bounds not finite or lower > upper) or a deme id outside 0 … 65535.
    DemeCore(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
             std::uint64_t seed, Evaluator& evaluator);

    // One tournament's draws (deme_core.cpp): 4 distinct contestants, the best two are
    // the parents; with probability p_c crossover of both chromosomes, else copies;
    // mutation of each child's program (r_mut) and reals. A child of crossover holds
    // the union of both parents' arrived_ancestors, a copy its parent's; mutation
    // does not change them. The population is not changed.
    Brood breed();

    // Makes `child` of breed() a member of the deme: a fresh id, the deme as origin,
    // birth_tournament = tournaments done + 1, and its result; no draw.
    void bring_up(Individual& child);

    // A child's standing against the population now and the archive (its novelty
    // computed only when the objectives need it), for ranking two children.
    Standing standing_of(const Individual& child) const;

    // Makes `candidate` the champion when it is strictly better (or there is none yet).
    bool consider_champion(const Individual& candidate);

    // What each EA's step() does after its work: the recordings of departed
    // individuals go (prefix_reuse), then enter_support_stage(); returns its result.
    bool end_step();
    // Shaping annealed over the run (EvolutionConfig::support_schedule): when the
    // tournaments done have entered a new stage, the evaluator gets that stage's support, the cache
    // is emptied, every individual is evaluated again (P evaluations in the counters) and the
    // champion becomes the best of them, since fitness under more support does not compare. Returns
    // whether it did (the champion is then new); no draw.
    bool enter_support_stage();

    std::vector<Individual>& mutable_population() { return state_.population; }
    Counters& mutable_counters() { return state_.counters; }

private:
    // Fills in the result, through the cache when it is on, else from a parent's
    // recorded episode when prefix_reuse is on and the individual replays alike, else by
    // an episode (recorded with prefix_reuse); counts the evaluation.
    void evaluate(Individual& individual);
    // The parent's episode, when `individual` replays it alike (prefix_reuse).
    const control::EpisodeResult* reused_result(const Individual& individual,
                                                const lgp::Program& effective);
    // Drops the recordings of individuals no longer in the population.
    void forget_departed();
    // Throws std::invalid_argument naming `what` when its reals are not one per gene.
    void check_reals(const Individual& individual, const std::string& what) const;

    EvolutionConfig config_;
    const lgp::RegisterLayout& layout_;
    Evaluator& evaluator_;
    lgp::Rng rng_;
    DemeState state_;
    EvaluationCache cache_;
    int support_stage_ = 0; // the stage the population was evaluated at

    // prefix_reuse: each individual's recorded episode by id (shared by a child that
    // replays its parent alike), for the population and the children being brought up.
    struct Recorded {
        control::EpisodeRecording recording;
        control::EpisodeResult result;
    };
    bool reuse_ = false;
    std::unordered_map<std::uint64_t, std::shared_ptr<const Recorded>> recordings_;
};

} // namespace strider::deme
