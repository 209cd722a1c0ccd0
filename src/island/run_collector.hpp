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

#include <cstdint>
#include <map>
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
    RunCollector(io::RunFile file, int demes, bool sync);

    // Takes one report into the run file (in memory) or the demes' state. Throws
    // io::IoError when the run file refuses a record.
    void apply(const Report& report);

    // Writes the run file when a checkpoint was committed since the last write, then
    // removes the checkpoint files that the commit replaced.
    void flush_commits();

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
};

} // namespace strider::island
