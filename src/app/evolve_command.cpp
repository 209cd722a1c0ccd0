// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// One deme in one process: initialise or resume, tournaments, statistics every S,
// run file and checkpoint every C, a clean stop on SIGINT/SIGTERM/SIGUSR1.

#include "app/evolve_command.hpp"

#include "app/build_info.hpp"
#include "app/config_options.hpp"
#include "app/progress.hpp"
#include "app/stop_signal.hpp"
#include "app/usage_error.hpp"
#include "deme/deme.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"
#include "lgp/register_layout.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

namespace {

namespace fs = std::filesystem;

struct EvolveOptions {
    ConfigOptions config;
    std::string out;
    bool resume = false;
    bool overwrite = false;
    bool force = false;
};

// Refuses a checkpoint from another configuration or build unless --force.
void check_compatible(const io::CheckpointHeader& header, std::uint64_t config_hash,
                      const fs::path& path, bool force) {
    if (force) {
        return;
    }
    if (header.config_hash != config_hash) {
        throw UsageError("checkpoint " + path.string() +
                         " was written with another configuration; resume with the same "
                         "--config and --set, or pass --force");
    }
    if (header.git_hash != git_hash() || header.strider_version != strider_version()) {
        throw UsageError("checkpoint " + path.string() + " was written by strider " +
                         header.strider_version + " (" + header.git_hash + "), this is " +
                         strider_version() + " (" + git_hash() +
                         "); pass --force to resume anyway");
    }
}

class SingleDemeRun {
public:
    SingleDemeRun(const io::Config& config, fs::path out, std::string command_line,
                  std::string resume_command)
        : config_(config), out_(std::move(out)), command_line_(std::move(command_line)),
          resume_command_(std::move(resume_command)), config_text_(io::format_config(config_)),
          evaluator_(config_.episode),
          deme_(config_.evolution, lgp::ode_layout(), 0, config_.run.seed, evaluator_) {}

    void start(bool overwrite) {
        run_file_.emplace(io::RunFile::create(out_, metadata(), 1, overwrite));
        if (overwrite) {
            std::error_code ec;
            fs::remove_all(io::checkpoint_folder(out_), ec);
        }
        deme_.initialise();
        run_file_->add_champion({0, 0, deme_.champion()});
        run_file_->append_stats(0, deme_.stats(wall_seconds()));
        save();
    }

    void resume(bool force) {
        // The checkpoint the run file commits is checked before the run file is rewritten,
        // so that a refused resume leaves it as it was.
        const std::int64_t committed = io::read_run_file(out_).checkpoints[0];
        if (committed < 0) {
            io::RunFile::resume(out_); // refuses: no checkpoint yet
        }
        const fs::path path = io::checkpoint_path(out_, 0, committed);
        const io::Checkpoint checkpoint = io::read_checkpoint(path, lgp::ode_layout());
        check_compatible(checkpoint.header, io::config_hash(config_text_), path, force);
        deme_.restore(checkpoint.state);
        earlier_seconds_ = checkpoint.header.wall_seconds;
        run_file_.emplace(io::RunFile::resume(out_));
        std::fprintf(stderr, "strider: resuming %s at tournament %lld of %lld\n",
                     out_.string().c_str(), static_cast<long long>(checkpoint.header.tournament),
                     static_cast<long long>(config_.evolution.tournaments));
    }

    // Tournaments until the budget is spent or a stop is asked for; true when complete.
    bool run() {
        const std::int64_t total = config_.evolution.tournaments;
        const std::int64_t s = config_.run.stats_interval;
        const std::int64_t c = config_.run.checkpoint_interval;
        Progress progress(deme_.counters().tournaments, total);
        while (deme_.counters().tournaments < total && !stop_requested()) {
            const deme::TournamentOutcome outcome = deme_.tournament();
            const std::int64_t t = deme_.counters().tournaments;
            if (outcome.new_champion) {
                run_file_->add_champion({0, t, deme_.champion()});
            }
            if (t % s == 0) {
                run_file_->append_stats(0, deme_.stats(wall_seconds()));
            }
            if (t % c == 0) {
                save();
            }
            if (progress.due(t)) {
                progress.show(t, deme_.counters().evaluations, deme_.champion().fitness(),
                              deme_.stats(wall_seconds()).mean);
            }
        }
        progress.finish();
        const std::int64_t t = deme_.counters().tournaments;
        const bool complete = t >= total;
        const auto& rows = run_file_->contents().stats[0];
        if (rows.empty() || rows.back().tournament != t) {
            run_file_->append_stats(0, deme_.stats(wall_seconds()));
        }
        run_file_->set_status(complete ? io::RunStatus::complete : io::RunStatus::interrupted);
        save();
        return complete;
    }

    void print_summary(bool complete) const {
        const deme::Counters& n = deme_.counters();
        const deme::Individual& best = deme_.champion();
        const control::EpisodeResult& r = best.result;
        if (!complete) {
            std::printf("strider: stopped by signal %d at tournament %lld of %lld; the run file "
                        "and a checkpoint are written.\nresume with: %s\n",
                        stop_signal(), static_cast<long long>(n.tournaments),
                        static_cast<long long>(config_.evolution.tournaments),
                        resume_command_.c_str());
            return;
        }
        std::printf("strider: run complete: %lld tournaments, %lld evaluations (%lld from the "
                    "cache), %.1f s\n",
                    static_cast<long long>(n.tournaments), static_cast<long long>(n.evaluations),
                    static_cast<long long>(n.cache_hits), wall_seconds());
        std::printf("champion: fitness %.6g (id %llu, born in tournament %lld)\n", best.fitness(),
                    static_cast<unsigned long long>(best.id),
                    static_cast<long long>(best.birth_tournament));
        std::printf("          distance %.4f m, mean speed %.4f m/s, energy %.2f J, %lld steps, "
                    "ended by %s\n",
                    r.distance_m, r.mean_speed_mps, r.energy_j, static_cast<long long>(r.steps),
                    std::string(sim::termination_name(r.termination)).c_str());
        std::printf("run file: %s\nreplay:   strider replay --from %s --json\n",
                    out_.string().c_str(), out_.string().c_str());
    }

private:
    io::RunMetadata metadata() const {
        io::RunMetadata m;
        m.strider_version = strider_version();
        m.git_hash = git_hash();
        m.created = utc_now();
        m.command_line = command_line_;
        m.config_toml = config_text_;
        m.mode = config_.run.mode;
        m.seed = config_.run.seed;
        m.ranks = 1;
        m.hosts = {host_name()};
        m.ode_version = ode_version();
        m.hdf5_version = hdf5_version();
        return m;
    }

    // The checkpoint first, then the run file that commits it, then the older checkpoints
    // go: a crash at any moment leaves a run file naming a complete checkpoint, and the
    // records beyond it, which a resume drops and makes again (no gap, no duplicate).
    void save() {
        const std::int64_t t = deme_.counters().tournaments;
        io::Checkpoint checkpoint;
        checkpoint.header.strider_version = strider_version();
        checkpoint.header.git_hash = git_hash();
        checkpoint.header.config_hash = io::config_hash(config_text_);
        checkpoint.header.ranks = 1;
        checkpoint.header.tournament = t;
        checkpoint.header.wall_seconds = wall_seconds();
        checkpoint.state = deme_.state();
        io::write_checkpoint(io::checkpoint_path(out_, 0, t), checkpoint);
        run_file_->commit_checkpoint(0, t);
        run_file_->flush();
        io::remove_checkpoints_before(out_, 0, t);
    }

    double wall_seconds() const {
        return earlier_seconds_ +
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    }

    io::Config config_;
    fs::path out_;
    std::string command_line_;
    std::string resume_command_;
    std::string config_text_;
    deme::OdeEvaluator evaluator_;
    deme::Deme deme_;
    std::optional<io::RunFile> run_file_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    double earlier_seconds_ = 0.0;
};

// The number of ranks a launcher started, from its environment (1 when started directly).
int launched_ranks() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
        if (const char* value = std::getenv(name)) {
            return std::max(1, std::atoi(value));
        }
    }
    return 1;
}

void run_evolve(const EvolveOptions& opt, const std::string& command_line) {
    // Until the island model lands, N processes would each run deme 0 into one file.
    if (const int ranks = launched_ranks(); ranks > 1) {
        throw UsageError("launched as " + std::to_string(ranks) +
                         " ranks, but this build evolves one deme in one process; start it "
                         "directly or with mpirun -np 1");
    }
    if (opt.resume && opt.overwrite) {
        throw UsageError("--resume and --overwrite exclude each other: continue the run, or "
                         "start it again");
    }
    io::Config config = opt.config.load();
    if (!opt.out.empty()) {
        config.run.output = opt.out;
    }
    // The same command with --resume instead of --overwrite, to print on a stop.
    std::string resume = "strider evolve --resume --out " + config.run.output;
    if (!opt.config.file.empty()) {
        resume += " --config " + opt.config.file;
    }
    for (const std::string& set : opt.config.sets) {
        resume += " --set " + set;
    }
    install_stop_handlers();
    SingleDemeRun run(config, config.run.output, command_line, resume);
    if (opt.resume) {
        run.resume(opt.force);
    } else {
        run.start(opt.overwrite);
    }
    run.print_summary(run.run());
}

} // namespace

void add_evolve_command(CLI::App& app, const std::string& command_line) {
    auto opt = std::make_shared<EvolveOptions>();
    CLI::App* sub = app.add_subcommand(
        "evolve",
        "Evolve gait controllers with the paper's steady-state EA (§3.1.4): a population of P "
        "random programs (expected length ⟨L_i⟩) is evaluated, then each tournament takes 4 "
        "individuals at random, the best two breed (two-point crossover with p_c, mutation "
        "with r_mut) and their two offspring replace the worst two. Statistics every S "
        "tournaments, the champions and the run's metadata go into an HDF5 run file; a "
        "checkpoint every C tournaments lets --resume continue after a kill. SIGINT, SIGTERM "
        "and SIGUSR1 stop cleanly (run file and checkpoint written, exit 0).");
    add_config_options(*sub, opt->config);
    sub->add_option("--out", opt->out, "the HDF5 run file (default: run.output of the config)")
        ->type_name("run.h5");
    sub->add_flag("--resume", opt->resume,
                  "continue the run in --out from its last checkpoint, appending to its run file");
    sub->add_flag("--overwrite", opt->overwrite,
                  "replace an existing run file (and its checkpoints)");
    sub->add_flag("--force", opt->force,
                  "with --resume: accept a checkpoint from another configuration or build");
    sub->callback([opt, command_line] { run_evolve(*opt, command_line); });
}

} // namespace strider::app
