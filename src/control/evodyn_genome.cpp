// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The 84 reals' names, initialisation ranges and checks.

#include "control/evodyn_genome.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace strider::control {

namespace {

constexpr double pi = std::numbers::pi;

// A, k and δ of joint-group g (0, 1, 2).
constexpr std::array<const char*, 3> parameter_names = {"A", "k", "δ"};

std::string number_text(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace

std::array<RealRange, evodyn_reals::count>
evodyn_real_ranges(double max_torque, double amplitude_share, double rate_crossing_s) {
    const double amplitude = amplitude_share * max_torque;
    const std::array<RealRange, 3> parameter = {
        RealRange{-amplitude, amplitude}, // A_i, N·m
        RealRange{0.0, 2.0 * pi * 2.0},   // k_i, rad/s: 0–2 Hz
        RealRange{-pi, pi}};              // δ_i, rad
    std::array<RealRange, evodyn_reals::count> ranges{};
    for (std::size_t g = 0; g < parameter.size(); ++g) {
        const RealRange rate{0.0, (parameter[g].upper - parameter[g].lower) / rate_crossing_s};
        for (std::size_t i = 0; i < evodyn_joints; ++i) {
            ranges[g * evodyn_joints + i] = parameter[g];
            ranges[evodyn_reals::parameters + g * evodyn_joints + i] = rate;
        }
    }
    return ranges;
}

std::vector<double> random_evodyn_reals(lgp::Rng& rng, double max_torque, double amplitude_share,
                                        double rate_crossing_s) {
    std::vector<double> reals;
    reals.reserve(evodyn_reals::count);
    for (const RealRange& range :
         evodyn_real_ranges(max_torque, amplitude_share, rate_crossing_s)) {
        reals.push_back(range.lower + (range.upper - range.lower) * rng.uniform01());
    }
    return reals;
}

std::string evodyn_real_name(std::size_t j) {
    if (j >= evodyn_reals::count) {
        throw std::out_of_range("EvoDyn mode has 84 reals, not " + std::to_string(j + 1));
    }
    const std::size_t p = j % evodyn_reals::parameters;
    const std::string name = std::string(parameter_names[p / evodyn_joints]) + "_" +
                             std::to_string(p % evodyn_joints + 1);
    return j < evodyn_reals::parameters ? name : "c(" + name + ")";
}

void check_evodyn_reals(std::span<const double> reals) {
    if (reals.size() != evodyn_reals::count) {
        throw std::invalid_argument("EvoDyn mode needs 84 reals (A_i, k_i, δ_i and their rate "
                                    "constants c, i = 1 … 14), got " +
                                    std::to_string(reals.size()));
    }
    for (std::size_t j = 0; j < reals.size(); ++j) {
        if (!std::isfinite(reals[j])) {
            throw std::invalid_argument("real " + std::to_string(j) + " (" + evodyn_real_name(j) +
                                        ") is " + number_text(reals[j]) + ": must be finite");
        }
    }
}

} // namespace strider::control
