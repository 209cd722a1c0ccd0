// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of checkpoints: exact round trips, atomic writing, and every kind of damage
// refused with a CheckpointError, never a crash.

#include "io/checkpoint.hpp"

#include "hash/fnv1a.hpp"
#include "io/checkpoint_serialization.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/validate.hpp"
#include "record_text.hpp"
#include "support/hex.hpp"
#include "support/temp_dir.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace strider::io {
namespace {

namespace fs = std::filesystem;
using test::text;

deme::Individual individual(int i) {
    deme::Individual in;
    in.id = (3ULL << 48) | static_cast<std::uint64_t>(i + 1);
    in.parents = {static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(i + 7)};
    in.birth_tournament = 10 * i;
    in.origin_deme = i % 2 == 0 ? 3 : 1;
    for (int j = 0; j <= i; ++j) {
        in.program.push_back({static_cast<std::uint8_t>(1 + j), static_cast<std::uint8_t>(67 - j),
                              static_cast<std::uint8_t>(1 + j % 7),
                              static_cast<std::uint8_t>(27 + j)});
    }
    in.reals = i % 2 == 0 ? std::vector<double>{} : std::vector<double>{0.1 * i, -1e-310, 1e300};
    control::EpisodeResult& r = in.result;
    r.fitness = 1.0 / 3.0 + i;
    r.steps = 4000 - i;
    r.duration_s = 35.991 - 0.009 * i;
    r.distance_m = 0.7 * i - 0.2;
    r.mean_speed_mps = r.distance_m / r.duration_s;
    r.energy_j = 512.25 * i;
    r.termination = static_cast<sim::Termination>(i % sim::termination_count);
    r.fell = i % 3 == 1;
    r.blew_up = i % 5 == 4;
    r.state_hash = 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(i + 1);
    // The first step forward: none for every other.
    if (i % 2 == 1) {
        r.first_step_ahead_s = 0.25 * i + 0.002;
    }
    r.weight_over_foot_s = 0.5 * i + 0.125;
    // Novelty search's path of the centre of mass: none for every third.
    for (int j = 0; j < 2 * (i % 3); ++j) {
        r.behaviour.push_back(0.1 * j - 1e-300 * i);
    }
    // Migrants that arrived in deme 3 and that it descends from: none for the first.
    for (int j = 0; j < i; ++j) {
        in.arrived_ancestors.push_back((static_cast<std::uint64_t>(j + 1) << 48) | (5 * j + 1));
    }
    return in;
}

Checkpoint sample() {
    Checkpoint c;
    c.header.strider_version = "0.1.0";
    c.header.git_hash = "0123456789abcdef";
    c.header.config_hash = config_hash("[world]\ndt = 0.009\n");
    c.header.ranks = 4;
    c.header.tournament = 1234;
    c.header.wall_seconds = 56.75;
    deme::DemeState& s = c.state;
    s.deme_id = 3;
    for (int i = 0; i < 5; ++i) {
        s.population.push_back(individual(i));
    }
    lgp::Rng rng(42, 3);
    rng();
    s.rng = rng.state();
    s.counters = {1234, 2470, 2000, 470, 8000000, {1500, 700, 200, 60, 10}, 12, 9, 617};
    s.next_serial = 2475;
    s.champion = individual(4);
    s.novelty.behaviours = {{{0.25, -1.5, 1e-310}}, {{}}, {{3.0, 4.0}}};
    s.novelty.added = 7;
    return c;
}

// A payload as write_checkpoint makes it, for frames the writer would refuse to make.
std::string payload_of(const Checkpoint& c) {
    std::ostringstream stream(std::ios::binary);
    {
        boost::archive::binary_oarchive archive(stream);
        archive << c;
    }
    return std::move(stream).str();
}

void put_le(std::string& out, std::uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) {
        out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
    }
}

// A well-formed frame around `payload`: magic, version, length, checksum.
std::string frame(const std::string& payload, std::uint32_t version = checkpoint_format_version) {
    std::string bytes = "STRIDERC";
    put_le(bytes, version, 4);
    put_le(bytes, payload.size(), 8);
    put_le(bytes, hash::fnv1a(payload), 8);
    return bytes + payload;
}

// The names in `folder`, sorted.
std::vector<std::string> names_in(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

class CheckpointTest : public ::testing::Test {
protected:
    void write_bytes(const std::string& bytes) const {
        fs::create_directories(path_.parent_path());
        std::ofstream out(path_, std::ios::binary);
        out << bytes;
        ASSERT_TRUE(out.flush()) << path_;
    }
    std::string read_bytes() const {
        std::ifstream in(path_, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    // The message of the CheckpointError reading the file gives, or "" when none.
    std::string error() const {
        try {
            read_checkpoint(path_, lgp::ode_layout());
        } catch (const CheckpointError& e) {
            return e.what();
        }
        return "";
    }
    std::string reason(const std::string& text) const {
        return "cannot read checkpoint " + path_.string() + ": " + text;
    }

    testing::TempDir dir_{"strider_checkpoint_test"};
    fs::path run_ = dir_.path() / "run.h5";
    fs::path path_ = checkpoint_path(run_, 3, 1234);
};

TEST_F(CheckpointTest, RoundTripGivesAnEqualState) {
    const Checkpoint written = sample();
    write_checkpoint(path_, written);
    const Checkpoint read = read_checkpoint(path_, lgp::ode_layout());
    EXPECT_EQ(text(read.state), text(written.state));
    EXPECT_EQ(read.state.rng, written.state.rng);
    // Arrived ancestors, empty or not, come back as they were.
    EXPECT_TRUE(read.state.population[0].arrived_ancestors.empty());
    ASSERT_EQ(written.state.population[2].arrived_ancestors.size(), 2u);
    EXPECT_EQ(read.state.population[2].arrived_ancestors,
              written.state.population[2].arrived_ancestors);
    EXPECT_EQ(read.state.champion.arrived_ancestors, written.state.champion.arrived_ancestors);
    // Behaviours and the novelty archive, empty or not, too.
    ASSERT_EQ(read.state.population[2].result.behaviour.size(), 4u);
    EXPECT_EQ(read.state.population[2].result.behaviour,
              written.state.population[2].result.behaviour);
    ASSERT_EQ(read.state.novelty.behaviours.size(), 3u);
    EXPECT_EQ(read.state.novelty.behaviours[0].values, written.state.novelty.behaviours[0].values);
    EXPECT_TRUE(read.state.novelty.behaviours[1].values.empty());
    EXPECT_EQ(read.state.novelty.added, 7u);
    EXPECT_EQ(read.header.format_version, checkpoint_format_version);
    EXPECT_EQ(read.header.strider_version, "0.1.0");
    EXPECT_EQ(read.header.git_hash, "0123456789abcdef");
    EXPECT_EQ(read.header.config_hash, written.header.config_hash);
    EXPECT_EQ(read.header.ranks, 4);
    EXPECT_EQ(read.header.tournament, 1234);
    EXPECT_EQ(read.header.wall_seconds, 56.75);
    // The generator continues the same stream.
    lgp::Rng a(0), b(0);
    a.set_state(written.state.rng);
    b.set_state(read.state.rng);
    EXPECT_EQ(a(), b());
}

TEST_F(CheckpointTest, BytesInMemoryAreTheFileAndReadAsIt) {
    const Checkpoint written = sample();
    write_checkpoint(path_, written);
    const std::string bytes = checkpoint_bytes(written);
    EXPECT_EQ(bytes, read_bytes());
    const Checkpoint read = read_checkpoint_bytes(bytes, "memory.bin", lgp::ode_layout());
    EXPECT_EQ(text(read.state), text(written.state));
    EXPECT_EQ(read.header.tournament, 1234);
    // Refusals name what the caller calls the bytes.
    try {
        read_checkpoint_bytes(bytes.substr(0, 20), "memory.bin", lgp::ode_layout());
        FAIL() << "a truncated checkpoint was read";
    } catch (const CheckpointError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot read checkpoint memory.bin: truncated: 20 bytes, the frame alone is 28");
    }
}

TEST_F(CheckpointTest, CountersOfClassVersionZeroLoadWithNoGenerationsAndNoReuse) {
    // Counters {7, 21, 15, 6, 4000, {1, 2, 3, 4, 5}, 2, 3} as Strider wrote them before
    // generational replacement (class version 0, without `generations`).
    const std::string hex = "160000000000000073657269616c697a6174696f6e3a3a617263686976651200"
                            "04080408010000000000000000070000000000000015000000000000000f0000"
                            "00000000000600000000000000a00f0000000000000000000000050000000000"
                            "0000010000000000000002000000000000000300000000000000040000000000"
                            "0000050000000000000002000000000000000300000000000000";
    std::istringstream stream(testing::from_hex(hex), std::ios::binary);
    deme::Counters c;
    {
        boost::archive::binary_iarchive archive(stream);
        archive >> c;
    }
    deme::Counters expected{7, 21, 15, 6, 4000, {1, 2, 3, 4, 5}, 2, 3, 0, 0, 0};
    EXPECT_EQ(text(c), text(expected));
}

TEST_F(CheckpointTest, AStateOfClassVersionZeroLoadsWithNoBehaviourAndAnEmptyArchive) {
    // A checkpoint as Strider wrote it before novelty search (DemeState and EpisodeResult
    // of class version 0): deme 0 of a quick.toml run of P = 4 after tournament 2.
    const std::string hex = "535452494445524301000000f90300000000000065fe5f9beab536b616000000"
                            "0000000073657269616c697a6174696f6e3a3a61726368697665120004080408"
                            "0100000000000000000000000000010000000500000000000000302e312e300c"
                            "000000000000003065353566336561643666614a6548cce31002680100000002"
                            "00000000000000caafd01bafbf993f0000000000000000000400000000000000"
                            "0001000000080000000000000000000000000200000000000000060000000000"
                            "0000030000000000000002000000000000000000000001000000000000000935"
                            "011f00000000000000000000000000c4e8f59703cc2e400b00000000000000f1"
                            "d24d621058b93f00c0970e10271ebf49ecdb49250953bfbcc871bb567dd63f00"
                            "00007d5d4ac64cae289900000000000000000600000000000000020000000000"
                            "0000010000000000000003000000000000000100000000000000000000000100"
                            "0000000000001e1d01300000000000000000c4e8f59703cc2e400b0000000000"
                            "0000f1d24d621058b93f00c0970e10271ebf49ecdb49250953bfbcc871bb567d"
                            "d63f0000007d5d4ac64cae289900000000000000000300000000000000020000"
                            "0000000000000000000000000000000000000000000000000000000000000000"
                            "0001000000000000001a3b072f0000000000000000c4e8f59703cc2e400b0000"
                            "0000000000f1d24d621058b93f00c0970e10271ebf49ecdb49250953bfbcc871"
                            "bb567dd63f0000007d5d4ac64cae289900000000000000000700000000000000"
                            "0200000000000000060000000000000003000000000000000200000000000000"
                            "0000000001000000000000004325031b0000000000000000c4e8f59703cc2e40"
                            "0b00000000000000f1d24d621058b93f00c0970e10271ebf49ecdb49250953bf"
                            "bcc871bb567dd63f0000007d5d4ac64cae289900000000000000000000000000"
                            "04000000000000007b2acd3bb3cdec89e4ad44ad3dd869ee28f27a2c2f201389"
                            "671c3a4a1c3148de000200000002000000000000000800000000000000040000"
                            "000000000004000000000000002c000000000000000000000000080000000000"
                            "0000080000000000000000000000000000000000000000000000000000000000"
                            "0000000000000000000000000000000000000000000000000000000000000000"
                            "0000000000000000000000000000000000000000000000000000020000000000"
                            "0000160000000000000009000000000000000100000000000000020000000000"
                            "0000000000000000000000000000000000000000000000000000000000000100"
                            "0000000000001e1d01300000000000000000c4e8f59703cc2e400b0000000000"
                            "0000f1d24d621058b93f00c0970e10271ebf49ecdb49250953bfbcc871bb567d"
                            "d63f0000007d5d4ac64cae28990000000000000000";
    const Checkpoint c =
        read_checkpoint_bytes(testing::from_hex(hex), "deme-0.t2.bin", lgp::ode_layout());
    EXPECT_EQ(c.header.tournament, 2);
    ASSERT_EQ(c.state.population.size(), 4u);
    for (const deme::Individual& in : c.state.population) {
        EXPECT_TRUE(in.result.behaviour.empty());
        EXPECT_FALSE(in.result.first_step_ahead_s.has_value());
        EXPECT_EQ(in.result.weight_over_foot_s, 0.0);
        EXPECT_GT(in.result.steps, 0);
    }
    EXPECT_TRUE(c.state.novelty.behaviours.empty());
    EXPECT_EQ(c.state.novelty.added, 0u);
    // Written again, it is read back as the same state.
    EXPECT_EQ(text(read_checkpoint_bytes(checkpoint_bytes(c), "again", lgp::ode_layout()).state),
              text(c.state));
}

TEST_F(CheckpointTest, PathIsBesideTheRunFileAndNamesDemeAndTournament) {
    EXPECT_EQ(checkpoint_path("out/run.h5", 2, 1000),
              fs::path("out/run.h5.checkpoint/deme-2.t1000.bin"));
    EXPECT_EQ(checkpoint_path("run.h5", 0, 0), fs::path("run.h5.checkpoint/deme-0.t0.bin"));
    EXPECT_EQ(checkpoint_folder("out/run.h5"), fs::path("out/run.h5.checkpoint"));
    EXPECT_EQ(path_.parent_path(), checkpoint_folder(run_));
    EXPECT_THROW(checkpoint_path(run_, -1, 0), std::invalid_argument);
    EXPECT_THROW(checkpoint_path(run_, 0, -1), std::invalid_argument);
}

TEST_F(CheckpointTest, ConfigHashIsFnv1aOfTheText) {
    EXPECT_EQ(config_hash(""), 14695981039346656037ULL);
    EXPECT_EQ(config_hash("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_NE(config_hash("[run]\nseed = 1\n"), config_hash("[run]\nseed = 2\n"));
}

TEST_F(CheckpointTest, WritingReplacesAtomicallyAndLeavesNoTemporary) {
    Checkpoint c = sample();
    write_checkpoint(path_, c); // makes RUN.checkpoint/
    c.header.wall_seconds = 60.5;
    write_checkpoint(path_, c);
    EXPECT_EQ(names_in(checkpoint_folder(run_)), std::vector<std::string>{"deme-3.t1234.bin"});
    EXPECT_EQ(read_checkpoint(path_, lgp::ode_layout()).header.wall_seconds, 60.5);
}

TEST_F(CheckpointTest, RemovingOlderCheckpointsKeepsNewerOnesOtherDemesAndOtherFiles) {
    const fs::path folder = checkpoint_folder(run_);
    fs::create_directories(folder);
    std::vector<std::string> created;
    for (const int deme : {0, 1, 10}) {
        for (const std::int64_t t : {0, 1000, 2000, 3000}) {
            created.push_back(checkpoint_path(run_, deme, t).filename().string());
        }
    }
    // Temporaries of killed writers, and names that only look like checkpoints.
    const std::vector<std::string> others = {
        ".deme-1.t1000.bin.tmp-4242-0", // deme 1, older: removed
        ".deme-1.t3000.bin.tmp-4242-1", // deme 1, newer: may be being written
        ".deme-0.t0.bin.tmp-4242-2",    // another deme's
        "deme-1.t01000.bin",            // not a name checkpoint_path gives
        "deme-1.t1000.bin.bak",         // nor these
        "deme-1.t-5.bin",
        "deme-1.bin",
        ".deme-1.t1000.bin.tmp-x",
        "notes.txt"};
    created.insert(created.end(), others.begin(), others.end());
    for (const std::string& name : created) {
        std::ofstream(folder / name) << name;
    }
    // A link whose target is gone is an entry like any other.
    fs::create_symlink(folder / "gone", folder / "deme-1.t500.bin");

    remove_checkpoints_before(run_, 1, 2000);

    std::vector<std::string> expected;
    for (const std::string& name : created) {
        if (name != "deme-1.t0.bin" && name != "deme-1.t1000.bin" &&
            name != ".deme-1.t1000.bin.tmp-4242-0") {
            expected.push_back(name);
        }
    }
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(names_in(folder), expected);
    // Nothing older is left: a second call removes nothing and does not fail.
    remove_checkpoints_before(run_, 1, 2000);
    EXPECT_EQ(names_in(folder), expected);
}

TEST_F(CheckpointTest, OneListingRemovesTheOlderCheckpointsOfManyDemes) {
    const fs::path folder = checkpoint_folder(run_);
    fs::create_directories(folder);
    for (int deme = 0; deme < 3; ++deme) {
        for (const std::int64_t t : {0, 100, 200}) {
            std::ofstream(checkpoint_path(run_, deme, t)) << t;
        }
    }
    // Deme 0 keeps 200, deme 1 keeps 100 and 200, deme 2 (not named) keeps all.
    remove_checkpoints_before(run_, std::map<int, std::int64_t>{{0, 200}, {1, 100}});
    EXPECT_EQ(names_in(folder),
              (std::vector<std::string>{"deme-0.t200.bin", "deme-1.t100.bin", "deme-1.t200.bin",
                                        "deme-2.t0.bin", "deme-2.t100.bin", "deme-2.t200.bin"}));
}

TEST_F(CheckpointTest, RemovingCheckpointsThatVanishMeanwhileIsNoError) {
    // Two processes (here threads) remove the same old files at once: each sees files
    // in its listing that the other has removed by the time it gets to them.
    const fs::path folder = checkpoint_folder(run_);
    fs::create_directories(folder);
    for (std::int64_t t = 0; t < 2000; ++t) {
        std::ofstream(checkpoint_path(run_, 0, t)) << t;
    }
    std::vector<std::string> failures(4);
    std::vector<std::thread> removers;
    for (std::size_t i = 0; i < failures.size(); ++i) {
        removers.emplace_back([&, i] {
            try {
                remove_checkpoints_before(run_, 0, 1999);
            } catch (const std::exception& e) {
                failures[i] = e.what();
            }
        });
    }
    for (std::thread& t : removers) {
        t.join();
    }
    EXPECT_EQ(failures, std::vector<std::string>(4));
    EXPECT_EQ(names_in(folder), std::vector<std::string>{"deme-0.t1999.bin"});
}

TEST_F(CheckpointTest, RemovingCheckpointsFromAMissingFolderIsAnIoError) {
    try {
        remove_checkpoints_before(run_, 0, 10);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot remove old checkpoints in " +
                                             checkpoint_folder(run_).string() +
                                             ": No such file or directory");
    }
}

TEST_F(CheckpointTest, WritingRefusesAStateThatCouldNotBeRead) {
    Checkpoint c = sample();
    c.state.population[2].result.fitness = std::numeric_limits<double>::quiet_NaN();
    try {
        write_checkpoint(path_, c);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write checkpoint " + path_.string() + ": population[2] (id " +
                      std::to_string(c.state.population[2].id) + "): fitness is not finite");
    }
    EXPECT_FALSE(fs::exists(path_));
}

TEST_F(CheckpointTest, MissingFileIsRefused) {
    EXPECT_EQ(error(), reason("No such file or directory"));
}

TEST_F(CheckpointTest, EveryTruncationIsRefused) {
    write_checkpoint(path_, sample());
    const std::string whole = read_bytes();
    ASSERT_GT(whole.size(), 28u);
    for (std::size_t length = 0; length < whole.size(); ++length) {
        write_bytes(whole.substr(0, length));
        const std::string message = error();
        ASSERT_FALSE(message.empty()) << "length " << length;
        if (length >= 28) {
            ASSERT_EQ(message, reason("truncated: " + std::to_string(length - 28) +
                                      " payload bytes, the frame says " +
                                      std::to_string(whole.size() - 28)));
        }
    }
    write_bytes(whole.substr(0, 5));
    EXPECT_EQ(error(), reason("truncated: 5 bytes, the frame alone is 28"));
    write_bytes(whole + "x");
    EXPECT_EQ(error(),
              reason("trailing bytes: " + std::to_string(whole.size() - 27) +
                     " payload bytes, the frame says " + std::to_string(whole.size() - 28)));
}

TEST_F(CheckpointTest, FlippedByteAnywhereIsRefused) {
    write_checkpoint(path_, sample());
    const std::string whole = read_bytes();
    for (std::size_t at = 0; at < whole.size(); ++at) {
        for (const unsigned char mask : {0x01, 0x80, 0xff}) {
            std::string damaged = whole;
            damaged[at] = static_cast<char>(damaged[at] ^ mask);
            write_bytes(damaged);
            ASSERT_FALSE(error().empty()) << "byte " << at << " ^ " << int{mask};
        }
    }
    std::string damaged = whole;
    damaged[whole.size() / 2] ^= 0x10;
    write_bytes(damaged);
    EXPECT_EQ(error(), reason("corrupt: the payload's checksum does not match"));
}

TEST_F(CheckpointTest, WrongMagicIsRefused) {
    write_checkpoint(path_, sample());
    std::string bytes = read_bytes();
    bytes.replace(0, 8, "STRIDERX");
    write_bytes(bytes);
    EXPECT_EQ(error(), reason("not a Strider checkpoint (no STRIDERC magic)"));
    write_bytes("\x89HDF\r\n\x1a\n");
    EXPECT_EQ(error(), reason("not a Strider checkpoint (no STRIDERC magic)"));
}

TEST_F(CheckpointTest, OtherFormatVersionIsRefused) {
    write_bytes(frame(payload_of(sample()), checkpoint_format_version + 1));
    EXPECT_EQ(error(), reason("format version 2, this Strider reads 1"));
    write_bytes(frame(payload_of(sample()), 0));
    EXPECT_EQ(error(), reason("format version 0, this Strider reads 1"));
}

TEST_F(CheckpointTest, ValidFrameHoldingAnInvalidProgramIsRefused) {
    Checkpoint c = sample();
    c.state.population[1].program[0].dst = 60; // r60 is a sensor register in ode
    write_checkpoint(path_, c);                // the writer knows no layout
    EXPECT_EQ(error(), reason("population[1] (id " + std::to_string(c.state.population[1].id) +
                              "): program: instruction 1: " +
                              lgp::instruction_error({1, 67, 1, 60}, lgp::ode_layout())));
    c = sample();
    c.state.champion.program.push_back({1, 1, 8, 30}); // op 8 does not exist
    write_checkpoint(path_, c);
    EXPECT_NE(error().find("champion (id "), std::string::npos) << error();
}

TEST_F(CheckpointTest, ValidFrameHoldingBadContentsIsRefused) {
    const std::vector<std::pair<std::function<void(Checkpoint&)>, std::string>> cases = {
        {[](Checkpoint& c) { c.state.population.clear(); }, "the population is empty"},
        {[](Checkpoint& c) {
             c.state.population[0].result.energy_j = std::numeric_limits<double>::infinity();
         },
         "population[0] (id " + std::to_string(individual(0).id) + "): energy_j is not finite"},
        {[](Checkpoint& c) {
             c.state.champion.reals = {1.0, std::nan("")};
         },
         "champion (id " + std::to_string(individual(4).id) + "): real 2 is not finite"},
        {[](Checkpoint& c) {
             c.state.population[3].arrived_ancestors = {9, 4};
         },
         "population[3] (id " + std::to_string(individual(3).id) +
             "): arrived ancestors are not strictly ascending"},
        {[](Checkpoint& c) {
             c.state.rng = {0, 0, 0, 0};
         },
         "the generator state is all zero"},
        {[](Checkpoint& c) { c.state.population[2].result.behaviour[3] = std::nan(""); },
         "population[2] (id " + std::to_string(individual(2).id) +
             "): behaviour value 4 is not finite"},
        {[](Checkpoint& c) { c.state.population[1].result.first_step_ahead_s = INFINITY; },
         "population[1] (id " + std::to_string(individual(1).id) +
             "): first_step_ahead_s is not finite"},
        {[](Checkpoint& c) { c.state.population[2].result.weight_over_foot_s = std::nan(""); },
         "population[2] (id " + std::to_string(individual(2).id) +
             "): weight_over_foot_s is not finite"},
        {[](Checkpoint& c) { c.state.novelty.behaviours[2].values[1] = -INFINITY; },
         "novelty archive[2]: a value is not finite"},
        {[](Checkpoint& c) { c.state.counters.cache_hits = -1; }, "a counter is negative"},
        {[](Checkpoint& c) { c.state.counters.generations = -1; }, "a counter is negative"},
        {[](Checkpoint& c) { c.header.tournament = 7; },
         "the header says tournament 7, the deme's counters 1234"},
    };
    for (const auto& [damage, expected] : cases) {
        Checkpoint c = sample();
        damage(c);
        write_bytes(frame(payload_of(c)));
        EXPECT_EQ(error(), reason(expected));
    }
}

TEST_F(CheckpointTest, MoreArrivedAncestorsThanTheBoundAreNeitherWrittenNorRead) {
    Checkpoint c = sample();
    std::vector<std::uint64_t>& ids = c.state.champion.arrived_ancestors;
    ids.resize(deme::max_arrived_ancestors + 1);
    std::iota(ids.begin(), ids.end(), std::uint64_t{1});
    const std::string too_many = std::to_string(ids.size()) + " arrived ancestors, at most " +
                                 std::to_string(deme::max_arrived_ancestors);
    try {
        write_checkpoint(path_, c);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write checkpoint " + path_.string() + ": champion (id " +
                      std::to_string(c.state.champion.id) + "): " + too_many);
    }
    // A file that holds them anyway is refused as the set's size is loaded.
    write_bytes(frame(payload_of(c)));
    EXPECT_EQ(error(), reason("cannot deserialise the payload: a size in it is too large"));
}

TEST_F(CheckpointTest, TerminationCodeOutOfRangeIsRefused) {
    Checkpoint c = sample();
    std::string payload = payload_of(c);
    // Find the one termination byte by difference: only population[0]'s changes.
    c.state.population[0].result.termination = sim::Termination::blow_up;
    const std::string other = payload_of(c);
    ASSERT_EQ(payload.size(), other.size());
    std::size_t at = 0;
    while (payload[at] == other[at]) {
        ++at;
    }
    payload[at] = 9;
    write_bytes(frame(payload));
    EXPECT_EQ(error(), reason("cannot deserialise the payload: termination code 9 is not one "
                              "of 0…7"));
}

TEST_F(CheckpointTest, ForgedHugeSizeIsRefusedWithoutAllocatingIt) {
    Checkpoint c = sample();
    c.header.git_hash = "GITHASH-MARKER";
    std::string payload = payload_of(c);
    // The string's size (u64) stands just before its bytes: claim 2^62 of them.
    const std::size_t at = payload.find("GITHASH-MARKER");
    ASSERT_NE(at, std::string::npos);
    ASSERT_GE(at, 8u);
    for (int i = 0; i < 8; ++i) {
        payload[at - 8 + static_cast<std::size_t>(i)] = static_cast<char>(i == 7 ? 0x40 : 0);
    }
    write_bytes(frame(payload));
    EXPECT_NE(error().find("cannot deserialise the payload"), std::string::npos) << error();
}

TEST_F(CheckpointTest, RandomBytesAreRefused) {
    lgp::Rng rng(7);
    for (int i = 0; i < 200; ++i) {
        std::string bytes(static_cast<std::size_t>(rng.uniform_int(0, 3000)), '\0');
        for (char& b : bytes) {
            b = static_cast<char>(rng.below(256));
        }
        // Half of them behind the magic, so that the later checks see them too.
        if (i % 2 == 1) {
            bytes.insert(0, "STRIDERC");
        }
        write_bytes(bytes);
        const std::string message = error();
        ASSERT_FALSE(message.empty()) << "case " << i;
        ASSERT_EQ(message.find("No such file"), std::string::npos) << message;
    }
}

TEST_F(CheckpointTest, ValidFrameAroundRandomBytesIsRefused) {
    lgp::Rng rng(11);
    const std::string good = payload_of(sample());
    int read = 0;
    int refused = 0;
    for (int i = 0; i < 300; ++i) {
        std::string payload;
        if (i % 3 == 0) {
            // Pure noise.
            payload.resize(static_cast<std::size_t>(rng.uniform_int(0, 2000)));
            for (char& b : payload) {
                b = static_cast<char>(rng.below(256));
            }
        } else {
            // A real archive with a few bytes changed: sizes and versions go wrong.
            payload = good;
            for (int k = 0; k < 1 + i % 4; ++k) {
                payload[rng.below(payload.size())] = static_cast<char>(rng.below(256));
            }
            if (payload == good) {
                continue;
            }
        }
        write_bytes(frame(payload));
        // Either refused, or (when the change hit only a value) read as a valid state.
        try {
            read_checkpoint(path_, lgp::ode_layout());
            ++read;
        } catch (const CheckpointError& e) {
            ASSERT_EQ(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
            ++refused;
        }
    }
    EXPECT_GT(refused, 150) << read << " read as valid";
    write_bytes(frame("definitely not an archive"));
    EXPECT_EQ(error(), reason("the payload is not a Boost binary archive"));
    // Boost's own header: a signature behind a length that Boost would allocate.
    std::string forged = good;
    forged[7] = 0x40;
    write_bytes(frame(forged));
    EXPECT_EQ(error(), reason("the payload is not a Boost binary archive"));
    forged = good.substr(0, 40) + "x"; // the header, then too little
    write_bytes(frame(forged));
    EXPECT_NE(error().find("cannot deserialise the payload"), std::string::npos) << error();
    write_bytes(frame(good + "extra"));
    EXPECT_EQ(error(), reason("the payload has bytes after the archive"));
}

} // namespace
} // namespace strider::io
