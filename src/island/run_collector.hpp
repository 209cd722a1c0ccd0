// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Rank 0's side of the island model: the run file, fed by every deme's reports
// (its own included), and the rule that makes a checkpoint the one to resume from.
//
// A deme's checkpoint at tournament c is committed (named in the run file) only
// once every record of that deme up to c is in the run file, and it takes effect
// with the run file's atomic rewrite: a kill at any moment leaves a file whose
// records reach at least as far as the checkpoints it names, so a resume never
// leaves a gap. In sync mode the demes' checkpoints are committed together, when
// every deme has written one at the same epoch boundary: one consistent global
// checkpoint.

#include "io/run_file.hpp"
#include "island/island_report.hpp"

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace strider::island {

// What rank 0 knows of a deme for the progress line and the summary.
struct DemeView {
    bool reported = false;    // a stats row has arrived
    deme::StatsRecord latest; // the deme's last stats row
    bool finished = false;
    bool complete = false;
};

class RunCollector {
public:
    // `sync`: commit checkpoints globally (see above); otherwise deme by deme.
    // `flush_interval_s` (run.flush_interval_s): the least time between two writes of
    // the run file for commits; 0 writes at every commit. Whatever it is, a write also
    // waits until the last one took at most `write_share` of the time since it began,
    // so that writing for commits never takes more than that share of rank 0's time,
    // however large the file grows (1: no such wait).
    RunCollector(io::RunFile file, int demes, bool sync, double flush_interval_s = 0.0,
                 double write_share = 0.1);

    // Takes one report into the run file (in memory) or the demes' state. Throws
    // io::IoError when the run file refuses a record.
    void apply(const Report& report);

    // Writes the run file when a checkpoint was committed since the last write and
    // the flush interval (and the write share) allow it (or `force`: at once, even with
    // nothing committed), then removes the checkpoint files that the commits replaced.
    // Until then the file on disk names the older checkpoints, which stay: a kill
    // resumes from them, redoing at most the interval's work.
    void flush_commits(bool force = false);
    // The run file's writes so far (creation and resume aside).
    std::int64_t flushes() const { return flushes_; }

    // Some deme asked for a stop, and the number of the first signal that asked.
    bool stop_requested() const { return stop_requested_; }
    int stop_signal() const { return stop_signal_; }
    bool all_finished() const;
    bool all_complete() const;
    const std::vector<DemeView>& demes() const { return demes_; }
    io::RunFile& file() { return file_; }
    const io::RunFile& file() const { return file_; }

private:
    // A deme wrote its checkpoint: committed at once (async), or once every deme
    // has written the one of that tournament (sync).
    void checkpoint_written(int deme, std::int64_t tournament);
    void commit(int deme, std::int64_t tournament);

    io::RunFile file_;
    bool sync_;
    std::vector<DemeView> demes_;
    std::map<std::int64_t, int> written_; // sync: checkpoints written per tournament
    std::vector<std::pair<int, std::int64_t>> committed_; // since the last flush
    bool stop_requested_ = false;
    int stop_signal_ = 0;
    double flush_interval_s_;
    double write_share_;
    double last_write_s_ = 0.0; // how long the last write took
    std::optional<std::chrono::steady_clock::time_point>
        last_flush_; // none: the first commit writes at once
    std::int64_t flushes_ = 0;
};

} // namespace strider::island
