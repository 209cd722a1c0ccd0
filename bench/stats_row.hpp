// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the run-file benchmarks share: a plausible statistics row, and a stopwatch.

#include "deme/statistics.hpp"

#include <chrono>
#include <cstdint>

namespace strider::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// A stats row at `tournament`, with numbers of the size a real one has.
inline deme::StatsRecord stats_row(std::int64_t tournament) {
    deme::StatsRecord r;
    r.tournament = tournament;
    r.evaluations = 2 * tournament + 64;
    r.simulated = r.evaluations;
    r.simulated_steps = 4000 * r.evaluations;
    r.wall_seconds = 0.01 * static_cast<double>(tournament);
    r.best = 126.0;
    r.mean = 50.0;
    r.median = 48.0;
    r.std = 10.0;
    r.worst = -3.0;
    r.mean_length = 128.0;
    r.mean_effective_length = 60.0;
    return r;
}

} // namespace strider::bench
