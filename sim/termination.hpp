// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Why an episode ended, each reason with its own code (stored in run files).

#include <cstdint>
#include <string_view>

namespace strider::sim {

enum class Termination : std::uint8_t {
    time_limit = 0, // T reached (or the --seconds of a replay)
    fall = 1,       // pelvis or head below its height, or a body other than a foot on the ground
    energy = 2,     // the motors used the energy budget E_i (Eq. 4)
    early_stop = 3, // Eq. 2: the fitness grew too slowly
    blow_up = 4,    // a non-finite or too fast body: worst fitness, flagged
};
inline constexpr int termination_count = 5;

constexpr std::string_view termination_name(Termination t) {
    switch (t) {
    case Termination::time_limit:
        return "time_limit";
    case Termination::fall:
        return "fall";
    case Termination::energy:
        return "energy";
    case Termination::early_stop:
        return "early_stop";
    case Termination::blow_up:
        return "blow_up";
    }
    return "unknown";
}

} // namespace strider::sim
