// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `run_file_writer PATH`: creates a run file, then appends a stats record for
// tournament 1, 2, 3, … and flushes after each until it is killed, printing each
// flushed tournament on stdout. The kill -9 test of run_file_test.cpp drives it.

#include "io/run_file.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>

namespace {

using namespace strider;

// Every value follows from the tournament, so that a reader can check it.
deme::StatsRecord stats(std::int64_t t) {
    deme::StatsRecord r;
    r.tournament = t;
    r.evaluations = 2 * t;
    r.simulated = t;
    r.cache_hits = t;
    r.simulated_steps = 4000 * t;
    r.wall_seconds = 0.001 * static_cast<double>(t);
    r.best = 0.5 * static_cast<double>(t);
    r.mean = 0.25 * static_cast<double>(t);
    r.median = r.mean;
    r.worst = -1.0;
    r.mean_length = 128.0;
    r.mean_effective_length = 32.0;
    r.terminations[0] = t;
    return r;
}

// A deme's new best every 25 tournaments: rows with a program string, as in a run.
io::ChampionRecord champion(std::int64_t t) {
    io::ChampionRecord c;
    c.tournament = t;
    c.individual.id = static_cast<std::uint64_t>(t);
    c.individual.program = {{55, 51, 3, 42}, {3, 7, 6, 27}};
    c.individual.result.fitness = static_cast<double>(t);
    return c;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: run_file_writer PATH\n");
        return 2;
    }
    try {
        io::RunMetadata metadata;
        metadata.strider_version = "test";
        metadata.command_line = "run_file_writer";
        metadata.hosts = {"localhost"};
        io::RunFile file = io::RunFile::create(argv[1], metadata, 1, true);
        for (std::int64_t t = 1;; ++t) {
            file.append_stats(0, stats(t));
            if (t % 25 == 0) {
                file.add_champion(champion(t));
            }
            file.flush();
            // Printed only once flushed: the test's lower bound on what the file holds.
            std::printf("%lld\n", static_cast<long long>(t));
            std::fflush(stdout);
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "run_file_writer: %s\n", e.what());
        return 2;
    }
}
