// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One statistics record of a deme, taken every S tournaments or generations (a row of
// /demes/<k>/stats).

#include "deme/individual.hpp"
#include "sim/termination.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace strider::deme {

// Counters a deme keeps over its whole run.
struct Counters {
    std::int64_t tournaments = 0;     // tournaments done (generational: ⌈(P − E)/2⌉ each)
    std::int64_t evaluations = 0;     // episodes asked for (cache hits included)
    std::int64_t simulated = 0;       // episodes actually simulated
    std::int64_t cache_hits = 0;      // answered unsimulated: the cache, or prefix_reuse
    std::int64_t simulated_steps = 0; // physics steps simulated
    std::array<std::int64_t, sim::termination_count> terminations{}; // by reason, all evaluations
    std::int64_t migrants_in = 0;
    std::int64_t migrants_out = 0;
    std::int64_t generations = 0; // generations done (generational replacement, §3.2.4; else 0)
    // Of cache_hits, those evolution.prefix_reuse answered with a parent's recorded
    // episode, and the physics steps those episodes ran: simulated_steps + reused_steps
    // is what the run would have simulated without reuse, less the cache's share.
    std::int64_t reused_episodes = 0;
    std::int64_t reused_steps = 0;
};

struct StatsRecord {
    std::int64_t tournament = 0; // tournaments done when taken
    std::int64_t generation = 0; // generations done when taken (0 in steady state)
    std::int64_t evaluations = 0;
    std::int64_t simulated = 0;
    std::int64_t cache_hits = 0;
    std::int64_t simulated_steps = 0;
    std::int64_t reused_episodes = 0; // of cache_hits: by prefix reuse (schema 3)
    std::int64_t reused_steps = 0;    // the steps those episodes ran (schema 3)
    double wall_seconds = 0.0;        // since the run started (resumed runs: summed over sessions)
    double best = 0.0;                // fitness over the population
    double mean = 0.0;
    double median = 0.0;
    double std = 0.0; // population standard deviation
    double worst = 0.0;
    double mean_length = 0.0;           // instructions
    double mean_effective_length = 0.0; // instructions after intron removal
    std::array<std::int64_t, sim::termination_count> terminations{}; // cumulative, by reason
    std::int64_t blow_ups = 0;                                       // cumulative
    std::int64_t migrants_in = 0;                                    // cumulative
    std::int64_t migrants_out = 0;                                   // cumulative
};

// The record of a population now, with the deme's counters and the run's wall time.
// `effective_lengths` holds each individual's effective length, in population order.
StatsRecord make_stats(std::span<const Individual> population,
                       std::span<const std::size_t> effective_lengths, const Counters& counters,
                       double wall_seconds);

} // namespace strider::deme
