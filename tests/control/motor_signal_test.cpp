// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Motor signal generation, Eq. 1, with κ = 0.12 (Table 2).

#include "control/motor_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::control {
namespace {

constexpr double kappa = 0.12;

TEST(MotorSignal, DeadBandGivesZeroWithinKappa) {
    const auto e = [](double x) { return motor_signal(x, kappa, MotorSignal::dead_band); };
    EXPECT_EQ(e(0.0), 0);
    EXPECT_EQ(e(0.12), 0);
    EXPECT_EQ(e(-0.12), 0);
    EXPECT_EQ(e(0.1200000001), 1);
    EXPECT_EQ(e(-0.1200000001), -1);
    EXPECT_EQ(e(1e8), 1);
    EXPECT_EQ(e(-1e8), -1);
}

TEST(MotorSignal, LiteralReadingGivesZeroOnlyAtKappa) {
    const auto e = [](double x) { return motor_signal(x, kappa, MotorSignal::literal); };
    EXPECT_EQ(e(0.12), 0);
    EXPECT_EQ(e(0.0), -1);
    EXPECT_EQ(e(-0.12), -1);
    EXPECT_EQ(e(0.13), 1);
}

TEST(MotorSignal, NotANumberGivesZero) {
    EXPECT_EQ(motor_signal(std::nan(""), kappa, MotorSignal::dead_band), 0);
    EXPECT_EQ(motor_signal(std::nan(""), kappa, MotorSignal::literal), 0);
}

} // namespace
} // namespace strider::control
