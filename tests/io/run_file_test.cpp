// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the run file: its schema read with h5py, exact round trips, resume, refusals,
// and a writer killed with SIGKILL at random moments.

#include "io/run_file.hpp"

#include "io/hdf5.hpp"
#include "lgp/random.hpp"
#include "record_text.hpp"
#include "support/python.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef STRIDER_RUN_FILE_WRITER
#error "STRIDER_RUN_FILE_WRITER must be defined by the build (tests/io/CMakeLists.txt)"
#endif

extern char** environ;

namespace strider::io {
namespace {

namespace fs = std::filesystem;
using test::text;
using testing::run_python;

RunMetadata full_metadata(std::string mode = "ode") {
    RunMetadata m;
    m.strider_version = "0.1.0";
    m.git_hash = "0123456789abcdef0123456789abcdef01234567";
    m.created = "2026-03-01T12:34:56Z";
    m.command_line = "strider evolve --config paper.toml --set evolution.mutation=0.2 # κ";
    m.config_toml = "[world]\ndt = 0.009\n\n[run]\nseed = 42\n";
    m.mode = std::move(mode);
    m.seed = 9223372036854775813ULL; // 2^63 + 5: needs the whole uint64
    m.ranks = 2;
    m.hosts = {"node-a", "node-b"};
    m.ode_version = "0.16.2";
    m.hdf5_version = "1.10.8";
    m.mpi_version = "Open MPI v4.1.4";
    return m;
}

// Every value follows from (deme k, tournament t) and is exact in binary, so that
// the Python check recomputes it bit for bit.
deme::StatsRecord stats_record(int k, std::int64_t t) {
    deme::StatsRecord r;
    const double base = k + 0.125 * static_cast<double>(t);
    r.tournament = t;
    r.generation = t / 5;
    r.evaluations = 128 + 2 * t;
    r.simulated = 100 + t;
    r.cache_hits = 28 + t;
    r.simulated_steps = 4000 * (100 + t);
    r.reused_episodes = 20 + t;
    r.reused_steps = 3000 * (20 + t);
    r.wall_seconds = 0.5 * static_cast<double>(t) + k;
    r.best = base;
    r.mean = base - 1;
    r.median = base - 2;
    r.std = 0.25;
    r.worst = base - 100;
    r.mean_length = 128.5;
    r.mean_effective_length = 40.25;
    for (int i = 0; i < sim::termination_count; ++i) {
        r.terminations[static_cast<std::size_t>(i)] = (i + 1) * t + k;
    }
    r.blow_ups = 5 * t + k;
    r.migrants_in = k;
    r.migrants_out = t;
    return r;
}

// A champion of deme k at tournament t: an ode-mode program, every metric set.
ChampionRecord champion_record(int k, std::int64_t t, double fitness) {
    ChampionRecord c;
    c.deme = k;
    c.tournament = t;
    deme::Individual& in = c.individual;
    in.id = (static_cast<std::uint64_t>(k) << 48) | static_cast<std::uint64_t>(t + 1);
    in.parents = {in.id + 100, deme::no_parent};
    in.birth_tournament = t;
    in.origin_deme = k;
    in.program = {{55, 51, 3, static_cast<std::uint8_t>(27 + k)},
                  {3, 7, 6, 28},
                  {27, 53, 4, static_cast<std::uint8_t>(30 + t % 10)}};
    control::EpisodeResult& r = in.result;
    r.fitness = fitness;
    r.steps = 4000 - t;
    r.duration_s = 0.5 + static_cast<double>(t);
    r.distance_m = 0.25 * k + 0.125;
    r.mean_speed_mps = 0.0625;
    r.energy_j = 1234.5;
    r.termination = static_cast<sim::Termination>((k + t) % sim::termination_count);
    r.fell = r.termination == sim::Termination::fall;
    r.blew_up = r.termination == sim::Termination::blow_up;
    r.state_hash = 0xfedcba9876543210ULL + static_cast<std::uint64_t>(t);
    // Deme 1's champions stepped forward; deme 0's did not.
    if (k == 1) {
        r.first_step_ahead_s = 0.25 + static_cast<double>(t);
    }
    r.weight_over_foot_s = 0.5 * k + 0.001 * static_cast<double>(t);
    return c;
}

// The migrations fill() appends: 0 → 1 leaving deme 0 at 5, arriving in deme 1 at 6;
// 1 → 0 leaving deme 1 at 7, arriving in deme 0 at 9. Deme 0's best descends from the
// second.
const MigrationRecord migration_a{5, 0, 1, 77, 1.5, 6, false};
const MigrationRecord migration_b{7, 1, 0, (1ULL << 48) | 3, 2.0, 9, true};

// The run the schema tests use: 2 demes, stats at 0, 10 (and 20 in deme 0), two
// champions each, two migrations; deme 1's champion at 10 (fitness 4.5) is the best.
// Deme 0's committed checkpoint is at 10, deme 1's at 0; the migrant totals differ.
void fill(RunFile& file) {
    for (const std::int64_t t : {0, 10, 20}) {
        file.append_stats(0, stats_record(0, t));
    }
    for (const std::int64_t t : {0, 10}) {
        file.append_stats(1, stats_record(1, t));
    }
    file.add_champion(champion_record(0, 0, 1.5));
    file.add_champion(champion_record(1, 0, 2.0));
    file.add_champion(champion_record(0, 10, 3.25));
    file.add_champion(champion_record(1, 10, 4.5));
    MigrationRecord a = migration_a;
    MigrationRecord b = migration_b;
    a.produced_best = true; // until deme 1 reports a best without it
    b.produced_best = false;
    file.append_migration(a);
    file.append_migration(b);
    const std::uint64_t ancestors_0[] = {5, migration_b.id, 1ULL << 50};
    file.mark_produced_best(0, ancestors_0);
    const std::uint64_t ancestors_1[] = {76, 78};
    file.mark_produced_best(1, ancestors_1);
    file.commit_checkpoint(0, 0);
    file.commit_checkpoint(0, 10);
    file.commit_checkpoint(1, 0);
    file.set_migrant_totals(0, 2, 0);
    file.set_migrant_totals(1, 0, 3);
}

// What a run file holds after fill(), with status `status`: written out by hand, to
// compare what is read back with.
RunContents filled_contents(RunStatus status) {
    RunContents c;
    c.metadata = full_metadata();
    c.status = status;
    c.stats = {{stats_record(0, 0), stats_record(0, 10), stats_record(0, 20)},
               {stats_record(1, 0), stats_record(1, 10)}};
    c.champions = {{champion_record(0, 0, 1.5), champion_record(0, 10, 3.25)},
                   {champion_record(1, 0, 2.0), champion_record(1, 10, 4.5)}};
    MigrationRecord a = migration_a; // to deme 1, whose ancestors (76, 78) it is not
    MigrationRecord b = migration_b; // to deme 0, which descends from it
    a.produced_best = false;
    b.produced_best = true;
    c.migrations = {a, b};
    c.checkpoints = {10, 0};
    c.late_migrants = {2, 0};
    c.rejected_messages = {0, 3};
    c.has_champion = true;
    c.champion = champion_record(1, 10, 4.5);
    return c;
}

// The error message of the IoError `action` throws, or "" when it throws none.
std::string io_error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

// Checks the whole schema of the file fill() writes: what docs/hdf5-layout.md promises.
const char* const check_schema = R"(
import sys
import h5py
import numpy as np

STATS = ["tournament", "generation", "evaluations", "simulated", "cache_hits", "simulated_steps",
         "reused_episodes", "reused_steps", "wall_seconds", "best", "mean", "median", "std", "worst", "mean_length",
         "mean_effective_length", "terminations_time_limit", "terminations_fall",
         "terminations_energy", "terminations_early_stop", "terminations_blow_up",
         "terminations_upper_body_below_waist", "terminations_lateral_deviation",
         "terminations_long_first_step", "blow_ups", "migrants_in", "migrants_out"]
CHAMPIONS = ["tournament", "fitness", "id", "parent_1", "parent_2", "birth_tournament",
             "origin_deme", "steps", "duration_s", "distance_m", "mean_speed_mps", "energy_j",
             "termination", "fell", "blew_up", "state_hash", "first_step_ahead_s",
             "weight_over_foot_s", "program"]
NAMES = ["time_limit", "fall", "energy", "early_stop", "blow_up", "upper_body_below_waist",
         "lateral_deviation", "long_first_step"]

def as_str(x):
    return x.decode() if isinstance(x, bytes) else x

def parse_program(text):
    lines = text.splitlines()
    assert lines[:2] == ["# strider program", "# layout: ode"], lines[:2]
    rows = []
    for line in lines:
        line = line.split("#")[0].strip()
        if line:
            fields = [int(x) for x in line.split()]
            assert len(fields) == 4 and all(0 <= x <= 255 for x in fields), line
            rows.append(fields)
    return np.array(rows, dtype=np.uint8).reshape(-1, 4)

def table(ds, fields):
    assert ds.dtype.names == tuple(fields), ds.dtype.names
    assert ds.maxshape == (None,) and ds.chunks is not None, (ds.maxshape, ds.chunks)
    assert ds.compression == "gzip" and ds.shuffle, (ds.compression, ds.shuffle)
    return ds[()]

with h5py.File(sys.argv[1], "r") as f:
    a = f.attrs
    assert a["format"] == "strider-run"
    assert a["schema_version"] == 5 and a["schema_version"].dtype == np.int64
    assert a["strider_version"] == "0.1.0"
    assert a["git_hash"] == "0123456789abcdef0123456789abcdef01234567"
    assert a["created"] == "2026-03-01T12:34:56Z"
    assert a["command_line"].endswith("# κ"), a["command_line"]
    assert a["config"] == "[world]\ndt = 0.009\n\n[run]\nseed = 42\n"
    assert a["mode"] == "ode"
    assert a["seed"] == 2**63 + 5 and a["seed"].dtype == np.uint64, a["seed"]
    assert a["ranks"] == 2
    assert list(a["hosts"]) == ["node-a", "node-b"], a["hosts"]
    assert a["ode_version"] == "0.16.2" and a["hdf5_version"] == "1.10.8"
    assert a["mpi_version"] == "Open MPI v4.1.4"
    assert a["status"] == "interrupted", a["status"]
    assert a["demes"] == 2
    assert sorted(f.keys()) == ["champion", "demes", "migrations"], list(f.keys())
    assert sorted(f["demes"].keys()) == ["0", "1"]

    for k, ts in [(0, [0, 10, 20]), (1, [0, 10])]:
        s = table(f["demes/%d/stats" % k], STATS)
        t = np.array(ts)
        base = k + 0.125 * t
        assert np.array_equal(s["tournament"], t), s["tournament"]
        assert np.array_equal(s["generation"], t // 5) and s["generation"].dtype == np.int64
        assert s["tournament"].dtype == np.int64 and s["best"].dtype == np.float64
        assert np.array_equal(s["evaluations"], 128 + 2 * t)
        assert np.array_equal(s["simulated"], 100 + t)
        assert np.array_equal(s["cache_hits"], 28 + t)
        assert np.array_equal(s["simulated_steps"], 4000 * (100 + t))
        assert np.array_equal(s["reused_episodes"], 20 + t)
        assert np.array_equal(s["reused_steps"], 3000 * (20 + t))
        assert np.array_equal(s["wall_seconds"], 0.5 * t + k)
        assert np.array_equal(s["best"], base) and np.array_equal(s["mean"], base - 1)
        assert np.array_equal(s["median"], base - 2) and np.all(s["std"] == 0.25)
        assert np.array_equal(s["worst"], base - 100)
        assert np.all(s["mean_length"] == 128.5) and np.all(s["mean_effective_length"] == 40.25)
        for i, name in enumerate(NAMES):
            assert np.array_equal(s["terminations_" + name], (i + 1) * t + k), name
        assert np.array_equal(s["blow_ups"], 5 * t + k)
        assert np.all(s["migrants_in"] == k) and np.array_equal(s["migrants_out"], t)

        g = f["demes/%d" % k]
        for name, values in [("checkpoint_tournament", [10, 0]), ("late_migrants", [2, 0]),
                             ("rejected_messages", [0, 3])]:
            assert g.attrs[name] == values[k] and g.attrs[name].dtype == np.int64, (name, k)
        c = table(g["champions"], CHAMPIONS)
        assert list(g["champions"].attrs["termination_names"]) == NAMES
        assert np.array_equal(c["tournament"], [0, 10])
        assert list(c["fitness"]) == ([1.5, 3.25] if k == 0 else [2.0, 4.5])
        assert np.array_equal(c["id"], (k << 48) | (np.array([0, 10]) + 1))
        assert c["id"].dtype == np.uint64 and c["state_hash"].dtype == np.uint64
        assert np.array_equal(c["parent_1"], c["id"] + 100) and np.all(c["parent_2"] == 0)
        assert np.array_equal(c["birth_tournament"], [0, 10]) and np.all(c["origin_deme"] == k)
        assert np.array_equal(c["steps"], [4000, 3990])
        assert np.array_equal(c["duration_s"], [0.5, 10.5])
        assert np.all(c["distance_m"] == 0.25 * k + 0.125) and np.all(c["energy_j"] == 1234.5)
        assert np.array_equal(c["termination"], [(k + 0) % 8, (k + 10) % 8])
        assert np.array_equal(c["fell"], c["termination"] == 1)
        assert np.array_equal(c["blew_up"], c["termination"] == 4)
        assert np.array_equal(c["state_hash"], np.uint64(0xfedcba9876543210) + np.array([0, 10], dtype=np.uint64))
        assert list(c["first_step_ahead_s"]) == ([-1.0, -1.0] if k == 0 else [0.25, 10.25])
        assert list(c["weight_over_foot_s"]) == [0.5 * k, 0.5 * k + 0.001 * 10]
        ins = g["champion_instructions"][()]
        assert ins.dtype == np.uint8 and ins.shape == (6, 4), ins.shape
        assert list(g["champion_instructions"].attrs["columns"]) == ["src1", "src2", "op", "dst"]
        off = g["champion_instruction_offsets"][()]
        assert list(off) == [0, 3, 6], off
        assert g["champion_reals"].shape == (0,) and list(g["champion_real_offsets"][()]) == [0, 0, 0]
        for i in range(2):
            program = parse_program(as_str(c["program"][i]))
            assert np.array_equal(program, ins[off[i]:off[i + 1]]), (program, ins)
        assert list(ins[0]) == [55, 51, 3, 27 + k]

    m = table(f["migrations"], ["tournament", "source", "destination", "id", "fitness",
                                "arrival_tournament", "produced_best"])
    assert list(m["tournament"]) == [5, 7] and list(m["source"]) == [0, 1]
    assert list(m["destination"]) == [1, 0] and list(m["id"]) == [77, (1 << 48) | 3]
    assert list(m["fitness"]) == [1.5, 2.0]
    assert list(m["arrival_tournament"]) == [6, 9] and m["arrival_tournament"].dtype == np.int64
    assert list(m["produced_best"]) == [0, 1] and m["produced_best"].dtype == np.uint8

    ch = f["champion"]
    assert ch.attrs["deme"] == 1 and ch.attrs["tournament"] == 10
    assert ch.attrs["fitness"] == 4.5 and ch.attrs["id"] == (1 << 48) | 11
    assert ch.attrs["termination"] == 3 and ch.attrs["termination_name"] == "early_stop"
    assert ch.attrs["fell"] == 0 and ch.attrs["blew_up"] == 0
    assert ch.attrs["state_hash"] == 0xfedcba9876543210 + 10
    assert ch.attrs["first_step_ahead_s"] == 10.25
    assert ch.attrs["weight_over_foot_s"] == 0.5 + 0.001 * 10
    assert ch.attrs["steps"] == 3990 and ch.attrs["energy_j"] == 1234.5
    assert np.array_equal(parse_program(ch.attrs["program"]), ch["instructions"][()])
    assert ch["instructions"].shape == (3, 4) and ch["reals"].shape == (0,)
print("ok")
)";

class RunFileTest : public ::testing::Test {
protected:
    // Files in the test folder other than the check script.
    std::vector<std::string> files() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_.path())) {
            if (entry.path().filename() != "check.py") {
                names.push_back(entry.path().filename().string());
            }
        }
        std::sort(names.begin(), names.end());
        return names;
    }
    // Runs `script` on `arguments`; expects it to print `expected` and exit 0.
    void expect_python(const std::string& script, const std::vector<std::string>& arguments,
                       const std::string& expected = "ok\n") {
        const auto [status, output] = run_python(dir_.path(), script, arguments);
        EXPECT_EQ(status, 0) << output;
        EXPECT_EQ(output, expected);
    }

    testing::TempDir dir_{"strider_run_file_test"};
    fs::path path_ = dir_.path() / "run.h5";
};

TEST_F(RunFileTest, CreateWritesTheMetadataAtOnce) {
    RunFile::create(path_, full_metadata(), 3, false);
    expect_python(R"(
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["format"] == "strider-run" and f.attrs["status"] == "running"
    assert f.attrs["demes"] == 3 and f.attrs["mode"] == "ode"
    for k in range(3):
        g = f["demes/%d" % k]
        assert g.attrs["checkpoint_tournament"] == -1
        assert g.attrs["late_migrants"] == 0 and g.attrs["rejected_messages"] == 0
        assert f["demes/%d/stats" % k].shape == (0,)
        assert "tournament" in f["demes/%d/stats" % k].dtype.names
        assert f["demes/%d/champions" % k].shape == (0,)
        assert f["demes/%d/champion_instructions" % k].shape == (0, 4)
        assert list(f["demes/%d/champion_instruction_offsets" % k][()]) == [0]
    assert f["migrations"].shape == (0,)
    assert "champion" not in f
print("ok")
)",
                  {path_.string()});
    const RunContents read = read_run_file(path_);
    EXPECT_EQ(read.metadata, full_metadata());
    EXPECT_EQ(read.status, RunStatus::running);
    EXPECT_EQ(read.stats.size(), 3u);
    EXPECT_EQ(read.checkpoints, (std::vector<std::int64_t>{-1, -1, -1}));
    EXPECT_EQ(read.late_migrants, (std::vector<std::int64_t>{0, 0, 0}));
    EXPECT_EQ(read.rejected_messages, (std::vector<std::int64_t>{0, 0, 0}));
    EXPECT_FALSE(read.has_champion);
    EXPECT_EQ(files(), std::vector<std::string>{"run.h5"});
}

TEST_F(RunFileTest, H5pyReadsTheSchemaAndEveryValue) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    fill(file);
    file.set_status(RunStatus::interrupted);
    file.flush();
    expect_python(check_schema, {path_.string()});
    // Flushing leaves no temporary file behind, only the spare copy the next flush updates.
    EXPECT_EQ(files(), (std::vector<std::string>{".run.h5.spare", "run.h5"}));
}

TEST_F(RunFileTest, ReadRunFileRoundTripsEverythingExactly) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    fill(file);
    file.set_status(RunStatus::complete);
    file.flush();
    const RunContents read = read_run_file(path_);
    EXPECT_EQ(text(read), text(filled_contents(RunStatus::complete)));
    EXPECT_EQ(read.metadata, full_metadata());
    EXPECT_EQ(read.migrations, (std::vector<MigrationRecord>{migration_a, migration_b}));
    EXPECT_EQ(read.checkpoints, (std::vector<std::int64_t>{10, 0}));
    EXPECT_EQ(read.late_migrants, (std::vector<std::int64_t>{2, 0}));
    EXPECT_EQ(read.rejected_messages, (std::vector<std::int64_t>{0, 3}));
    EXPECT_EQ(read.status, RunStatus::complete);
    ASSERT_TRUE(read.has_champion);
    EXPECT_EQ(read.champion.deme, 1);
    EXPECT_EQ(read.champion.individual.fitness(), 4.5);
}

TEST_F(RunFileTest, StatsWithoutTheEvoDynTerminationColumnsReadWithThoseCountsAtZero) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    fill(file);
    file.flush();
    // The stats tables as Strider wrote them before termination codes 5–7 existed.
    expect_python(R"(
import sys, h5py, numpy as np
NEW = ["terminations_upper_body_below_waist", "terminations_lateral_deviation",
       "terminations_long_first_step"]
with h5py.File(sys.argv[1], "r+") as f:
    for k in f["demes"]:
        g = f["demes"][k]
        old = g["stats"][()]
        names = [n for n in old.dtype.names if n not in NEW]
        rows = np.empty(len(old), dtype=[(n, old.dtype[n]) for n in names])
        for n in names:
            rows[n] = old[n]
        del g["stats"]
        g.create_dataset("stats", data=rows, maxshape=(None,), chunks=True,
                         compression="gzip", shuffle=True)
print("ok")
)",
                  {path_.string()});
    const RunContents read = read_run_file(path_);
    const RunContents written = filled_contents(RunStatus::running);
    ASSERT_EQ(read.stats.size(), written.stats.size());
    for (std::size_t k = 0; k < read.stats.size(); ++k) {
        ASSERT_EQ(read.stats[k].size(), written.stats[k].size());
        for (std::size_t i = 0; i < read.stats[k].size(); ++i) {
            deme::StatsRecord expected = written.stats[k][i];
            for (std::size_t t = 5; t < expected.terminations.size(); ++t) {
                expected.terminations[t] = 0;
            }
            EXPECT_EQ(read.stats[k][i].terminations, expected.terminations) << k << " " << i;
            EXPECT_EQ(read.stats[k][i].best, expected.best);
        }
    }
}

TEST_F(RunFileTest, EvoDynChampionsKeepTheirRealsExactly) {
    RunFile file = RunFile::create(path_, full_metadata("evodyn"), 1, false);
    ChampionRecord first = champion_record(0, 0, 1.0);
    first.individual.program = {{60, 63, 1, 15}, {1, 2, 5, 59}}; // r15–r59 are written
    first.individual.reals = {0.1, -2.5e-300, 1e300, 0.0};
    ChampionRecord second = champion_record(0, 4, 2.0);
    second.individual.program = {};
    second.individual.reals = {3.0};
    file.add_champion(first);
    file.add_champion(second);
    file.flush();
    const RunContents read = read_run_file(path_);
    ASSERT_EQ(read.champions.size(), 1u);
    EXPECT_EQ(text(read.champions[0]), text(std::vector{first, second}));
    EXPECT_EQ(text(read.champion), text(second));
    expect_python(R"(
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    g = f["demes/0"]
    assert list(g["champion_real_offsets"][()]) == [0, 4, 5]
    assert list(g["champion_reals"][()]) == [0.1, -2.5e-300, 1e300, 0.0, 3.0]
    assert list(g["champion_instruction_offsets"][()]) == [0, 2, 2]
    p = g["champions"]["program"][0]
    p = p.decode() if isinstance(p, bytes) else p
    assert p == "# strider program\n# layout: evodyn\n60 63 1 15\n1 2 5 59\n", p
    assert list(f["champion/reals"][()]) == [3.0]
print("ok")
)",
                  {path_.string()});
}

TEST_F(RunFileTest, CreateRefusesAnExistingFileAndLeavesIt) {
    std::ofstream(path_) << "keep me";
    EXPECT_EQ(io_error_of([&] { RunFile::create(path_, full_metadata(), 1, false); }),
              "cannot create run file " + path_.string() +
                  ": it exists (pass --overwrite or --resume)");
    std::ifstream in(path_);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
}

TEST_F(RunFileTest, CreateWithOverwriteReplacesTheFile) {
    {
        RunFile old = RunFile::create(path_, full_metadata(), 2, false);
        fill(old);
        old.flush();
    }
    RunFile::create(path_, full_metadata(), 1, true);
    const RunContents read = read_run_file(path_);
    EXPECT_EQ(read.stats.size(), 1u);
    EXPECT_TRUE(read.stats[0].empty());
    EXPECT_FALSE(read.has_champion);
    EXPECT_EQ(files(), std::vector<std::string>{"run.h5"});
}

TEST_F(RunFileTest, CreateRefusesAMissingFolderAndAnUnknownMode) {
    const fs::path missing = dir_.path() / "no_such_folder" / "run.h5";
    EXPECT_EQ(io_error_of([&] { RunFile::create(missing, full_metadata(), 1, false); }),
              "cannot write " + missing.string() + ": folder " + missing.parent_path().string() +
                  " does not exist");
    const std::string message =
        io_error_of([&] { RunFile::create(path_, full_metadata("walking"), 1, false); });
    EXPECT_NE(message.find("mode 'walking'"), std::string::npos) << message;
    EXPECT_TRUE(files().empty());
}

TEST_F(RunFileTest, ResumeDropsRecordsAfterEachDemesCommittedCheckpoint) {
    {
        RunFile file = RunFile::create(path_, full_metadata(), 2, false);
        fill(file); // deme 0 committed at 10, deme 1 at 0
        file.set_status(RunStatus::interrupted);
        file.flush();
    }
    RunFile resumed = RunFile::resume(path_);
    // Written at once.
    const RunContents c = read_run_file(path_);
    ASSERT_EQ(c.stats.size(), 2u);
    EXPECT_EQ(text(c.stats[0]), text(std::vector{stats_record(0, 0), stats_record(0, 10)}));
    EXPECT_EQ(text(c.stats[1]), text(std::vector{stats_record(1, 0)}));
    EXPECT_EQ(text(c.champions[0]),
              text(std::vector{champion_record(0, 0, 1.5), champion_record(0, 10, 3.25)}));
    EXPECT_EQ(text(c.champions[1]), text(std::vector{champion_record(1, 0, 2.0)}));
    // Migrations go by their destination's checkpoint: a, which arrived in deme 1 at 6
    // (after its checkpoint at 0), is dropped though its source's checkpoint (10) is
    // after it left; b, which arrived in deme 0 at 9 (before 10), is kept though its
    // source's checkpoint (0) is before it left. Its produced_best flag is reset.
    MigrationRecord kept = migration_b;
    kept.produced_best = false;
    EXPECT_EQ(c.migrations, std::vector<MigrationRecord>{kept});
    // The overall champion (deme 1 at 10) was dropped; the best kept is deme 0's at 10.
    ASSERT_TRUE(c.has_champion);
    EXPECT_EQ(text(c.champion), text(champion_record(0, 10, 3.25)));
    EXPECT_EQ(c.status, RunStatus::running);
    EXPECT_EQ(c.metadata, full_metadata());
    // The committed checkpoints and the migrant totals are kept.
    EXPECT_EQ(c.checkpoints, (std::vector<std::int64_t>{10, 0}));
    EXPECT_EQ(c.late_migrants, (std::vector<std::int64_t>{2, 0}));
    EXPECT_EQ(c.rejected_messages, (std::vector<std::int64_t>{0, 3}));
    EXPECT_EQ(resumed.checkpoints(), c.checkpoints);
    ASSERT_TRUE(resumed.has_champion());
    EXPECT_EQ(text(resumed.champion()), text(c.champion));
    // The resumed run appends after its checkpoints: deme 1's next arrival may come before
    // the dropped one's (6), as the order check follows what is kept.
    resumed.append_stats(1, stats_record(1, 10));
    resumed.append_migration({3, 0, 1, 90, 1.0, 2, false});
    resumed.flush();
    const RunContents again = read_run_file(path_);
    EXPECT_EQ(again.stats[1].size(), 2u);
    EXPECT_EQ(again.migrations.size(), 2u);
}

TEST_F(RunFileTest, ResumeRefusesADemeWithoutACheckpointAndLeavesTheFile) {
    {
        RunFile file = RunFile::create(path_, full_metadata(), 3, false);
        file.append_stats(1, stats_record(1, 0));
        file.commit_checkpoint(0, 0);
        file.commit_checkpoint(2, 0);
        file.set_status(RunStatus::interrupted);
        file.flush();
    }
    const RunContents before = read_run_file(path_);
    EXPECT_EQ(io_error_of([&] { RunFile::resume(path_); }),
              "cannot resume " + path_.string() +
                  ": deme 1 has no checkpoint yet (start again with --overwrite)");
    EXPECT_EQ(text(read_run_file(path_)), text(before));
    EXPECT_EQ(read_run_file(path_).status, RunStatus::interrupted);
}

TEST_F(RunFileTest, CommittedCheckpointIsWrittenAtTheNextFlush) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    file.commit_checkpoint(1, 1000);
    EXPECT_EQ(file.checkpoints(), (std::vector<std::int64_t>{-1, 1000}));
    // Until the flush the file names none: the rename is the commit.
    EXPECT_EQ(read_run_file(path_).checkpoints, (std::vector<std::int64_t>{-1, -1}));
    file.flush();
    EXPECT_EQ(read_run_file(path_).checkpoints, (std::vector<std::int64_t>{-1, 1000}));
    // The same checkpoint again (a session that ends where it checkpointed) is accepted.
    file.commit_checkpoint(1, 1000);
    file.commit_checkpoint(1, 2000);
    file.flush();
    EXPECT_EQ(read_run_file(path_).checkpoints, (std::vector<std::int64_t>{-1, 2000}));
}

TEST_F(RunFileTest, CommitCheckpointRefusesWhatAResumeCouldNotUse) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    file.commit_checkpoint(0, 500);
    const std::string cannot = "cannot write " + path_.string() + ": ";
    EXPECT_EQ(io_error_of([&] { file.commit_checkpoint(2, 0); }),
              cannot + "checkpoint: deme 2 is not in the run (0…1)");
    EXPECT_EQ(io_error_of([&] { file.commit_checkpoint(-1, 0); }),
              cannot + "checkpoint: deme -1 is not in the run (0…1)");
    EXPECT_EQ(io_error_of([&] { file.commit_checkpoint(1, -1); }),
              cannot + "/demes/1: checkpoint of tournament -1: the tournament is negative");
    EXPECT_EQ(io_error_of([&] { file.commit_checkpoint(0, 499); }),
              cannot + "/demes/0: checkpoint of tournament 499 is older than the committed one "
                       "of tournament 500");
    EXPECT_EQ(file.checkpoints(), (std::vector<std::int64_t>{500, -1}));
}

TEST_F(RunFileTest, MigrantTotalsAreStoredAndMustNotBeNegative) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    file.set_migrant_totals(1, 4, 7);
    file.set_migrant_totals(1, 5, 7); // replaces
    const std::string cannot = "cannot write " + path_.string() + ": ";
    EXPECT_EQ(io_error_of([&] { file.set_migrant_totals(0, -1, 0); }),
              cannot + "/demes/0: late_migrants = -1, rejected_messages = 0 (totals are not "
                       "negative)");
    EXPECT_NE(
        io_error_of([&] { file.set_migrant_totals(0, 0, -2); }).find("rejected_messages = -2"),
        std::string::npos);
    EXPECT_EQ(io_error_of([&] { file.set_migrant_totals(2, 0, 0); }),
              cannot + "migrant totals: deme 2 is not in the run (0…1)");
    file.flush();
    const RunContents read = read_run_file(path_);
    EXPECT_EQ(read.late_migrants, (std::vector<std::int64_t>{0, 5}));
    EXPECT_EQ(read.rejected_messages, (std::vector<std::int64_t>{0, 7}));
}

TEST_F(RunFileTest, MarkProducedBestFlagsExactlyTheDestinationsAncestors) {
    RunFile file = RunFile::create(path_, full_metadata(), 3, false);
    // id, source → destination; arrivals increase per destination.
    file.append_migration({1, 0, 1, 10, 1.0, 1, true});  // to 1, not an ancestor: cleared
    file.append_migration({1, 2, 1, 20, 1.0, 2, false}); // to 1, an ancestor: set
    file.append_migration({2, 1, 0, 20, 1.0, 2, true});  // to 0, same id: left as it is
    file.append_migration({3, 1, 2, 30, 1.0, 3, false}); // to 2, id 30 is listed: left too
    file.append_migration({4, 0, 1, 40, 1.0, 4, false}); // to 1, an ancestor: set
    file.append_migration({5, 0, 1, 50, 1.0, 5, true});  // to 1, not listed: cleared
    const std::uint64_t ancestors[] = {5, 20, 30, 40, 1ULL << 60};
    file.mark_produced_best(1, ancestors);
    // The flags as the file holds them after a flush.
    const auto flags = [&] {
        file.flush();
        std::vector<bool> out;
        for (const MigrationRecord& m : read_run_file(path_).migrations) {
            out.push_back(m.produced_best);
        }
        return out;
    };
    // First appended with the rows; then changed in rows that the file and its spare
    // hold already (three flushes: each copy gets each change).
    EXPECT_EQ(flags(), (std::vector<bool>{false, true, true, false, true, false}));
    // An empty list clears the destination's flags; a deme without migrations is fine.
    file.mark_produced_best(0, {});
    file.mark_produced_best(2, ancestors);
    EXPECT_EQ(flags(), (std::vector<bool>{false, true, false, true, true, false}));
    file.mark_produced_best(2, {});
    const std::vector<bool> expected{false, true, false, false, true, false};
    EXPECT_EQ(flags(), expected);
    EXPECT_EQ(flags(), expected);
    // Refused: ids not strictly ascending, a destination out of range; nothing changes.
    const std::uint64_t unsorted[] = {40, 20};
    const std::uint64_t repeated[] = {10, 10};
    EXPECT_THROW(file.mark_produced_best(1, unsorted), std::invalid_argument);
    EXPECT_THROW(file.mark_produced_best(1, repeated), std::invalid_argument);
    EXPECT_EQ(io_error_of([&] { file.mark_produced_best(3, ancestors); }),
              "cannot write " + path_.string() + ": produced_best: deme 3 is not in the run (0…2)");
    // Stored as 0/1 in the table.
    EXPECT_EQ(flags(), expected);
    expect_python(R"(
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    m = f["migrations"][()]
    assert list(m["produced_best"]) == [0, 1, 0, 0, 1, 0], m["produced_best"]
    assert list(m["destination"]) == [1, 1, 0, 2, 1, 1]
print("ok")
)",
                  {path_.string()});
}

TEST_F(RunFileTest, MigrationsAreCheckedAndKeptInArrivalOrderPerDestination) {
    RunFile file = RunFile::create(path_, full_metadata(), 3, false);
    file.append_migration({100, 0, 1, 1, 1.0, 50, false});
    file.append_migration({90, 2, 1, 2, 1.0, 50, false}); // the same arrival tournament
    file.append_migration({10, 1, 0, 3, 1.0, 20, false}); // another destination: its own order
    const std::string cannot = "cannot write " + path_.string() + ": ";
    EXPECT_EQ(io_error_of([&] {
                  file.append_migration({5, 2, 1, 4, 1.0, 49, false});
              }),
              cannot + "/migrations: 2 → 1 arriving at tournament 49 comes after tournament 50 "
                       "(a deme's arrival tournaments must not decrease)");
    EXPECT_EQ(io_error_of([&] {
                  file.append_migration({5, 1, 1, 4, 1.0, 60, false});
              }),
              cannot + "/migrations: 1 → 1 arriving at tournament 60: source and destination "
                       "are the same deme");
    EXPECT_EQ(io_error_of([&] {
                  file.append_migration(
                      {5, 0, 2, 4, std::numeric_limits<double>::quiet_NaN(), 60, false});
              }),
              cannot + "/migrations: 0 → 2 arriving at tournament 60: fitness is nan (a run "
                       "file stores finite numbers only)");
    EXPECT_EQ(io_error_of([&] {
                  file.append_migration({-1, 0, 2, 4, 1.0, 60, false});
              }),
              cannot + "/migrations: 0 → 2 arriving at tournament 60: it left at tournament -1, "
                       "a negative count");
    EXPECT_EQ(io_error_of([&] {
                  file.append_migration({0, 0, 2, 4, 1.0, -1, false});
              }),
              cannot + "/migrations: 0 → 2 arriving at tournament -1: the arrival tournament is "
                       "negative");
    EXPECT_THROW(file.append_migration({5, 3, 1, 4, 1.0, 60, false}), std::out_of_range);
    EXPECT_THROW(file.append_migration({5, 0, -1, 4, 1.0, 60, false}), std::out_of_range);
    file.flush();
    std::vector<MigrationRecord> stored = read_run_file(path_).migrations;
    EXPECT_EQ(stored.size(), 3u);
    // A refused record leaves the order as it was: deme 2 may still get one at 59.
    file.append_migration({5, 0, 2, 5, 1.0, 59, false});
    file.flush();
    stored.push_back({5, 0, 2, 5, 1.0, 59, false});
    EXPECT_EQ(text(read_run_file(path_).migrations), text(stored));
}

TEST_F(RunFileTest, ReaderRefusesBadMigrationsAndPerDemeAttributes) {
    {
        RunFile file = RunFile::create(path_, full_metadata(), 2, false);
        fill(file);
        file.flush();
    }
    const fs::path original = dir_.path() / "original.h5";
    fs::copy_file(path_, original);
    const std::string script = R"(
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    what = sys.argv[2]
    if what in ("flag", "self"):
        m = f["migrations"][()]
        if what == "flag":
            m["produced_best"][1] = 2
        else:
            m["source"][1] = 0
        f["migrations"][...] = m
    elif what == "checkpoint":
        f["demes/1"].attrs["checkpoint_tournament"] = np.int64(-2)
    elif what == "negative":
        f["demes/0"].attrs["late_migrants"] = np.int64(-1)
    elif what == "missing":
        del f["demes/1"].attrs["rejected_messages"]
print("ok")
)";
    const std::string cannot = "cannot read " + path_.string() + ": ";
    const std::pair<std::string, std::string> cases[] = {
        {"flag", cannot + "/migrations: 1 → 0 arriving at tournament 9: produced_best is 2 (0 "
                          "or 1)"},
        {"self", cannot + "/migrations: 0 → 0 arriving at tournament 9: source and destination "
                          "are the same deme"},
        {"checkpoint", cannot + "/demes/1: checkpoint_tournament = -2 is below -1"},
        {"negative", cannot + "/demes/0: late_migrants = -1 is below 0"},
    };
    for (const auto& [what, expected] : cases) {
        fs::copy_file(original, path_, fs::copy_options::overwrite_existing);
        expect_python(script, {path_.string(), what});
        EXPECT_EQ(io_error_of([&] { read_run_file(path_); }), expected) << what;
    }
    fs::copy_file(original, path_, fs::copy_options::overwrite_existing);
    expect_python(script, {path_.string(), "missing"});
    const std::string missing = io_error_of([&] { read_run_file(path_); });
    EXPECT_NE(missing.find("rejected_messages"), std::string::npos) << missing;
}

TEST_F(RunFileTest, ReaderRefusesArrivalsOutOfOrder) {
    {
        RunFile file = RunFile::create(path_, full_metadata(), 3, false);
        file.append_migration({1, 0, 2, 1, 1.0, 7, false});
        file.append_migration({1, 1, 2, 2, 1.0, 8, false});
        file.flush();
    }
    expect_python(R"(
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    m = f["migrations"][()]
    m["arrival_tournament"][1] = 6
    f["migrations"][...] = m
print("ok")
)",
                  {path_.string()});
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }),
              "cannot read " + path_.string() +
                  ": /migrations: 1 → 2 arriving at tournament 6 comes after tournament 7 (a "
                  "deme's arrival tournaments must not decrease)");
}

TEST_F(RunFileTest, MissingFileIsRefused) {
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }),
              "cannot read " + path_.string() + ": no such file");
}

TEST_F(RunFileTest, NonHdf5FileIsRefusedWithOneLine) {
    std::ofstream(path_) << "not an HDF5 file\n";
    const std::string expected = "cannot read " + path_.string() + ": not an HDF5 file";
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }), expected);
    EXPECT_EQ(io_error_of([&] { RunFile::resume(path_); }), expected);
}

TEST_F(RunFileTest, Hdf5FileWithoutTheFormatAttributeIsRefused) {
    hdf5::File::create(path_).close();
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }),
              "cannot read " + path_.string() +
                  ": not a Strider run file (no attribute format = \"strider-run\")");
}

TEST_F(RunFileTest, NewerSchemaVersionIsRefused) {
    RunFile::create(path_, full_metadata(), 1, false);
    expect_python(R"(
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    f.attrs["schema_version"] = np.int64(6)
print("ok")
)",
                  {path_.string()});
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }),
              "cannot read " + path_.string() +
                  ": schema version 6 is newer than this Strider reads (5); use a newer Strider");
}

TEST_F(RunFileTest, SchemaOneFileReadsWithGenerationZeroAndResumesAsTheCurrentSchema) {
    {
        RunFile file = RunFile::create(path_, full_metadata(), 2, false);
        fill(file);
        file.set_status(RunStatus::interrupted);
        file.flush();
    }
    // What Strider wrote before generational replacement: no generation column (nor the
    // reuse counts of schema 3, nor schema 4's first step forward, nor schema 5's weight
    // over a foot).
    expect_python(R"(
import sys, h5py, numpy as np
import numpy.lib.recfunctions as rf
with h5py.File(sys.argv[1], "r+") as f:
    f.attrs["schema_version"] = np.int64(1)
    for k in range(2):
        for name, dropped in (("stats", ["generation", "reused_episodes", "reused_steps"]),
                              ("champions", ["first_step_ahead_s", "weight_over_foot_s"])):
            ds = f["demes/%d/%s" % (k, name)]
            attrs = dict(ds.attrs)
            rows = rf.drop_fields(ds[()], dropped, usemask=False)
            del f["demes/%d/%s" % (k, name)]
            f.create_dataset("demes/%d/%s" % (k, name), data=rows, maxshape=(None,), chunks=True)
            f["demes/%d/%s" % (k, name)].attrs.update(attrs)
    del f["champion"].attrs["first_step_ahead_s"]
    del f["champion"].attrs["weight_over_foot_s"]
print("ok")
)",
                  {path_.string()});
    const RunContents old = read_run_file(path_);
    EXPECT_EQ(old.schema_version, 1);
    std::vector<deme::StatsRecord> expected{stats_record(0, 0), stats_record(0, 10),
                                            stats_record(0, 20)};
    for (deme::StatsRecord& r : expected) {
        r.generation = 0;
        r.reused_episodes = 0;
        r.reused_steps = 0;
    }
    EXPECT_EQ(text(old.stats[0]), text(expected));
    // No first step forward was measured then.
    ASSERT_EQ(old.champions[1].size(), 2u);
    EXPECT_FALSE(old.champions[1][1].individual.result.first_step_ahead_s.has_value());
    EXPECT_FALSE(old.champion.individual.result.first_step_ahead_s.has_value());
    EXPECT_EQ(old.champions[1][1].individual.result.weight_over_foot_s, 0.0);
    EXPECT_EQ(old.champion.individual.result.weight_over_foot_s, 0.0);

    RunFile resumed = RunFile::resume(path_);
    EXPECT_EQ(read_run_file(path_).schema_version, run_file_schema_version);
    resumed.append_stats(1, stats_record(1, 10));
    resumed.flush();
    const RunContents again = read_run_file(path_);
    EXPECT_EQ(again.schema_version, run_file_schema_version);
    EXPECT_EQ(again.stats[1].back().generation, 2); // the new row's, 10 / 5
    EXPECT_EQ(again.stats[1].front().generation, 0);
}

TEST_F(RunFileTest, FileMissingAFieldIsRefusedNamingIt) {
    RunFile::create(path_, full_metadata(), 1, false);
    expect_python(R"(
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    del f["demes/0/stats"]
    f["demes/0/stats"] = np.zeros(0, dtype=[("tournament", "<i8")])
print("ok")
)",
                  {path_.string()});
    EXPECT_EQ(io_error_of([&] { read_run_file(path_); }),
              "cannot read " + path_.string() + ": /demes/0/stats: no field 'generation'");
}

TEST_F(RunFileTest, NonFiniteNumbersAreRefusedAndNotStored) {
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    deme::StatsRecord stats = stats_record(1, 3);
    stats.mean = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(io_error_of([&] { file.append_stats(1, stats); }),
              "cannot write " + path_.string() +
                  ": /demes/1/stats: tournament 3: mean is nan (a run file stores finite "
                  "numbers only)");

    ChampionRecord champion = champion_record(0, 2, 1.0);
    champion.individual.result.fitness = std::numeric_limits<double>::infinity();
    EXPECT_EQ(io_error_of([&] { file.add_champion(champion); }),
              "cannot write " + path_.string() +
                  ": /demes/0/champions: tournament 2: fitness is inf (a run file stores finite "
                  "numbers only)");
    champion = champion_record(0, 2, 1.0);
    champion.individual.result.energy_j = -std::numeric_limits<double>::infinity();
    EXPECT_NE(io_error_of([&] { file.add_champion(champion); }).find("energy_j is -inf"),
              std::string::npos);
    champion = champion_record(0, 2, 1.0);
    champion.individual.reals = {1.0, std::nan("")};
    EXPECT_NE(io_error_of([&] { file.add_champion(champion); }).find("real 2 is nan"),
              std::string::npos);
    EXPECT_NE(io_error_of([&] {
                  file.append_migration({1, 0, 1, 5, std::numeric_limits<double>::infinity()});
              }).find("/migrations: 0 → 1 arriving at tournament 0: fitness is inf"),
              std::string::npos);

    file.flush();
    const RunContents c = read_run_file(path_);
    EXPECT_TRUE(c.stats[1].empty());
    EXPECT_TRUE(c.champions[0].empty());
    EXPECT_TRUE(c.migrations.empty());
    EXPECT_FALSE(c.has_champion);
}

TEST_F(RunFileTest, InvalidChampionProgramIsRefused) {
    RunFile file = RunFile::create(path_, full_metadata(), 1, false);
    ChampionRecord champion = champion_record(0, 0, 1.0);
    champion.individual.program.push_back({1, 2, 1, 60}); // r60 is a sensor in ode
    const std::string message = io_error_of([&] { file.add_champion(champion); });
    EXPECT_NE(message.find("/demes/0/champions: tournament 0: program: instruction 4: dst r60"),
              std::string::npos)
        << message;
    file.flush();
    EXPECT_TRUE(read_run_file(path_).champions[0].empty());
}

TEST_F(RunFileTest, RecordsOutOfOrderAreRefused) {
    RunFile file = RunFile::create(path_, full_metadata(), 1, false);
    file.append_stats(0, stats_record(0, 10));
    EXPECT_NE(io_error_of([&] {
                  file.append_stats(0, stats_record(0, 10));
              }).find("tournament 10 comes after tournament 10"),
              std::string::npos);
    file.add_champion(champion_record(0, 10, 1.0));
    EXPECT_NE(io_error_of([&] {
                  file.add_champion(champion_record(0, 9, 2.0));
              }).find("tournament 9 comes after tournament 10"),
              std::string::npos);
    file.add_champion(champion_record(0, 10, 2.0)); // two champions in one tournament
    EXPECT_THROW(file.append_stats(1, stats_record(1, 0)), std::out_of_range);
    file.flush();
    const RunContents c = read_run_file(path_);
    EXPECT_EQ(c.stats[0].size(), 1u);
    EXPECT_EQ(c.champions[0].size(), 2u);
}

TEST_F(RunFileTest, OverallChampionIsTheFittestAndTheEarliestOnTies) {
    RunFile file = RunFile::create(path_, full_metadata(), 3, false);
    file.add_champion(champion_record(2, 5, 7.0));
    file.add_champion(champion_record(1, 5, 7.0)); // same tournament, lower deme: wins
    EXPECT_EQ(file.champion().deme, 1);
    file.add_champion(champion_record(2, 6, 7.0)); // later: does not
    EXPECT_EQ(file.champion().deme, 1);
    file.add_champion(champion_record(0, 9, 7.5)); // fitter: wins
    EXPECT_EQ(file.champion().deme, 0);
    file.flush();
    EXPECT_EQ(text(read_run_file(path_).champion), text(champion_record(0, 9, 7.5)));
    // Resume recomputes it by the same rule from what is kept.
    file.commit_checkpoint(0, 0);
    file.commit_checkpoint(1, 100);
    file.commit_checkpoint(2, 100);
    file.flush();
    const RunFile resumed = RunFile::resume(path_);
    EXPECT_EQ(text(resumed.champion()), text(champion_record(1, 5, 7.0)));
}

TEST_F(RunFileTest, WithTheSupportAnnealedTheOverallChampionIsOfTheLatestStage) {
    // Two stages of 10 tournaments: 0–9 held, 10–19 at half, from 20 on no support.
    const deme::SupportSchedule schedule{.anneal_tournaments = 20, .stages = 2};
    RunFile file = RunFile::create(path_, full_metadata(), 2, false, schedule);
    file.add_champion(champion_record(0, 0, 9.0));
    file.add_champion(champion_record(1, 10, 4.0)); // less fit, but under less support: wins
    EXPECT_EQ(file.champion().deme, 1);
    file.add_champion(champion_record(0, 19, 5.0)); // same stage, fitter: wins
    EXPECT_EQ(text(file.champion()), text(champion_record(0, 19, 5.0)));
    file.add_champion(champion_record(1, 20, 0.5)); // no support: wins
    EXPECT_EQ(text(file.champion()), text(champion_record(1, 20, 0.5)));
    file.flush();
    EXPECT_EQ(text(read_run_file(path_).champion), text(champion_record(1, 20, 0.5)));
    // Resume recomputes it by the same rule from what is kept.
    file.commit_checkpoint(0, 100);
    file.commit_checkpoint(1, 15);
    file.flush();
    EXPECT_EQ(text(RunFile::resume(path_, schedule).champion()), text(champion_record(0, 19, 5.0)));
    // Without the schedule the fittest would be chosen: the rule above is the schedule's.
    EXPECT_EQ(text(RunFile::resume(path_).champion()), text(champion_record(0, 0, 9.0)));
}

// A process that exits at once: its PID then belongs to no process (for a while).
pid_t dead_pid() {
    pid_t pid = 0;
    const char* argv[] = {"/bin/true", nullptr};
    EXPECT_EQ(::posix_spawn(&pid, "/bin/true", nullptr, nullptr, const_cast<char**>(argv), environ),
              0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

TEST_F(RunFileTest, LeftoverTemporaryOfAKilledWriterIsRemovedAndDoesNotBreakAFlush) {
    const std::string stale = ".run.h5.tmp-" + std::to_string(dead_pid()) + "-0";
    const std::string live = ".run.h5.tmp-1-0"; // PID 1 runs: it may be writing
    std::ofstream(dir_.path() / stale) << "half an HDF5 file";
    std::ofstream(dir_.path() / live) << "half an HDF5 file";
    RunFile file = RunFile::create(path_, full_metadata(), 1, false);
    file.append_stats(0, stats_record(0, 1));
    file.flush();
    EXPECT_EQ(read_run_file(path_).stats[0].size(), 1u);
    EXPECT_EQ(files(), (std::vector<std::string>{".run.h5.spare", live, "run.h5"}));
}

TEST_F(RunFileTest, FlushesAppendInPlaceAndKeepOnlyTheSparesMissingRowsInMemory) {
    // 4 demes, 120 flushes: each adds a stats row per deme, and now and then a champion,
    // a migration, a flag change and a checkpoint; what is expected is kept here.
    constexpr int demes = 4;
    RunFile file = RunFile::create(path_, full_metadata(), demes, false);
    RunContents expected;
    expected.metadata = full_metadata();
    expected.stats.resize(demes);
    expected.champions.resize(demes);
    expected.checkpoints.assign(demes, -1);
    expected.late_migrants.assign(demes, 0);
    expected.rejected_messages.assign(demes, 0);
    std::size_t most_in_memory = 0;
    for (std::int64_t t = 0; t < 120; ++t) {
        for (int k = 0; k < demes; ++k) {
            file.append_stats(k, stats_record(k, t));
            expected.stats[static_cast<std::size_t>(k)].push_back(stats_record(k, t));
        }
        if (t % 7 == 0) {
            const int k = static_cast<int>(t / 7) % demes;
            const ChampionRecord c = champion_record(k, t, static_cast<double>(t));
            file.add_champion(c);
            expected.champions[static_cast<std::size_t>(k)].push_back(c);
            expected.champion = c; // each is fitter than the last
            expected.has_champion = true;
        }
        if (t % 3 == 0) {
            const int destination = static_cast<int>(t / 3) % demes;
            const MigrationRecord m{t,           (destination + 1) % demes,
                                    destination, static_cast<std::uint64_t>(1000 + t),
                                    1.0,         t,
                                    false};
            file.append_migration(m);
            expected.migrations.push_back(m);
        }
        if (t % 11 == 10) {
            // Deme 1's best descends from every third of its migrants: rows already in
            // both copies change, and rows still in memory.
            std::vector<std::uint64_t> ancestors;
            for (MigrationRecord& m : expected.migrations) {
                if (m.destination == 1) {
                    m.produced_best = (m.id / 3) % 2 == static_cast<std::uint64_t>(t % 2);
                    if (m.produced_best) {
                        ancestors.push_back(m.id);
                    }
                }
            }
            file.mark_produced_best(1, ancestors);
        }
        if (t % 20 == 19) {
            for (int k = 0; k < demes; ++k) {
                file.commit_checkpoint(k, t);
                expected.checkpoints[static_cast<std::size_t>(k)] = t;
            }
            file.set_migrant_totals(2, t, 1);
            expected.late_migrants[2] = t;
            expected.rejected_messages[2] = 1;
        }
        file.flush();
        most_in_memory = std::max(most_in_memory, file.rows_in_memory());
        if (t % 40 == 0 || t == 119) {
            ASSERT_EQ(text(read_run_file(path_)), text(expected)) << "after flush " << t;
        }
    }
    // At most two flushes' rows: 4 stats rows, a champion and a migration each.
    EXPECT_LE(most_in_memory, 12u);
    // The file does not grow by what its updates freed: no bigger than the same run
    // written at once (a resume writes it anew) by more than a little.
    const auto in_place = fs::file_size(path_);
    const RunFile resumed = RunFile::resume(path_);
    const auto at_once = fs::file_size(path_);
    std::cout << "[ in place ] " << in_place << " bytes; written at once " << at_once << "\n";
    EXPECT_LE(in_place, 2 * at_once + 64 * 1024);
}

TEST_F(RunFileTest, AFlushRemakesASpareThatIsGoneOrDamaged) {
    RunFile file = RunFile::create(path_, full_metadata(), 1, false);
    const fs::path spare = RunFile::spare_of(path_);
    EXPECT_EQ(spare.filename(), ".run.h5.spare");
    std::vector<deme::StatsRecord> expected;
    const auto add_and_check = [&](std::int64_t t) {
        file.append_stats(0, stats_record(0, t));
        expected.push_back(stats_record(0, t));
        file.flush();
        EXPECT_EQ(text(read_run_file(path_).stats[0]), text(expected)) << t;
    };
    add_and_check(0);
    add_and_check(1);
    fs::remove(spare);
    add_and_check(2);
    std::ofstream(spare, std::ios::trunc) << "not an HDF5 file";
    add_and_check(3);
    fs::resize_file(spare, 100); // a copy cut short
    add_and_check(4);
    add_and_check(5);
}

TEST_F(RunFileTest, WithoutNameSwapsTheSpareIsRenamedOverTheFileAndMadeAgain) {
    // Every file system here has RENAME_EXCHANGE; the writer is told to act as
    // without it, as on one that lacks it.
    set_name_swap_for_tests(false);
    struct Restore {
        ~Restore() { set_name_swap_for_tests(true); }
    } restore;
    RunFile file = RunFile::create(path_, full_metadata(), 2, false);
    std::vector<deme::StatsRecord> expected;
    for (std::int64_t t = 0; t < 5; ++t) {
        file.append_stats(1, stats_record(1, t));
        expected.push_back(stats_record(1, t));
        file.commit_checkpoint(1, t);
        file.flush();
        const RunContents read = read_run_file(path_);
        EXPECT_EQ(text(read.stats[1]), text(expected)) << t;
        EXPECT_EQ(read.checkpoints[1], t);
        // Renamed over the file: no spare until the next flush copies it.
        EXPECT_FALSE(fs::exists(RunFile::spare_of(path_))) << t;
    }
    EXPECT_EQ(file.rows_in_memory(), 0u); // the file holds every row, and there is no spare
}

TEST_F(RunFileTest, AReaderHoldingTheFileOpenKeepsReadingWhatItOpened) {
    // A notebook that keeps the file open while the run goes on: HDF5's lock on the
    // copy it holds makes the writer make a new spare instead of writing into it.
    RunFile file = RunFile::create(path_, full_metadata(), 1, false);
    for (std::int64_t t = 0; t < 3; ++t) {
        file.append_stats(0, stats_record(0, t));
        file.flush();
    }
    const fs::path opened = dir_.path() / "opened";
    const fs::path go = dir_.path() / "go";
    std::pair<int, std::string> reader;
    std::thread thread([&] {
        reader = run_python(dir_.path(), R"(
import os, sys, time, h5py
path, opened, go = sys.argv[1:]
with h5py.File(path, "r") as f:
    first = list(f["demes/0/stats"]["tournament"])
    open(opened, "w").close()
    while not os.path.exists(go):
        time.sleep(0.01)
    again = list(f["demes/0/stats"]["tournament"])
assert first == again == [0, 1, 2], (first, again)
print("ok")
)",
                            {path_.string(), opened.string(), go.string()});
    });
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(opened) && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    for (std::int64_t t = 3; t < 6; ++t) {
        file.append_stats(0, stats_record(0, t));
        file.flush();
    }
    std::ofstream(go).close();
    thread.join();
    EXPECT_EQ(reader.first, 0) << reader.second;
    EXPECT_EQ(read_run_file(path_).stats[0].size(), 6u);
}

// A child process with its stdout in a pipe.
struct Child {
    pid_t pid = -1;
    int out = -1;
};

Child spawn_writer(const fs::path& path) {
    int fds[2];
    EXPECT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    const std::string program = STRIDER_RUN_FILE_WRITER;
    const std::string argument = path.string();
    char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(argument.c_str()),
                    nullptr};
    Child child;
    EXPECT_EQ(::posix_spawn(&child.pid, program.c_str(), &actions, nullptr, argv, environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    child.out = fds[0];
    return child;
}

// Reads what is there (waiting up to `timeout_ms`); false at end of file.
bool read_some(int fd, std::string& into, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) {
        return true;
    }
    char buffer[4096];
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got <= 0) {
        return false;
    }
    into.append(buffer, static_cast<std::size_t>(got));
    return true;
}

// The last complete line's number: the last tournament the writer said it flushed.
std::int64_t last_flushed(const std::string& output) {
    const auto end = output.rfind('\n');
    if (end == std::string::npos) {
        return 0;
    }
    const auto begin = output.rfind('\n', end - 1);
    return std::stoll(output.substr(begin == std::string::npos ? 0 : begin + 1, end));
}

// For each FILE PRINTED pair: the stats tournaments are 1…n with no gap, n ≥ PRINTED.
const char* const check_killed = R"(
import sys
import h5py
import numpy as np

args = sys.argv[1:]
counts = []
for path, printed in zip(args[0::2], args[1::2]):
    with h5py.File(path, "r") as f:
        assert f.attrs["format"] == "strider-run"
        t = f["demes/0/stats"]["tournament"]
        n = len(t)
        assert np.array_equal(t, np.arange(1, n + 1)), (path, t)
        assert np.array_equal(f["demes/0/stats"]["best"], 0.5 * t), path
        assert n >= int(printed), (path, n, printed)
        assert len(f["demes/0/champions"]) == n // 25, path
        counts.append(n)
print(" ".join(str(n) for n in counts))
)";

TEST_F(RunFileTest, WriterKilledAtRandomMomentsLeavesEveryFlushedRecord) {
    lgp::Rng rng(20260301);
    constexpr int kills = 14;
    std::vector<std::string> arguments;
    std::vector<std::int64_t> printed;
    std::vector<int> delays;
    for (int i = 0; i < kills; ++i) {
        // Each writer starts afresh (the file is removed; any temporary is not).
        fs::remove(path_);
        // One kill at once (before or during create), the others after 20–400 ms.
        const int delay_ms = i == 0 ? 0 : rng.uniform_int(20, 400);
        const Child child = spawn_writer(path_);
        std::string output;
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms);
        while (std::chrono::steady_clock::now() < deadline) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (!read_some(child.out, output, static_cast<int>(left.count()) + 1)) {
                break;
            }
        }
        ASSERT_EQ(::kill(child.pid, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the writer ended by itself, status " << status << ": " << output;
        while (read_some(child.out, output, 1000)) {
        }
        ::close(child.out);
        const std::int64_t flushed = last_flushed(output);
        if (!fs::exists(path_)) {
            // Killed before its first flush: nothing was promised.
            EXPECT_EQ(flushed, 0) << "kill " << i;
            continue;
        }
        // Kept for one h5py check of all of them; read back here too.
        const fs::path kept = dir_.path() / ("killed-" + std::to_string(i) + ".h5");
        fs::copy_file(path_, kept);
        const RunContents read = read_run_file(kept);
        ASSERT_GE(static_cast<std::int64_t>(read.stats[0].size()), flushed) << "kill " << i;
        for (std::size_t j = 0; j < read.stats[0].size(); ++j) {
            ASSERT_EQ(read.stats[0][j].tournament, static_cast<std::int64_t>(j + 1));
        }
        arguments.push_back(kept.string());
        arguments.push_back(std::to_string(flushed));
        printed.push_back(flushed);
        delays.push_back(delay_ms);
    }
    ASSERT_GE(printed.size(), 10u);
    const auto [status, output] = run_python(dir_.path(), check_killed, arguments);
    ASSERT_EQ(status, 0) << output;
    std::istringstream counts(output);
    std::cout << "[ kill -9 ] delay ms / printed as flushed / tournaments in the file:";
    for (std::size_t i = 0; i < printed.size(); ++i) {
        std::int64_t n = 0;
        counts >> n;
        std::cout << " " << delays[i] << "/" << printed[i] << "/" << n;
    }
    std::cout << "\n";
    // Writers did flush records: the test saw more than empty files.
    EXPECT_GT(*std::max_element(printed.begin(), printed.end()), 10);

    // A killed writer's temporary (if it left one) does not break the next run's
    // flushes, and the next run removes it.
    RunFile file = RunFile::create(path_, full_metadata(), 1, true);
    for (std::int64_t t = 1; t <= 3; ++t) {
        file.append_stats(0, stats_record(0, t));
        file.flush();
    }
    EXPECT_EQ(read_run_file(path_).stats[0].size(), 3u);
    for (const std::string& name : files()) {
        EXPECT_FALSE(name.starts_with(".run.h5.tmp-")) << name;
    }
}

} // namespace
} // namespace strider::io
