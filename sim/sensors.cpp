// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Accelerations from velocity differences, touch from ground contacts, tilt from orientation.

#include "sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strider::sim {

namespace {

Vec3 linear_velocity(dBodyID body) {
    const dReal* v = dBodyGetLinearVel(body);
    return {v[0], v[1], v[2]};
}

} // namespace

Sensors::Sensors(const Robot& robot, const SensorSettings& settings, double dt)
    : inverse_dt_(1.0 / dt),
      accelerations_(settings.accelerations ? acceleration_channels : 0, settings.moving_average),
      touch_(settings.touch ? touch_channels : 0, settings.moving_average),
      tilt_(settings.tilt ? tilt_channels : 0, settings.moving_average),
      clock_step_(settings.clock_period_s > 0.0
                      ? 2.0 * std::numbers::pi * dt / settings.clock_period_s
                      : 0.0) {
    if (settings.accelerations) {
        // A model without a head (biped14) has no head accelerations to give.
        sensed_ = {robot.body(Role::left_foot).id, robot.body(Role::right_foot).id,
                   robot.body(Role::head).id};
        for (std::size_t k = 0; k < sensed_.size(); ++k) {
            last_linear_[k] = linear_velocity(sensed_[k]);
        }
        const dReal* w = dBodyGetAngularVel(sensed_[2]);
        last_angular_ = {w[0], w[1], w[2]};
    }
    bool has_head = false;
    for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
        if (robot.bodies[b].role == Role::left_foot) {
            left_foot_ = b;
        } else if (robot.bodies[b].role == Role::right_foot) {
            right_foot_ = b;
        }
        has_head = has_head || robot.bodies[b].role == Role::head;
    }
    if (settings.tilt) {
        // biped14's upper body carries the head: its second tilt is the pelvis's.
        tilted_ = {robot.body(Role::torso).id, robot.body(has_head ? Role::head : Role::pelvis).id};
    }
    all_.resize(channels());
}

void Sensors::step(const Robot& robot, const World& world) {
    if (accelerations_.channels() > 0) {
        read_accelerations(robot);
    }
    if (touch_.channels() > 0 || clock_step_ > 0.0) {
        read_touch(robot, world);
    }
    if (tilt_.channels() > 0) {
        read_tilt(robot);
    }
    if (clock_step_ > 0.0) {
        advance_clock();
    }
}

void Sensors::advance_clock() {
    const auto down = [&](std::size_t first) {
        return std::any_of(touch_sample_.begin() + static_cast<long>(first),
                           touch_sample_.begin() + static_cast<long>(first + 4),
                           [](double c) { return c > 0.0; });
    };
    const std::array<bool, 2> now{down(0), down(4)};
    if (now[0] && !foot_down_[0]) {
        phase_ = 0.0;
    } else if (now[1] && !foot_down_[1]) {
        phase_ = std::numbers::pi;
    } else {
        phase_ = std::fmod(phase_ + clock_step_, 2.0 * std::numbers::pi);
    }
    foot_down_ = now;
}

void Sensors::read_accelerations(const Robot&) {
    for (std::size_t k = 0; k < sensed_.size(); ++k) {
        const Vec3 v = linear_velocity(sensed_[k]);
        for (std::size_t axis = 0; axis < 3; ++axis) {
            sample_[3 * k + axis] = (v[axis] - last_linear_[k][axis]) * inverse_dt_;
        }
        last_linear_[k] = v;
    }
    const dReal* w = dBodyGetAngularVel(sensed_[2]);
    for (std::size_t axis = 0; axis < 3; ++axis) {
        sample_[9 + axis] = (w[axis] - last_angular_[axis]) * inverse_dt_;
        last_angular_[axis] = w[axis];
    }
    accelerations_.push(sample_);
}

void Sensors::read_touch(const Robot& robot, const World& world) {
    touch_sample_.fill(0.0);
    for (const World::GroundContact& contact : world.ground_contacts()) {
        const std::size_t b = robot.body_of(contact.geom);
        if (b >= robot.bodies.size() || !robot.bodies[b].touches_ground_allowed) {
            continue;
        }
        // A foot's own contact is its own; a toe's belongs to the foot nearer to it. Then
        // heel and toe halves, outer and inner halves, in that foot's frame.
        const dBodyID left_id = robot.bodies[left_foot_].id;
        const dBodyID right_id = robot.bodies[right_foot_].id;
        dVector3 in_left;
        dVector3 in_right;
        bool left = b == left_foot_;
        if (b != left_foot_ && b != right_foot_) {
            dBodyGetPosRelPoint(left_id, contact.position[0], contact.position[1],
                                contact.position[2], in_left);
            dBodyGetPosRelPoint(right_id, contact.position[0], contact.position[1],
                                contact.position[2], in_right);
            left = std::hypot(in_left[0], in_left[1]) <= std::hypot(in_right[0], in_right[1]);
        } else {
            dBodyGetPosRelPoint(left ? left_id : right_id, contact.position[0], contact.position[1],
                                contact.position[2], left ? in_left : in_right);
        }
        const dReal* local = left ? in_left : in_right;
        const bool toe = local[0] >= 0.0;
        const bool outer = left ? local[1] > 0.0 : local[1] < 0.0;
        const std::size_t channel = (left ? 0 : 4) + (toe ? 2 : 0) + (outer ? 0 : 1);
        touch_sample_[channel] = 1.0;
    }
    if (touch_.channels() > 0) {
        touch_.push(touch_sample_);
    }
}

void Sensors::read_tilt(const Robot&) {
    for (std::size_t k = 0; k < tilted_.size(); ++k) {
        // The body's up axis in the world is the third column of its rotation.
        const dReal* r = dBodyGetRotation(tilted_[k]);
        tilt_sample_[2 * k] = std::atan2(r[2], r[10]);
        tilt_sample_[2 * k + 1] = std::atan2(r[6], r[10]);
    }
    tilt_.push(tilt_sample_);
}

std::span<const double> Sensors::filtered() {
    auto out = all_.begin();
    for (MovingAverage* filter : {&accelerations_, &touch_, &tilt_}) {
        if (filter->channels() > 0) {
            const std::span<const double> m = filter->mean();
            out = std::copy(m.begin(), m.end(), out);
        }
    }
    if (clock_step_ > 0.0) {
        *out++ = std::sin(phase_);
        *out = std::cos(phase_);
    }
    return all_;
}

} // namespace strider::sim
