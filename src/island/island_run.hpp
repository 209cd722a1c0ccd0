// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One rank of an island-model run (§2.3): the demes dealt to it (run.demes = D demes,
// deme d on rank d mod R: migration/deme_placement.hpp), each evaluated in its own ODE
// worlds with its own random stream Rng(seed, d); migration between neighbouring demes,
// through MPI or, between two demes of one rank, directly; the reports to rank 0,
// which also keeps the run file (RunCollector); checkpoints, one file per deme; and the
// end of the run, where every rank meets. A deme's work depends on its index alone, so
// the ranks only decide where it runs.
//
// A step of a deme's EA is a tournament (steady state, §3.1.4) or a generation
// (evolution.replacement_scheme = "generational", §3.2.4). Records and checkpoints
// are keyed by tournaments done; S, C and the sync epoch count tournaments too, and a
// record falls due at the step that reaches or crosses a multiple of its interval.
// A rank steps its demes in turn: one step each (async), or each to the next epoch
// boundary (sync).
//
// Migration, once per step, with probability p_mig:
// - async: `migrants` individuals chosen by the selection policy leave at once
//   (MPI_Isend); arrivals are polled between steps and placed by the replacement
//   policy. No rank ever waits for another while it has work.
// - sync: the steps whose draw fires are counted; at each epoch boundary (every
//   migration.sync_interval tournaments) a deme sends n × migrants individuals (n the
//   count, at most P) to each neighbour in one message, and takes one message from
//   each. Arrivals depend only on tournament counts, so one seed and D demes give one
//   run on any number of ranks, and a stop (agreed at a boundary) leaves one
//   consistent global checkpoint.

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"
#include "island/island_report.hpp"
#include "island/progress.hpp"
#include "island/run_collector.hpp"
#include "migration/byte_channel.hpp"
#include "migration/deme_placement.hpp"
#include "migration/epoch_exchange.hpp"
#include "migration/replacement_policy.hpp"
#include "migration/selection_policy.hpp"
#include "migration/topology.hpp"

#include <mpi.h>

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

// The first rank that holds demes: 1 with a dedicated collector
// (run.collector_rank = "dedicated": rank 0 only keeps the run file), else 0.
int first_deme_rank(const io::Config& config);

class IslandRun {
public:
    // `config.run.demes` is D (0: one deme per rank that holds demes). Throws
    // std::invalid_argument for settings the demes or the policies refuse, and for
    // fewer demes than ranks to hold them.
    IslandRun(const io::Config& config, std::filesystem::path out, int rank, int ranks);

    // Rank 0 only: keeps the run file (new, or resumed) and feeds it every report.
    void keep_run_file(io::RunFile file);

    // A new run: each deme's initial population (P evaluations), its reports, and its
    // checkpoint at tournament 0.
    void start();
    // Continues every deme of this rank from its checkpoint: deme d's at
    // `tournaments[d]` (the ones the run file names, one per deme of the run). Throws
    // CheckpointError for an unreadable one, and ResumeRefused for one of another
    // configuration or build, unless `force`.
    void resume(const std::vector<std::int64_t>& tournaments, bool force);

    // Steps until the budget is spent or a stop is asked for, then the end of the run
    // on every rank together: final records and checkpoints, the migrants still in
    // flight drained (and counted as late), the run file's status. Returns whether the
    // run is complete (on rank 0: every deme; elsewhere: this rank's).
    bool run();

    // Rank 0, after run(): the summary of all demes on stdout; `resume_command` is
    // printed when the run stopped early.
    void print_summary(const std::string& resume_command) const;

    // The run's budget per deme, in tournaments (for the progress line and messages).
    std::int64_t budget_tournaments() const;
    // D, the run's demes.
    int demes() const { return placement_.demes(); }

    // The tournaments all demes had done at resume, summed (rank 0 only), for the
    // progress line.
    void set_resumed_tournaments_total(std::int64_t sum) { resumed_tournaments_total_ = sum; }

private:
    // One deme of this rank, with what the driver keeps of it between steps.
    struct Local {
        int id = 0;                                 // the deme's index, 0 … D−1
        std::unique_ptr<deme::Evaluator> evaluator; // its own episodes (and cache)
        std::unique_ptr<deme::DemeCore> core;       // SteadyStateDeme or GenerationalDeme
        std::vector<int> destinations;              // its neighbours in the topology
        double earlier_seconds = 0.0;               // wall time before this launch
        std::int64_t last_stats = -1;
        std::int64_t last_checkpoint = -1;
        std::int64_t fired = 0; // sync: migration events drawn in this epoch
        // sync: the tournaments before the step that reached the epoch boundary
        std::optional<std::int64_t> boundary_from;
        std::int64_t late = 0;
        std::int64_t rejected = 0;
        bool finished = false; // its final records and checkpoint are reported
    };

    void report(const Report& report);
    void report_stats(Local& d);
    void report_champion(const Local& d, std::int64_t t);
    void checkpoint(Local& d);
    // One step of deme d: its champion report and its migration draw. Returns the
    // tournaments done before the step.
    std::int64_t advance(Local& d);
    // The records and checkpoints that fell due with the step from `before`.
    void records_due(Local& d, std::int64_t before);
    // The deme's last records, once its budget is spent or the run stops.
    void finish_deme(Local& d);
    // Copies of `count` residents chosen by the selection policy, without their
    // arrived ancestors (those mean something only in their deme).
    std::vector<deme::Individual> departing(Local& d, std::size_t count);
    void emigrate(Local& d);
    void exchange_epoch();
    // Async: every message that has arrived from another rank, placed or counted.
    void take_arrivals();
    void arrive(const migration::ReceivedBytes& message);
    void immigrate(Local& d, const std::string& bytes, int source);
    Local* local(int deme);
    void run_async();
    void run_sync();
    // Async: whether this rank should stop now (a signal here, or rank 0's order).
    bool stop_now();
    void order_stop();
    // Rank 0: takes the reports that have arrived, and writes committed checkpoints.
    void serve();
    void show_progress();
    void finish();
    double wall_seconds(const Local& d) const;
    double elapsed_seconds() const;

    io::Config config_;
    std::filesystem::path out_;
    int rank_;
    int ranks_;
    migration::DemePlacement placement_;
    bool sync_epochs_; // sync mode with neighbours: exchanges at epoch boundaries
    std::string config_text_;
    const lgp::RegisterLayout& layout_; // of run.mode: ode (§3.1) or evodyn (§3.2)
    std::unique_ptr<migration::Topology> topology_;
    std::unique_ptr<migration::SelectionPolicy> selection_;
    std::unique_ptr<migration::ReplacementPolicy> replacement_;
    std::vector<Local> demes_; // this rank's, ascending
    migration::ByteChannel migrants_;
    migration::ByteChannel reports_;
    migration::ByteChannel control_;
    std::optional<migration::EpochExchange> exchange_;
    std::optional<RunCollector> collector_;
    std::optional<Progress> progress_;
    MPI_Comm deme_ranks_ = MPI_COMM_NULL; // sync: the ranks that hold demes, during run()

    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    bool stop_asked_ = false;   // this rank asked rank 0 for a stop
    bool stop_ordered_ = false; // rank 0 ordered the stop (or, on rank 0, sent the order)
    std::int64_t resumed_tournaments_total_ = 0;
    std::vector<DemeTotals> totals_; // rank 0, after run()
    bool complete_ = false;
};

} // namespace strider::island
