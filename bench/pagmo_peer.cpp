// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The peer a user might pick instead of Strider: pagmo2's archipelago (docs/benchmarks.md).
// The humanoid26 episode of Strider's ODE mode becomes a pagmo problem over a fixed-length
// integer encoding of an LGP program (128 instructions × 4 integers: src1, src2, op, dst,
// with the ode layout's ranges), and pagmo's sga evolves it on islands in a ring. Only the
// episode is Strider's; selection, variation and migration are pagmo's. Prints one JSON line.
//
// The islands are fork_islands, a process each, as Strider's demes are ranks: ODE worlds
// cannot step in two threads of one process (its default threading implementation is
// process-wide, and QuickStep draws from one process-wide generator), so thread_island
// aborts inside ODE.
// Usage: pagmo_peer --config FILE [--seed S] [--evaluations N] [--islands I] [--population P]
//                   [--epoch-generations G]

#include "control/episode.hpp"
#include "io/config.hpp"
#include "lgp/register_layout.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/islands/fork_island.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/topologies/ring.hpp>
#include <pagmo/topology.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

namespace {

using namespace strider;

constexpr std::size_t instructions = 128;
constexpr std::size_t genes_per_instruction = 4;

// Copied into each island's process and sent back with its population (pagmo serialises
// both), so it holds the config file's name and loads the episode where it runs.
struct WalkProblem {
    std::string config_file;
    mutable std::shared_ptr<const control::EpisodeConfig> episode;

    const control::EpisodeConfig& episode_config() const {
        if (!episode) {
            episode = std::make_shared<const control::EpisodeConfig>(
                io::load_config(config_file).episode);
        }
        return *episode;
    }

    // pagmo minimises: the objective is −fitness (Eq. 5).
    pagmo::vector_double fitness(const pagmo::vector_double& x) const {
        lgp::Program program(instructions);
        for (std::size_t i = 0; i < instructions; ++i) {
            const auto gene = [&](std::size_t j) {
                return static_cast<std::uint8_t>(std::lround(x[genes_per_instruction * i + j]));
            };
            program[i] = {gene(0), gene(1), gene(2), gene(3)};
        }
        return {-control::evaluate(program, episode_config()).fitness};
    }

    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        const lgp::RegisterLayout& layout = lgp::layout_by_name("ode");
        pagmo::vector_double lo;
        pagmo::vector_double hi;
        for (std::size_t i = 0; i < instructions; ++i) {
            lo.insert(lo.end(), {1.0, 1.0, static_cast<double>(lgp::first_op_code),
                                 static_cast<double>(layout.calculation.first)});
            hi.insert(hi.end(),
                      {static_cast<double>(layout.count), static_cast<double>(layout.count),
                       static_cast<double>(lgp::last_op_code),
                       static_cast<double>(layout.calculation.last)});
        }
        return {lo, hi};
    }

    pagmo::vector_double::size_type get_nix() const { return instructions * genes_per_instruction; }
    std::string get_name() const { return "Strider humanoid26 walk (ODE mode, Eq. 5)"; }

    template <typename Archive>
    void serialize(Archive& archive, unsigned) {
        archive& config_file;
    }
};

long option(int argc, char** argv, std::string_view name, long fallback) {
    for (int i = 1; i + 1 < argc; ++i) {
        if (argv[i] == name) {
            return std::atol(argv[i + 1]);
        }
    }
    return fallback;
}

} // namespace

PAGMO_S11N_PROBLEM_EXPORT(WalkProblem)

int main(int argc, char** argv) {
    std::string config_file;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::string_view(argv[i]) == "--config") {
            config_file = argv[i + 1];
        }
    }
    const long seed = option(argc, argv, "--seed", 1);
    const long budget = option(argc, argv, "--evaluations", 2000);
    const long islands = option(argc, argv, "--islands", 2);
    const long population = option(argc, argv, "--population", 32);
    const long epoch_generations = option(argc, argv, "--epoch-generations", 25);
    if (config_file.empty() || seed < 0 || islands < 1 || population < 5 || epoch_generations < 1 ||
        budget < islands * population) {
        std::fprintf(stderr, "usage: pagmo_peer --config FILE [--seed S>=0] [--evaluations N>=I*P] "
                             "[--islands I>=1] [--population P>=5] [--epoch-generations G>=1]\n");
        return 2;
    }
    WalkProblem walk{config_file, nullptr};
    try {
        walk.episode_config(); // a bad config fails here, once
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pagmo_peer: %s\n", e.what());
        return 2;
    }
    const pagmo::problem problem{walk};

    // Each island evaluates its initial population, then P children a generation.
    const long per_island = budget / islands;
    const long generations = std::max(1L, (per_island - population) / population);
    const long epochs = std::max(1L, generations / epoch_generations);
    // Strider's operators where sga has them: p_c = 0.8, tournaments of 4; a gene
    // mutates with probability 0.05, about r_mut = 0.2 per instruction of four genes.
    const pagmo::algorithm algorithm{pagmo::sga(static_cast<unsigned>(generations / epochs), 0.8,
                                                1.0, 0.05, 1.0, 4, "single", "uniform",
                                                "tournament", static_cast<unsigned>(seed))};
    // A ring of islands; pagmo migrates (best one out, fair replacement) between epochs.
    pagmo::archipelago archipelago{pagmo::topology{pagmo::ring{}}};
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < islands; ++k) {
        archipelago.push_back(pagmo::fork_island{}, algorithm, problem,
                              static_cast<pagmo::population::size_type>(population),
                              static_cast<unsigned>(seed * 1000 + k));
    }
    archipelago.evolve(static_cast<unsigned>(epochs));
    archipelago.wait_check();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double best = -INFINITY;
    long long evaluations = 0;
    for (const auto& island : archipelago) {
        const pagmo::population pop = island.get_population();
        best = std::max(best, -pop.champion_f()[0]);
        evaluations += static_cast<long long>(pop.get_problem().get_fevals());
    }
    std::printf("{\"islands\": %ld, \"population\": %ld, \"generations\": %ld, \"epochs\": %ld, "
                "\"seed\": %ld, \"evaluations\": %lld, \"wall_s\": %.3f, "
                "\"evaluations_per_s\": %.2f, \"best_fitness\": %.17g}\n",
                islands, population, (generations / epochs) * epochs, epochs, seed, evaluations,
                wall, static_cast<double>(evaluations) / wall, best);
    return 0;
}
