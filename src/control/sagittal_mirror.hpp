// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// humanoid26 reflected through its sagittal plane (world y → −y, the start pose's
// plane of symmetry): which DOF and which sensor channel becomes which, and with what
// sign. The mirrored controller (control.symmetry = "mirrored") runs a program on the
// reflected state to drive the right side, so that one program drives both legs.

#include "control/episode_config.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace strider::control {

// Where a DOF sits: a leg's or an arm's DOF has a partner on the other side; a trunk
// DOF (waist, neck) is its own mirror image.
enum class BodySide { right, left, centre };

// One entry of a reflection: value_mirrored[i] = sign · value[source].
struct MirrorEntry {
    std::size_t source = 0;
    double sign = 1.0;
};

class SagittalMirror {
public:
    // humanoid26's 26 DOFs in the ode layout's order (r1–r26, docs/models.md) and the
    // ODE-mode sensor channels of `sensors` (sim/sensors.hpp's order): accelerations
    // always, touch, tilt and the clock when on.
    explicit SagittalMirror(const SensorConfig& sensors);

    std::size_t dofs() const { return dofs_.size(); }
    std::size_t sensor_channels() const { return sensors_.size(); }
    BodySide side(std::size_t dof) const { return sides_[dof]; }
    const MirrorEntry& dof(std::size_t d) const { return dofs_[d]; }

    // The reflected joint angles: a pitch is the partner's angle, a roll or a yaw its
    // negative (the axes are the same world axes on both sides, docs/models.md).
    void angles(std::span<const double> in, std::span<double> out) const;
    // The reflected sensor readings: the feet's accelerations swap sides, every linear
    // acceleration's y and the head's angular acceleration's x and z change sign (an
    // angular quantity is a pseudovector), the touch sensors swap feet, the sideways
    // tilts change sign, and the clock turns by half a period (sin φ, cos φ negated).
    void sensors(std::span<const double> in, std::span<double> out) const;
    // The reflected motor signals, as for the angles.
    void signals(std::span<const std::int8_t> in, std::span<std::int8_t> out) const;

private:
    std::vector<MirrorEntry> dofs_;
    std::vector<BodySide> sides_;
    std::vector<MirrorEntry> sensors_;
};

} // namespace strider::control
