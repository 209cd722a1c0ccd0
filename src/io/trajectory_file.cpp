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

// Every body's orientation each sample: value (N, bodies, 4), quaternions w, x, y, z.
void write_orientations(const hdf5::Group& observables, const sim::Trajectory& trajectory) {
    write_observable<double>(observables, "body_orientations", trajectory,
                             {trajectory.body_names.size(), 4}, nullptr,
                             [](const sim::TrajectorySample& s, double* out) {
                                 for (const sim::Quaternion& q : s.body_orientations) {
                                     out = std::copy(q.begin(), q.end(), out);
                                 }
                             });
}

// shapes/: one row per collision shape, the body it belongs to, its kind, size and offset.
void write_shapes(const hdf5::Group& root, const std::vector<sim::BodyShape>& shapes) {
    const hdf5::Group group = root.create_group("shapes");
    std::vector<std::int64_t> bodies;
    std::vector<std::string> kinds;
    std::vector<double> sizes;
    std::vector<double> offsets;
    for (const sim::BodyShape& shape : shapes) {
        bodies.push_back(shape.body);
        kinds.emplace_back(shape.kind == sim::BodyShape::Kind::box ? "box" : "capsule");
        sizes.insert(sizes.end(), shape.size.begin(), shape.size.end());
        offsets.insert(offsets.end(), shape.offset.begin(), shape.offset.end());
    }
    group.write_dataset<std::int64_t>("body", bodies, {shapes.size()});
    group.write_strings("kind", kinds);
    group.write_dataset<double>("size", sizes, {shapes.size(), 3}).write_attribute("unit", "m");
    group.write_dataset<double>("offset", offsets, {shapes.size(), 3}).write_attribute("unit", "m");
}

// Whether the samples carry orientations (all of them do, or none).
bool has_orientations(const sim::Trajectory& trajectory) {
    return !trajectory.samples.empty() && !trajectory.samples.front().body_orientations.empty();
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
    if (!trajectory.shapes.empty()) {
        write_shapes(root, trajectory.shapes);
    }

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
    if (has_orientations(trajectory)) {
        write_orientations(observables, trajectory);
    }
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
    for (const sim::BodyShape& shape : trajectory.shapes) {
        if (shape.body < 0 || static_cast<std::size_t>(shape.body) >= bodies) {
            cannot_write(path, "a shape names body " + std::to_string(shape.body) +
                                   ", not one of the " + std::to_string(bodies) + " body names");
        }
    }
    // Every sample has one row per name; the counts are checked in this order. Orientations
    // are optional, but then for every sample or none.
    const std::size_t orientations = has_orientations(trajectory) ? bodies : 0;
    const std::array<std::tuple<const char*, std::size_t, const char*>, 4> counts = {
        std::tuple{"joint angles", trajectory.dof_names.size(), "dof name"},
        std::tuple{"body positions", bodies, "body name"},
        std::tuple{"joint anchors", joints, "joint name"},
        std::tuple{"body orientations", orientations, "body name, as the first sample"}};
    for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
        const sim::TrajectorySample& s = trajectory.samples[i];
        const std::array<std::size_t, 4> got = {s.joint_angles.size(), s.body_positions.size(),
                                                s.joint_anchors.size(), s.body_orientations.size()};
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

[[noreturn]] void cannot_read(const fs::path& path, const std::string& reason) {
    throw IoError("cannot read " + path.string() + ": " + reason);
}

// An observable's values as rows of `row` numbers (the N samples' rows, flattened); its
// shape must be N × `shape` and its steps those of the first observable read.
template <class T>
std::vector<T> read_observable(const fs::path& path, const hdf5::Group& observables,
                               const std::string& name, const std::vector<hsize_t>& shape,
                               std::vector<std::int64_t>& steps) {
    if (!observables.has(name)) {
        cannot_read(path, "/observables/" + name + ": no such observable");
    }
    const hdf5::Group group = observables.open_group(name);
    std::vector<hsize_t> dims;
    std::vector<std::int64_t> own_steps = group.read_dataset<std::int64_t>("step", dims);
    if (steps.empty()) {
        steps = std::move(own_steps);
    } else if (own_steps != steps) {
        cannot_read(path, "/observables/" + name + "/step: not the steps of the other observables");
    }
    std::vector<T> values = group.read_dataset<T>("value", dims);
    std::vector<hsize_t> expected = {steps.size()};
    expected.insert(expected.end(), shape.begin(), shape.end());
    if (dims != expected) {
        std::string want = std::to_string(steps.size());
        for (const hsize_t d : shape) {
            want += " × " + std::to_string(d);
        }
        cannot_read(path, "/observables/" + name + "/value: not of shape " + want);
    }
    return values;
}

std::vector<sim::Vec3> vec3s(const std::vector<double>& values, std::size_t begin,
                             std::size_t count) {
    std::vector<sim::Vec3> out(count);
    for (std::size_t k = 0; k < count; ++k) {
        std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(begin + 3 * k), 3, out[k].begin());
    }
    return out;
}

// shapes/ into BodyShapes, checked against the number of bodies.
std::vector<sim::BodyShape> read_shapes(const fs::path& path, const hdf5::Group& group,
                                        std::size_t bodies) {
    std::vector<hsize_t> dims;
    const std::vector<std::int64_t> body = group.read_dataset<std::int64_t>("body", dims);
    const std::vector<std::string> kinds = group.read_strings("kind");
    const std::vector<double> sizes = group.read_dataset<double>("size", dims);
    const std::vector<double> offsets = group.read_dataset<double>("offset", dims);
    const std::size_t n = body.size();
    if (kinds.size() != n || sizes.size() != 3 * n || offsets.size() != 3 * n) {
        cannot_read(path, "/shapes: body, kind, size and offset differ in length");
    }
    std::vector<sim::BodyShape> shapes(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (body[i] < 0 || static_cast<std::size_t>(body[i]) >= bodies) {
            cannot_read(path, "/shapes/body: " + std::to_string(body[i]) + " is not a body index");
        }
        if (kinds[i] != "box" && kinds[i] != "capsule") {
            cannot_read(path, "/shapes/kind: '" + kinds[i] + "' is neither box nor capsule");
        }
        shapes[i].body = body[i];
        shapes[i].kind =
            kinds[i] == "box" ? sim::BodyShape::Kind::box : sim::BodyShape::Kind::capsule;
        std::copy_n(sizes.begin() + static_cast<std::ptrdiff_t>(3 * i), 3, shapes[i].size.begin());
        std::copy_n(offsets.begin() + static_cast<std::ptrdiff_t>(3 * i), 3,
                    shapes[i].offset.begin());
    }
    return shapes;
}

} // namespace

bool is_trajectory_file(const fs::path& path) {
    if (!hdf5::is_hdf5(path)) {
        return false;
    }
    const hdf5::File file = hdf5::File::open(path);
    const hdf5::Group root = file.root();
    return root.has("h5md") && root.has("observables");
}

sim::Trajectory read_trajectory(const fs::path& path,
                                std::map<std::string, std::string>* attributes) {
    if (!hdf5::is_hdf5(path)) {
        cannot_read(path, "not an HDF5 file");
    }
    const hdf5::File file = hdf5::File::open(path);
    const hdf5::Group root = file.root();
    if (!root.has("observables") || !root.has("body_names")) {
        cannot_read(path, "not a trajectory file (no observables/ or body_names; "
                          "docs/trajectory-format.md)");
    }
    sim::Trajectory t;
    t.model = root.read_string_attribute("model");
    t.dt = root.read_attribute<double>("dt");
    t.every = root.read_attribute<std::int64_t>("every");
    if (attributes != nullptr) {
        for (const char* name : {"program", "config", "result", "reals"}) {
            if (root.has_attribute(name)) {
                (*attributes)[name] = root.read_string_attribute(name);
            }
        }
    }
    t.dof_names = root.read_strings("dof_names");
    t.body_names = root.read_strings("body_names");
    t.joint_names = root.read_strings("joint_names");
    std::vector<hsize_t> dims;
    const std::vector<std::int64_t> pairs = root.read_dataset<std::int64_t>("joint_bodies", dims);
    if (pairs.size() != 2 * t.joint_names.size()) {
        cannot_read(path, "/joint_bodies: not one (parent, child) pair per joint name");
    }
    const std::size_t bodies = t.body_names.size();
    for (std::size_t j = 0; j < t.joint_names.size(); ++j) {
        for (const std::int64_t b : {pairs[2 * j], pairs[2 * j + 1]}) {
            if (b < 0 || static_cast<std::size_t>(b) >= bodies) {
                cannot_read(path, "/joint_bodies: " + std::to_string(b) + " is not a body index");
            }
        }
        t.joint_bodies.push_back({pairs[2 * j], pairs[2 * j + 1]});
    }
    const std::size_t joints = t.joint_names.size();
    if (root.has("shapes")) {
        t.shapes = read_shapes(path, root.open_group("shapes"), bodies);
    }

    const hdf5::Group obs = root.open_group("observables");
    std::vector<std::int64_t> steps;
    const auto com = read_observable<double>(path, obs, "centre_of_mass", {3}, steps);
    const auto pelvis = read_observable<double>(path, obs, "pelvis", {3}, steps);
    const auto left = read_observable<double>(path, obs, "left_foot", {3}, steps);
    const auto right = read_observable<double>(path, obs, "right_foot", {3}, steps);
    const std::size_t dofs = t.dof_names.size();
    const auto angles = read_observable<double>(path, obs, "joint_angles", {dofs}, steps);
    const auto contact = read_observable<std::uint8_t>(path, obs, "foot_contact", {2}, steps);
    const auto positions = read_observable<double>(path, obs, "body_positions", {bodies, 3}, steps);
    const auto anchors = read_observable<double>(path, obs, "joint_anchors", {joints, 3}, steps);
    std::vector<double> orientations;
    if (obs.has("body_orientations")) {
        orientations = read_observable<double>(path, obs, "body_orientations", {bodies, 4}, steps);
    }
    const std::vector<double> times =
        obs.open_group("centre_of_mass").read_dataset<double>("time", dims);
    if (times.size() != steps.size()) {
        cannot_read(path, "/observables/centre_of_mass/time: not one time per step");
    }

    t.samples.resize(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        sim::TrajectorySample& s = t.samples[i];
        s.step = steps[i];
        s.time = times[i];
        s.centre_of_mass = vec3s(com, 3 * i, 1)[0];
        s.pelvis = vec3s(pelvis, 3 * i, 1)[0];
        s.left_foot = vec3s(left, 3 * i, 1)[0];
        s.right_foot = vec3s(right, 3 * i, 1)[0];
        s.joint_angles.assign(angles.begin() + static_cast<std::ptrdiff_t>(dofs * i),
                              angles.begin() + static_cast<std::ptrdiff_t>(dofs * (i + 1)));
        s.foot_contact = {contact[2 * i], contact[2 * i + 1]};
        s.body_positions = vec3s(positions, 3 * bodies * i, bodies);
        s.joint_anchors = vec3s(anchors, 3 * joints * i, joints);
        if (!orientations.empty()) {
            s.body_orientations.resize(bodies);
            for (std::size_t b = 0; b < bodies; ++b) {
                std::copy_n(orientations.begin() +
                                static_cast<std::ptrdiff_t>(4 * (bodies * i + b)),
                            4, s.body_orientations[b].begin());
            }
        }
    }
    return t;
}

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
