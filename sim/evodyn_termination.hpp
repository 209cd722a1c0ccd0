// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The termination criteria of the EvoDyn-mode episode (§3.2.3), checked after every
// step: a fall of the centre of mass, the upper body below the waist, and the optional
// limits on sideways deviation and on the length of the first step.

#include "sim/robot.hpp"
#include "sim/termination.hpp"

#include <optional>
#include <span>

namespace strider::sim {

struct EvoDynLimits {
    // evodyn.fall_com_height, m: "the center-of-mass of the robot dropped below a
    // pre-specified threshold". Standing, biped14's is at 0.844 m; 0.5 m, the pelvis
    // height of ODE mode's fall, is a robot on its knees or sitting, never a gait.
    double fall_com_height = 0.5;
    // evodyn.upper_body_below_waist: "the center-of-mass of the upper body dropped below
    // that of the waist"; the waist's is the pelvis's (the body the waist joint carries
    // the upper body on).
    bool upper_body_below_waist = true;
    // evodyn.max_lateral_deviation, m: the centre of mass farther than this from its
    // start in y ("deviated strongly from a straight-line path"); none: no limit.
    std::optional<double> max_lateral_deviation;
    // evodyn.max_first_step, m: the feet farther apart than this along x before the
    // first step has ended ("a very long initial step"); none: no limit.
    std::optional<double> max_first_step;
};

class EvoDynTermination {
public:
    // Reads the start state (the centre of mass's y). The robot needs the roles pelvis,
    // torso (the upper body), left_foot and right_foot.
    EvoDynTermination(const Robot& robot, const EvoDynLimits& limits);

    // After each step, with that step's filtered touch readings (the 8 channels of
    // sensors.hpp: left foot's 4, then the right's). Returns the first criterion that
    // holds, in this order, or nothing:
    //   fall: centre of mass below fall_com_height;
    //   upper_body_below_waist: the upper body's centre of mass below the pelvis's;
    //   lateral_deviation: |y_com − y_com(0)| > max_lateral_deviation;
    //   long_first_step: |x_L − x_R| (foot centres) > max_first_step while the first
    //   step has not ended.
    // The first step ends when a foot that was in the air touches the ground again; a foot
    // is in the air when its 4 filtered readings are all 0, i.e. none of its corners has
    // touched for a whole filter window (25 steps, 0.05 s, in the paper's setting), so
    // that a corner flickering on the ground is not a step.
    // The touch readings are read only while needs_touch() (the episode then computes
    // the filter's means for this check); otherwise `touch` may be empty.
    std::optional<Termination> check(const Robot& robot, std::span<const double> touch);

    bool needs_touch() const { return limits_.max_first_step && !first_step_ended_; }

    // Tracked only while the first step's limit is on (max_first_step given).
    bool first_step_ended() const { return first_step_ended_; }

private:
    EvoDynLimits limits_;
    dBodyID pelvis_;
    dBodyID upper_body_;
    dBodyID left_;
    dBodyID right_;
    double start_y_;
    bool airborne_[2] = {false, false}; // left, right
    bool first_step_ended_ = false;
};

} // namespace strider::sim
