// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The per-rank loop of the island model, its migration, and the end of a run.

#include "island/island_run.hpp"

#include "app/episode_setup.hpp"
#include "io/build_info.hpp"
#include "io/checkpoint.hpp"
#include "island/deme_setup.hpp"
#include "island/stop_signal.hpp"
#include "lgp/register_layout.hpp"
#include "migration/codec.hpp"
#include "migration/drain.hpp"
#include "migration/rank_agreement.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <thread>

namespace strider::island {
namespace {

namespace fs = std::filesystem;

// One MPI tag per kind of traffic: nothing else in the process uses these.
constexpr int migrant_tag = 1;
constexpr int report_tag = 2;
constexpr int control_tag = 3;
constexpr int epoch_tag = 4;

// Whether a step from `before` to `after` tournaments reached a multiple of `every`.
bool due(std::int64_t before, std::int64_t after, std::int64_t every) {
    return after / every > before / every;
}

// Refuses a checkpoint from another configuration or build unless --force.
void check_compatible(const io::CheckpointHeader& header, std::uint64_t config_hash,
                      const fs::path& path, bool force) {
    if (force) {
        return;
    }
    if (header.config_hash != config_hash) {
        throw ResumeRefused("checkpoint " + path.string() +
                            " was written with another configuration; resume with the same "
                            "--config and --set, or pass --force");
    }
    if (header.git_hash != io::git_hash() || header.strider_version != io::strider_version()) {
        throw ResumeRefused("checkpoint " + path.string() + " was written by strider " +
                            header.strider_version + " (" + header.git_hash + "), this is " +
                            io::strider_version() + " (" + io::git_hash() +
                            "); pass --force to resume anyway");
    }
}

// D: the config's, or one deme per rank that holds demes when it names none.
int demes_of(const io::Config& config, int ranks) {
    return config.run.demes == 0 ? ranks - first_deme_rank(config) : config.run.demes;
}

io::Config with_demes(io::Config config, int ranks) {
    config.run.demes = demes_of(config, ranks);
    return config;
}

} // namespace

int first_deme_rank(const io::Config& config) {
    return config.run.collector_rank == io::CollectorRank::dedicated ? 1 : 0;
}

IslandRun::IslandRun(const io::Config& config, fs::path out, int rank, int ranks)
    : config_(with_demes(config, ranks)), out_(std::move(out)), rank_(rank), ranks_(ranks),
      placement_(config_.run.demes, ranks, first_deme_rank(config_)),
      sync_epochs_(config_.migration.mode == io::MigrationMode::sync && config_.run.demes > 1),
      config_text_(io::format_config(config_)), layout_(io::mode_layout(config_)),
      topology_(migration::make_topology(config_.migration.topology, config_.run.demes)),
      selection_(migration::make_selection_policy(config_.migration.selection)),
      replacement_(migration::make_replacement_policy(config_.migration.replacement)),
      migrants_(migrant_tag), reports_(report_tag), control_(control_tag) {
    for (const int id : placement_.demes_of(rank_)) {
        Local d;
        d.id = id;
        d.evaluator = make_evaluator(config_);
        d.core = make_deme(config_, layout_, id, *d.evaluator);
        d.destinations = topology_->destinations(id);
        demes_.push_back(std::move(d));
    }
    if (sync_epochs_) {
        exchange_.emplace(*topology_, placement_, rank_, epoch_tag);
    }
}

void IslandRun::keep_run_file(io::RunFile file) {
    collector_.emplace(std::move(file), demes(), sync_epochs_, config_.run.flush_interval_s);
}

void IslandRun::start() {
    for (Local& d : demes_) {
        d.core->initialise();
        report_champion(d, 0);
        report_stats(d);
        checkpoint(d);
        if (rank_ == 0) {
            serve();
        }
    }
}

void IslandRun::resume(const std::vector<std::int64_t>& tournaments, bool force) {
    if (tournaments.size() != static_cast<std::size_t>(demes())) {
        throw std::invalid_argument(
            "resume needs one checkpoint per deme: " + std::to_string(tournaments.size()) +
            " for " + std::to_string(demes()) + " demes");
    }
    for (Local& d : demes_) {
        const std::int64_t tournament = tournaments[static_cast<std::size_t>(d.id)];
        const fs::path path = io::checkpoint_path(out_, d.id, tournament);
        const io::Checkpoint checkpoint = io::read_checkpoint(path, layout_);
        check_compatible(checkpoint.header, io::config_hash(config_text_), path, force);
        if (checkpoint.header.tournament != tournament) {
            throw io::CheckpointError("cannot read checkpoint " + path.string() +
                                      ": it holds tournament " +
                                      std::to_string(checkpoint.header.tournament) +
                                      ", the run file names " + std::to_string(tournament));
        }
        d.core->restore(checkpoint.state);
        d.earlier_seconds = checkpoint.header.wall_seconds;
        d.last_checkpoint = tournament;
        d.last_stats = tournament; // the row at the checkpoint is in the run file (or none is due)
    }
}

void IslandRun::report(const Report& r) {
    if (rank_ == 0) {
        collector_->apply(r);
    } else {
        reports_.send(0, encode_report(r));
    }
}

void IslandRun::report_stats(Local& d) {
    report({d.id, StatsReport{d.core->stats(wall_seconds(d))}});
    d.last_stats = d.core->counters().tournaments;
}

void IslandRun::report_champion(const Local& d, std::int64_t t) {
    report({d.id, ChampionReport{{d.id, t, d.core->champion()}}});
}

// The checkpoint file first, then the report: rank 0 names it in the run file (the
// commit) only after every record before it, and only then removes the older ones.
void IslandRun::checkpoint(Local& d) {
    const std::int64_t t = d.core->counters().tournaments;
    io::Checkpoint c;
    c.header.strider_version = io::strider_version();
    c.header.git_hash = io::git_hash();
    c.header.config_hash = io::config_hash(config_text_);
    c.header.ranks = ranks_;
    c.header.tournament = t;
    c.header.wall_seconds = wall_seconds(d);
    c.state = d.core->state();
    io::write_checkpoint(io::checkpoint_path(out_, d.id, t), c);
    report({d.id, CheckpointReport{t}});
    d.last_checkpoint = t;
}

std::vector<deme::Individual> IslandRun::departing(Local& d, std::size_t count) {
    std::vector<deme::Individual> copies;
    for (const std::size_t i : selection_->select(d.core->population(), count, d.core->rng())) {
        deme::Individual copy = d.core->population()[i];
        copy.arrived_ancestors.clear();
        copies.push_back(std::move(copy));
    }
    return copies;
}

IslandRun::Local* IslandRun::local(int deme) {
    for (Local& d : demes_) {
        if (d.id == deme) {
            return &d;
        }
    }
    return nullptr;
}

void IslandRun::emigrate(Local& d) {
    const auto count = static_cast<std::size_t>(config_.migration.migrants);
    const std::string bytes =
        migration::encode(departing(d, count), d.id, d.core->counters().tournaments);
    for (const int destination : d.destinations) {
        if (Local* here = local(destination)) {
            // A neighbour on this rank: no message, no wait. One that has finished
            // counts the migrants as late, as a rank would.
            if (here->finished) {
                here->late += static_cast<std::int64_t>(count);
            } else {
                immigrate(*here, bytes, d.id);
            }
        } else {
            migrants_.send(placement_.owner(destination),
                           migration::address(d.id, destination, bytes));
        }
    }
    d.core->note_emigrants(static_cast<std::int64_t>(count * d.destinations.size()));
}

void IslandRun::exchange_epoch() {
    const auto population = static_cast<std::int64_t>(config_.evolution.population_size);
    std::map<migration::Route, std::string> outgoing;
    for (Local& d : demes_) {
        const std::int64_t count = std::min(d.fired * config_.migration.migrants, population);
        d.fired = 0;
        if (count == 0) {
            continue;
        }
        const std::string bytes = migration::encode(departing(d, static_cast<std::size_t>(count)),
                                                    d.id, d.core->counters().tournaments);
        for (const int destination : d.destinations) {
            outgoing[{d.id, destination}] = bytes;
        }
        d.core->note_emigrants(count * static_cast<std::int64_t>(d.destinations.size()));
    }
    for (const migration::AddressedBytes& arrival : exchange_->exchange(outgoing)) {
        immigrate(*local(arrival.destination), arrival.payload, arrival.source);
    }
}

void IslandRun::take_arrivals() {
    while (const auto message = migrants_.poll()) {
        arrive(*message);
    }
}

// A message from another rank: to a deme at work, placed; to one that has finished,
// counted as late; one that names no route into this rank, refused.
void IslandRun::arrive(const migration::ReceivedBytes& message) {
    Local* d = nullptr;
    migration::AddressedBytes addressed;
    try {
        addressed = migration::read_address(message.bytes, demes());
        d = local(addressed.destination);
        const std::vector<int> routes = topology_->destinations(addressed.source);
        if (d == nullptr || placement_.owner(addressed.source) != message.source ||
            std::find(routes.begin(), routes.end(), addressed.destination) == routes.end()) {
            throw migration::CodecError("a migrant message from rank " +
                                        std::to_string(message.source) + " names deme " +
                                        std::to_string(addressed.source) + " → deme " +
                                        std::to_string(addressed.destination) +
                                        ", not a route into rank " + std::to_string(rank_));
        }
    } catch (const migration::CodecError& e) {
        if (!demes_.empty()) { // counted on this rank's first deme
            ++demes_.front().rejected;
        }
        std::fprintf(stderr, "strider: rank %d: refused a message: %s\n", rank_, e.what());
        return;
    }
    if (!d->finished) {
        immigrate(*d, addressed.payload, addressed.source);
        return;
    }
    try {
        d->late += static_cast<std::int64_t>(
            migration::decode(addressed.payload, layout_,
                              static_cast<std::size_t>(config_.migration.migrants))
                .migrants.size());
    } catch (const migration::CodecError&) {
        ++d->rejected;
    }
}

void IslandRun::immigrate(Local& d, const std::string& bytes, int source) {
    const std::int64_t t = d.core->counters().tournaments;
    // Sync messages carry up to P migrants (see exchange_epoch), async ones `migrants`.
    const auto most = static_cast<std::size_t>(sync_epochs_ ? config_.evolution.population_size
                                                            : config_.migration.migrants);
    migration::Message message;
    try {
        message = migration::decode(bytes, layout_, most);
        if (message.source_deme != source) {
            throw migration::CodecError("cannot decode migrant message: it names deme " +
                                        std::to_string(message.source_deme) +
                                        " but came from deme " + std::to_string(source));
        }
    } catch (const migration::CodecError& e) {
        ++d.rejected;
        std::fprintf(stderr, "strider: deme %d: refused a message: %s\n", d.id, e.what());
        return;
    }
    const std::uint64_t champion = d.core->champion().id;
    migration::receive(*d.core, message.migrants, *replacement_);
    for (const deme::Individual& migrant : message.migrants) {
        MigrationReport r;
        r.migration.tournament = message.source_tournament;
        r.migration.arrival_tournament = t;
        r.migration.source = message.source_deme;
        r.migration.destination = d.id;
        r.migration.id = migrant.id;
        r.migration.fitness = migrant.fitness();
        report({d.id, r});
    }
    if (d.core->champion().id != champion) {
        report_champion(d, t);
    }
}

bool IslandRun::stop_now() {
    if (rank_ == 0) {
        if (stop_requested() || collector_->stop_requested()) {
            order_stop();
        }
        return stop_ordered_;
    }
    while (control_.poll()) {
        stop_ordered_ = true;
    }
    if (stop_requested() && !stop_asked_) {
        report({demes_.front().id, StopRequestReport{stop_signal()}});
        stop_asked_ = true;
    }
    return stop_ordered_ || stop_requested();
}

// Every other rank is told once; one that has finished meanwhile gets its order in drain().
void IslandRun::order_stop() {
    if (stop_ordered_) {
        return;
    }
    for (int r = 1; r < ranks_; ++r) {
        control_.send(r, std::string());
    }
    stop_ordered_ = true;
}

void IslandRun::serve() {
    while (const auto message = reports_.poll()) {
        collector_->apply(decode_report(message->bytes));
    }
    collector_->flush_commits();
}

void IslandRun::show_progress() {
    std::int64_t done = 0;
    std::int64_t evaluations = 0;
    std::int64_t simulated_steps = 0;
    std::int64_t reused_steps = 0;
    double best = 0.0;
    double mean = 0.0;
    int reported = 0;
    for (const DemeView& d : collector_->demes()) {
        if (!d.reported) {
            continue;
        }
        done += d.latest.tournament;
        evaluations += d.latest.evaluations;
        simulated_steps += d.latest.simulated_steps;
        reused_steps += d.latest.reused_steps;
        best = reported == 0 ? d.latest.best : std::max(best, d.latest.best);
        mean += d.latest.mean;
        ++reported;
    }
    if (!progress_) {
        progress_.emplace(resumed_tournaments_total_, budget_tournaments() * demes());
    }
    if (reported > 0 && progress_->due(done)) {
        std::optional<double> reused_share;
        if (config_.evolution.prefix_reuse && simulated_steps + reused_steps > 0) {
            reused_share = static_cast<double>(reused_steps) /
                           static_cast<double>(simulated_steps + reused_steps);
        }
        progress_->show(done, evaluations, best, mean / reported, reused_share);
    }
}

std::int64_t IslandRun::budget_tournaments() const {
    return deme::budget_tournaments(config_.evolution);
}

std::int64_t IslandRun::advance(Local& d) {
    const std::int64_t before = d.core->counters().tournaments;
    const bool new_champion = d.core->step().new_champion;
    if (new_champion) {
        report_champion(d, d.core->counters().tournaments);
    }
    const double p = config_.migration.probability;
    if (!d.destinations.empty() && p > 0.0 && d.core->rng().bernoulli(p)) {
        if (sync_epochs_) {
            ++d.fired;
        } else {
            emigrate(d);
        }
    }
    return before;
}

void IslandRun::records_due(Local& d, std::int64_t before) {
    const std::int64_t t = d.core->counters().tournaments;
    if (due(before, t, config_.run.stats_interval)) {
        report_stats(d);
    }
    if (due(before, t, config_.run.checkpoint_interval)) {
        checkpoint(d);
    }
}

void IslandRun::finish_deme(Local& d) {
    if (d.finished) {
        return;
    }
    const std::int64_t t = d.core->counters().tournaments;
    if (d.last_stats != t) {
        report_stats(d);
    }
    if (d.last_checkpoint != t) {
        checkpoint(d);
    }
    report({d.id, FinishedReport{t, d.core->budget_spent(), d.core->champion().arrived_ancestors}});
    d.finished = true;
}

// One step of each deme at work in turn, arrivals taken after each.
void IslandRun::run_async() {
    bool working = true;
    while (working && !stop_now()) {
        working = false;
        for (Local& d : demes_) {
            if (d.finished) {
                continue;
            }
            if (d.core->budget_spent()) { // resumed after its budget: nothing more to do
                finish_deme(d);
                continue;
            }
            const std::int64_t before = advance(d);
            take_arrivals();
            records_due(d, before);
            if (d.core->budget_spent()) {
                finish_deme(d);
            }
            working = working || !d.finished;
            if (rank_ == 0) {
                serve();
                show_progress();
            }
        }
    }
}

// Each deme to the next epoch boundary in turn, then the exchange of all of them.
void IslandRun::run_sync() {
    const std::int64_t epoch = config_.migration.sync_interval;
    bool stopping = false;
    while (!stopping) {
        bool at_boundary = false;
        for (Local& d : demes_) {
            while (!d.core->budget_spent()) {
                const std::int64_t before = advance(d);
                if (due(before, d.core->counters().tournaments, epoch) && !d.core->budget_spent()) {
                    d.boundary_from = before; // its records wait for the exchange
                    at_boundary = true;
                    break;
                }
                records_due(d, before);
                if (rank_ == 0) {
                    serve();
                    show_progress();
                }
            }
        }
        if (!at_boundary) {
            break; // every deme has spent its budget (they share one)
        }
        exchange_epoch();
        for (Local& d : demes_) {
            if (d.boundary_from) {
                records_due(d, *d.boundary_from);
                d.boundary_from.reset();
            }
        }
        if (rank_ == 0) {
            serve();
            show_progress();
        }
        // A stop asked here, or ordered by a dedicated rank 0, agreed by the deme ranks.
        while (control_.poll()) {
            stop_ordered_ = true;
        }
        stopping = migration::any_rank(stop_requested() || stop_ordered_, deme_ranks_);
    }
}

bool IslandRun::run() {
    if (sync_epochs_) {
        // The stop agreement at epoch boundaries is among the ranks with demes: a
        // dedicated rank 0 has no boundaries to meet them at.
        MPI_Comm_split(MPI_COMM_WORLD, demes_.empty() ? MPI_UNDEFINED : 0, rank_, &deme_ranks_);
        if (!demes_.empty()) {
            run_sync();
            MPI_Comm_free(&deme_ranks_);
        }
    } else {
        run_async();
    }
    finish();
    return complete_;
}

void IslandRun::finish() {
    for (Local& d : demes_) {
        finish_deme(d);
    }
    if (rank_ == 0) {
        // Rank 0 keeps the run file going until every deme is done; a stop asked for
        // meanwhile (here or by another deme) still reaches the demes at work.
        serve();
        while (!collector_->all_finished()) {
            // In sync mode a rank 0 with demes took its own signal to the boundary
            // agreement; a dedicated one orders the stop, which the demes agree on there.
            if ((!sync_epochs_ || demes_.empty()) &&
                (stop_requested() || collector_->stop_requested())) {
                order_stop();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            serve();
            show_progress();
        }
        if (progress_) {
            progress_->finish();
        }
    }
    // Migrants still in flight arrived after their destination finished: counted, not
    // placed (the deme's last records are written). Reports and stop orders: taken.
    std::array<migration::ByteChannel*, 3> channels{&migrants_, &reports_, &control_};
    migration::drain(channels, [&](std::size_t channel, migration::ReceivedBytes message) {
        if (channel == 0) {
            arrive(message);
        } else if (channel == 1) {
            collector_->apply(decode_report(message.bytes));
        }
    });
    // Every deme's late and refused counts, summed over the ranks (each deme lives on one).
    std::vector<std::int64_t> mine(static_cast<std::size_t>(2 * demes()), 0);
    for (const Local& d : demes_) {
        mine[static_cast<std::size_t>(2 * d.id)] = d.late;
        mine[static_cast<std::size_t>(2 * d.id + 1)] = d.rejected;
    }
    std::vector<std::int64_t> all(mine.size(), 0);
    if (MPI_Reduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_INT64_T, MPI_SUM, 0,
                   MPI_COMM_WORLD) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Reduce of the demes' migrant totals failed");
    }
    if (rank_ != 0) {
        complete_ = std::all_of(demes_.begin(), demes_.end(),
                                [](const Local& d) { return d.core->budget_spent(); });
        return;
    }
    io::RunFile& file = collector_->file();
    for (int k = 0; k < demes(); ++k) {
        const auto i = static_cast<std::size_t>(2 * k);
        totals_.push_back({all[i], all[i + 1]});
        file.set_migrant_totals(k, all[i], all[i + 1]);
    }
    complete_ = collector_->all_complete();
    file.set_status(complete_ ? io::RunStatus::complete : io::RunStatus::interrupted);
    collector_->flush_commits(/*force=*/true);
}

double IslandRun::elapsed_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

double IslandRun::wall_seconds(const Local& d) const {
    return d.earlier_seconds + elapsed_seconds();
}

void IslandRun::print_summary(const std::string& resume_command) const {
    // The signal rank 0 got, or the one that reached another deme first.
    const int signal = stop_signal() != 0 ? stop_signal() : collector_->stop_signal();
    const io::RunFile& run = collector_->file();
    const auto& views = collector_->demes();
    double seconds = 0.0; // the run's wall time: its slowest deme's, at its last row
    for (const DemeView& d : views) {
        seconds = std::max(seconds, d.latest.wall_seconds);
    }
    if (!complete_) {
        std::int64_t done = 0;
        for (const DemeView& d : views) {
            done += d.latest.tournament;
        }
        std::printf("strider: stopped by signal %d at %lld of %lld tournaments; the run file and "
                    "the checkpoints are written.\nresume with: %s\n",
                    signal, static_cast<long long>(done),
                    static_cast<long long>(budget_tournaments() * demes()), resume_command.c_str());
        return;
    }
    std::int64_t evaluations = 0;
    std::int64_t hits = 0;
    std::int64_t reused = 0;
    for (const DemeView& d : views) {
        evaluations += d.latest.evaluations;
        hits += d.latest.cache_hits;
        reused += d.latest.reused_episodes;
    }
    // "(781 from the cache)", and with prefix reuse "(781 from the cache, 2039 from a
    // parent's episode)": the evaluations that were not simulated.
    std::string unsimulated = std::to_string(hits - reused) + " from the cache";
    if (config_.evolution.prefix_reuse) {
        unsimulated += ", " + std::to_string(reused) + " from a parent's episode";
    }
    // "80 tournaments", or for a generational run "80 tournaments (20 generations)".
    const std::string budget =
        std::to_string(budget_tournaments()) + " tournaments" +
        (config_.evolution.replacement == deme::ReplacementScheme::generational
             ? " (" + std::to_string(config_.evolution.generations) + " generations)"
             : std::string());
    if (demes() == 1) {
        std::printf("strider: run complete: %s, %lld evaluations (%s), %.1f s\n", budget.c_str(),
                    static_cast<long long>(evaluations), unsimulated.c_str(), seconds);
    } else {
        std::printf("strider: run complete: %d demes × %s, %lld evaluations (%s), %.1f s\n",
                    demes(), budget.c_str(), static_cast<long long>(evaluations),
                    unsimulated.c_str(), seconds);
        for (int k = 0; k < demes(); ++k) {
            const deme::StatsRecord& s = views[static_cast<std::size_t>(k)].latest;
            const DemeTotals& n = totals_[static_cast<std::size_t>(k)];
            std::printf("deme %d: best %.6g, mean %.6g, %lld evaluations, migrants in %lld, out "
                        "%lld, late %lld, refused messages %lld\n",
                        k, s.best, s.mean, static_cast<long long>(s.evaluations),
                        static_cast<long long>(s.migrants_in),
                        static_cast<long long>(s.migrants_out),
                        static_cast<long long>(n.late_migrants),
                        static_cast<long long>(n.rejected_messages));
        }
    }
    const deme::Individual& best = run.champion().individual;
    const control::EpisodeResult& r = best.result;
    std::printf("champion: fitness %.6g (deme %d, id %llu, born in tournament %lld)\n",
                best.fitness(), run.champion().deme, static_cast<unsigned long long>(best.id),
                static_cast<long long>(best.birth_tournament));
    std::printf("          distance %.4f m, mean speed %.4f m/s, energy %.2f J, %lld steps, "
                "ended by %s\n",
                r.distance_m, r.mean_speed_mps, r.energy_j, static_cast<long long>(r.steps),
                std::string(sim::termination_name(r.termination)).c_str());
    std::printf("run file: %s\nreplay:   strider replay --from %s --json\n", out_.string().c_str(),
                out_.string().c_str());
}

} // namespace strider::island
