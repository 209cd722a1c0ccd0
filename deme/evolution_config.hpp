// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The evolutionary algorithm's settings (Tables 3–4, §3.1.4), with the paper's defaults.

#include <cstddef>
#include <cstdint>

namespace strider::deme {

struct EvolutionConfig {
    int population_size = 128;          // population.size: P (per deme)
    int initial_length = 128;           // population.initial_length: ⟨L_i⟩
    int max_length = 512;               // population.max_length: bound of two-point crossover
    double crossover = 0.8;             // evolution.crossover: p_c
    double mutation = 0.2;              // evolution.mutation: r_mut, per offspring
    int tournament_size = 4;            // evolution.tournament_size (the paper: 4)
    std::int64_t tournaments = 25000;   // run.tournaments: selection steps of the run
    bool cache = true;                  // evolution.cache: reuse results of equal effective code
    std::size_t cache_capacity = 65536; // evolution.cache_capacity: entries kept
};

} // namespace strider::deme
