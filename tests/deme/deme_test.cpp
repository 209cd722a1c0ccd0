// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// One deme over real ODE episodes: tournaments, ids, champion, variation, reproducibility.

#include "deme/deme.hpp"

#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <iterator>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace strider::deme {
namespace {

// Short episodes keep the suite fast; random programs mostly fall well before T anyway.
control::EpisodeConfig short_episodes() {
    control::EpisodeConfig config;
    config.termination.duration_s = 2.0;
    return config;
}

EvolutionConfig small_config(int population_size = 12) {
    EvolutionConfig config;
    config.population_size = population_size;
    config.initial_length = 48;
    return config;
}

// Real episodes, counted, so that tests can see how many were simulated.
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

// A deme with its own evaluator.
struct TestDeme {
    TestDeme(const EvolutionConfig& config, int deme_id, std::uint64_t seed)
        : deme(config, lgp::ode_layout(), deme_id, seed, evaluator) {}
    CountingEvaluator evaluator;
    Deme deme;
};

class Fnv {
public:
    void word(std::uint64_t w) {
        for (int b = 0; b < 8; ++b) {
            h_ = (h_ ^ ((w >> (8 * b)) & 0xff)) * 0x100000001b3ULL;
        }
    }
    void real(double x) { word(std::bit_cast<std::uint64_t>(x)); }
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
        real(i.result.fitness);
        word(static_cast<std::uint64_t>(i.result.steps));
        word(static_cast<std::uint64_t>(i.result.termination));
        word(i.result.state_hash);
    }
    std::uint64_t value() const { return h_; }

private:
    std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

// Everything that decides a deme's future, except the counters the cache changes.
std::uint64_t evolution_hash(const Deme& deme) {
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
    return h.value();
}

std::uint64_t run_hash(const EvolutionConfig& config, std::uint64_t seed, int tournaments) {
    TestDeme run(config, 0, seed);
    run.deme.initialise();
    for (int t = 0; t < tournaments; ++t) {
        run.deme.tournament();
    }
    return evolution_hash(run.deme);
}

std::size_t instructions_differing(const lgp::Program& a, const lgp::Program& b) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        n += a[k] == b[k] ? 0 : 1;
    }
    return n;
}

// One tournament's draws replayed on a copy of the generator, as deme.cpp documents them.
struct Replay {
    std::array<std::size_t, 4> contestants{};
    bool crossed = false;
    std::array<lgp::Program, 2> children;
    std::array<bool, 2> mutated{};
    lgp::Rng after{0};
};

Replay replay(lgp::Rng rng, const std::vector<Individual>& population,
              const EvolutionConfig& config) {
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
    const lgp::Program& mother = population[r.contestants[0]].program;
    const lgp::Program& father = population[r.contestants[1]].program;
    r.crossed = rng.bernoulli(config.crossover);
    if (r.crossed) {
        std::tie(r.children[0], r.children[1]) = lgp::two_point_crossover(
            mother, father, static_cast<std::size_t>(config.max_length), rng);
    } else {
        r.children = {mother, father};
    }
    for (std::size_t k = 0; k < 2; ++k) {
        r.mutated[k] = lgp::mutate(r.children[k], lgp::ode_layout(), config.mutation, rng);
    }
    r.after = rng;
    return r;
}

TEST(Deme, InitialPopulationHasPEvaluatedIndividualsWithSerialIdsAndNoParents) {
    const EvolutionConfig config = small_config(12);
    TestDeme run(config, 3, 11);
    run.deme.initialise();
    const std::vector<Individual>& pop = run.deme.population();
    ASSERT_EQ(pop.size(), 12u);
    for (std::size_t i = 0; i < pop.size(); ++i) {
        EXPECT_EQ(pop[i].id, (std::uint64_t{3} << 48) | (i + 1));
        EXPECT_EQ(pop[i].parents[0], no_parent);
        EXPECT_EQ(pop[i].parents[1], no_parent);
        EXPECT_EQ(pop[i].birth_tournament, 0);
        EXPECT_EQ(pop[i].origin_deme, 3);
        EXPECT_GE(pop[i].program.size(), 1u);
        EXPECT_LE(pop[i].program.size(), 2u * 48 - 1);
        EXPECT_GT(pop[i].result.steps, 0); // it was simulated
        EXPECT_TRUE(pop[i].arrived_ancestors.empty());
    }
    EXPECT_EQ(run.deme.counters().evaluations, 12);
    EXPECT_EQ(run.deme.counters().tournaments, 0);
    // The champion is the first of the best.
    const auto best = std::ranges::max_element(
        pop, [](const Individual& a, const Individual& b) { return a.fitness() < b.fitness(); });
    EXPECT_EQ(run.deme.champion().id, best->id);
}

TEST(Deme, PopulationSizeStaysPAfterEveryTournament) {
    TestDeme run(small_config(8), 0, 2);
    run.deme.initialise();
    for (int t = 0; t < 20; ++t) {
        run.deme.tournament();
        ASSERT_EQ(run.deme.population().size(), 8u);
    }
    EXPECT_EQ(run.deme.counters().tournaments, 20);
}

TEST(Deme, ParentsAreTheTwoBestContestantsAndTheTwoWorstAreReplaced) {
    TestDeme run(small_config(10), 0, 3);
    run.deme.initialise();
    for (int t = 0; t < 30; ++t) {
        const std::vector<Individual> before = run.deme.population();
        const TournamentOutcome out = run.deme.tournament();
        const std::vector<Individual>& after = run.deme.population();
        const auto& c = out.contestants;

        const std::set<std::size_t> distinct(c.begin(), c.end());
        ASSERT_EQ(distinct.size(), 4u);
        for (std::size_t k = 0; k + 1 < 4; ++k) {
            EXPECT_GE(before[c[k]].fitness(), before[c[k + 1]].fitness());
        }
        for (const Individual& child : out.offspring) {
            EXPECT_EQ(child.parents[0], before[c[0]].id);
            EXPECT_EQ(child.parents[1], before[c[1]].id);
        }
        // The parents stay; the better child takes the second worst's place.
        EXPECT_EQ(after[c[0]].id, before[c[0]].id);
        EXPECT_EQ(after[c[1]].id, before[c[1]].id);
        const std::size_t better = out.offspring[1].fitness() > out.offspring[0].fitness() ? 1 : 0;
        EXPECT_EQ(after[c[2]].id, out.offspring[better].id);
        EXPECT_EQ(after[c[3]].id, out.offspring[1 - better].id);
        EXPECT_GE(after[c[2]].fitness(), after[c[3]].fitness());
        // Nobody outside the tournament changed.
        for (std::size_t i = 0; i < after.size(); ++i) {
            if (!distinct.contains(i)) {
                EXPECT_EQ(after[i].id, before[i].id);
            }
        }
    }
}

TEST(Deme, OffspringGetFreshIdsTheirParentsAndTheirBirthTournament) {
    const int p = 8;
    TestDeme run(small_config(p), 5, 4);
    run.deme.initialise();
    std::set<std::uint64_t> seen;
    for (const Individual& i : run.deme.population()) {
        seen.insert(i.id);
    }
    for (int t = 0; t < 25; ++t) {
        const TournamentOutcome out = run.deme.tournament();
        for (std::size_t k = 0; k < 2; ++k) {
            const Individual& child = out.offspring[k];
            EXPECT_TRUE(seen.insert(child.id).second) << "id reused: " << child.id;
            EXPECT_EQ(child.id,
                      (std::uint64_t{5} << 48) |
                          static_cast<std::uint64_t>(p + 2 * t + static_cast<int>(k) + 1));
            EXPECT_EQ(child.birth_tournament, t + 1);
            EXPECT_EQ(child.origin_deme, 5);
            EXPECT_NE(child.parents[0], no_parent);
            EXPECT_NE(child.parents[1], no_parent);
        }
    }
    EXPECT_EQ(run.deme.state().next_serial, static_cast<std::uint64_t>(p + 2 * 25 + 1));
}

TEST(Deme, ChampionNeverGetsWorseAndIsTheBestEverSeen) {
    TestDeme run(small_config(8), 0, 5);
    run.deme.initialise();
    double best_seen = -1.0e300;
    for (const Individual& i : run.deme.population()) {
        best_seen = std::max(best_seen, i.fitness());
    }
    EXPECT_EQ(run.deme.champion().fitness(), best_seen);
    int new_champions = 0;
    for (int t = 0; t < 100; ++t) {
        const double before = run.deme.champion().fitness();
        const TournamentOutcome out = run.deme.tournament();
        const double child_best = std::max(out.offspring[0].fitness(), out.offspring[1].fitness());
        EXPECT_EQ(out.new_champion, child_best > best_seen);
        new_champions += out.new_champion ? 1 : 0;
        best_seen = std::max(best_seen, child_best);
        ASSERT_GE(run.deme.champion().fitness(), before);
        ASSERT_EQ(run.deme.champion().fitness(), best_seen);
    }
    EXPECT_GT(new_champions, 0); // evolution did improve on the initial population
}

TEST(Deme, WithoutCrossoverChildrenAreCopiesOfTheirParentsUpToOneMutation) {
    EvolutionConfig config = small_config(8);
    config.crossover = 0.0;
    config.mutation = 0.5;
    TestDeme run(config, 0, 6);
    run.deme.initialise();
    int mutated = 0;
    int copies = 0;
    for (int t = 0; t < 30; ++t) {
        const std::vector<Individual> before = run.deme.population();
        const TournamentOutcome out = run.deme.tournament();
        EXPECT_FALSE(out.crossed);
        for (std::size_t k = 0; k < 2; ++k) {
            const lgp::Program& parent = before[out.contestants[k]].program;
            const lgp::Program& child = out.offspring[k].program;
            ASSERT_EQ(child.size(), parent.size());
            const std::size_t differing = instructions_differing(child, parent);
            EXPECT_LE(differing, out.mutated[k] ? 1u : 0u);
            (out.mutated[k] ? mutated : copies) += 1;
        }
    }
    EXPECT_GT(mutated, 0);
    EXPECT_GT(copies, 0);
}

TEST(Deme, WithCertainCrossoverAndNoMutationChildrenAreTheParentsTwoPointCrossover) {
    EvolutionConfig config = small_config(8);
    config.crossover = 1.0;
    config.mutation = 0.0;
    TestDeme run(config, 0, 7);
    run.deme.initialise();
    for (int t = 0; t < 20; ++t) {
        const std::vector<Individual> before = run.deme.population();
        const Replay expected = replay(run.deme.rng(), before, config);
        const TournamentOutcome out = run.deme.tournament();
        EXPECT_TRUE(out.crossed);
        EXPECT_FALSE(out.mutated[0] || out.mutated[1]);
        const lgp::Program& mother = before[out.contestants[0]].program;
        const lgp::Program& father = before[out.contestants[1]].program;
        // Segments are swapped, so no instruction is lost or made.
        EXPECT_EQ(out.offspring[0].program.size() + out.offspring[1].program.size(),
                  mother.size() + father.size());
        EXPECT_EQ(out.offspring[0].program, expected.children[0]);
        EXPECT_EQ(out.offspring[1].program, expected.children[1]);
    }
}

TEST(Deme, TournamentDrawsFollowTheOrderDocumentedInDemeCpp) {
    EvolutionConfig config = small_config(10);
    config.crossover = 0.5;
    config.mutation = 0.5;
    TestDeme run(config, 2, 8);
    run.deme.initialise();
    for (int t = 0; t < 30; ++t) {
        const Replay expected = replay(run.deme.rng(), run.deme.population(), config);
        const TournamentOutcome out = run.deme.tournament();
        EXPECT_EQ(out.contestants, expected.contestants);
        EXPECT_EQ(out.crossed, expected.crossed);
        EXPECT_EQ(out.mutated, expected.mutated);
        EXPECT_EQ(out.offspring[0].program, expected.children[0]);
        EXPECT_EQ(out.offspring[1].program, expected.children[1]);
        ASSERT_EQ(run.deme.rng().state(), expected.after.state());
    }
}

TEST(Deme, SameSeedGivesABitIdenticalRunAndAnotherSeedADifferentOne) {
    const EvolutionConfig config = small_config(8);
    const std::uint64_t first = run_hash(config, 42, 25);
    EXPECT_EQ(run_hash(config, 42, 25), first);
    EXPECT_NE(run_hash(config, 43, 25), first);
}

TEST(Deme, CacheSavesEpisodesWithoutChangingTheRun) {
    EvolutionConfig config = small_config(10);
    config.crossover = 0.5;
    config.mutation = 0.2;
    EvolutionConfig uncached = config;
    uncached.cache = false;
    TestDeme on(config, 0, 9);
    TestDeme off(uncached, 0, 9);
    on.deme.initialise();
    off.deme.initialise();
    for (int t = 0; t < 40; ++t) {
        on.deme.tournament();
        off.deme.tournament();
    }
    EXPECT_EQ(evolution_hash(on.deme), evolution_hash(off.deme));
    EXPECT_EQ(on.deme.champion().id, off.deme.champion().id);

    const Counters& a = on.deme.counters();
    const Counters& b = off.deme.counters();
    EXPECT_EQ(a.evaluations, 10 + 2 * 40);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.terminations, b.terminations); // hits count by their reason too
    EXPECT_GT(a.cache_hits, 0);
    EXPECT_EQ(a.simulated + a.cache_hits, a.evaluations);
    EXPECT_EQ(a.simulated, on.evaluator.calls);
    EXPECT_LT(a.simulated_steps, b.simulated_steps);
    EXPECT_EQ(b.cache_hits, 0);
    EXPECT_EQ(b.simulated, b.evaluations);
    EXPECT_EQ(off.evaluator.calls, b.evaluations);
    EXPECT_EQ(off.deme.cache().size(), 0u);
}

TEST(Deme, CountersAddUpEveryEpisodeByTerminationAndItsSteps) {
    EvolutionConfig config = small_config(8);
    config.cache = false;
    TestDeme run(config, 0, 10);
    run.deme.initialise();
    std::int64_t steps = 0;
    for (const Individual& i : run.deme.population()) {
        steps += i.result.steps;
    }
    for (int t = 0; t < 20; ++t) {
        const TournamentOutcome out = run.deme.tournament();
        steps += out.offspring[0].result.steps + out.offspring[1].result.steps;
    }
    const Counters& c = run.deme.counters();
    EXPECT_EQ(c.evaluations, 8 + 2 * 20);
    EXPECT_EQ(std::accumulate(c.terminations.begin(), c.terminations.end(), std::int64_t{0}),
              c.evaluations);
    EXPECT_EQ(c.simulated_steps, steps);
}

TEST(Deme, RestoredDemeContinuesExactlyAsTheOriginal) {
    const EvolutionConfig config = small_config(8);
    TestDeme original(config, 4, 12);
    original.deme.initialise();
    for (int t = 0; t < 15; ++t) {
        original.deme.tournament();
    }
    // Another seed: the restored generator state, not the seed, must decide the future.
    TestDeme restored(config, 4, 999);
    restored.deme.restore(original.deme.state());
    EXPECT_EQ(evolution_hash(restored.deme), evolution_hash(original.deme));
    EXPECT_EQ(restored.deme.counters().tournaments, 15);
    for (int t = 0; t < 15; ++t) {
        const TournamentOutcome a = original.deme.tournament();
        const TournamentOutcome b = restored.deme.tournament();
        ASSERT_EQ(a.offspring[0].id, b.offspring[0].id);
        ASSERT_EQ(a.offspring[1].program, b.offspring[1].program);
    }
    EXPECT_EQ(evolution_hash(restored.deme), evolution_hash(original.deme));
    EXPECT_EQ(restored.deme.counters().tournaments, 30);
    EXPECT_EQ(restored.deme.counters().evaluations, original.deme.counters().evaluations);
}

TEST(Deme, RestoreRejectsAStateOfAnotherDemeOrSizeOrWithoutGenerator) {
    const EvolutionConfig config = small_config(8);
    TestDeme source(config, 1, 13);
    source.deme.initialise();
    TestDeme other_id(config, 2, 13);
    EXPECT_THROW(other_id.deme.restore(source.deme.state()), std::invalid_argument);
    TestDeme other_size(small_config(9), 1, 13);
    EXPECT_THROW(other_size.deme.restore(source.deme.state()), std::invalid_argument);
    // A state whose generator was never written would hang the first tournament.
    DemeState lost = source.deme.state();
    lost.rng = {};
    TestDeme same(config, 1, 13);
    EXPECT_THROW(same.deme.restore(lost), std::invalid_argument);
}

TEST(Deme, DemesWithDifferentIdsDrawDifferentStreamsFromOneSeed) {
    const EvolutionConfig config = small_config(8);
    TestDeme a(config, 0, 14);
    TestDeme b(config, 1, 14);
    EXPECT_NE(a.deme.rng().state(), b.deme.rng().state());
    a.deme.initialise();
    b.deme.initialise();
    int equal = 0;
    for (std::size_t i = 0; i < 8; ++i) {
        equal += a.deme.population()[i].program == b.deme.population()[i].program ? 1 : 0;
        EXPECT_EQ(b.deme.population()[i].id >> 48, 1u);
        EXPECT_NE(a.deme.population()[i].id, b.deme.population()[i].id);
    }
    EXPECT_EQ(equal, 0);
}

TEST(Deme, MigrantKeepsItsIdAndOriginAndBecomesChampionOnlyWhenBetter) {
    TestDeme run(small_config(8), 0, 15);
    run.deme.initialise();
    const std::uint64_t champion_id = run.deme.champion().id;

    Individual weak = run.deme.population()[0];
    weak.id = (std::uint64_t{7} << 48) | 1;
    weak.origin_deme = 7;
    weak.result.fitness = control::blow_up_fitness;
    run.deme.replace(2, weak);
    EXPECT_EQ(run.deme.population()[2].id, weak.id);
    EXPECT_EQ(run.deme.population()[2].origin_deme, 7);
    EXPECT_EQ(run.deme.champion().id, champion_id);

    Individual strong = weak;
    strong.id = (std::uint64_t{7} << 48) | 2;
    strong.result.fitness = run.deme.champion().fitness() + 1000.0;
    run.deme.replace(5, strong);
    EXPECT_EQ(run.deme.champion().id, strong.id);
    EXPECT_EQ(run.deme.champion().origin_deme, 7);
    EXPECT_EQ(run.deme.population().size(), 8u);
    EXPECT_EQ(run.deme.counters().migrants_in, 2);
    EXPECT_EQ(run.deme.counters().evaluations, 8); // migrants are not evaluated again
}

// Copies of residents as if they came from deme 7, fitter than anyone at home, each
// carrying ids of arrivals it met in other demes.
std::vector<Individual> strangers(const Deme& home, std::size_t n) {
    std::vector<Individual> out;
    for (std::size_t k = 0; k < n; ++k) {
        Individual a = home.population()[k];
        a.id = (std::uint64_t{7} << 48) | (k + 1);
        a.origin_deme = 7;
        a.result.fitness = home.champion().fitness() + 1000.0 + static_cast<double>(k);
        a.arrived_ancestors = {5, 9};
        out.push_back(a);
    }
    return out;
}

bool strictly_ascending(const std::vector<std::uint64_t>& ids) {
    return std::ranges::adjacent_find(ids, std::greater_equal<>()) == ids.end();
}

TEST(Deme, AnArrivalHoldsOnlyItsOwnIdAsArrivedAncestor) {
    TestDeme run(small_config(8), 0, 17);
    run.deme.initialise();
    const Individual arrival = strangers(run.deme, 1)[0];
    ASSERT_EQ(arrival.arrived_ancestors, (std::vector<std::uint64_t>{5, 9}));
    run.deme.replace(3, arrival);
    EXPECT_EQ(run.deme.population()[3].id, arrival.id);
    EXPECT_EQ(run.deme.population()[3].arrived_ancestors, std::vector<std::uint64_t>{arrival.id});
    // The champion is a copy of the resident, set included.
    ASSERT_EQ(run.deme.champion().id, arrival.id);
    EXPECT_EQ(run.deme.champion().arrived_ancestors, std::vector<std::uint64_t>{arrival.id});
    for (std::size_t i = 0; i < 8; ++i) {
        if (i != 3) {
            EXPECT_TRUE(run.deme.population()[i].arrived_ancestors.empty()) << i;
        }
    }
}

TEST(Deme, ChildrenInheritTheUnionOfTheirParentsArrivalsOrTheirParentsOwn) {
    EvolutionConfig config = small_config(10);
    config.crossover = 0.5;
    config.mutation = 0.5;
    TestDeme run(config, 0, 18);
    run.deme.initialise();
    const std::vector<Individual> incoming = strangers(run.deme, 4);
    std::set<std::uint64_t> arrived;
    for (std::size_t k = 0; k < incoming.size(); ++k) {
        run.deme.replace(2 * k, incoming[k]);
        arrived.insert(incoming[k].id);
    }
    int crossed_two_lines = 0;
    int copied_a_line = 0;
    for (int t = 0; t < 60; ++t) {
        const std::vector<Individual> before = run.deme.population();
        const TournamentOutcome out = run.deme.tournament();
        const std::vector<std::uint64_t>& mother = before[out.contestants[0]].arrived_ancestors;
        const std::vector<std::uint64_t>& father = before[out.contestants[1]].arrived_ancestors;
        if (out.crossed) {
            std::vector<std::uint64_t> both;
            std::ranges::set_union(mother, father, std::back_inserter(both));
            EXPECT_EQ(out.offspring[0].arrived_ancestors, both) << "tournament " << t;
            EXPECT_EQ(out.offspring[1].arrived_ancestors, both) << "tournament " << t;
            crossed_two_lines += !mother.empty() && !father.empty() && mother != father ? 1 : 0;
        } else {
            EXPECT_EQ(out.offspring[0].arrived_ancestors, mother) << "tournament " << t;
            EXPECT_EQ(out.offspring[1].arrived_ancestors, father) << "tournament " << t;
            copied_a_line += !mother.empty() || !father.empty() ? 1 : 0;
        }
        // What entered the population is what the outcome reports.
        for (std::size_t k = 2; k < 4; ++k) {
            const Individual& placed = run.deme.population()[out.contestants[k]];
            const Individual& child = out.offspring[placed.id == out.offspring[0].id ? 0 : 1];
            ASSERT_EQ(placed.id, child.id);
            EXPECT_EQ(placed.arrived_ancestors, child.arrived_ancestors);
        }
    }
    // Both cases were met with arrivals in the parents' lines, so the checks meant something.
    EXPECT_GT(crossed_two_lines, 0);
    EXPECT_GT(copied_a_line, 0);

    // Every line holds only ids that arrived here: none of the {5, 9} they brought.
    int descendants = 0;
    for (const Individual& i : run.deme.population()) {
        EXPECT_TRUE(strictly_ascending(i.arrived_ancestors)) << i.id;
        for (const std::uint64_t id : i.arrived_ancestors) {
            EXPECT_TRUE(arrived.contains(id)) << i.id << " holds " << id;
        }
        descendants += !i.arrived_ancestors.empty() && !arrived.contains(i.id) ? 1 : 0;
    }
    EXPECT_GT(descendants, 0);
}

TEST(Deme, NoteEmigrantsAddsToMigrantsOutAndRefusesANegativeCount) {
    TestDeme run(small_config(8), 0, 19);
    run.deme.initialise();
    EXPECT_EQ(run.deme.counters().migrants_out, 0);
    run.deme.note_emigrants(3);
    run.deme.note_emigrants(0);
    run.deme.note_emigrants(2);
    EXPECT_EQ(run.deme.counters().migrants_out, 5);
    EXPECT_THROW(run.deme.note_emigrants(-1), std::invalid_argument);
    EXPECT_EQ(run.deme.counters().migrants_out, 5);
    EXPECT_EQ(run.deme.counters().migrants_in, 0);
    EXPECT_EQ(run.deme.state().counters.migrants_out, 5); // checkpoints carry it
}

TEST(Deme, StatsDescribeThePopulationNow) {
    TestDeme run(small_config(8), 0, 16);
    run.deme.initialise();
    for (int t = 0; t < 10; ++t) {
        run.deme.tournament();
    }
    const StatsRecord s = run.deme.stats(2.5);
    const std::vector<Individual>& pop = run.deme.population();
    double best = pop[0].fitness();
    double worst = pop[0].fitness();
    double length = 0.0;
    for (const Individual& i : pop) {
        best = std::max(best, i.fitness());
        worst = std::min(worst, i.fitness());
        length += static_cast<double>(i.program.size());
    }
    EXPECT_EQ(s.best, best);
    EXPECT_EQ(s.worst, worst);
    EXPECT_DOUBLE_EQ(s.mean_length, length / 8.0);
    EXPECT_GT(s.mean_effective_length, 0.0);
    EXPECT_LE(s.mean_effective_length, s.mean_length);
    EXPECT_EQ(s.tournament, 10);
    EXPECT_EQ(s.evaluations, 8 + 2 * 10);
    EXPECT_EQ(s.wall_seconds, 2.5);
}

TEST(Deme, ConstructorRejectsSettingsItCannotRun) {
    CountingEvaluator evaluator;
    const auto make = [&](const EvolutionConfig& config, int id = 0) {
        Deme deme(config, lgp::ode_layout(), id, 1, evaluator);
    };
    EvolutionConfig c = small_config(8);
    EXPECT_NO_THROW(make(c));
    c.population_size = 3;
    EXPECT_THROW(make(c), std::invalid_argument);
    c = small_config(8);
    c.tournament_size = 5;
    EXPECT_THROW(make(c), std::invalid_argument);
    c = small_config(8);
    c.initial_length = 0;
    EXPECT_THROW(make(c), std::invalid_argument);
    c = small_config(8);
    c.crossover = 1.5;
    EXPECT_THROW(make(c), std::invalid_argument);
    c = small_config(8);
    c.mutation = -0.1;
    EXPECT_THROW(make(c), std::invalid_argument);
    EXPECT_THROW(make(small_config(8), -1), std::invalid_argument);
    EXPECT_THROW(make(small_config(8), 65536), std::invalid_argument);
}

} // namespace
} // namespace strider::deme
