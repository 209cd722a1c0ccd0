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

} // namespace

IslandRun::IslandRun(const io::Config& config, fs::path out, int rank, int ranks)
    : config_(config), out_(std::move(out)), rank_(rank), ranks_(ranks),
      sync_epochs_(config.migration.mode == io::MigrationMode::sync && ranks > 1),
      config_text_(io::format_config(config_)), layout_(io::mode_layout(config_)),
      evaluator_(make_evaluator(config_)), deme_(make_deme(config_, layout_, rank, *evaluator_)),
      topology_(migration::make_topology(config_.migration.topology, ranks)),
      destinations_(topology_->destinations(rank)),
      selection_(migration::make_selection_policy(config_.migration.selection)),
      replacement_(migration::make_replacement_policy(config_.migration.replacement)),
      migrants_(migrant_tag), reports_(report_tag), control_(control_tag) {
    if (sync_epochs_) {
        exchange_.emplace(*topology_, rank_, epoch_tag);
    }
}

void IslandRun::keep_run_file(io::RunFile file) {
    collector_.emplace(std::move(file), ranks_, sync_epochs_);
}

void IslandRun::start() {
    deme_->initialise();
    report_champion(0);
    report_stats(0);
    checkpoint(0);
    if (rank_ == 0) {
        serve();
    }
}

void IslandRun::resume(std::int64_t tournament, bool force) {
    const fs::path path = io::checkpoint_path(out_, rank_, tournament);
    const io::Checkpoint checkpoint = io::read_checkpoint(path, layout_);
    check_compatible(checkpoint.header, io::config_hash(config_text_), path, force);
    if (checkpoint.header.tournament != tournament) {
        throw io::CheckpointError("cannot read checkpoint " + path.string() +
                                  ": it holds tournament " +
                                  std::to_string(checkpoint.header.tournament) +
                                  ", the run file names " + std::to_string(tournament));
    }
    deme_->restore(checkpoint.state);
    earlier_seconds_ = checkpoint.header.wall_seconds;
    last_checkpoint_ = tournament;
    last_stats_ = tournament; // the row at the checkpoint is in the run file (or none is due)
}

void IslandRun::report(const Report& r) {
    if (rank_ == 0) {
        collector_->apply(r);
    } else {
        reports_.send(0, encode_report(r));
    }
}

void IslandRun::report_stats(std::int64_t t) {
    report({rank_, StatsReport{deme_->stats(wall_seconds())}});
    last_stats_ = t;
}

void IslandRun::report_champion(std::int64_t t) {
    report({rank_, ChampionReport{{rank_, t, deme_->champion()}}});
}

// The checkpoint file first, then the report: rank 0 names it in the run file (the
// commit) only after every record before it, and only then removes the older ones.
void IslandRun::checkpoint(std::int64_t t) {
    io::Checkpoint c;
    c.header.strider_version = io::strider_version();
    c.header.git_hash = io::git_hash();
    c.header.config_hash = io::config_hash(config_text_);
    c.header.ranks = ranks_;
    c.header.tournament = t;
    c.header.wall_seconds = wall_seconds();
    c.state = deme_->state();
    io::write_checkpoint(io::checkpoint_path(out_, rank_, t), c);
    report({rank_, CheckpointReport{t}});
    last_checkpoint_ = t;
}

std::vector<deme::Individual> IslandRun::departing(std::size_t count) {
    std::vector<deme::Individual> copies;
    for (const std::size_t i : selection_->select(deme_->population(), count, deme_->rng())) {
        deme::Individual copy = deme_->population()[i];
        copy.arrived_ancestors.clear();
        copies.push_back(std::move(copy));
    }
    return copies;
}

void IslandRun::emigrate(std::int64_t t) {
    const auto count = static_cast<std::size_t>(config_.migration.migrants);
    const std::string bytes = migration::encode(departing(count), rank_, t);
    for (const int destination : destinations_) {
        migrants_.send(destination, bytes);
    }
    deme_->note_emigrants(static_cast<std::int64_t>(count * destinations_.size()));
}

void IslandRun::exchange_epoch(std::int64_t t) {
    const auto population = static_cast<std::int64_t>(config_.evolution.population_size);
    const std::int64_t count = std::min(fired_ * config_.migration.migrants, population);
    fired_ = 0;
    std::map<int, std::string> outgoing;
    if (count > 0) {
        const std::string bytes =
            migration::encode(departing(static_cast<std::size_t>(count)), rank_, t);
        for (const int destination : destinations_) {
            outgoing[destination] = bytes;
        }
        deme_->note_emigrants(count * static_cast<std::int64_t>(destinations_.size()));
    }
    for (const migration::ReceivedBytes& arrival : exchange_->exchange(outgoing)) {
        immigrate(arrival, t);
    }
}

void IslandRun::immigrate(const migration::ReceivedBytes& bytes, std::int64_t t) {
    // Sync messages carry up to P migrants (see exchange_epoch), async ones `migrants`.
    const auto most = static_cast<std::size_t>(sync_epochs_ ? config_.evolution.population_size
                                                            : config_.migration.migrants);
    migration::Message message;
    try {
        message = migration::decode(bytes.bytes, layout_, most);
        if (message.source_deme != bytes.source) {
            throw migration::CodecError("cannot decode migrant message: it names deme " +
                                        std::to_string(message.source_deme) +
                                        " but came from rank " + std::to_string(bytes.source));
        }
    } catch (const migration::CodecError& e) {
        ++rejected_;
        std::fprintf(stderr, "strider: deme %d: refused a message: %s\n", rank_, e.what());
        return;
    }
    const std::uint64_t champion = deme_->champion().id;
    migration::receive(*deme_, message.migrants, *replacement_);
    for (const deme::Individual& migrant : message.migrants) {
        MigrationReport r;
        r.migration.tournament = message.source_tournament;
        r.migration.arrival_tournament = t;
        r.migration.source = message.source_deme;
        r.migration.destination = rank_;
        r.migration.id = migrant.id;
        r.migration.fitness = migrant.fitness();
        report({rank_, r});
    }
    if (deme_->champion().id != champion) {
        report_champion(t);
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
        report({rank_, StopRequestReport{stop_signal()}});
        stop_asked_ = true;
    }
    return stop_ordered_ || stop_requested();
}

// Every other deme is told once; one that has finished meanwhile gets its order in drain().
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
        progress_.emplace(resumed_tournaments_total_, budget_tournaments() * ranks_);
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
    return deme_->budget_tournaments();
}

bool IslandRun::run() {
    const std::int64_t s = config_.run.stats_interval;
    const std::int64_t c = config_.run.checkpoint_interval;
    const std::int64_t epoch = config_.migration.sync_interval;
    const double p = config_.migration.probability;
    const bool migrating = !destinations_.empty() && p > 0.0;
    // Whether a step from `before` to `after` tournaments reached a multiple of `every`.
    const auto due = [](std::int64_t before, std::int64_t after, std::int64_t every) {
        return after / every > before / every;
    };
    bool stopping = false;
    while (!deme_->budget_spent() && !stopping) {
        if (!sync_epochs_ && stop_now()) {
            break;
        }
        const std::int64_t before = deme_->counters().tournaments;
        const bool new_champion = deme_->step().new_champion;
        const std::int64_t t = deme_->counters().tournaments;
        if (new_champion) {
            report_champion(t);
        }
        if (migrating && deme_->rng().bernoulli(p)) {
            if (sync_epochs_) {
                ++fired_;
            } else {
                emigrate(t);
            }
        }
        if (sync_epochs_ && due(before, t, epoch) && !deme_->budget_spent()) {
            exchange_epoch(t);
            stopping = migration::any_rank(stop_requested());
        } else if (!sync_epochs_) {
            while (const auto arrival = migrants_.poll()) {
                immigrate(*arrival, t);
            }
        }
        if (due(before, t, s)) {
            report_stats(t);
        }
        if (due(before, t, c)) {
            checkpoint(t);
        }
        if (rank_ == 0) {
            serve();
            show_progress();
        }
    }
    finish();
    return complete_;
}

void IslandRun::finish() {
    const std::int64_t t = deme_->counters().tournaments;
    const bool complete = deme_->budget_spent();
    if (last_stats_ != t) {
        report_stats(t);
    }
    if (last_checkpoint_ != t) {
        checkpoint(t);
    }
    report({rank_, FinishedReport{t, complete, deme_->champion().arrived_ancestors}});
    if (rank_ == 0) {
        // Rank 0 keeps the run file going until every deme is done; a stop asked for
        // meanwhile (here or by another deme) still reaches the demes at work.
        serve();
        while (!collector_->all_finished()) {
            if (!sync_epochs_ && (stop_requested() || collector_->stop_requested())) {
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
            try {
                late_ += static_cast<std::int64_t>(
                    migration::decode(message.bytes, layout_,
                                      static_cast<std::size_t>(config_.migration.migrants))
                        .migrants.size());
            } catch (const migration::CodecError&) {
                ++rejected_;
            }
        } else if (channel == 1) {
            collector_->apply(decode_report(message.bytes));
        }
    });
    const std::array<std::int64_t, 2> mine{late_, rejected_};
    std::vector<std::int64_t> all(static_cast<std::size_t>(2 * ranks_));
    if (MPI_Gather(mine.data(), 2, MPI_INT64_T, all.data(), 2, MPI_INT64_T, 0, MPI_COMM_WORLD) !=
        MPI_SUCCESS) {
        throw std::runtime_error("MPI_Gather of the demes' migrant totals failed");
    }
    if (rank_ != 0) {
        complete_ = complete;
        return;
    }
    io::RunFile& file = collector_->file();
    for (int k = 0; k < ranks_; ++k) {
        const auto i = static_cast<std::size_t>(2 * k);
        totals_.push_back({all[i], all[i + 1]});
        file.set_migrant_totals(k, all[i], all[i + 1]);
    }
    complete_ = collector_->all_complete();
    file.set_status(complete_ ? io::RunStatus::complete : io::RunStatus::interrupted);
    file.flush();
    collector_->flush_commits();
}

double IslandRun::wall_seconds() const {
    return earlier_seconds_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void IslandRun::print_summary(const std::string& resume_command) const {
    // The signal rank 0 got, or the one that reached another deme first.
    const int signal = stop_signal() != 0 ? stop_signal() : collector_->stop_signal();
    const io::RunContents& run = collector_->file().contents();
    const auto& demes = collector_->demes();
    if (!complete_) {
        std::int64_t done = 0;
        for (const DemeView& d : demes) {
            done += d.latest.tournament;
        }
        std::printf("strider: stopped by signal %d at %lld of %lld tournaments; the run file and "
                    "the checkpoints are written.\nresume with: %s\n",
                    signal, static_cast<long long>(done),
                    static_cast<long long>(budget_tournaments() * ranks_), resume_command.c_str());
        return;
    }
    std::int64_t evaluations = 0;
    std::int64_t hits = 0;
    std::int64_t reused = 0;
    for (const DemeView& d : demes) {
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
    if (ranks_ == 1) {
        std::printf("strider: run complete: %s, %lld evaluations (%s), %.1f s\n", budget.c_str(),
                    static_cast<long long>(evaluations), unsimulated.c_str(), wall_seconds());
    } else {
        std::printf("strider: run complete: %d demes × %s, %lld evaluations (%s), %.1f s\n", ranks_,
                    budget.c_str(), static_cast<long long>(evaluations), unsimulated.c_str(),
                    wall_seconds());
        for (int k = 0; k < ranks_; ++k) {
            const deme::StatsRecord& s = demes[static_cast<std::size_t>(k)].latest;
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
    const deme::Individual& best = run.champion.individual;
    const control::EpisodeResult& r = best.result;
    std::printf("champion: fitness %.6g (deme %d, id %llu, born in tournament %lld)\n",
                best.fitness(), run.champion.deme, static_cast<unsigned long long>(best.id),
                static_cast<long long>(best.birth_tournament));
    std::printf("          distance %.4f m, mean speed %.4f m/s, energy %.2f J, %lld steps, "
                "ended by %s\n",
                r.distance_m, r.mean_speed_mps, r.energy_j, static_cast<long long>(r.steps),
                std::string(sim::termination_name(r.termination)).c_str());
    std::printf("run file: %s\nreplay:   strider replay --from %s --json\n", out_.string().c_str(),
                out_.string().c_str());
}

} // namespace strider::island
