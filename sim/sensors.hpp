// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The robot's senses, read after every step and filtered by a moving average:
// the paper's accelerations (§3.1.3: each foot's linear, the head's linear and
// angular, 3-D each, from velocity differences) and the §5 extensions, touch
// sensors under the feet and the tilt of torso and head.

#include "sim/moving_average.hpp"
#include "sim/robot.hpp"
#include "sim/world.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace strider::sim {

struct SensorSettings {
    int moving_average = 10; // steps
    bool touch = false;
    bool tilt = false;
    bool accelerations = true;   // off for EvoDyn mode, whose registers hold only touch
    double clock_period_s = 0.0; // the phase clock's period; 0: no clock
};

// Channel order, which is also register order after the joint angles in ODE mode:
// accelerations (when on): left foot (x, y, z), right foot (x, y, z), head linear
// (x, y, z), head angular (x, y, z) — m/s² and rad/s², world frame, gravity not included;
// touch (when on): left foot heel-outer, heel-inner, toe-outer, toe-inner, then the
// right foot likewise — 1 in a step whose contacts include a point in that quarter of
// the foot's sole (the foot body's frame: toe half x ≥ 0, heel half x < 0; outer half
// away from the body's midline, y > 0 on the left foot, y < 0 on the right), else 0. A
// foot's own contacts count for it; one of another body allowed on the ground (a toe)
// counts for the foot whose centre is nearer in that foot's x–y plane. On a box foot the contacts
// are the box's corners, so each channel is the contact of one corner; tilt (when on): torso
// forward, torso sideways, head forward, head sideways — rad, the angle of the body's up axis from
// the vertical in the x–z and y–z planes (a model without a head, biped14, whose upper body
// carries it: upper body, then pelvis); clock (when on): sin φ, cos φ of a phase φ that
// turns by 2π per clock period and is reset at heel strike, to 0 when the left foot comes
// down (none of its contacts in the step before, some in this one) and to π when the right
// one does (both at once: the left), so that the clock can fall into step with a gait.
// The clock is not filtered.
inline constexpr std::size_t acceleration_channels = 12;
inline constexpr std::size_t touch_channels = 8;
inline constexpr std::size_t tilt_channels = 4;
inline constexpr std::size_t clock_channels = 2;

class Sensors {
public:
    // Reads the start state (velocities) so the first step's differences are defined.
    Sensors(const Robot& robot, const SensorSettings& settings, double dt);

    std::size_t channels() const {
        return accelerations_.channels() + touch_.channels() + tilt_.channels() +
               (clock_step_ > 0.0 ? clock_channels : 0);
    }

    // After each world step.
    void step(const Robot& robot, const World& world);

    // The filtered readings of every channel, in the order above.
    std::span<const double> filtered();

private:
    void read_accelerations(const Robot& robot);
    void read_touch(const Robot& robot, const World& world);
    void read_tilt(const Robot& robot);
    void advance_clock();

    double inverse_dt_;
    std::array<dBodyID, 3> sensed_{}; // left foot, right foot, head
    std::array<dBodyID, 2> tilted_{}; // torso, then the head (a model without one: the pelvis)
    std::array<Vec3, 3> last_linear_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    Vec3 last_angular_ = Vec3::Zero();
    MovingAverage accelerations_;
    MovingAverage touch_;
    MovingAverage tilt_;
    std::size_t left_foot_ = 0, right_foot_ = 0;
    double clock_step_ = 0.0; // 2π·dt / period: the phase's turn per step (0: no clock)
    double phase_ = 0.0;
    std::array<bool, 2> foot_down_{true, true}; // in the last step (the start pose stands)
    std::array<double, acceleration_channels> sample_{};
    std::array<double, touch_channels> touch_sample_{};
    std::array<double, tilt_channels> tilt_sample_{};
    std::vector<double> all_;
};

} // namespace strider::sim
