// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One rank of an island-model run (§2.3): its deme (deme id = rank) evaluated in its
// own ODE world with its own random stream Rng(seed, rank); migration to and from the
// neighbouring demes; its reports to rank 0, which also keeps the run file
// (RunCollector); its checkpoints; and the end of the run, where every rank meets.
//
// A step of the deme's EA is a tournament (steady state, §3.1.4) or a generation
// (evolution.replacement_scheme = "generational", §3.2.4). Records and checkpoints
// are keyed by tournaments done; S, C and the sync epoch count tournaments too, and a
// record falls due at the step that reaches or crosses a multiple of its interval.
//
// Migration, once per step, with probability p_mig:
// - async: `migrants` individuals chosen by the selection policy leave at once
//   (MPI_Isend); arrivals are polled between tournaments and placed by the
//   replacement policy. No rank ever waits for another while it has work.
// - sync: the tournaments whose draw fires are counted; at each epoch boundary
//   (every migration.sync_interval tournaments) a deme sends n × migrants
//   individuals (n the count, at most P) to each neighbour in one message, and
//   takes one message from each. Arrivals depend only on tournament counts, so one
//   seed and one number of ranks give one run, and a stop (agreed at a boundary)
//   leaves one consistent global checkpoint.

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"
#include "island/island_report.hpp"
#include "island/progress.hpp"
#include "island/run_collector.hpp"
#include "migration/byte_channel.hpp"
#include "migration/epoch_exchange.hpp"
#include "migration/replacement_policy.hpp"
#include "migration/selection_policy.hpp"
#include "migration/topology.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::island {

// A resume refused: the checkpoint was written with another configuration or by another
// build, and no --force was given. The message says which, and what to do.
class ResumeRefused : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What the summary needs of a deme beyond its stats rows (gathered at the end).
struct DemeTotals {
    std::int64_t late_migrants = 0;     // arrived after the deme had finished: discarded
    std::int64_t rejected_messages = 0; // malformed migrant messages refused
};

class IslandRun {
public:
    // Throws std::invalid_argument for settings the deme or the policies refuse.
    IslandRun(const io::Config& config, std::filesystem::path out, int rank, int ranks);

    // Rank 0 only: keeps the run file (new, or resumed) and feeds it every report.
    void keep_run_file(io::RunFile file);

    // A new run: the initial population (P evaluations), its reports, and the
    // checkpoint at tournament 0.
    void start();
    // Continues from this deme's checkpoint at `tournament` (the one the run file
    // names). Throws CheckpointError for an unreadable one, and ResumeRefused for one of
    // another configuration or build, unless `force`.
    void resume(std::int64_t tournament, bool force);

    // Tournaments until the budget is spent or a stop is asked for, then the end of
    // the run on every rank together: final records and checkpoints, the migrants
    // still in flight drained (and counted as late), the run file's status. Returns
    // whether the run is complete (on rank 0: every deme; elsewhere: this one).
    bool run();

    // Rank 0, after run(): the summary of all demes on stdout; `resume_command` is
    // printed when the run stopped early.
    void print_summary(const std::string& resume_command) const;

    // The run's budget per deme, in tournaments (for the progress line and messages).
    std::int64_t budget_tournaments() const;

    // The tournaments all demes had done at resume, summed (rank 0 only), for the
    // progress line.
    void set_resumed_tournaments_total(std::int64_t sum) { resumed_tournaments_total_ = sum; }

private:
    void report(const Report& report);
    void report_stats(std::int64_t t);
    void report_champion(std::int64_t t);
    void checkpoint(std::int64_t t);
    // Copies of `count` residents chosen by the selection policy, without their
    // arrived ancestors (those mean something only in this deme).
    std::vector<deme::Individual> departing(std::size_t count);
    void emigrate(std::int64_t t);
    void exchange_epoch(std::int64_t t);
    void immigrate(const migration::ReceivedBytes& message, std::int64_t t);
    // Async: whether this deme should stop now (a signal here, or rank 0's order).
    bool stop_now();
    void order_stop();
    // Rank 0: takes the reports that have arrived, and writes committed checkpoints.
    void serve();
    void show_progress();
    void finish();
    double wall_seconds() const;

    io::Config config_;
    std::filesystem::path out_;
    int rank_;
    int ranks_;
    bool sync_epochs_; // sync mode with neighbours: exchanges at epoch boundaries
    std::string config_text_;
    const lgp::RegisterLayout& layout_; // of run.mode: ode (§3.1) or evodyn (§3.2)
    std::unique_ptr<deme::Evaluator> evaluator_;
    std::unique_ptr<deme::DemeCore> deme_; // SteadyStateDeme or GenerationalDeme
    std::unique_ptr<migration::Topology> topology_;
    std::vector<int> destinations_;
    std::unique_ptr<migration::SelectionPolicy> selection_;
    std::unique_ptr<migration::ReplacementPolicy> replacement_;
    migration::ByteChannel migrants_;
    migration::ByteChannel reports_;
    migration::ByteChannel control_;
    std::optional<migration::EpochExchange> exchange_;
    std::optional<RunCollector> collector_;
    std::optional<Progress> progress_;

    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    double earlier_seconds_ = 0.0;
    std::int64_t last_stats_ = -1;
    std::int64_t last_checkpoint_ = -1;
    std::int64_t fired_ = 0; // sync: migration events drawn in this epoch
    std::int64_t late_ = 0;
    std::int64_t rejected_ = 0;
    bool stop_asked_ = false;   // this deme asked rank 0 for a stop
    bool stop_ordered_ = false; // rank 0 ordered the stop (or, on rank 0, sent the order)
    std::int64_t resumed_tournaments_total_ = 0;
    std::vector<DemeTotals> totals_; // rank 0, after run()
    bool complete_ = false;
};

} // namespace strider::island
