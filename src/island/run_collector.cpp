// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reports into the run file; checkpoints committed deme by deme (async) or all at once (sync).

#include "island/run_collector.hpp"

#include "io/checkpoint.hpp"

#include <algorithm>
#include <map>
#include <type_traits>
#include <variant>

namespace strider::island {

RunCollector::RunCollector(io::RunFile file, int demes, bool sync, double flush_interval_s,
                           double write_share)
    : file_(std::move(file)), sync_(sync), demes_(static_cast<std::size_t>(demes)),
      flush_interval_s_(flush_interval_s), write_share_(write_share) {}

void RunCollector::apply(const Report& report) {
    const int deme = report.deme;
    DemeView& view = demes_.at(static_cast<std::size_t>(deme));
    std::visit(
        [&](const auto& r) {
            using Kind = std::decay_t<decltype(r)>;
            if constexpr (std::is_same_v<Kind, StatsReport>) {
                file_.append_stats(deme, r.stats);
                view.reported = true;
                view.latest = r.stats;
            } else if constexpr (std::is_same_v<Kind, ChampionReport>) {
                file_.add_champion(r.champion);
            } else if constexpr (std::is_same_v<Kind, MigrationReport>) {
                file_.append_migration(r.migration);
            } else if constexpr (std::is_same_v<Kind, CheckpointReport>) {
                checkpoint_written(deme, r.tournament);
            } else if constexpr (std::is_same_v<Kind, StopRequestReport>) {
                if (!stop_requested_) {
                    stop_signal_ = r.signal;
                }
                stop_requested_ = true;
            } else {
                static_assert(std::is_same_v<Kind, FinishedReport>);
                view.finished = true;
                view.complete = r.complete;
                file_.mark_produced_best(deme, r.ancestors);
            }
        },
        report.body);
}

void RunCollector::checkpoint_written(int deme, std::int64_t tournament) {
    if (!sync_) {
        commit(deme, tournament);
    } else if (++written_[tournament] == static_cast<int>(demes_.size())) {
        for (int k = 0; k < static_cast<int>(demes_.size()); ++k) {
            commit(k, tournament);
        }
        written_.erase(written_.begin(), std::next(written_.find(tournament)));
    }
}

void RunCollector::commit(int deme, std::int64_t tournament) {
    file_.commit_checkpoint(deme, tournament);
    committed_.emplace_back(deme, tournament);
}

void RunCollector::flush_commits(bool force) {
    const auto now = std::chrono::steady_clock::now();
    const double wait_s = std::max(flush_interval_s_, last_write_s_ / write_share_);
    if (!force &&
        (committed_.empty() ||
         (last_flush_ && std::chrono::duration<double>(now - *last_flush_).count() < wait_s))) {
        return;
    }
    file_.flush();
    last_flush_ = now;
    ++flushes_;
    // Only now are the older checkpoints no longer named by the file on disk.
    std::map<int, std::int64_t> newest;
    for (const auto& [deme, tournament] : committed_) {
        newest[deme] = std::max(newest[deme], tournament);
    }
    io::remove_checkpoints_before(file_.path(), newest);
    committed_.clear();
    last_write_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
}

bool RunCollector::all_finished() const {
    return std::all_of(demes_.begin(), demes_.end(), [](const DemeView& d) { return d.finished; });
}

bool RunCollector::all_complete() const {
    return std::all_of(demes_.begin(), demes_.end(), [](const DemeView& d) { return d.complete; });
}

} // namespace strider::island
