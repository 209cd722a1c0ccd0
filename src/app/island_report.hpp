// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What a deme tells rank 0, which keeps the run file: its statistics rows, each new
// champion, each migrant that arrived, each checkpoint written, a stop it was asked
// for, and that it has finished. Rank 0's own deme hands the same reports over
// directly; the others send them as bytes (encode_report) with a non-blocking send.

#include "deme/statistics.hpp"
#include "io/run_file.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace strider::app {

enum class ReportKind : std::uint8_t {
    stats = 1,        // `stats`: a row of /demes/<deme>/stats
    champion = 2,     // `champion`: the deme's new best
    migration = 3,    // `migration`: a migrant entered the deme
    checkpoint = 4,   // `tournament`: the deme wrote its checkpoint at that tournament
    stop_request = 5, // `signal`: the deme got a stop signal; rank 0 stops every deme
    finished = 6,     // `tournament`, `complete`, `ancestors`: the deme's last report
};

struct Report {
    ReportKind kind = ReportKind::stats;
    int deme = 0;
    deme::StatsRecord stats;
    io::ChampionRecord champion;
    io::MigrationRecord migration;
    std::int64_t tournament = 0;
    int signal = 0;        // stop_request: the signal's number
    bool complete = false; // finished: the deme spent its whole budget
    // finished: the arrived ancestors of the deme's best (io::RunFile::mark_produced_best)
    std::vector<std::uint64_t> ancestors;
};

// A report as bytes (a Boost binary archive of the fields its kind uses).
std::string encode_report(const Report& report);

// The report in `bytes`. Reports come from the run's own ranks, one build, over MPI;
// bytes that do not decode are a fault of the run, not input: std::runtime_error.
Report decode_report(std::string_view bytes);

} // namespace strider::app
