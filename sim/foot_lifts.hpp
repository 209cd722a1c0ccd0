// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Whether a robot steps or only shuffles: how often each foot leaves the ground and
// comes down again, how high a foot rose, and where each foot came down against the
// other, measured from the feet's centres. A shuffle (feet sliding, rattling by
// millimetres) counts no lift; a step lifts a foot by centimetres (Fig. 5's h(t)), and
// a step forward (§4.2's "one or a few human-like steps forward") sets it down ahead
// of the other foot. A lift that does not topple the robot needs its weight over the
// other foot first: how far the centre of mass had moved toward that foot when the
// lift began says whether it was (docs/results.md, "What the steps lack").

#include "sim/vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <vector>

namespace strider::sim {

struct FootLifts {
    std::int64_t lifts = 0; // lifts completed by a touchdown, both feet together
    double highest_m = 0.0; // the most either foot's centre rose above its start height
    // Of `lifts`, those set down more than FootLiftMeter::ahead_m in front of the other
    // foot along x: steps forward.
    std::int64_t lifts_ahead = 0;
    // Each lift's step length in order: at its touchdown, the foot's x less the other
    // foot's x, m (negative: set down behind it).
    std::vector<double> step_lengths_m;
    // Each lift's weight shift, in the same order: when the foot rose past lift_m, how
    // far the centre of mass was from the feet's midpoint along y toward the other (the
    // stance) foot, m. 0: between the feet; half the feet's spacing: over the stance
    // foot; negative: toward the lifted foot's side.
    std::vector<double> weight_shifts_m;
    // The meter's step (1 for the first step() call) in which the first step forward
    // touched down, or 0 without one.
    std::int64_t first_ahead_step = 0;
    // The weight over one foot, summed over the steps with both feet down: in each such
    // step, how far the centre of mass was from the feet's midpoint along y toward
    // either foot, as a share of half the feet's spacing, capped at 1 (over that foot's
    // centre). Times dt, the seconds spent with the weight over a foot: 0 for a statue
    // that keeps it between its feet, up to every second of double support for one that
    // leans over a foot, the posture from which the other foot can rise without a fall.
    double weight_over_foot_steps = 0.0;
};

class FootLiftMeter {
public:
    // A lift: a foot's centre rises at least `lift_m` above its start height and then
    // comes back within `landed_m` of it (a touchdown).
    static constexpr double lift_m = 0.02;
    static constexpr double landed_m = 0.005;
    // A touchdown more than this far in front of the other foot is a step forward: a
    // whole foot is about 0.23 m long (Winter's 0.152 of a 1.5 m height), so 5 cm is more
    // than the feet's rattle and less than Fig. 8's short steps, which follow a first
    // step "roughly equal to the length of the foot".
    static constexpr double ahead_m = 0.05;

    FootLiftMeter(double left_start_z, double right_start_z)
        : start_{left_start_z, right_start_z} {}

    // The feet's centres after a step (x along the heading, y to the left, z the
    // height) and the centre of mass's y.
    void step(const Vec3& left, const Vec3& right, double com_y) {
        step(left, right, [com_y] { return com_y; });
    }
    // The same with the centre of mass's y asked of `com_y()` only when it is needed (a
    // lift beginning, or both feet down): the centre of mass sums every body.
    template <class ComY>
    requires std::invocable<ComY&>
    void step(const Vec3& left, const Vec3& right, ComY&& com_y) {
        const std::array<const Vec3*, 2> foot{&left, &right};
        ++steps_;
        for (std::size_t side = 0; side < 2; ++side) {
            const double rise = (*foot[side])[2] - start_[side];
            feet_.highest_m = std::max(feet_.highest_m, rise);
            if (!up_[side] && rise >= lift_m) {
                up_[side] = true;
                const double mid_y = 0.5 * (left[1] + right[1]);
                const double toward = (*foot[1 - side])[1] - mid_y;
                const double y = toward != 0.0 ? com_y() : mid_y;
                shift_at_lift_[side] = toward > 0.0 ? y - mid_y : mid_y - y;
            } else if (up_[side] && rise <= landed_m) {
                up_[side] = false;
                const double length = (*foot[side])[0] - (*foot[1 - side])[0];
                ++feet_.lifts;
                if (length > ahead_m) {
                    ++feet_.lifts_ahead;
                    if (feet_.first_ahead_step == 0) {
                        feet_.first_ahead_step = steps_;
                    }
                }
                feet_.step_lengths_m.push_back(length);
                feet_.weight_shifts_m.push_back(shift_at_lift_[side]);
            }
        }
        const double half_spacing = 0.5 * std::abs(left[1] - right[1]);
        if (!up_[0] && !up_[1] && left[2] - start_[0] <= landed_m &&
            right[2] - start_[1] <= landed_m && half_spacing > 0.0) {
            const double mid_y = 0.5 * (left[1] + right[1]);
            feet_.weight_over_foot_steps += std::min(1.0, std::abs(com_y() - mid_y) / half_spacing);
        }
    }

    const FootLifts& summary() const { return feet_; }

private:
    std::array<double, 2> start_;
    std::int64_t steps_ = 0;
    std::array<bool, 2> up_{false, false};
    std::array<double, 2> shift_at_lift_{0.0, 0.0}; // each foot's lift in progress
    FootLifts feet_;
};

} // namespace strider::sim
