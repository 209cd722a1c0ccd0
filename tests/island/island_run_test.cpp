// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The island model as a unit, on real MPI ranks (mpirun -np 2): two demes spend their
// budget, migrate, and rank 0's run file holds every row; in sync mode the same seed
// gives the same run, hash for hash.

#include "island/island_run.hpp"

#include "hash/fnv1a.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace strider::island {
namespace {

namespace fs = std::filesystem;

int rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

int ranks() {
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}

// A folder every rank names alike (checkpoints are written beside the run file by each
// rank), emptied by rank 0 before the others go on.
fs::path shared_folder(const std::string& name) {
    const fs::path folder = fs::current_path() / "island_run_test" / name;
    if (rank() == 0) {
        fs::remove_all(folder);
        fs::create_directories(folder);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    return folder;
}

io::Config tiny_config(const std::string& mode) {
    return io::load_config(
        std::nullopt, {"population.size=8", "population.initial_length=32", "run.tournaments=60",
                       "run.stats_interval=20", "run.checkpoint_interval=20",
                       "termination.duration_s=1.0", "migration.mode=" + mode,
                       "migration.sync_interval=20", "migration.probability=0.5", "run.seed=5"});
}

// One whole run, every rank; rank 0 returns its run file read back.
io::RunContents run_islands(const io::Config& config, const fs::path& out) {
    IslandRun island(config, out, rank(), ranks());
    if (rank() == 0) {
        io::RunMetadata m;
        m.config_toml = io::format_config(config);
        m.layout = io::mode_layout(config).name;
        m.seed = config.run.seed;
        m.ranks = ranks();
        island.keep_run_file(
            io::RunFile::create(out, m, island.demes(), false, config.evolution.support_schedule));
    }
    island.start();
    EXPECT_TRUE(island.run());
    MPI_Barrier(MPI_COMM_WORLD);
    return rank() == 0 ? io::read_run_file(out) : io::RunContents{};
}

// What a run computed, without what the clock or the host add: every stats row's
// numbers but wall_seconds, every champion's program and fitness, every migration (in
// arrival order per destination: rows of different destinations interleave by timing).
std::uint64_t digest(const io::RunContents& run) {
    std::ostringstream text;
    text.precision(17);
    for (const auto& rows : run.stats) {
        for (const deme::StatsRecord& s : rows) {
            text << s.tournament << ' ' << s.evaluations << ' ' << s.simulated << ' '
                 << s.simulated_steps << ' ' << s.best << ' ' << s.mean << ' ' << s.worst << ' '
                 << s.migrants_in << ' ' << s.migrants_out << '\n';
        }
    }
    for (const auto& champions : run.champions) {
        for (const io::ChampionRecord& c : champions) {
            text << c.deme << ' ' << c.tournament << ' ' << c.individual.fitness() << ':';
            for (const lgp::Instruction& i : c.individual.program) {
                text << ' ' << +i.src1 << ',' << +i.src2 << ',' << +i.op << ',' << +i.dst;
            }
            text << '\n';
        }
    }
    std::vector<io::MigrationRecord> migrations = run.migrations;
    std::stable_sort(migrations.begin(), migrations.end(),
                     [](const auto& a, const auto& b) { return a.destination < b.destination; });
    for (const io::MigrationRecord& m : migrations) {
        text << m.tournament << ' ' << m.source << ' ' << m.destination << ' ' << m.id << ' '
             << m.arrival_tournament << '\n';
    }
    return hash::fnv1a(text.str());
}

TEST(IslandRun, EveryDemeSpendsItsBudgetAndRank0KeepsEveryRow) {
    ASSERT_EQ(ranks(), 2) << "run as mpirun -np 2";
    const io::RunContents run =
        run_islands(tiny_config("async"), shared_folder("async") / "run.h5");
    if (rank() != 0) {
        return;
    }
    EXPECT_EQ(run.status, io::RunStatus::complete);
    ASSERT_EQ(run.stats.size(), 2u);
    for (std::size_t d = 0; d < 2; ++d) {
        ASSERT_FALSE(run.stats[d].empty());
        EXPECT_EQ(run.stats[d].front().tournament, 0);
        EXPECT_EQ(run.stats[d].back().tournament, 60) << "deme " << d;
        EXPECT_EQ(run.stats[d].size(), 4u) << "rows at 0, 20, 40, 60";
        EXPECT_EQ(run.stats[d].back().evaluations, 8 + 2 * 60) << "P, then 2 per tournament";
        EXPECT_EQ(run.checkpoints[d], 60);
        EXPECT_FALSE(run.champions[d].empty());
    }
    // p_mig = 0.5 over 60 tournaments in each direction of the ring.
    EXPECT_GT(run.migrations.size(), 20u);
    EXPECT_TRUE(run.has_champion);
}

TEST(IslandRun, SyncModeGivesTheSameRunForTheSameSeed) {
    ASSERT_EQ(ranks(), 2) << "run as mpirun -np 2";
    const fs::path folder = shared_folder("sync");
    const io::Config config = tiny_config("sync");
    const io::RunContents first = run_islands(config, folder / "first.h5");
    const io::RunContents second = run_islands(config, folder / "second.h5");
    io::Config other = config;
    other.run.seed = 6;
    const io::RunContents third = run_islands(other, folder / "third.h5");
    if (rank() != 0) {
        return;
    }
    EXPECT_EQ(digest(first), digest(second));
    EXPECT_NE(digest(first), digest(third));
    EXPECT_FALSE(first.migrations.empty());
}

// run.demes = 4 on two ranks: demes 0 and 2 here, 1 and 3 there, each of them
// spending its budget; in sync mode the run is one run, hash for hash.
TEST(IslandRun, FourDemesOnTwoRanksEachSpendTheirBudget) {
    ASSERT_EQ(ranks(), 2) << "run as mpirun -np 2";
    const fs::path folder = shared_folder("four");
    for (const std::string mode : {"async", "sync"}) {
        io::Config config = tiny_config(mode);
        config.run.demes = 4;
        const io::RunContents first = run_islands(config, folder / (mode + "-first.h5"));
        const io::RunContents second = run_islands(config, folder / (mode + "-second.h5"));
        if (rank() != 0) {
            continue;
        }
        ASSERT_EQ(first.stats.size(), 4u) << mode;
        for (std::size_t d = 0; d < 4; ++d) {
            EXPECT_EQ(first.stats[d].back().tournament, 60) << mode << " deme " << d;
            EXPECT_EQ(first.stats[d].back().evaluations, 8 + 2 * 60) << mode << " deme " << d;
            EXPECT_EQ(first.checkpoints[d], 60) << mode << " deme " << d;
        }
        // Around the ring of four: every deme hears from its one source.
        for (int d = 0; d < 4; ++d) {
            const int source = (d + 3) % 4;
            const auto from =
                std::count_if(first.migrations.begin(), first.migrations.end(),
                              [&](const io::MigrationRecord& m) { return m.destination == d; });
            const auto right = std::count_if(first.migrations.begin(), first.migrations.end(),
                                             [&](const io::MigrationRecord& m) {
                                                 return m.destination == d && m.source == source;
                                             });
            EXPECT_GT(from, 0) << mode << " deme " << d;
            EXPECT_EQ(from, right) << mode << " deme " << d << " hears only from " << source;
        }
        if (mode == "sync") {
            EXPECT_EQ(digest(first), digest(second));
        }
    }
}

} // namespace
} // namespace strider::island
