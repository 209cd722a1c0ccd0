// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writing a trajectory as H5MD-style HDF5: h5md/, the names, observables/<quantity>/.

#include "io/trajectory_file.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <set>
#include <tuple>
#include <vector>

// The creator version written into every file; the build should define it as the project's.
#ifndef STRIDER_VERSION
#define STRIDER_VERSION "unknown"
#endif

namespace strider::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void cannot_write(const fs::path& path, const std::string& reason) {
    throw IoError("cannot write " + path.string() + ": " + reason);
}

// Root attributes the writer sets itself; the caller's attributes may not reuse them.
const std::set<std::string, std::less<>> reserved_attributes = {"model", "dt", "every"};

// An observable of H5MD: step and time of each sample, and the values, one row of shape
// `row_shape` per sample (N × columns, or N × bodies × 3).
template <class T>
void write_observable(const hdf5::Group& observables, const char* name,
                      const sim::Trajectory& trajectory, const std::vector<hsize_t>& row_shape,
                      const char* unit,
                      const std::function<void(const sim::TrajectorySample&, T*)>& row) {
    const std::size_t n = trajectory.samples.size();
    std::size_t row_size = 1;
    for (const hsize_t d : row_shape) {
        row_size *= static_cast<std::size_t>(d);
    }
    std::vector<std::int64_t> steps(n);
    std::vector<double> times(n);
    std::vector<T> values(n * row_size);
    for (std::size_t i = 0; i < n; ++i) {
        steps[i] = trajectory.samples[i].step;
        times[i] = trajectory.samples[i].time;
        row(trajectory.samples[i], values.data() + i * row_size);
    }
    const hdf5::Group group = observables.create_group(name);
    group.write_dataset<std::int64_t>("step", steps, {n});
    group.write_dataset<double>("time", times, {n}).write_attribute("unit", "s");
    std::vector<hsize_t> dims = {n};
    dims.insert(dims.end(), row_shape.begin(), row_shape.end());
    const hdf5::Dataset value = group.write_dataset<T>("value", values, dims);
    if (unit != nullptr) {
        value.write_attribute("unit", unit);
    }
}

void write_vec3(const hdf5::Group& observables, const char* name, const sim::Trajectory& trajectory,
                sim::Vec3 sim::TrajectorySample::*member) {
    write_observable<double>(observables, name, trajectory, {3}, "m",
                             [member](const sim::TrajectorySample& s, double* out) {
                                 std::copy((s.*member).begin(), (s.*member).end(), out);
                             });
}

// One position per body or joint each sample: value (N, count, 3).
void write_vec3s(const hdf5::Group& observables, const char* name,
                 const sim::Trajectory& trajectory, std::size_t count,
                 std::vector<sim::Vec3> sim::TrajectorySample::*member) {
    write_observable<double>(observables, name, trajectory, {count, 3}, "m",
                             [member](const sim::TrajectorySample& s, double* out) {
                                 for (const sim::Vec3& p : s.*member) {
                                     out = std::copy(p.begin(), p.end(), out);
                                 }
                             });
}

void write_contents(const hdf5::File& file, const sim::Trajectory& trajectory,
                    const std::map<std::string, std::string>& attributes) {
    const hdf5::Group root = file.root();
    root.write_attribute("model", trajectory.model);
    root.write_attribute("dt", trajectory.dt);
    root.write_attribute("every", trajectory.every);
    for (const auto& [name, value] : attributes) {
        root.write_attribute(name, value);
    }

    // H5MD 1.1: version, author (required) and creator; units are SI.
    {
        const hdf5::Group h5md = root.create_group("h5md");
        const std::array<std::int64_t, 2> version = {1, 1};
        h5md.write_attribute("version", version);
        const char* user = std::getenv("USER");
        h5md.create_group("author").write_attribute("name", user != nullptr ? user : "unknown");
        const hdf5::Group creator = h5md.create_group("creator");
        creator.write_attribute("name", "strider");
        creator.write_attribute("version", STRIDER_VERSION);
        const hdf5::Group units = h5md.create_group("modules").create_group("units");
        const std::array<std::int64_t, 2> units_version = {1, 0};
        units.write_attribute("version", units_version);
        units.write_attribute("system", "SI");
    }

    root.write_strings("dof_names", trajectory.dof_names);
    root.write_strings("body_names", trajectory.body_names);
    root.write_strings("joint_names", trajectory.joint_names);
    std::vector<std::int64_t> joint_bodies;
    for (const auto& [parent, child] : trajectory.joint_bodies) {
        joint_bodies.push_back(parent);
        joint_bodies.push_back(child);
    }
    root.write_dataset<std::int64_t>("joint_bodies", joint_bodies,
                                     {trajectory.joint_bodies.size(), 2})
        .write_attribute("columns", "parent, child");

    const hdf5::Group observables = root.create_group("observables");
    write_vec3(observables, "centre_of_mass", trajectory, &sim::TrajectorySample::centre_of_mass);
    write_vec3(observables, "pelvis", trajectory, &sim::TrajectorySample::pelvis);
    write_vec3(observables, "left_foot", trajectory, &sim::TrajectorySample::left_foot);
    write_vec3(observables, "right_foot", trajectory, &sim::TrajectorySample::right_foot);
    write_observable<double>(observables, "joint_angles", trajectory, {trajectory.dof_names.size()},
                             "rad", [](const sim::TrajectorySample& s, double* out) {
                                 std::copy(s.joint_angles.begin(), s.joint_angles.end(), out);
                             });
    write_observable<std::uint8_t>(observables, "foot_contact", trajectory, {2}, nullptr,
                                   [](const sim::TrajectorySample& s, std::uint8_t* out) {
                                       out[0] = s.foot_contact[0];
                                       out[1] = s.foot_contact[1];
                                   });
    write_vec3s(observables, "body_positions", trajectory, trajectory.body_names.size(),
                &sim::TrajectorySample::body_positions);
    write_vec3s(observables, "joint_anchors", trajectory, trajectory.joint_names.size(),
                &sim::TrajectorySample::joint_anchors);
}

// What would make the file wrong rather than unwritable, checked before any file exists.
void check_contents(const fs::path& path, const sim::Trajectory& trajectory,
                    const std::map<std::string, std::string>& attributes) {
    for (const auto& [name, value] : attributes) {
        if (reserved_attributes.contains(name)) {
            cannot_write(path, "attribute '" + name + "' is the writer's own (model, dt, every)");
        }
        if (name.empty() || name == "h5md" || name.find('/') != std::string::npos) {
            cannot_write(path, "attribute name '" + name + "' is not allowed");
        }
    }
    const std::size_t bodies = trajectory.body_names.size();
    const std::size_t joints = trajectory.joint_names.size();
    if (trajectory.joint_bodies.size() != joints) {
        std::string reason = std::to_string(trajectory.joint_bodies.size());
        reason += " joint body pairs, expected ";
        reason += std::to_string(joints);
        reason += " (one per joint name)";
        cannot_write(path, reason);
    }
    for (std::size_t j = 0; j < joints; ++j) {
        for (const std::int64_t b : trajectory.joint_bodies[j]) {
            if (b < 0 || static_cast<std::size_t>(b) >= bodies) {
                std::string reason = "joint ";
                reason += trajectory.joint_names[j];
                reason += " names body ";
                reason += std::to_string(b);
                reason += ", not one of the ";
                reason += std::to_string(bodies);
                reason += " body names";
                cannot_write(path, reason);
            }
        }
    }
    // Every sample has one row per name; the counts are checked in this order.
    const std::array<std::tuple<const char*, std::size_t, const char*>, 3> counts = {
        std::tuple{"joint angles", trajectory.dof_names.size(), "dof name"},
        std::tuple{"body positions", bodies, "body name"},
        std::tuple{"joint anchors", joints, "joint name"}};
    for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
        const sim::TrajectorySample& s = trajectory.samples[i];
        const std::array<std::size_t, 3> got = {s.joint_angles.size(), s.body_positions.size(),
                                                s.joint_anchors.size()};
        for (std::size_t k = 0; k < counts.size(); ++k) {
            const auto& [what, expected, per] = counts[k];
            if (got[k] != expected) {
                std::string reason = "sample ";
                reason += std::to_string(i);
                reason += " has ";
                reason += std::to_string(got[k]);
                reason += " ";
                reason += what;
                reason += ", expected ";
                reason += std::to_string(expected);
                reason += " (one per ";
                reason += per;
                reason += ")";
                cannot_write(path, reason);
            }
        }
    }
}

} // namespace

void write_trajectory(const fs::path& path, const sim::Trajectory& trajectory,
                      const std::map<std::string, std::string>& attributes) {
    check_writable(path);
    check_contents(path, trajectory, attributes);
    // Errors name `path`, the file the user asked for, not the temporary one.
    replace_file(path, [&](const fs::path& temporary) {
        const hdf5::File file = hdf5::File::create_in_memory(path.string());
        write_contents(file, trajectory, attributes);
        write_bytes(temporary, file.image(), path);
    });
}

} // namespace strider::io
