// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the trajectory file: its layout read with h5py as a notebook would, and safe replacing.

#include "io/trajectory_file.hpp"
#include "support/python.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace strider::io {
namespace {

namespace fs = std::filesystem;
using testing::run_python;

// A trajectory whose every number follows from (sample i, column j), with values exact
// in binary so that Python can recompute them bit for bit.
sim::Trajectory synthetic(std::size_t samples, std::size_t dofs) {
    sim::Trajectory t;
    t.model = "humanoid26";
    for (std::size_t j = 0; j < dofs; ++j) {
        t.dof_names.push_back("dof_" + std::to_string(j + 1));
    }
    t.dt = 0.009;
    t.every = 4;
    // A skeleton of three bodies in a chain: pelvis → thigh → shank.
    t.body_names = {"pelvis", "left_thigh", "left_shank"};
    t.joint_names = {"left_hip", "left_knee"};
    t.joint_bodies = {{0, 1}, {1, 2}};
    for (std::size_t i = 0; i < samples; ++i) {
        sim::TrajectorySample s;
        const double x = static_cast<double>(i);
        s.step = static_cast<std::int64_t>(4 * (i + 1));
        s.time = static_cast<double>(s.step) * t.dt;
        s.centre_of_mass = {x * 0.25, 0.5, 0.75};
        s.pelvis = {x * 0.25, -0.125, 0.8125};
        s.left_foot = {x * 0.5, 0.0625, 0.03125};
        s.right_foot = {x * 0.5 + 0.25, -0.0625, 0.03125};
        for (std::size_t j = 0; j < dofs; ++j) {
            s.joint_angles.push_back(x * 0.0078125 - static_cast<double>(j) * 0.125);
        }
        s.foot_contact = {static_cast<std::uint8_t>(i % 2), static_cast<std::uint8_t>(i % 3 == 0)};
        for (std::size_t b = 0; b < 3; ++b) {
            const double z = 1.0 - 0.25 * static_cast<double>(b);
            s.body_positions.push_back({x * 0.25, 0.125 * static_cast<double>(b), z});
        }
        for (std::size_t j = 0; j < 2; ++j) {
            const double z = 0.875 - 0.25 * static_cast<double>(j);
            s.joint_anchors.push_back({x * 0.25 + 0.0625, -0.5 * static_cast<double>(j), z});
        }
        t.samples.push_back(s);
    }
    return t;
}

// Checks the whole layout against synthetic(N, D): what docs/trajectory-format.md promises.
const char* const check_layout = R"(
import sys
import h5py
import numpy as np

N, D = int(sys.argv[2]), int(sys.argv[3])
with h5py.File(sys.argv[1], "r") as f:
    assert list(f["h5md"].attrs["version"]) == [1, 1], f["h5md"].attrs["version"]
    assert f["h5md/creator"].attrs["name"] == "strider"
    assert isinstance(f["h5md/creator"].attrs["version"], str)
    assert isinstance(f["h5md/author"].attrs["name"], str)
    assert f.attrs["model"] == "humanoid26"
    assert f.attrs["dt"] == 0.009
    assert f.attrs["every"] == 4
    assert f.attrs["program"] == "55 51 3 42\n"
    assert f.attrs["config"] == "[world]\ndt = 0.009\n"
    names = f["dof_names"].asstr()[()]
    assert list(names) == ["dof_%d" % (j + 1) for j in range(D)], names

    bodies = f["body_names"]
    assert list(bodies.asstr()[()]) == ["pelvis", "left_thigh", "left_shank"], bodies[()]
    assert list(f["joint_names"].asstr()[()]) == ["left_hip", "left_knee"]
    pairs = f["joint_bodies"]
    assert pairs.dtype == np.int64 and pairs.shape == (2, 2), (pairs.dtype, pairs.shape)
    assert pairs[()].tolist() == [[0, 1], [1, 2]], pairs[()]
    assert pairs.attrs["columns"] == "parent, child"

    assert sorted(f["observables"].keys()) == sorted([
        "centre_of_mass", "pelvis", "left_foot", "right_foot", "joint_angles", "foot_contact",
        "body_positions", "joint_anchors"])
    step = 4 * (np.arange(N) + 1)
    x = np.arange(N, dtype=float)
    expected = {
        "centre_of_mass": np.stack([x * 0.25, np.full(N, 0.5), np.full(N, 0.75)], axis=1),
        "pelvis": np.stack([x * 0.25, np.full(N, -0.125), np.full(N, 0.8125)], axis=1),
        "left_foot": np.stack([x * 0.5, np.full(N, 0.0625), np.full(N, 0.03125)], axis=1),
        "right_foot": np.stack([x * 0.5 + 0.25, np.full(N, -0.0625), np.full(N, 0.03125)], axis=1),
        "joint_angles": x[:, None] * 0.0078125 - np.arange(D)[None, :] * 0.125,
        "body_positions": np.stack([
            np.stack([x * 0.25, np.full(N, 0.125 * b), np.full(N, 1.0 - 0.25 * b)], axis=1)
            for b in range(3)], axis=1),
        "joint_anchors": np.stack([
            np.stack([x * 0.25 + 0.0625, np.full(N, -0.5 * j), np.full(N, 0.875 - 0.25 * j)],
                     axis=1)
            for j in range(2)], axis=1),
    }
    for name, value in expected.items():
        g = f["observables"][name]
        assert g["step"].dtype == np.int64 and g["step"].shape == (N,), name
        assert np.array_equal(g["step"][()], step), name
        assert g["time"].dtype == np.float64 and g["time"].shape == (N,), name
        assert np.array_equal(g["time"][()], step * 0.009), name
        assert g["time"].attrs["unit"] == "s"
        v = g["value"]
        assert v.dtype == np.float64 and v.shape == value.shape, (name, v.shape)
        assert np.array_equal(v[()], value), name
        assert v.attrs["unit"] == ("rad" if name == "joint_angles" else "m")

    contact = f["observables/foot_contact/value"]
    assert contact.dtype == np.uint8 and contact.shape == (N, 2), contact.shape
    i = np.arange(N)
    assert np.array_equal(contact[()], np.stack([i % 2, i % 3 == 0], axis=1).astype(np.uint8))
    assert np.array_equal(f["observables/foot_contact/step"][()], step)
print("ok")
)";

class TrajectoryFileTest : public ::testing::Test {
protected:
    // Files in the test folder other than the check script: nothing may be left behind.
    std::vector<std::string> files_in(const fs::path& folder) const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (entry.path().filename() != "check.py") {
                names.push_back(entry.path().filename().string());
            }
        }
        std::sort(names.begin(), names.end());
        return names;
    }
    void expect_layout(const fs::path& path, std::size_t n, std::size_t d) {
        const auto [status, output] = run_python(
            dir_.path(), check_layout, {path.string(), std::to_string(n), std::to_string(d)});
        EXPECT_EQ(status, 0) << output;
        EXPECT_EQ(output, "ok\n");
    }

    const std::map<std::string, std::string> attributes_ = {{"program", "55 51 3 42\n"},
                                                            {"config", "[world]\ndt = 0.009\n"}};
    testing::TempDir dir_{"strider_trajectory_test"};
};

TEST_F(TrajectoryFileTest, H5pyReadsTheLayoutAndValuesExactly) {
    const fs::path path = dir_.path() / "walk.h5";
    write_trajectory(path, synthetic(5, 26), attributes_);
    expect_layout(path, 5, 26);
    EXPECT_EQ(files_in(dir_.path()), std::vector<std::string>{"walk.h5"});
}

TEST_F(TrajectoryFileTest, LongTrajectoryIsCompressedAndExact) {
    // A whole 36 s episode sampled every step: 4000 samples, chunked and deflated.
    const fs::path path = dir_.path() / "long.h5";
    write_trajectory(path, synthetic(4000, 26), attributes_);
    expect_layout(path, 4000, 26);
}

TEST_F(TrajectoryFileTest, EmptyTrajectoryHasZeroRows) {
    const fs::path path = dir_.path() / "empty.h5";
    write_trajectory(path, synthetic(0, 26), attributes_);
    expect_layout(path, 0, 26);
}

TEST_F(TrajectoryFileTest, ReplacesAnExistingFile) {
    const fs::path path = dir_.path() / "walk.h5";
    std::ofstream(path) << "not an HDF5 file";
    write_trajectory(path, synthetic(3, 4), attributes_);
    expect_layout(path, 3, 4);
    write_trajectory(path, synthetic(2, 4), attributes_);
    expect_layout(path, 2, 4);
    EXPECT_EQ(files_in(dir_.path()), std::vector<std::string>{"walk.h5"});
}

TEST_F(TrajectoryFileTest, MissingFolderGivesIoErrorAndLeavesNothing) {
    const fs::path path = dir_.path() / "no_such_folder" / "walk.h5";
    try {
        write_trajectory(path, synthetic(3, 4));
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + path.string() + ": folder " +
                                             path.parent_path().string() + " does not exist");
    }
    EXPECT_TRUE(files_in(dir_.path()).empty());
}

TEST_F(TrajectoryFileTest, FolderPathGivesIoErrorAndLeavesItAlone) {
    const fs::path folder = dir_.path() / "out";
    fs::create_directory(folder);
    EXPECT_THROW(check_writable(folder), IoError);
    try {
        write_trajectory(folder, synthetic(3, 4));
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + folder.string() + ": is a folder");
    }
    EXPECT_TRUE(fs::is_directory(folder));
    EXPECT_EQ(files_in(dir_.path()), std::vector<std::string>{"out"});
    EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(TrajectoryFileTest, CheckWritableAcceptsANewFileInAnExistingFolder) {
    EXPECT_NO_THROW(check_writable(dir_.path() / "new.h5"));
    EXPECT_NO_THROW(check_writable("relative-name.h5")); // in the working folder
    EXPECT_THROW(check_writable(dir_.path() / "missing" / "new.h5"), IoError);
    EXPECT_FALSE(fs::exists(dir_.path() / "new.h5")); // checking creates nothing
}

TEST_F(TrajectoryFileTest, MismatchedJointAnglesAreRefusedBeforeWriting) {
    sim::Trajectory t = synthetic(3, 4);
    t.samples[1].joint_angles.pop_back();
    const fs::path path = dir_.path() / "walk.h5";
    try {
        write_trajectory(path, t);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + path.string() +
                                             ": sample 1 has 3 joint angles, expected 4 (one "
                                             "per dof name)");
    }
    EXPECT_TRUE(files_in(dir_.path()).empty());
}

TEST_F(TrajectoryFileTest, MismatchedSkeletonCountsAreRefusedBeforeWriting) {
    const fs::path path = dir_.path() / "walk.h5";
    const auto message = [&](const sim::Trajectory& t) {
        try {
            write_trajectory(path, t);
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("no IoError");
    };
    const std::string prefix = "cannot write " + path.string() + ": ";

    sim::Trajectory t = synthetic(3, 4);
    t.samples[2].body_positions.push_back({0.0, 0.0, 0.0});
    EXPECT_EQ(message(t), prefix + "sample 2 has 4 body positions, expected 3 (one per body name)");

    t = synthetic(3, 4);
    t.samples[0].joint_anchors.pop_back();
    EXPECT_EQ(message(t), prefix + "sample 0 has 1 joint anchors, expected 2 (one per joint name)");

    t = synthetic(3, 4);
    t.joint_bodies.pop_back();
    EXPECT_EQ(message(t), prefix + "1 joint body pairs, expected 2 (one per joint name)");

    t = synthetic(3, 4);
    t.joint_bodies[1][1] = 3;
    EXPECT_EQ(message(t), prefix + "joint left_knee names body 3, not one of the 3 body names");
    t.joint_bodies[1][1] = -1;
    EXPECT_EQ(message(t), prefix + "joint left_knee names body -1, not one of the 3 body names");

    EXPECT_TRUE(files_in(dir_.path()).empty());
}

TEST_F(TrajectoryFileTest, ReservedAttributeNameIsRefused) {
    const fs::path path = dir_.path() / "walk.h5";
    EXPECT_THROW(write_trajectory(path, synthetic(1, 1), {{"dt", "0.01"}}), IoError);
    EXPECT_TRUE(files_in(dir_.path()).empty());
}

} // namespace
} // namespace strider::io
