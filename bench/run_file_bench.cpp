// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// What rank 0 pays for the run file (docs/benchmarks.md): appending one statistics
// record, and one commit's flush (a stats row and a committed checkpoint per deme, the
// spare copy updated, fsynced and swapped in) as a function of how many records the file
// holds.
// Prints one JSON line. Usage: run_file_bench [--dir DIR] [--demes D] [--max-records N]

#include "bench/stats_row.hpp"
#include "io/run_file.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <unistd.h>

namespace {

using namespace strider;
using bench::Clock;
using bench::seconds_since;

} // namespace

int main(int argc, char** argv) {
    std::filesystem::path dir = std::filesystem::temp_directory_path();
    int demes = 16;
    long max_records = 100000;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view flag = argv[i];
        if (flag == "--dir") {
            dir = argv[i + 1];
        } else if (flag == "--demes" && std::atoi(argv[i + 1]) > 0) {
            demes = std::atoi(argv[i + 1]);
        } else if (flag == "--max-records" && std::atol(argv[i + 1]) >= 1000) {
            max_records = std::atol(argv[i + 1]);
        } else {
            std::fprintf(stderr, "usage: run_file_bench [--dir DIR] [--demes D>0] "
                                 "[--max-records N>=1000]\n");
            return 2;
        }
    }
    const std::filesystem::path path = dir / ("run_file_bench." + std::to_string(getpid()) + ".h5");
    io::RunMetadata meta;
    meta.config_toml = "[run]\nseed = 1\n";
    io::RunFile file = io::RunFile::create(path, meta, demes, true);

    std::string flushes;
    long records = 0;
    double append_seconds = 0.0;
    for (long target = 1000; target <= max_records; target *= 10) {
        const auto start = Clock::now();
        for (; records < target; ++records) {
            const int deme = static_cast<int>(records % demes);
            file.append_stats(deme, bench::stats_row(100 * (records / demes)));
        }
        append_seconds += seconds_since(start);
        file.flush(); // the bulk, into the file and (at the next flush) its spare
        // The median of three commits at this size: each a row and a checkpoint per deme.
        double times[3];
        for (double& t : times) {
            for (int i = 0; i < demes; ++i, ++records) {
                const int deme = static_cast<int>(records % demes);
                const std::int64_t tournament = 100 * (records / demes);
                file.append_stats(deme, bench::stats_row(tournament));
                file.commit_checkpoint(deme, tournament);
            }
            const auto flush_start = Clock::now();
            file.flush();
            t = seconds_since(flush_start);
        }
        std::sort(std::begin(times), std::end(times));
        char entry[128];
        std::snprintf(entry, sizeof entry,
                      "%s{\"records\": %ld, \"flush_ms\": %.3f, \"bytes\": %ju}",
                      flushes.empty() ? "" : ", ", records, times[1] * 1e3,
                      static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
        flushes += entry;
    }
    std::filesystem::remove(path);
    std::filesystem::remove(io::RunFile::spare_of(path));
    std::printf("{\"demes\": %d, \"append_ns_per_record\": %.1f, \"flushes\": [%s]}\n", demes,
                append_seconds * 1e9 / static_cast<double>(records), flushes.c_str());
    return 0;
}
