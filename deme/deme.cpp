// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The steady-state tournament EA of one deme (§3.1.4).
//
// initialise() draws the P random programs in population order, and nothing else.
// A tournament draws from the deme's generator in this order, and nowhere else:
//   1. the 4 contestants, by a partial Fisher–Yates shuffle of the indices 0 … P−1:
//      for k = 0 … 3, j = k + below(P − k), swap(index[k], index[j]), contestant k
//      is index[k];
//   2. bernoulli(p_c), always, whether crossover applies or not;
//   3. when it applies: two_point_crossover(parent 0, parent 1, max_length);
//   4. mutate(child 0, r_mut), then mutate(child 1, r_mut): each draws its
//      bernoulli(r_mut) always, and the instruction and its replacement when it hits.
// Sorting, ids and evaluation draw nothing; the cache changes no draw and no result.

#include "deme/deme.hpp"

#include "lgp/effective.hpp"
#include "lgp/variation.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>
#include <stdexcept>
#include <string>

namespace strider::deme {

namespace {

constexpr int max_deme_id = 0xffff;                // ids keep 16 bits for the deme
constexpr std::uint64_t serial_limit = 1ULL << 48; // and 48 for the serial

void check(const EvolutionConfig& config, int deme_id) {
    const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
    if (config.tournament_size != 4) {
        fail("evolution.tournament_size = " + std::to_string(config.tournament_size) +
             ": the steady-state EA of §3.1.4 uses tournaments of 4");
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
    if (deme_id < 0 || deme_id > max_deme_id) {
        fail("deme id " + std::to_string(deme_id) + " outside 0 … 65535");
    }
}

std::size_t effective_length(const lgp::Program& program, const lgp::RegisterLayout& layout) {
    const std::vector<bool> mask = lgp::effective_mask(program, layout);
    return static_cast<std::size_t>(std::ranges::count(mask, true));
}

} // namespace

Deme::Deme(const EvolutionConfig& config, const lgp::RegisterLayout& layout, int deme_id,
           std::uint64_t seed, Evaluator& evaluator)
    : config_(config), layout_(layout), evaluator_(evaluator),
      rng_(seed, static_cast<std::uint64_t>(deme_id)),
      cache_(config.cache ? config.cache_capacity : 0) {
    check(config, deme_id);
    state_.deme_id = deme_id;
}

std::uint64_t Deme::make_id() {
    assert(state_.next_serial < serial_limit);
    return (static_cast<std::uint64_t>(state_.deme_id) << 48) | state_.next_serial++;
}

void Deme::evaluate(Individual& individual) {
    const lgp::Program effective = lgp::effective_program(individual.program, layout_);
    std::optional<control::EpisodeResult> known;
    if (config_.cache) {
        known = cache_.find(effective, individual.reals);
    }
    Counters& c = state_.counters;
    if (known) {
        individual.result = *known;
        ++c.cache_hits;
    } else {
        individual.result = evaluator_.evaluate(effective, individual.reals);
        ++c.simulated;
        c.simulated_steps += individual.result.steps;
        if (config_.cache) {
            cache_.insert(effective, individual.reals, individual.result);
        }
    }
    ++c.evaluations;
    ++c.terminations[static_cast<std::size_t>(individual.result.termination)];
}

bool Deme::consider_champion(const Individual& candidate) {
    // Strictly better only, so that of equal champions the first one seen stays.
    if (state_.champion.id != 0 && !(candidate.fitness() > state_.champion.fitness())) {
        return false;
    }
    state_.champion = candidate;
    return true;
}

void Deme::initialise() {
    assert(state_.population.empty());
    const auto p = static_cast<std::size_t>(config_.population_size);
    state_.population.reserve(p);
    for (std::size_t i = 0; i < p; ++i) {
        Individual individual;
        individual.id = make_id();
        individual.origin_deme = state_.deme_id;
        individual.program = lgp::random_program(layout_, config_.initial_length, rng_);
        evaluate(individual);
        consider_champion(individual);
        state_.population.push_back(std::move(individual));
    }
}

TournamentOutcome Deme::tournament() {
    std::vector<Individual>& population = state_.population;
    assert(population.size() >= 4);
    TournamentOutcome outcome;

    // 1. Four distinct contestants, uniformly (partial Fisher–Yates).
    std::vector<std::size_t> index(population.size());
    std::iota(index.begin(), index.end(), std::size_t{0});
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t j = k + rng_.below(index.size() - k);
        std::swap(index[k], index[j]);
        outcome.contestants[k] = index[k];
    }
    // Best first; a stable sort keeps the draw order among equal fitness.
    std::ranges::stable_sort(outcome.contestants, [&](std::size_t a, std::size_t b) {
        return population[a].fitness() > population[b].fitness();
    });
    const Individual& mother = population[outcome.contestants[0]];
    const Individual& father = population[outcome.contestants[1]];

    // 2–3. Crossover with probability p_c, else copies of the parents.
    std::array<Individual, 2>& child = outcome.offspring;
    outcome.crossed = rng_.bernoulli(config_.crossover);
    if (outcome.crossed) {
        auto [first, second] = lgp::two_point_crossover(
            mother.program, father.program, static_cast<std::size_t>(config_.max_length), rng_);
        child[0].program = std::move(first);
        child[1].program = std::move(second);
    } else {
        child[0].program = mother.program;
        child[1].program = father.program;
    }
    // The real chromosome (EvoDyn mode) is inherited from the same parent as a copy.
    child[0].reals = mother.reals;
    child[1].reals = father.reals;
    // A child of crossover descends from both parents' arrivals, a copy from its
    // parent's; mutation changes no line. Nothing here draws.
    if (outcome.crossed) {
        child[0].arrived_ancestors = merged_ancestors(mother, father);
        child[1].arrived_ancestors = child[0].arrived_ancestors;
    } else {
        child[0].arrived_ancestors = mother.arrived_ancestors;
        child[1].arrived_ancestors = father.arrived_ancestors;
    }

    // 4. Mutation, child 0 first.
    for (std::size_t k = 0; k < 2; ++k) {
        outcome.mutated[k] = lgp::mutate(child[k].program, layout_, config_.mutation, rng_);
    }

    const std::int64_t birth = state_.counters.tournaments + 1;
    for (Individual& c : child) {
        c.id = make_id();
        c.parents = {mother.id, father.id};
        c.birth_tournament = birth;
        c.origin_deme = state_.deme_id;
        evaluate(c);
    }
    for (const Individual& c : child) {
        outcome.new_champion = consider_champion(c) || outcome.new_champion;
    }

    // The better child takes the second worst's place, the other the worst's.
    const std::size_t better = child[1].fitness() > child[0].fitness() ? 1 : 0;
    population[outcome.contestants[2]] = child[better];
    population[outcome.contestants[3]] = child[1 - better];

    ++state_.counters.tournaments;
    return outcome;
}

StatsRecord Deme::stats(double wall_seconds) const {
    std::vector<std::size_t> lengths;
    lengths.reserve(state_.population.size());
    for (const Individual& individual : state_.population) {
        lengths.push_back(effective_length(individual.program, layout_));
    }
    return make_stats(state_.population, lengths, state_.counters, wall_seconds);
}

DemeState Deme::state() const {
    DemeState s = state_;
    s.rng = rng_.state();
    return s;
}

void Deme::restore(const DemeState& state) {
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
    state_ = state;
    rng_.set_state(state.rng);
}

void Deme::replace(std::size_t index, const Individual& arrival) {
    assert(index < state_.population.size());
    Individual& resident = state_.population[index];
    resident = arrival;
    // Only arrivals into this deme count for its records: what it carried is dropped.
    resident.arrived_ancestors = {arrival.id};
    consider_champion(resident);
    ++state_.counters.migrants_in;
}

void Deme::note_emigrants(std::int64_t count) {
    if (count < 0) {
        throw std::invalid_argument("emigrant count " + std::to_string(count) + " is negative");
    }
    state_.counters.migrants_out += count;
}

} // namespace strider::deme
