// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writing a trajectory as H5MD-style HDF5: h5md/, dof_names, observables/<quantity>/.

#include "io/trajectory_file.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <set>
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

// An observable of H5MD: step and time of each sample, and the values (N × columns).
template <class T>
void write_observable(const hdf5::Group& observables, const char* name,
                      const sim::Trajectory& trajectory, std::size_t columns, const char* unit,
                      const std::function<void(const sim::TrajectorySample&, T*)>& row) {
    const std::size_t n = trajectory.samples.size();
    std::vector<std::int64_t> steps(n);
    std::vector<double> times(n);
    std::vector<T> values(n * columns);
    for (std::size_t i = 0; i < n; ++i) {
        steps[i] = trajectory.samples[i].step;
        times[i] = trajectory.samples[i].time;
        row(trajectory.samples[i], values.data() + i * columns);
    }
    const hdf5::Group group = observables.create_group(name);
    group.write_dataset<std::int64_t>("step", steps, {n});
    group.write_dataset<double>("time", times, {n}).write_attribute("unit", "s");
    const hdf5::Dataset value = group.write_dataset<T>("value", values, {n, columns});
    if (unit != nullptr) {
        value.write_attribute("unit", unit);
    }
}

void write_vec3(const hdf5::Group& observables, const char* name, const sim::Trajectory& trajectory,
                sim::Vec3 sim::TrajectorySample::*member) {
    write_observable<double>(observables, name, trajectory, 3, "m",
                             [member](const sim::TrajectorySample& s, double* out) {
                                 std::copy((s.*member).begin(), (s.*member).end(), out);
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

    const hdf5::Group observables = root.create_group("observables");
    write_vec3(observables, "centre_of_mass", trajectory, &sim::TrajectorySample::centre_of_mass);
    write_vec3(observables, "pelvis", trajectory, &sim::TrajectorySample::pelvis);
    write_vec3(observables, "left_foot", trajectory, &sim::TrajectorySample::left_foot);
    write_vec3(observables, "right_foot", trajectory, &sim::TrajectorySample::right_foot);
    write_observable<double>(observables, "joint_angles", trajectory, trajectory.dof_names.size(),
                             "rad", [](const sim::TrajectorySample& s, double* out) {
                                 std::copy(s.joint_angles.begin(), s.joint_angles.end(), out);
                             });
    write_observable<std::uint8_t>(observables, "foot_contact", trajectory, 2, nullptr,
                                   [](const sim::TrajectorySample& s, std::uint8_t* out) {
                                       out[0] = s.foot_contact[0];
                                       out[1] = s.foot_contact[1];
                                   });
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
    const std::size_t dofs = trajectory.dof_names.size();
    for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
        const std::size_t got = trajectory.samples[i].joint_angles.size();
        if (got != dofs) {
            cannot_write(path, "sample " + std::to_string(i) + " has " + std::to_string(got) +
                                   " joint angles, expected " + std::to_string(dofs) +
                                   " (one per dof name)");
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
        hdf5::File file = hdf5::File::create(temporary, path.string());
        write_contents(file, trajectory, attributes);
        file.close();
    });
}

} // namespace strider::io
