// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT

#include "sim/fitness.hpp"

#include <algorithm>
#include <cmath>

namespace strider::sim {

namespace {

dBodyID head_or_torso(const Robot& robot) {
    const auto head = std::find_if(robot.bodies.begin(), robot.bodies.end(),
                                   [](const Body& b) { return b.role == Role::head; });
    return head != robot.bodies.end() ? head->id : robot.body(Role::torso).id;
}

} // namespace

FitnessMeter::FitnessMeter(FitnessFunction function, const GatedSpeed& gate, const Robot& robot,
                           double dt)
    : function_(function), left_(robot.body(Role::left_foot).id),
      right_(robot.body(Role::right_foot).id), torso_(robot.body(Role::torso).id),
      head_(head_or_torso(robot)), left_y0_(dBodyGetPosition(left_)[1]),
      right_y0_(dBodyGetPosition(right_)[1]), max_gain_(gate.target_speed_mps * dt),
      min_up_z_(std::cos(gate.max_tilt_rad)),
      min_head_z_(gate.min_head_share * dBodyGetPosition(head_)[2]),
      last_com_x_(robot.centre_of_mass()[0]), slide_penalty_(gate.slide_penalty),
      bank_steps_(function == FitnessFunction::gated_speed
                      ? static_cast<std::int64_t>(std::llround(gate.bank_after_s / dt))
                      : 0),
      min_foot_lift_m_(gate.min_foot_lift_m), graded_lift_(gate.graded_lift),
      fall_forfeit_(gate.fall_forfeit), credit_on_touchdown_(gate.credit_on_touchdown),
      cutoffs_forfeit_(gate.cutoffs_forfeit) {
    for (std::size_t side = 0; side < 2; ++side) {
        const dReal* p = dBodyGetPosition(side == 0 ? left_ : right_);
        last_feet_xy_[side] = {p[0], p[1]};
        start_z_[side] = p[2];
    }
}

bool FitnessMeter::upright() const {
    // The body's up axis in the world is the third column of its rotation; its z
    // component is the cosine of the tilt from the vertical.
    return dBodyGetRotation(torso_)[10] >= min_up_z_ && dBodyGetPosition(head_)[2] >= min_head_z_;
}

double FitnessMeter::track_slides(const dReal* left, const dReal* right,
                                  const std::array<bool, 2>& on_ground) {
    double slid = 0.0;
    for (std::size_t side = 0; side < 2; ++side) {
        const dReal* p = side == 0 ? left : right;
        const double dx = p[0] - last_feet_xy_[side][0];
        const double length = std::hypot(dx, p[1] - last_feet_xy_[side][1]);
        if (on_ground[side]) {
            // A flight ends; what of it was too low to be a step (a skim) is a slide.
            const double skimmed = 1.0 - credited_share(flight_[side]);
            if (skimmed > 0.0) {
                slid_x_[side] += skimmed * flight_[side].x;
                slid += skimmed * flight_[side].length;
            }
            flight_[side] = Flight{};
            slid_x_[side] += dx;
            slid += length;
        } else {
            Flight& flight = flight_[side];
            flight.x += dx;
            flight.length += length;
            flight.rise = std::max(flight.rise, p[2] - start_z_[side]);
        }
        last_feet_xy_[side] = {p[0], p[1]};
    }
    return slid;
}

void FitnessMeter::step(const Robot& robot, const std::array<bool, 2>& on_ground) {
    const dReal* left = dBodyGetPosition(left_);
    const dReal* right = dBodyGetPosition(right_);
    if (function_ != FitnessFunction::gated_speed && slide_penalty_ > 0.0) {
        track_slides(left, right, on_ground);
    }
    // The feet's x as Eq. 5 and Eq. 8 count them (their x itself unless w > 0).
    const double x_left = left[0] - slide_penalty_ * charged_x(0);
    const double x_right = right[0] - slide_penalty_ * charged_x(1);
    switch (function_) {
    case FitnessFunction::eq5:
        value_ += x_right + x_left;
        break;
    case FitnessFunction::eq8:
        value_ +=
            x_right + x_left - (std::fabs(right[1] - right_y0_) + std::fabs(left[1] - left_y0_));
        break;
    case FitnessFunction::gated_speed: {
        const double com_x = robot.centre_of_mass()[0];
        const bool up = upright();
        const double gain = up ? std::clamp(com_x - last_com_x_, -max_gain_, max_gain_) : 0.0;
        last_com_x_ = com_x;
        ++steps_;
        if (bank_steps_ == 0) {
            value_ += gain;
        } else if (!up) {
            pending_.clear(); // the gains of the last L seconds led out of the gate
        } else {
            pending_.emplace_back(steps_, gain);
            while (pending_.front().first <= steps_ - bank_steps_) {
                value_ += pending_.front().second;
                pending_.pop_front();
            }
        }
        if (slide_penalty_ > 0.0) {
            value_ -= slide_penalty_ * track_slides(left, right, on_ground);
        }
        break;
    }
    }
}

} // namespace strider::sim
