// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider evolve` on N ranks (one, when started directly): the run's set-up, where
// every rank agrees before going on, then the island model (island/island_run.hpp).

#include "app/evolve_command.hpp"

#include "app/config_options.hpp"
#include "app/episode_setup.hpp"
#include "app/usage_error.hpp"
#include "io/build_info.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"
#include "io/run_lock.hpp"
#include "island/island_run.hpp"
#include "island/stop_signal.hpp"
#include "migration/mpi_session.hpp"
#include "migration/rank_agreement.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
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

// Runs `step` on every rank; when it throws on some, the lowest such rank rethrows its
// error (main prints it) and every other rank leaves with PeerFailed (exit 2, silent).
template <class Step>
void on_every_rank(int rank, Step&& step) {
    std::exception_ptr error;
    try {
        step();
    } catch (...) {
        error = std::current_exception();
    }
    const int first = migration::first_failed_rank(error != nullptr);
    if (first < 0) {
        return;
    }
    if (first == rank) {
        std::rethrow_exception(error);
    }
    throw PeerFailed();
}

// Every rank's host name, on rank 0 (empty elsewhere).
std::vector<std::string> gather_hosts(int rank, int ranks) {
    std::array<char, 256> mine{};
    const std::string name = io::host_name();
    std::copy_n(name.begin(), std::min(name.size(), mine.size() - 1), mine.begin());
    std::vector<char> all(rank == 0 ? mine.size() * static_cast<std::size_t>(ranks) : 0);
    if (MPI_Gather(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, all.data(),
                   static_cast<int>(mine.size()), MPI_CHAR, 0, MPI_COMM_WORLD) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Gather of the ranks' host names failed");
    }
    std::vector<std::string> hosts;
    for (std::size_t k = 0; rank == 0 && k < static_cast<std::size_t>(ranks); ++k) {
        hosts.emplace_back(all.data() + k * mine.size());
    }
    return hosts;
}

std::string mpi_library_version() {
    std::array<char, MPI_MAX_LIBRARY_VERSION_STRING> text{};
    int length = 0;
    if (MPI_Get_library_version(text.data(), &length) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Get_library_version failed");
    }
    std::string version(text.data(), static_cast<std::size_t>(std::max(length, 0)));
    return version.substr(0, version.find_first_of(",\n")); // "Open MPI v4.1.4"
}

io::RunMetadata metadata(const io::Config& config, const std::string& command_line, int ranks,
                         std::vector<std::string> hosts) {
    io::RunMetadata m;
    m.strider_version = io::strider_version();
    m.git_hash = io::git_hash();
    m.created = io::utc_now();
    m.command_line = command_line;
    m.config_toml = io::format_config(config);
    m.mode = io::run_mode_name(config.run.mode);
    m.layout = io::mode_layout(config).name;
    m.seed = config.run.seed;
    m.ranks = ranks;
    m.hosts = std::move(hosts);
    m.ode_version = io::ode_version();
    m.hdf5_version = io::hdf5_version();
    m.mpi_version = mpi_library_version();
    return m;
}

// The same command with --resume instead of --overwrite, to print on a stop.
std::string resume_command(const EvolveOptions& opt, const std::string& out, int ranks) {
    std::string resume = ranks > 1 ? "mpirun -np " + std::to_string(ranks) + " " : "";
    resume += "strider evolve --resume --out " + out;
    if (!opt.config.file.empty()) {
        resume += " --config " + opt.config.file;
    }
    for (const std::string& set : opt.config.sets) {
        resume += " --set " + set;
    }
    return resume;
}

// Rank 0, for --resume: D, the number of demes of the run in `out`, checked against
// the run.demes asked for (0: whatever the run has).
int demes_to_resume(const fs::path& out, int asked) {
    if (!fs::exists(out)) {
        throw UsageError("no run to resume: " + out.string() +
                         " does not exist; start it without --resume");
    }
    const int demes = static_cast<int>(io::read_run_file(out).checkpoints.size());
    if (asked != 0 && asked != demes) {
        throw UsageError("cannot resume " + out.string() +
                         " with run.demes = " + std::to_string(asked) + ": it is a run of " +
                         std::to_string(demes) + " demes (leave run.demes out, or set it to " +
                         std::to_string(demes) + ")");
    }
    return demes;
}

// Every rank: the run's D (run.demes resolved: the run file's on --resume, else the
// config's, else one deme per rank that holds demes), which must leave each of those
// ranks a deme.
void resolve_demes(io::Config& config, const EvolveOptions& opt, const fs::path& out, int rank,
                   int ranks) {
    const int first = island::first_deme_rank(config);
    on_every_rank(rank, [&] {
        if (first >= ranks) {
            throw UsageError("run.collector_rank = \"dedicated\" needs at least 2 ranks (rank 0 "
                             "keeps the run file, the others evolve the demes): launch with "
                             "mpirun -np N, N ≥ 2, or leave it \"shared\"");
        }
    });
    int demes = config.run.demes;
    on_every_rank(rank, [&] {
        if (rank == 0 && opt.resume) {
            demes = demes_to_resume(out, config.run.demes);
        }
    });
    if (MPI_Bcast(&demes, 1, MPI_INT, 0, MPI_COMM_WORLD) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Bcast of the run's number of demes failed");
    }
    config.run.demes = demes == 0 ? ranks - first : demes;
    on_every_rank(rank, [&] {
        if (config.run.demes < ranks - first) {
            const int most = config.run.demes + first;
            const std::string d = std::to_string(config.run.demes);
            throw UsageError(
                (opt.resume ? "cannot resume " + out.string() + ": it is a run of "
                            : "run.demes = ") +
                d + (opt.resume ? " demes" : "") + ", launched now as " + std::to_string(ranks) +
                " ranks" + (first > 0 ? " with a dedicated collector" : "") +
                ": every rank needs a deme; launch at most " + std::to_string(most) +
                (most == 1 ? " rank" : " ranks") + " (mpirun -np " + std::to_string(most) + ")");
        }
    });
}

// Rank 0: the run file's committed checkpoints, one per deme, checked against this launch.
std::vector<std::int64_t> resumable_checkpoints(const fs::path& out, int demes, bool sync) {
    const io::RunContents run = io::read_run_file(out);
    if (static_cast<int>(run.checkpoints.size()) != demes) {
        throw UsageError("cannot resume " + out.string() + ": it changed while starting (" +
                         std::to_string(run.checkpoints.size()) + " demes, not " +
                         std::to_string(demes) + ")");
    }
    for (int k = 0; k < demes; ++k) {
        if (run.checkpoints[static_cast<std::size_t>(k)] < 0) {
            throw UsageError("cannot resume " + out.string() + ": deme " + std::to_string(k) +
                             " has no checkpoint yet; start again with --overwrite");
        }
    }
    if (sync && std::adjacent_find(run.checkpoints.begin(), run.checkpoints.end(),
                                   std::not_equal_to<>()) != run.checkpoints.end()) {
        throw UsageError("cannot resume " + out.string() +
                         " in sync mode: its demes' checkpoints are at different tournaments");
    }
    return run.checkpoints;
}

// A fault after the start is this rank's alone: say it, and take the job down.
template <class Step>
void or_abort(int rank, int ranks, Step&& step) {
    try {
        step();
    } catch (const std::exception& e) {
        if (ranks == 1) {
            throw;
        }
        std::fprintf(stderr, "strider: rank %d: %s\n", rank, e.what());
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, 2); // takes every rank down: nothing to check after it
    }
}

// A new run: rank 0 creates the run file and clears old checkpoints, then every deme
// starts (initial population, first records, checkpoint 0).
void start_run(island::IslandRun& this_island, const EvolveOptions& opt, const io::Config& config,
               const std::string& command_line, const fs::path& out, int rank, int ranks) {
    const std::vector<std::string> hosts = gather_hosts(rank, ranks);
    on_every_rank(rank, [&] {
        if (rank == 0) {
            io::RunFile file = io::RunFile::create(
                out, metadata(config, command_line, ranks, hosts), config.run.demes, opt.overwrite,
                config.evolution.support_schedule);
            std::error_code ec;
            fs::remove_all(io::checkpoint_folder(out), ec);
            this_island.keep_run_file(std::move(file));
        }
    });
    or_abort(rank, ranks, [&] { this_island.start(); });
}

// A run continued: rank 0 finds the checkpoints every deme can resume from, each deme
// restores its own, and only then is the run file rewritten for the resume.
void resume_run(island::IslandRun& this_island, const EvolveOptions& opt, const io::Config& config,
                const fs::path& out, int rank) {
    const bool sync = config.migration.mode == io::MigrationMode::sync;
    const int demes = config.run.demes;
    std::vector<std::int64_t> checkpoints(static_cast<std::size_t>(demes));
    on_every_rank(rank, [&] {
        if (rank == 0) {
            checkpoints = resumable_checkpoints(out, demes, sync);
        }
    });
    if (MPI_Bcast(checkpoints.data(), demes, MPI_INT64_T, 0, MPI_COMM_WORLD) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Bcast of the resumable checkpoints failed");
    }
    on_every_rank(rank, [&] { this_island.resume(checkpoints, opt.force); });
    on_every_rank(rank, [&] {
        if (rank == 0) {
            this_island.keep_run_file(io::RunFile::resume(out, config.evolution.support_schedule));
            std::int64_t sum = 0;
            std::string at;
            for (const std::int64_t t : checkpoints) {
                sum += t;
                at += (at.empty() ? "" : ", ") + std::to_string(t);
            }
            this_island.set_resumed_tournaments_total(sum);
            std::fprintf(stderr, "strider: resuming %s at tournament%s %s of %lld\n",
                         out.string().c_str(), demes > 1 ? "s" : "", at.c_str(),
                         static_cast<long long>(this_island.budget_tournaments()));
        }
    });
}

void run_evolve(const EvolveOptions& opt, const std::string& command_line) {
    int argc = 0;
    char** argv = nullptr;
    migration::MpiSession mpi(argc, argv);
    const int rank = mpi.rank();
    const int ranks = mpi.size();
    island::install_stop_handlers();

    io::Config config;
    on_every_rank(rank, [&] {
        if (opt.resume && opt.overwrite) {
            throw UsageError("--resume and --overwrite exclude each other: continue the run, "
                             "or start it again");
        }
        config = opt.config.load();
        if (!opt.out.empty()) {
            config.run.output = opt.out;
        }
    });
    const fs::path out = config.run.output;
    resolve_demes(config, opt, out, rank, ranks);
    std::unique_ptr<island::IslandRun> this_island;
    on_every_rank(
        rank, [&] { this_island = std::make_unique<island::IslandRun>(config, out, rank, ranks); });

    // Rank 0 writes the run file: it holds the run's lock until it exits.
    std::optional<io::RunLock> lock;
    on_every_rank(rank, [&] {
        if (rank == 0) {
            lock = io::RunLock::acquire(out);
        }
    });
    if (opt.resume) {
        resume_run(*this_island, opt, config, out, rank);
    } else {
        start_run(*this_island, opt, config, command_line, out, rank, ranks);
    }
    or_abort(rank, ranks, [&] { this_island->run(); });
    if (rank == 0) {
        this_island->print_summary(resume_command(opt, out.string(), ranks));
    }
}

} // namespace

void add_evolve_command(CLI::App& app, const std::string& command_line) {
    auto opt = std::make_shared<EvolveOptions>();
    CLI::App* sub = app.add_subcommand(
        "evolve",
        "Evolve gait controllers with the paper's steady-state EA (§3.1.4) as an island "
        "model: started as N MPI ranks (mpirun -np N strider evolve ...; directly: one rank), "
        "it evolves D demes (run.demes, default N) dealt to the ranks, deme d on rank d mod N, "
        "each in its own ODE worlds with its own random stream (run.seed, d). "
        "Each deme starts from P random programs (expected length ⟨L_i⟩); each tournament "
        "takes 4 individuals at random, the best two breed (two-point crossover with p_c, "
        "mutation with r_mut) and their two offspring replace the worst two. With probability "
        "migration.probability per tournament, copies of migration.migrants individuals go "
        "to the next deme on the ring (migration.mode: async sends at once; sync exchanges "
        "every migration.sync_interval tournaments, so that a seed gives one run). Rank 0 "
        "writes every deme's statistics (every S tournaments), champions and migrations into "
        "one HDF5 run file; checkpoints every C tournaments let --resume (on any N up to D) "
        "continue after a kill. SIGINT, SIGTERM and SIGUSR1 (mpirun forwards SIGUSR1; Slurm: "
        "--signal) stop every deme cleanly: run file and checkpoints written, exit 0.");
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
