// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Whether a robot steps or only shuffles: how often each foot leaves the ground and
// comes down again, and how high a foot rose, measured from the heights of the feet's
// centres. A shuffle (feet sliding, rattling by millimetres) counts no lift; a step
// lifts a foot by centimetres (Fig. 5's h(t)).

#include <algorithm>
#include <array>
#include <cstdint>

namespace strider::sim {

struct FootLifts {
    std::int64_t lifts = 0; // lifts completed by a touchdown, both feet together
    double highest_m = 0.0; // the most either foot's centre rose above its start height
};

class FootLiftMeter {
public:
    // A lift: a foot's centre rises at least `lift_m` above its start height and then
    // comes back within `landed_m` of it (a touchdown).
    static constexpr double lift_m = 0.02;
    static constexpr double landed_m = 0.005;

    FootLiftMeter(double left_start_z, double right_start_z)
        : start_{left_start_z, right_start_z} {}

    void step(double left_z, double right_z) {
        const std::array<double, 2> z{left_z, right_z};
        for (std::size_t side = 0; side < 2; ++side) {
            const double rise = z[side] - start_[side];
            highest_ = std::max(highest_, rise);
            if (!up_[side] && rise >= lift_m) {
                up_[side] = true;
            } else if (up_[side] && rise <= landed_m) {
                up_[side] = false;
                ++lifts_;
            }
        }
    }

    FootLifts summary() const { return {lifts_, highest_}; }

private:
    std::array<double, 2> start_;
    std::array<bool, 2> up_{false, false};
    std::int64_t lifts_ = 0;
    double highest_ = 0.0;
};

} // namespace strider::sim
