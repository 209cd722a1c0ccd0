// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// What a deme tells rank 0 (island/island_report.hpp) survives the wire, and rank 0's
// collector (island/run_collector.hpp) commits checkpoints as the run file's
// guarantees need: deme by deme in async mode, all together in sync mode.

#include "island/island_report.hpp"
#include "island/run_collector.hpp"

#include "io/checkpoint.hpp"
#include "io/run_file.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace strider::island {
namespace {

deme::StatsRecord stats_at(std::int64_t tournament, double best) {
    deme::StatsRecord s;
    s.tournament = tournament;
    s.evaluations = 32 + 2 * tournament;
    s.simulated = 20 + tournament;
    s.simulated_steps = 4000 * s.simulated;
    s.best = best;
    s.mean = best / 2;
    s.terminations[1] = 3;
    s.migrants_in = tournament / 10;
    return s;
}

ChampionReport champion_at(int deme, std::int64_t tournament, double fitness) {
    ChampionReport c;
    c.champion.deme = deme;
    c.champion.tournament = tournament;
    c.champion.individual.id = 100 + static_cast<std::uint64_t>(tournament);
    c.champion.individual.result.fitness = fitness;
    c.champion.individual.result.steps = 400;
    c.champion.individual.program = {{55, 51, 3, 42}, {42, 53, 1, 27}};
    return c;
}

TEST(IslandReport, EveryKindComesBackAsItWasSent) {
    io::MigrationRecord migration{40, 1, 0, 77, 12.5, 41, false};
    const std::vector<Report> sent = {
        {1, StatsReport{stats_at(100, 5.5)}}, {0, champion_at(0, 12, 48.25)},
        {0, MigrationReport{migration}},      {1, CheckpointReport{250}},
        {1, StopRequestReport{15}},           {0, FinishedReport{1000, true, {3, 9, 27}}},
    };
    for (const Report& report : sent) {
        const Report back = decode_report(encode_report(report));
        EXPECT_EQ(back.deme, report.deme);
        ASSERT_EQ(back.body.index(), report.body.index());
        // The bytes of the decoded report are those of the sent one: every field came back.
        EXPECT_EQ(encode_report(back), encode_report(report)) << "kind " << report.body.index();
    }
    const Report stats = decode_report(encode_report(sent[0]));
    EXPECT_EQ(std::get<StatsReport>(stats.body).stats.simulated_steps, 4000 * 120);
    const Report finished = decode_report(encode_report(sent[5]));
    EXPECT_EQ(std::get<FinishedReport>(finished.body).ancestors,
              (std::vector<std::uint64_t>{3, 9, 27}));
}

TEST(IslandReport, BytesThatAreNotAReportAreRefused) {
    const std::string bytes = encode_report({0, CheckpointReport{250}});
    EXPECT_THROW(decode_report(bytes.substr(0, bytes.size() / 2)), std::runtime_error);
    EXPECT_THROW(decode_report(""), std::runtime_error);
    const std::string report = encode_report({0, StopRequestReport{2}});
    EXPECT_THROW(decode_report(std::string(report.size(), '\x7f')), std::runtime_error);
}

class RunCollectorTest : public ::testing::Test {
protected:
    io::RunFile new_file() {
        io::RunMetadata m;
        m.config_toml = "[run]\n";
        m.ranks = 2;
        // The demes' checkpoint files live here; committing one removes the older ones.
        std::filesystem::create_directories(io::checkpoint_folder(path()));
        return io::RunFile::create(path(), m, 2, false, {});
    }
    std::filesystem::path path() const { return dir_.path() / "run.h5"; }

    testing::TempDir dir_{"strider_island_test"};
};

TEST_F(RunCollectorTest, SyncModeCommitsACheckpointOnlyWhenEveryDemeHasWrittenIt) {
    RunCollector collector(new_file(), 2, true, 0.0, /*write_share=*/1.0);
    for (int d = 0; d < 2; ++d) {
        collector.apply({d, StatsReport{stats_at(0, 1.0)}});
        collector.apply({d, champion_at(d, 0, 1.0 + d)});
    }
    collector.apply({0, CheckpointReport{0}});
    collector.apply({1, CheckpointReport{0}});
    collector.apply({0, StatsReport{stats_at(100, 2.0)}});
    collector.apply({0, CheckpointReport{100}}); // deme 1 has not reached 100 yet
    collector.flush_commits();
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{0, 0}));
    collector.apply({1, StatsReport{stats_at(100, 3.0)}});
    collector.apply({1, CheckpointReport{100}});
    collector.flush_commits();
    const io::RunContents file = io::read_run_file(path());
    EXPECT_EQ(file.checkpoints, (std::vector<std::int64_t>{100, 100}));
    ASSERT_EQ(file.stats.size(), 2u);
    EXPECT_EQ(file.stats[1].back().best, 3.0);
    EXPECT_EQ(file.champion.deme, 1); // 2.0 beats deme 0's 1.0
    EXPECT_FALSE(collector.all_finished());
    collector.apply({0, FinishedReport{100, true, {}}});
    collector.apply({1, FinishedReport{100, false, {}}});
    EXPECT_TRUE(collector.all_finished());
    EXPECT_FALSE(collector.all_complete());
}

TEST_F(RunCollectorTest, AsyncModeCommitsEachDemesCheckpointByItself) {
    RunCollector collector(new_file(), 2, false, 0.0, /*write_share=*/1.0);
    collector.apply({1, StatsReport{stats_at(0, 1.0)}});
    collector.apply({1, CheckpointReport{0}});
    collector.flush_commits();
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{-1, 0}));
    collector.apply({0, StopRequestReport{15}});
    EXPECT_TRUE(collector.stop_requested());
    EXPECT_EQ(collector.stop_signal(), 15);
}

// run.flush_interval_s: the first commit is written at once, later ones wait for the
// interval (the file on disk keeps naming the older checkpoint), and a forced write
// (the end of the run) takes them all.
TEST_F(RunCollectorTest, FlushIntervalHoldsLaterCommitsUntilItHasPassed) {
    RunCollector collector(new_file(), 2, false, 3600.0);
    collector.apply({0, StatsReport{stats_at(0, 1.0)}});
    collector.apply({0, CheckpointReport{0}});
    collector.flush_commits();
    EXPECT_EQ(collector.flushes(), 1);
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{0, -1}));
    collector.apply({0, StatsReport{stats_at(100, 2.0)}});
    collector.apply({0, CheckpointReport{100}});
    collector.apply({1, StatsReport{stats_at(0, 1.0)}});
    collector.apply({1, CheckpointReport{0}});
    collector.flush_commits();
    EXPECT_EQ(collector.flushes(), 1) << "within the hour: not written";
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{0, -1}));
    collector.flush_commits(/*force=*/true);
    EXPECT_EQ(collector.flushes(), 2);
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{100, 0}));
}

TEST_F(RunCollectorTest, WithoutAnIntervalOrAShareEveryCommitIsWritten) {
    RunCollector collector(new_file(), 2, false, 0.0, /*write_share=*/1.0);
    for (std::int64_t t : {0, 100, 200}) {
        collector.apply({0, StatsReport{stats_at(t, 1.0)}});
        collector.apply({0, CheckpointReport{t}});
        collector.flush_commits();
        EXPECT_EQ(io::read_run_file(path()).checkpoints[0], t);
    }
    EXPECT_EQ(collector.flushes(), 3);
    collector.flush_commits();
    EXPECT_EQ(collector.flushes(), 3) << "nothing new committed";
}

// However short the interval, writes for commits take at most `write_share` of the
// time: with a share of a billionth, the write after the first waits for ages.
TEST_F(RunCollectorTest, TheWriteShareSpacesWritesByWhatTheyCost) {
    RunCollector collector(new_file(), 2, false, 0.0, 1e-9);
    collector.apply({0, StatsReport{stats_at(0, 1.0)}});
    collector.apply({0, CheckpointReport{0}});
    collector.flush_commits();
    collector.apply({1, StatsReport{stats_at(0, 1.0)}});
    collector.apply({1, CheckpointReport{0}});
    collector.flush_commits();
    EXPECT_EQ(collector.flushes(), 1);
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{0, -1}));
    collector.flush_commits(/*force=*/true);
    EXPECT_EQ(io::read_run_file(path()).checkpoints, (std::vector<std::int64_t>{0, 0}));
}

} // namespace
} // namespace strider::island
