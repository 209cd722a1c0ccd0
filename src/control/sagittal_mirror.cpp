// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The reflection through the sagittal plane, from the DOFs' names.

#include "control/sagittal_mirror.hpp"

#include "sim/sensors.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace strider::control {
namespace {

// humanoid26's DOFs in r1–r26 order (docs/models.md; tests check it against the model).
constexpr std::array<std::string_view, 26> dof_names{
    "right_hip_pitch",    "right_hip_roll",    "right_hip_yaw",        "right_knee_pitch",
    "right_ankle_pitch",  "right_ankle_roll",  "right_toe_pitch",      "left_hip_pitch",
    "left_hip_roll",      "left_hip_yaw",      "left_knee_pitch",      "left_ankle_pitch",
    "left_ankle_roll",    "left_toe_pitch",    "waist_pitch",          "waist_roll",
    "neck_pitch",         "neck_yaw",          "right_shoulder_pitch", "right_shoulder_roll",
    "right_shoulder_yaw", "right_elbow_pitch", "left_shoulder_pitch",  "left_shoulder_roll",
    "left_shoulder_yaw",  "left_elbow_pitch",
};

// The partner's name: right_… ↔ left_…; a trunk DOF is its own.
std::string partner_name(std::string_view name) {
    if (name.starts_with("right_")) {
        return "left_" + std::string(name.substr(6));
    }
    if (name.starts_with("left_")) {
        return "right_" + std::string(name.substr(5));
    }
    return std::string(name);
}

// A reflection through the x–z plane turns a rotation by θ about +y into one by θ about
// +y, and one about +x or +z into one by −θ.
double reflected_sign(std::string_view name) {
    return name.ends_with("_roll") || name.ends_with("_yaw") ? -1.0 : 1.0;
}

template <typename T>
void reflect(const std::vector<MirrorEntry>& map, std::span<const T> in, std::span<T> out,
             const char* what) {
    if (in.size() != map.size() || out.size() != map.size()) {
        throw std::invalid_argument(
            std::string("sagittal mirror: ") + what + ": " + std::to_string(in.size()) + " in, " +
            std::to_string(out.size()) + " out, expected " + std::to_string(map.size()));
    }
    for (std::size_t i = 0; i < map.size(); ++i) {
        out[i] = static_cast<T>(map[i].sign * static_cast<double>(in[map[i].source]));
    }
}

} // namespace

SagittalMirror::SagittalMirror(const SensorConfig& sensors) {
    for (std::string_view name : dof_names) {
        const std::string partner = partner_name(name);
        const auto at = std::ranges::find(dof_names, partner);
        dofs_.push_back({static_cast<std::size_t>(at - dof_names.begin()), reflected_sign(name)});
        sides_.push_back(name.starts_with("right_")  ? BodySide::right
                         : name.starts_with("left_") ? BodySide::left
                                                     : BodySide::centre);
    }
    // Accelerations (sim/sensors.hpp): left foot, right foot, head linear (x, y, z each),
    // head angular (x, y, z).
    const auto linear = [&](std::size_t from) {
        sensors_.push_back({from, 1.0});
        sensors_.push_back({from + 1, -1.0});
        sensors_.push_back({from + 2, 1.0});
    };
    linear(3);
    linear(0);
    linear(6);
    sensors_.push_back({9, -1.0});
    sensors_.push_back({10, 1.0});
    sensors_.push_back({11, -1.0});
    std::size_t next = sim::acceleration_channels;
    if (sensors.touch) { // left foot's four quarters, then the right's, each outer/inner by side
        const std::size_t per_foot = sim::touch_channels / 2;
        for (std::size_t c = 0; c < sim::touch_channels; ++c) {
            sensors_.push_back({next + (c + per_foot) % sim::touch_channels, 1.0});
        }
        next += sim::touch_channels;
    }
    if (sensors.tilt) { // torso forward, torso sideways, head forward, head sideways
        for (std::size_t c = 0; c < sim::tilt_channels; ++c) {
            sensors_.push_back({next + c, c % 2 == 0 ? 1.0 : -1.0});
        }
        next += sim::tilt_channels;
    }
    if (sensors.clock_period_s) { // sin(φ + π) = −sin φ, cos(φ + π) = −cos φ
        sensors_.push_back({next, -1.0});
        sensors_.push_back({next + 1, -1.0});
    }
}

void SagittalMirror::angles(std::span<const double> in, std::span<double> out) const {
    reflect(dofs_, in, out, "angles");
}

void SagittalMirror::sensors(std::span<const double> in, std::span<double> out) const {
    reflect(sensors_, in, out, "sensors");
}

void SagittalMirror::signals(std::span<const std::int8_t> in, std::span<std::int8_t> out) const {
    reflect(dofs_, in, out, "signals");
}

} // namespace strider::control
