// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Writes a recorded trajectory as an HDF5 file in H5MD style (docs/trajectory-format.md).

#include "io/atomic_file.hpp" // check_writable
#include "io/io_error.hpp"
#include "sim/trajectory.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace strider::io {

// Writes `trajectory` to `path`, replacing it: first to a temporary file beside it,
// then fsynced and renamed, so `path` is either the complete file or untouched. `attributes`
// become string attributes of the root (e.g. program, config); their names may not
// be the root's own (model, dt, every). Throws IoError, also when a sample's joint
// angles, body positions or joint anchors do not match dof_names, body_names or
// joint_names in number, or when joint_bodies does not give each joint two bodies.
void write_trajectory(const std::filesystem::path& path, const sim::Trajectory& trajectory,
                      const std::map<std::string, std::string>& attributes = {});

// Reads a trajectory file back: names, skeleton, shapes and every observable's samples
// (step, time, values); a file written before orientations and shapes has none of them.
// `attributes`, when given, receives the root's string attributes other than model (program,
// config, result, …). Throws IoError naming the file and what is missing or malformed.
sim::Trajectory read_trajectory(const std::filesystem::path& path,
                                std::map<std::string, std::string>* attributes = nullptr);

// Whether `path` is an HDF5 file laid out as a trajectory (has h5md/ and observables/).
bool is_trajectory_file(const std::filesystem::path& path);

// check_writable (io/atomic_file.hpp) checks before an episode that `path` can be
// created, so that a bad --record fails at once.

} // namespace strider::io
