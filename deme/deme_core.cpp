// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The part every deme shares: initialisation, breeding in a tournament, evaluation
// through the cache, the champion, statistics, checkpoint state and migration.
//
// initialise() draws, for each of the P individuals in population order, its random
// program, then its random real chromosome (one uniform per gene; nothing without
// genes), and nothing else.
// breed() draws from the deme's generator in this order, and nowhere else:
//   1. the 4 contestants, by a partial Fisher–Yates shuffle of the indices 0 … P−1:
//      for k = 0 … 3, j = k + below(P − k), swap(index[k], index[j]), contestant k
//      is index[k];
//   2. bernoulli(p_c), always, whether crossover applies or not;
//   3. when it applies: two_point_crossover(parent 0, parent 1, max_length) of the
//      programs, then one_point_crossover(parent 0, parent 1) of the real chromosomes
//      (one draw, the cut, and only with 2 genes or more);
//   4. mutate(child 0, r_mut), then mutate(child 1, r_mut): each draws its
//      bernoulli(r_mut) always, and the instruction and its replacement when it hits;
//   5. mutate_reals(child 0), then mutate_reals(child 1): for each gene its
//      bernoulli(p_real), and a normal() when it hits; nothing without genes.
// Without a real chromosome (ODE mode) steps 3 and 5 draw exactly what the programs
// alone draw. Sorting, ids and evaluation draw nothing; the cache changes no draw and
// no result.
// bring_up() draws, only when evolution.objectives ranks by novelty, one
// bernoulli(novelty.archive_probability) per child after its evaluation: whether its
// behaviour enters the archive (a blow-up's never does, but the draw is made).

#include "deme/deme_core.hpp"

#include "deme/contestant_order.hpp"
#include "deme/real_variation.hpp"
#include "lgp/effective.hpp"
#include "lgp/variation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace strider::deme {

namespace {

constexpr int max_deme_id = 0xffff;                // ids keep 16 bits for the deme
constexpr std::uint64_t serial_limit = 1ULL << 48; // and 48 for the serial

void check_real_genes(const EvolutionConfig& config) {
    const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
    if (!(config.real_mutation >= 0.0 && config.real_mutation <= 1.0)) {
        fail("evolution.real_mutation = " + std::to_string(config.real_mutation) +
             ": the per-gene rate must lie in [0, 1]");
    }
    if (!(config.real_mutation_sigma >= 0.0 && std::isfinite(config.real_mutation_sigma))) {
        fail("evolution.real_mutation_sigma = " + std::to_string(config.real_mutation_sigma) +
             ": σ must be finite and not negative");
    }
    for (std::size_t i = 0; i < config.real_genes.size(); ++i) {
        const RealGene& gene = config.real_genes[i];
        if (!(std::isfinite(gene.lower) && std::isfinite(gene.upper) && gene.lower <= gene.upper)) {
            fail("real gene " + std::to_string(i + 1) + ": range [" + std::to_string(gene.lower) +
                 ", " + std::to_string(gene.upper) + "] must be finite with lower ≤ upper");
        }
    }
}

void check(const EvolutionConfig& config, int deme_id) {
    const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
    if (config.tournament_size != 4) {
        fail("evolution.tournament_size = " + std::to_string(config.tournament_size) +
             ": the paper's EAs (§3.1.4, §3.2.4) use tournaments of 4");
    }
    if (config.population_size < config.tournament_size) {
        fail("population.size = " + std::to_string(config.population_size) +
             ": a tournament needs at least 4 individuals");
    }
    if (config.initial_length < 1) {
        fail("population.initial_length = " + std::to_string(config.initial_length) +
             ": ⟨L_i⟩ must be at least 1");
    }
    if (config.max_length < 1) {
        fail("population.max_length = " + std::to_string(config.max_length) +
             ": must be at least 1");
    }
    if (!(config.crossover >= 0.0 && config.crossover <= 1.0)) {
        fail("evolution.crossover = " + std::to_string(config.crossover) +
             ": p_c must lie in [0, 1]");
    }
    if (!(config.mutation >= 0.0 && config.mutation <= 1.0)) {
        fail("evolution.mutation = " + std::to_string(config.mutation) +
             ": r_mut must lie in [0, 1]");
    }
    check_real_genes(config);
    const NoveltyConfig& novelty = config.novelty;
    if (novelty.neighbours < 1 || novelty.archive_capacity < 0 ||
        !(novelty.archive_probability >= 0.0 && novelty.archive_probability <= 1.0)) {
        fail("novelty.neighbours = " + std::to_string(novelty.neighbours) +
             ", novelty.archive_capacity = " + std::to_string(novelty.archive_capacity) +
             ", novelty.archive_probability = " + std::to_string(novelty.archive_probability) +
             ": k must be at least 1, the capacity not negative, the probability in [0, 1]");
    }
    if (deme_id < 0 || deme_id > max_deme_id) {
        fail("deme id " + std::to_string(deme_id) + " outside 0 … 65535");
    }
}

std::size_t effective_length(const lgp::Program& program, const lgp::RegisterLayout& layout) {
    const std::vector<bool> mask = lgp::effective_mask(program, layout);
    return static_cast<std::size_t>(std::ranges::count(mask, true));
}

} // namespace

DemeCore::DemeCore(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
                   std::uint64_t seed, Evaluator& evaluator)
    : config_(config), layout_(layout), evaluator_(evaluator),
      rng_(seed, static_cast<std::uint64_t>(deme_id)),
      cache_(config.cache ? config.cache_capacity : 0),
      reuse_(config.prefix_reuse && evaluator.records()) {
    check(config, deme_id);
    state_.deme_id = deme_id;
    if (config.support_schedule.active()) {
        evaluator_.set_support_scale(config.support_schedule.scale_at_stage(0));
    }
}

std::uint64_t DemeCore::make_id() {
    assert(state_.next_serial < serial_limit);
    return (static_cast<std::uint64_t>(state_.deme_id) << 48) | state_.next_serial++;
}

void DemeCore::evaluate(Individual& individual) {
    const lgp::Program effective = lgp::effective_program(individual.program, layout_);
    std::optional<control::EpisodeResult> known;
    if (config_.cache) {
        known = cache_.find(effective, individual.reals);
    }
    Counters& c = state_.counters;
    const control::EpisodeResult* reused =
        known || !reuse_ ? nullptr : reused_result(individual, effective);
    if (known) {
        individual.result = *known;
        ++c.cache_hits;
    } else if (reused != nullptr) {
        individual.result = *reused;
        ++c.cache_hits;
        ++c.reused_episodes;
        c.reused_steps += reused->steps;
    } else {
        if (reuse_) {
            auto recorded = std::make_shared<Recorded>();
            recorded->result =
                evaluator_.evaluate(effective, individual.reals, recorded->recording);
            individual.result = recorded->result;
            recordings_[individual.id] = std::move(recorded);
        } else {
            individual.result = evaluator_.evaluate(effective, individual.reals);
        }
        ++c.simulated;
        c.simulated_steps += individual.result.steps;
    }
    if (config_.cache && !known) {
        cache_.insert(effective, individual.reals, individual.result);
    }
    ++c.evaluations;
    ++c.terminations[static_cast<std::size_t>(individual.result.termination)];
}

const control::EpisodeResult* DemeCore::reused_result(const Individual& individual,
                                                      const lgp::Program& effective) {
    for (const std::uint64_t parent : individual.parents) {
        const auto it = recordings_.find(parent);
        if (parent == 0 || it == recordings_.end()) {
            continue;
        }
        if (evaluator_.replays_alike(effective, individual.reals, it->second->recording)) {
            recordings_[individual.id] = it->second; // its episode is the parent's
            return &it->second->result;
        }
    }
    return nullptr;
}

void DemeCore::forget_departed() {
    if (recordings_.size() <= 2 * state_.population.size()) {
        return; // cheaper to keep a few until there are many
    }
    std::unordered_map<std::uint64_t, std::shared_ptr<const Recorded>> kept;
    for (const Individual& individual : state_.population) {
        if (const auto it = recordings_.find(individual.id); it != recordings_.end()) {
            kept.emplace(it->first, it->second);
        }
    }
    recordings_ = std::move(kept);
}

bool DemeCore::consider_champion(const Individual& candidate) {
    // Strictly better only, so that of equal champions the first one seen stays.
    if (state_.champion.id != 0 && !(candidate.fitness() > state_.champion.fitness())) {
        return false;
    }
    state_.champion = candidate;
    return true;
}

bool DemeCore::end_step() {
    forget_departed();
    return enter_support_stage();
}

bool DemeCore::enter_support_stage() {
    const SupportSchedule& schedule = config_.support_schedule;
    const int stage = schedule.stage(state_.counters.tournaments);
    if (stage == support_stage_) {
        return false;
    }
    support_stage_ = stage;
    evaluator_.set_support_scale(schedule.scale_at_stage(stage));
    cache_.clear();
    recordings_.clear(); // episodes under another support
    state_.champion = Individual{};
    for (Individual& individual : state_.population) {
        evaluate(individual);
        consider_champion(individual);
    }
    return true;
}

void DemeCore::check_reals(const Individual& individual, const std::string& what) const {
    // Crossover and mutation need every chromosome as long as the gene ranges.
    if (individual.reals.size() != config_.real_genes.size()) {
        throw std::invalid_argument(what + " (id " + std::to_string(individual.id) + ") has " +
                                    std::to_string(individual.reals.size()) +
                                    " reals; this deme's real chromosome has " +
                                    std::to_string(config_.real_genes.size()) + " genes");
    }
}

void DemeCore::initialise() {
    assert(state_.population.empty());
    const auto p = static_cast<std::size_t>(config_.population_size);
    state_.population.reserve(p);
    for (std::size_t i = 0; i < p; ++i) {
        Individual individual;
        individual.id = make_id();
        individual.origin_deme = state_.deme_id;
        individual.program = lgp::random_program(layout_, config_.initial_length, rng_);
        individual.reals = random_reals(config_.real_genes, rng_);
        evaluate(individual);
        consider_champion(individual);
        state_.population.push_back(std::move(individual));
    }
    // Without behaviours every novelty is 0 and the tournaments would be draws.
    if (uses_novelty(config_.objectives) && state_.population.front().result.behaviour.empty()) {
        throw std::invalid_argument(
            "evolution.objectives ranks by novelty, but the episodes record no behaviour "
            "(control::EpisodeConfig::behaviour_sample_s is unset)");
    }
}

Brood DemeCore::breed() {
    const std::vector<Individual>& population = state_.population;
    assert(population.size() >= 4);
    Brood brood;

    // 1. Four distinct contestants, uniformly (partial Fisher–Yates).
    std::vector<std::size_t> index(population.size());
    std::iota(index.begin(), index.end(), std::size_t{0});
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t j = k + rng_.below(index.size() - k);
        std::swap(index[k], index[j]);
        brood.contestants[k] = index[k];
    }
    // Best first (by evolution.objectives); a stable sort keeps the draw order among
    // equals. Novelty is each contestant's among the others and the archive.
    if (uses_novelty(config_.objectives)) {
        std::array<Standing, 4> standings;
        for (std::size_t k = 0; k < 4; ++k) {
            const std::size_t c = brood.contestants[k];
            standings[k] = standing(
                config_.objectives, population[c],
                novelty(population[c], population, c, state_.novelty, config_.novelty.neighbours));
        }
        order_contestants(config_.objectives, standings, brood.contestants);
    } else {
        order_contestants(config_.objectives, population, brood.contestants);
    }
    const Individual& mother = population[brood.contestants[0]];
    const Individual& father = population[brood.contestants[1]];

    // 2–3. Crossover with probability p_c, of both chromosomes (§3.2.4: two-point on
    // the program, one-point on the reals), else copies of the parents.
    std::array<Individual, 2>& child = brood.children;
    brood.crossed = rng_.bernoulli(config_.crossover);
    if (brood.crossed) {
        auto [first, second] = lgp::two_point_crossover(
            mother.program, father.program, static_cast<std::size_t>(config_.max_length), rng_);
        child[0].program = std::move(first);
        child[1].program = std::move(second);
        auto [first_reals, second_reals] = one_point_crossover(mother.reals, father.reals, rng_);
        child[0].reals = std::move(first_reals);
        child[1].reals = std::move(second_reals);
    } else {
        child[0].program = mother.program;
        child[1].program = father.program;
        child[0].reals = mother.reals;
        child[1].reals = father.reals;
    }
    // A child of crossover descends from both parents' arrivals, a copy from its
    // parent's; mutation changes no line. Nothing here draws.
    if (brood.crossed) {
        child[0].arrived_ancestors = merged_ancestors(mother, father);
        child[1].arrived_ancestors = child[0].arrived_ancestors;
    } else {
        child[0].arrived_ancestors = mother.arrived_ancestors;
        child[1].arrived_ancestors = father.arrived_ancestors;
    }

    // 4. Mutation of the programs, child 0 first; 5. then of the real chromosomes.
    for (std::size_t k = 0; k < 2; ++k) {
        brood.mutated[k] = lgp::mutate(child[k].program, layout_, config_.mutation, rng_);
    }
    for (std::size_t k = 0; k < 2; ++k) {
        brood.reals_mutated[k] =
            mutate_reals(child[k].reals, config_.real_genes, config_.real_mutation,
                         config_.real_mutation_sigma, rng_);
    }
    for (Individual& c : child) {
        c.parents = {mother.id, father.id};
    }
    return brood;
}

void DemeCore::bring_up(Individual& child) {
    child.id = make_id();
    child.birth_tournament = state_.counters.tournaments + 1;
    child.origin_deme = state_.deme_id;
    evaluate(child);
    if (uses_novelty(config_.objectives) && rng_.bernoulli(config_.novelty.archive_probability) &&
        !child.result.blew_up) {
        state_.novelty.add(child.result.behaviour,
                           static_cast<std::size_t>(config_.novelty.archive_capacity));
    }
}

Standing DemeCore::standing_of(const Individual& child) const {
    if (!uses_novelty(config_.objectives)) {
        return standing(config_.objectives, child);
    }
    return standing(config_.objectives, child,
                    novelty(child, state_.population, state_.population.size(), state_.novelty,
                            config_.novelty.neighbours));
}

StatsRecord DemeCore::stats(double wall_seconds) const {
    std::vector<std::size_t> lengths;
    lengths.reserve(state_.population.size());
    for (const Individual& individual : state_.population) {
        lengths.push_back(effective_length(individual.program, layout_));
    }
    return make_stats(state_.population, lengths, state_.counters, wall_seconds);
}

DemeState DemeCore::state() const {
    DemeState s = state_;
    s.rng = rng_.state();
    return s;
}

void DemeCore::restore(const DemeState& state) {
    if (state.deme_id != state_.deme_id) {
        throw std::invalid_argument("a state of deme " + std::to_string(state.deme_id) +
                                    " cannot continue deme " + std::to_string(state_.deme_id));
    }
    if (state.population.size() != static_cast<std::size_t>(config_.population_size)) {
        throw std::invalid_argument("a state of " + std::to_string(state.population.size()) +
                                    " individuals cannot continue a deme of population.size = " +
                                    std::to_string(config_.population_size));
    }
    // xoshiro256** never leaves the all-zero state (it would draw 0 for ever and
    // below() would never return), so such a state can only be a lost one.
    if (state.rng == lgp::Rng::State{}) {
        throw std::invalid_argument("a state of deme " + std::to_string(state.deme_id) +
                                    " has an all-zero generator state");
    }
    for (const Individual& individual : state.population) {
        check_reals(individual, "a state's individual");
    }
    state_ = state;
    rng_.set_state(state.rng);
    recordings_.clear();
    if (config_.support_schedule.active()) {
        support_stage_ = config_.support_schedule.stage(state.counters.tournaments);
        evaluator_.set_support_scale(config_.support_schedule.scale_at_stage(support_stage_));
        cache_.clear();
    }
}

void DemeCore::replace(std::size_t index, const Individual& arrival) {
    assert(index < state_.population.size());
    check_reals(arrival, "an arrival");
    Individual& resident = state_.population[index];
    resident = arrival;
    // Only arrivals into this deme count for its records: what it carried is dropped.
    resident.arrived_ancestors = {arrival.id};
    if (config_.support_schedule.active()) {
        evaluate(resident);
    }
    consider_champion(resident);
    ++state_.counters.migrants_in;
}

void DemeCore::note_emigrants(std::int64_t count) {
    if (count < 0) {
        throw std::invalid_argument("emigrant count " + std::to_string(count) + " is negative");
    }
    state_.counters.migrants_out += count;
}

} // namespace strider::deme
