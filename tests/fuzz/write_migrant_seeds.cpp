// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writes the migrant codec target's seeds: real encoded messages, one per layout.
// Usage: write_migrant_seeds FOLDER   (the checked-in ones: tests/fuzz/corpus/migrant_codec_fuzz)

#include "deme/individual.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "migration/codec.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace strider;

// An individual as a deme sends it: a random program, its episode's result.
deme::Individual migrant(const lgp::RegisterLayout& layout, lgp::Rng& rng, int i,
                         std::size_t reals) {
    deme::Individual in;
    in.id = (2ULL << 48) | static_cast<std::uint64_t>(40 + i);
    in.parents = {static_cast<std::uint64_t>(11 + i), static_cast<std::uint64_t>(17 + i)};
    in.birth_tournament = 120 + i;
    in.origin_deme = 2;
    in.program = lgp::random_program(layout, 8, rng);
    for (std::size_t k = 0; k < reals; ++k) {
        in.reals.push_back(rng.uniform01() - 0.5);
    }
    in.result.fitness = 1.25 + i;
    in.result.steps = 3000 + i;
    in.result.duration_s = 27.0;
    in.result.distance_m = 0.5;
    in.result.mean_speed_mps = 0.5 / 27.0;
    in.result.energy_j = 130.5;
    in.result.termination = static_cast<sim::Termination>(i % sim::termination_count);
    in.result.fell = i % 2 == 1;
    in.result.state_hash = 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(i + 1);
    if (i > 0) {
        in.arrived_ancestors = {(1ULL << 48) | 3, (3ULL << 48) | 9};
    }
    return in;
}

void write(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    if (!out.flush()) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        std::exit(1);
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_migrant_seeds FOLDER\n");
        return 2;
    }
    const std::filesystem::path folder = argv[1];
    lgp::Rng rng(7, 2);
    // ODE mode: two migrants, no reals. EvoDyn mode: one with its 84 real genes.
    const std::vector<deme::Individual> ode = {migrant(lgp::ode_layout(), rng, 0, 0),
                                               migrant(lgp::ode_layout(), rng, 1, 0)};
    write(folder / "ode-two-migrants.bin", migration::encode(ode, 2, 130));
    const std::vector<deme::Individual> evodyn = {migrant(lgp::evodyn_layout(), rng, 2, 84)};
    write(folder / "evodyn-one-migrant.bin", migration::encode(evodyn, 2, 250));
    return 0;
}
