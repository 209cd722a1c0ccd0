// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Why an episode ended, each reason with its own code (stored in run files).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace strider::sim {

// The numbers are fixed: run files and checkpoints store them. New reasons get new numbers.
enum class Termination : std::uint8_t {
    time_limit = 0, // T reached (or the --seconds of a replay)
    // ODE mode: pelvis or head below its height, or a body other than a foot on the
    // ground; EvoDyn mode: the centre of mass below its height (§3.2.3, criterion 2)
    fall = 1,
    energy = 2,     // the motors used the energy budget E_i (Eq. 4)
    early_stop = 3, // Eq. 2: the fitness grew too slowly
    blow_up = 4,    // a non-finite or too fast body: worst fitness, flagged
    // EvoDyn mode (§3.2.3): the upper body's centre of mass below the waist's (criterion
    // 3, "using the upper body as a third leg"), a strong sideways deviation from the
    // straight path, a very long first step
    upper_body_below_waist = 5,
    lateral_deviation = 6,
    long_first_step = 7,
};
inline constexpr int termination_count = 8;

// Each code's name, at its number: what run files and JSON output call it.
inline constexpr std::array<std::string_view, termination_count> termination_names = {
    "time_limit",        "fall",           "energy",
    "early_stop",        "blow_up",        "upper_body_below_waist",
    "lateral_deviation", "long_first_step"};

// Whether the robot fell: the centre of mass, pelvis or head too low or a body on the
// ground (fall), or the upper body below the waist (§3.2.3's criterion 3).
constexpr bool is_fall(Termination t) {
    return t == Termination::fall || t == Termination::upper_body_below_waist;
}

// §3.2.3's additional criteria, which cut an episode off: a strong sideways deviation
// and a very long first step (fitness.cutoffs_forfeit lets them forfeit as a fall does).
constexpr bool is_cutoff(Termination t) {
    return t == Termination::lateral_deviation || t == Termination::long_first_step;
}

constexpr std::string_view termination_name(Termination t) {
    const auto code = static_cast<std::size_t>(t);
    return code < termination_names.size() ? termination_names[code] : "unknown";
}

} // namespace strider::sim
