// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Rank 0's busy share at a modelled number of demes (docs/benchmarks.md, "Scaling
// beyond this machine"), without starting that many processes: the real RunCollector
// and run file are fed the reports D demes would send over a modelled stretch of a
// run, and the time rank 0 spends on them (decoding and appending each report, the run
// file's writes, the removal of replaced checkpoint files) is divided by the modelled
// time. Each deme does r tournaments/s, reports a stats row every S tournaments and
// commits a checkpoint every C (the deme's checkpoint file is made first, as a deme
// rank would, untimed), and a new champion (a random program of ⟨L_i⟩ = 128) with each
// commit; the demes' phases are staggered. Commits are written every F modelled
// seconds (run.flush_interval_s), or at each one when F = 0.
// Prints one JSON line. Usage: collector_bench [--dir DIR] [--demes D] [--seconds T]
//   [--rate r] [--stats-interval S] [--checkpoint-interval C] [--flush-interval F]

#include "bench/stats_row.hpp"
#include "io/checkpoint.hpp"
#include "io/run_file.hpp"
#include "island/island_report.hpp"
#include "island/run_collector.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

namespace {

using namespace strider;
using bench::Clock;
using bench::seconds_since;

struct Settings {
    std::filesystem::path dir = std::filesystem::temp_directory_path();
    int demes = 1024;
    double seconds = 600.0; // modelled
    double rate = 124.0;    // tournaments per second and deme (the quick config)
    std::int64_t stats_every = 100;
    std::int64_t checkpoint_every = 1000;
    double flush_interval_s = 10.0;
};

bool parse(int argc, char** argv, Settings& s) {
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view flag = argv[i];
        const double v = std::atof(argv[i + 1]);
        if (flag == "--dir") {
            s.dir = argv[i + 1];
        } else if (flag == "--demes" && v >= 1) {
            s.demes = static_cast<int>(v);
        } else if (flag == "--seconds" && v > 0) {
            s.seconds = v;
        } else if (flag == "--rate" && v > 0) {
            s.rate = v;
        } else if (flag == "--stats-interval" && v >= 1) {
            s.stats_every = static_cast<std::int64_t>(v);
        } else if (flag == "--checkpoint-interval" && v >= 1) {
            s.checkpoint_every = static_cast<std::int64_t>(v);
        } else if (flag == "--flush-interval" && v >= 0) {
            s.flush_interval_s = v;
        } else {
            return false;
        }
    }
    return argc % 2 == 1;
}

} // namespace

int main(int argc, char** argv) {
    Settings s;
    if (!parse(argc, argv, s)) {
        std::fprintf(stderr, "usage: collector_bench [--dir DIR] [--demes D>=1] [--seconds T>0] "
                             "[--rate r>0] [--stats-interval S>=1] [--checkpoint-interval C>=1] "
                             "[--flush-interval F>=0]\n");
        return 2;
    }
    const std::filesystem::path path =
        s.dir / ("collector_bench." + std::to_string(getpid()) + ".h5");
    std::filesystem::create_directories(io::checkpoint_folder(path));
    io::RunMetadata meta;
    meta.config_toml = "[run]\nseed = 1\n";
    meta.ranks = s.demes;
    island::RunCollector collector(io::RunFile::create(path, meta, s.demes, true), s.demes, false);

    // One tick is one tournament of every deme; deme d is d·C/D tournaments ahead, so
    // that its reports and commits are spread over the interval.
    const auto ticks = static_cast<std::int64_t>(s.seconds * s.rate);
    const auto flush_ticks = static_cast<std::int64_t>(s.flush_interval_s * s.rate);
    lgp::Rng rng(17, 0);
    double busy = 0.0;
    double flush_seconds = 0.0;
    double last_flush = 0.0;
    double longest_flush = 0.0;
    std::int64_t reports = 0;
    std::int64_t rows = 0;
    for (std::int64_t k = 1; k <= ticks; ++k) {
        bool committed = false;
        for (int d = 0; d < s.demes; ++d) {
            const std::int64_t t = k + d * s.checkpoint_every / s.demes;
            if (t % s.stats_every == 0) {
                const std::string bytes =
                    island::encode_report({d, island::StatsReport{bench::stats_row(t)}});
                const auto start = Clock::now();
                collector.apply(island::decode_report(bytes));
                busy += seconds_since(start);
                ++reports;
                ++rows;
            }
            if (t % s.checkpoint_every == 0) {
                io::ChampionRecord champion;
                champion.deme = d;
                champion.tournament = t;
                champion.individual.id = static_cast<std::uint64_t>(k * s.demes + d + 1);
                champion.individual.origin_deme = d;
                champion.individual.program = lgp::random_program(lgp::ode_layout(), 128, rng);
                champion.individual.result.fitness = static_cast<double>(t);
                const std::string best =
                    island::encode_report({d, island::ChampionReport{champion}});
                const auto champion_start = Clock::now();
                collector.apply(island::decode_report(best));
                busy += seconds_since(champion_start);
                ++reports;
                std::ofstream(io::checkpoint_path(path, d, t)).put('c'); // the deme's, untimed
                const std::string bytes = island::encode_report({d, island::CheckpointReport{t}});
                const auto start = Clock::now();
                collector.apply(island::decode_report(bytes));
                busy += seconds_since(start);
                ++reports;
                committed = true;
            }
        }
        const bool due = flush_ticks == 0 ? committed : k % flush_ticks == 0;
        if (due) {
            const auto start = Clock::now();
            collector.flush_commits(/*force=*/true);
            last_flush = seconds_since(start);
            busy += last_flush;
            flush_seconds += last_flush;
            longest_flush = std::max(longest_flush, last_flush);
        }
    }
    const std::uintmax_t bytes = std::filesystem::file_size(path);
    std::filesystem::remove_all(io::checkpoint_folder(path));
    std::filesystem::remove(path);
    std::printf("{\"demes\": %d, \"modelled_s\": %.0f, \"rate\": %.1f, \"stats_interval\": %lld, "
                "\"checkpoint_interval\": %lld, \"flush_interval_s\": %.1f, \"reports\": %lld, "
                "\"rows\": %lld, \"file_bytes\": %ju, \"flushes\": %lld, \"flush_s\": %.3f, "
                "\"last_flush_ms\": %.1f, \"longest_flush_ms\": %.1f, \"busy_s\": %.3f, "
                "\"busy_share\": %.4f}\n",
                s.demes, s.seconds, s.rate, static_cast<long long>(s.stats_every),
                static_cast<long long>(s.checkpoint_every), s.flush_interval_s,
                static_cast<long long>(reports), static_cast<long long>(rows), bytes,
                static_cast<long long>(collector.flushes()), flush_seconds, last_flush * 1e3,
                longest_flush * 1e3, busy, busy / s.seconds);
    return 0;
}
