// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the deme tests share: short real episodes, a fake evaluator that reads the reals,
// gene ranges, and a hash of everything that decides a deme's future.

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "deme/real_variation.hpp"
#include "hash/fnv1a.hpp"
#include "lgp/variation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <vector>

namespace strider::deme::test_support {

// Short episodes keep the suite fast; random programs mostly fall well before T anyway.
inline control::EpisodeConfig short_episodes() {
    control::EpisodeConfig config;
    config.termination.duration_s = 2.0;
    return config;
}

// Real ODE episodes, counted, so that tests can see how many were simulated.
class CountingEvaluator final : public Evaluator {
public:
    CountingEvaluator() : ode_(short_episodes()) {}
    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override {
        ++calls;
        return ode_.evaluate(effective, reals);
    }
    std::int64_t calls = 0;

private:
    OdeEvaluator ode_;
};

// A fake of the EvoDyn episode, for operator and invariant tests: no simulation, and a
// fitness that depends on the reals (the closer each gene to 0.25 of its range, the
// better) and a little on the effective program (its length and first instruction), so
// that both chromosomes matter for selection and for the cache. Deterministic, as
// episodes are; the state hash mixes the same inputs.
class RealsEvaluator final : public Evaluator {
public:
    explicit RealsEvaluator(std::vector<RealGene> genes) : genes_(std::move(genes)) {}
    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override {
        ++calls;
        control::EpisodeResult r;
        double distance = 0.0;
        hash::Fnv1a hash;
        for (std::size_t i = 0; i < reals.size(); ++i) {
            const RealGene& g = genes_[i];
            const double target = g.lower + 0.25 * (g.upper - g.lower);
            distance += std::abs(reals[i] - target);
            hash.real(reals[i]);
        }
        const double program_term =
            effective.empty() ? 0.0 : 0.01 * static_cast<double>(effective.front().op);
        r.fitness = 100.0 - distance + program_term + 0.001 * static_cast<double>(effective.size());
        r.steps = static_cast<std::int64_t>(effective.size()) + 1;
        r.duration_s = 0.01 * static_cast<double>(r.steps);
        r.state_hash = hash.value() ^ effective.size();
        return r;
    }
    std::int64_t calls = 0;

private:
    std::vector<RealGene> genes_;
};

// n genes of different widths and signs, as EvoDyn's 84 might be.
inline std::vector<RealGene> real_genes(std::size_t n) {
    std::vector<RealGene> genes;
    for (std::size_t i = 0; i < n; ++i) {
        const double lower = -0.5 * static_cast<double>(1 + i % 4);
        genes.push_back({lower, lower + 1.0 + static_cast<double>(i % 3)});
    }
    return genes;
}

// FNV-1a (hash/fnv1a.hpp) that also takes a whole individual.
class Fnv : public hash::Fnv1a {
public:
    void individual(const Individual& i) {
        word(i.id);
        word(i.parents[0]);
        word(i.parents[1]);
        word(static_cast<std::uint64_t>(i.birth_tournament));
        word(static_cast<std::uint64_t>(i.origin_deme));
        word(i.program.size());
        for (const lgp::Instruction& ins : i.program) {
            word(static_cast<std::uint64_t>(ins.src1) | static_cast<std::uint64_t>(ins.src2) << 8 |
                 static_cast<std::uint64_t>(ins.op) << 16 |
                 static_cast<std::uint64_t>(ins.dst) << 24);
        }
        word(i.reals.size());
        for (const double x : i.reals) {
            real(x);
        }
        real(i.result.fitness);
        word(static_cast<std::uint64_t>(i.result.steps));
        word(static_cast<std::uint64_t>(i.result.termination));
        word(i.result.state_hash);
        word(i.arrived_ancestors.size());
        for (const std::uint64_t id : i.arrived_ancestors) {
            word(id);
        }
    }
};

// Everything that decides a deme's future, except the counters the cache changes.
inline std::uint64_t evolution_hash(const DemeCore& deme) {
    const DemeState s = deme.state();
    Fnv h;
    for (const Individual& i : s.population) {
        h.individual(i);
    }
    h.individual(s.champion);
    for (std::uint64_t w : s.rng) {
        h.word(w);
    }
    h.word(s.next_serial);
    h.word(static_cast<std::uint64_t>(s.counters.tournaments));
    h.word(static_cast<std::uint64_t>(s.counters.evaluations));
    h.word(static_cast<std::uint64_t>(s.counters.generations));
    return h.value();
}

// One tournament's breeding replayed on a copy of the generator, as deme_core.cpp
// documents its draws.
struct Replay {
    std::array<std::size_t, 4> contestants{};
    bool crossed = false;
    std::array<lgp::Program, 2> children;
    std::array<std::vector<double>, 2> reals;
    std::array<bool, 2> mutated{};
    lgp::Rng after{0};
};

inline Replay replay(lgp::Rng rng, const std::vector<Individual>& population,
                     const EvolutionConfig& config, const lgp::RegisterLayout& layout) {
    Replay r;
    std::vector<std::size_t> index(population.size());
    std::iota(index.begin(), index.end(), std::size_t{0});
    for (std::size_t k = 0; k < 4; ++k) {
        std::swap(index[k], index[k + rng.below(index.size() - k)]);
        r.contestants[k] = index[k];
    }
    std::ranges::stable_sort(r.contestants, [&](std::size_t a, std::size_t b) {
        return population[a].fitness() > population[b].fitness();
    });
    const Individual& mother = population[r.contestants[0]];
    const Individual& father = population[r.contestants[1]];
    r.crossed = rng.bernoulli(config.crossover);
    if (r.crossed) {
        std::tie(r.children[0], r.children[1]) = lgp::two_point_crossover(
            mother.program, father.program, static_cast<std::size_t>(config.max_length), rng);
        std::tie(r.reals[0], r.reals[1]) = one_point_crossover(mother.reals, father.reals, rng);
    } else {
        r.children = {mother.program, father.program};
        r.reals = {mother.reals, father.reals};
    }
    for (std::size_t k = 0; k < 2; ++k) {
        r.mutated[k] = lgp::mutate(r.children[k], layout, config.mutation, rng);
    }
    for (std::size_t k = 0; k < 2; ++k) {
        mutate_reals(r.reals[k], config.real_genes, config.real_mutation,
                     config.real_mutation_sigma, rng);
    }
    r.after = rng;
    return r;
}

} // namespace strider::deme::test_support
