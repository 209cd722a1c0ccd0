// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The paper's fitness measures: Eq. 5 (distance of the feet along the initial
// heading, summed over steps) and Eq. 8 (the same with a sideways penalty).

#include "sim/trajectory.hpp"

#include <cmath>

namespace strider::sim {

enum class FitnessFunction {
    eq5, // F = Σ_t (x_R + x_L)
    eq8, // F = Σ_t (x_R + x_L − |y_R − y_R⁰| − |y_L − y_L⁰|)
};

// Accumulates F one step at a time from the feet's positions (world frame; the
// robot starts facing +x, so x is the initial heading).
class FitnessMeter {
public:
    FitnessMeter(FitnessFunction function, const Vec3& left_start, const Vec3& right_start)
        : function_(function), left_y0_(left_start[1]), right_y0_(right_start[1]) {}

    void step(const Vec3& left, const Vec3& right) {
        double contribution = right[0] + left[0];
        if (function_ == FitnessFunction::eq8) {
            contribution -= std::fabs(right[1] - right_y0_) + std::fabs(left[1] - left_y0_);
        }
        value_ += contribution;
    }

    // F(i): the sum over the steps so far (Eq. 2 reads it at every step).
    double value() const { return value_; }

private:
    FitnessFunction function_;
    double left_y0_;
    double right_y0_;
    double value_ = 0.0;
};

} // namespace strider::sim
