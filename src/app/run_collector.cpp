// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reports into the run file; checkpoints committed deme by deme (async) or all at once (sync).

#include "app/run_collector.hpp"

#include "io/checkpoint.hpp"

#include <algorithm>

namespace strider::app {

RunCollector::RunCollector(io::RunFile file, int demes, bool sync)
    : file_(std::move(file)), sync_(sync), demes_(static_cast<std::size_t>(demes)) {}

void RunCollector::apply(const Report& report) {
    DemeView& view = demes_.at(static_cast<std::size_t>(report.deme));
    switch (report.kind) {
    case ReportKind::stats:
        file_.append_stats(report.deme, report.stats);
        view.reported = true;
        view.latest = report.stats;
        break;
    case ReportKind::champion:
        file_.add_champion(report.champion);
        break;
    case ReportKind::migration:
        file_.append_migration(report.migration);
        break;
    case ReportKind::checkpoint:
        if (!sync_) {
            commit(report.deme, report.tournament);
        } else if (++written_[report.tournament] == static_cast<int>(demes_.size())) {
            for (int k = 0; k < static_cast<int>(demes_.size()); ++k) {
                commit(k, report.tournament);
            }
            written_.erase(written_.begin(), std::next(written_.find(report.tournament)));
        }
        break;
    case ReportKind::stop_request:
        if (!stop_requested_) {
            stop_signal_ = report.signal;
        }
        stop_requested_ = true;
        break;
    case ReportKind::finished:
        view.finished = true;
        view.complete = report.complete;
        file_.mark_produced_best(report.deme, report.ancestors);
        break;
    }
}

void RunCollector::commit(int deme, std::int64_t tournament) {
    file_.commit_checkpoint(deme, tournament);
    committed_.emplace_back(deme, tournament);
}

void RunCollector::flush_commits() {
    if (committed_.empty()) {
        return;
    }
    file_.flush();
    // Only now are the older checkpoints no longer named by the file on disk.
    for (const auto& [deme, tournament] : committed_) {
        io::remove_checkpoints_before(file_.path(), deme, tournament);
    }
    committed_.clear();
}

bool RunCollector::all_finished() const {
    return std::all_of(demes_.begin(), demes_.end(), [](const DemeView& d) { return d.finished; });
}

bool RunCollector::all_complete() const {
    return std::all_of(demes_.begin(), demes_.end(), [](const DemeView& d) { return d.complete; });
}

} // namespace strider::app
