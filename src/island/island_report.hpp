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
#include <variant>
#include <vector>

namespace strider::island {

// One kind of report each; the wire's kind byte is the variant's index + 1, in this order.
struct StatsReport {
    deme::StatsRecord stats; // a row of /demes/<deme>/stats
};
struct ChampionReport {
    io::ChampionRecord champion; // the deme's new best
};
struct MigrationReport {
    io::MigrationRecord migration; // a migrant entered the deme
};
struct CheckpointReport {
    std::int64_t tournament = 0; // the deme wrote its checkpoint at this tournament
};
struct StopRequestReport {
    int signal = 0; // the deme got this stop signal; rank 0 stops every deme
};
struct FinishedReport { // the deme's last report
    std::int64_t tournament = 0;
    bool complete = false; // the deme spent its whole budget
    // the arrived ancestors of the deme's best (io::RunFile::mark_produced_best)
    std::vector<std::uint64_t> ancestors;
};

struct Report {
    int deme = 0;
    std::variant<StatsReport, ChampionReport, MigrationReport, CheckpointReport, StopRequestReport,
                 FinishedReport>
        body;
};

// A report as bytes (a Boost binary archive: the kind, the deme, then its kind's fields).
std::string encode_report(const Report& report);

// The report in `bytes`. Reports come from the run's own ranks, one build, over MPI;
// bytes that do not decode are a fault of the run, not input: std::runtime_error.
Report decode_report(std::string_view bytes);

} // namespace strider::island
