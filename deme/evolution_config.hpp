// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The evolutionary algorithm's settings (Tables 3–4, §3.1.4, §3.2.4), with the paper's defaults.

#include "control/episode_config.hpp"
#include "control/real_range.hpp"
#include "deme/support_schedule.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strider::deme {

// One gene of the real chromosome: the range its initial value is drawn from and that
// mutation keeps it in (finite, lower ≤ upper); the mode defines them (EvoDyn mode:
// control::evodyn_real_ranges).
using RealGene = control::RealRange;

// How offspring enter the population.
enum class ReplacementScheme {
    steady_state, // §3.1.4: a tournament's two children replace its two worst (SteadyStateDeme)
    generational, // §3.2.4: P − E children replace all but the E best (GenerationalDeme)
};

// Which individuals a generation keeps (deme/elite_choice.hpp): the fittest, or the
// fittest of each niche of time upright and first step forward (not in the paper).
enum class EliteNiches {
    none,
    time_and_step,
};

// What a tournament ranks its contestants by (deme/contestant_order.hpp).
enum class Objectives {
    fitness,                  // higher F first (the paper, §3.1.4)
    fitness_and_time,         // Pareto ranking on (F, time upright), then F (not in the paper)
    novelty,                  // the more novel behaviour first (deme/novelty.hpp; not in the paper)
    fitness_and_novelty,      // Pareto ranking on (F, novelty), then F (not in the paper)
    fitness_time_and_novelty, // Pareto ranking on (F, time upright, novelty), then F (not in the
                              // paper)
    // Pareto ranking on (F, time upright after the first step forward), then F (not in the
    // paper)
    fitness_and_time_after_step,
    // Pareto ranking on (F, time upright + time upright after the first step forward),
    // then F (not in the paper)
    fitness_and_step_weighted_time,
    // Pareto ranking on (F, time upright + time with the weight over a foot), then F (not
    // in the paper)
    fitness_and_weight_shifted_time,
    // Pareto ranking on (F, time with the weight over a foot), then F (not in the paper)
    fitness_and_weight_over_foot,
};

// Whether a tournament needs its contestants' novelty (and episodes their behaviour).
constexpr bool uses_novelty(Objectives objectives) {
    return objectives == Objectives::novelty || objectives == Objectives::fitness_and_novelty ||
           objectives == Objectives::fitness_time_and_novelty;
}

// Novelty search's settings (deme/novelty.hpp), used only when evolution.objectives
// ranks by novelty.
struct NoveltyConfig {
    int neighbours = 15;               // novelty.neighbours: k (Lehman & Stanley's 15)
    double archive_probability = 0.02; // novelty.archive_probability: per child
    int archive_capacity = 2000;       // novelty.archive_capacity: the oldest leaves
    double sample_s = 1.0;             // novelty.sample_s (Lehman & Stanley: every second)
    control::Behaviour behaviour = control::Behaviour::centre_of_mass; // novelty.behaviour
};

// How robust evaluation scores an individual's trials (deme/robust_evaluator.hpp).
enum class RobustScore {
    worst, // the trial of lowest F, all its metrics
    mean,  // the nominal trial's metrics with the mean F of all trials
};

// Robust evaluation: each individual tried in the nominal world and in `trials`
// perturbed ones, in this order: mass × (1 + m), mass × (1 − m), friction × (1 − f),
// friction × (1 + f), a push forward, one backward, one to the left, the other ODE
// stepper, the step halved (the control interval and the contact's spring and damper
// kept, as `strider replay --dt`). `first_trial` picks where in that order the trials
// start, so that e.g. the last two (the integrators alone) can be asked for. Not in the
// paper; off (0 trials) by default.
struct RobustConfig {
    int trials = 0;                         // robust.trials: 0 … 9 perturbed trials
    int first_trial = 1;                    // robust.first_trial: 1 … 9, where they start
    RobustScore score = RobustScore::worst; // robust.score
    double mass_share = 0.05;               // robust.mass_share: m
    double friction_share = 0.3;            // robust.friction_share: f
    double push_n = 50.0;                   // robust.push_n: the pushes' force, N
    double push_at_s = 5.0;                 // robust.push_at_s: when they come, s
};
inline constexpr int max_robust_trials = 9;

// Whether robust.first_trial and robust.trials stay within the trials there are, and
// the one line that says how they do not (the config's check and robust_trials' share it).
inline bool robust_trials_in_range(const RobustConfig& robust) {
    return robust.first_trial >= 1 && robust.first_trial + robust.trials - 1 <= max_robust_trials;
}
inline std::string robust_range_error(const RobustConfig& robust) {
    return "robust.first_trial = " + std::to_string(robust.first_trial) +
           " with robust.trials = " + std::to_string(robust.trials) + " asks for trials " +
           std::to_string(robust.first_trial) + " … " +
           std::to_string(robust.first_trial + robust.trials - 1) + ": there are 1 … " +
           std::to_string(max_robust_trials);
}

struct EvolutionConfig {
    int population_size = 128; // population.size: P (per deme)
    int initial_length = 128;  // population.initial_length: ⟨L_i⟩
    int max_length = 512;      // population.max_length: bound of two-point crossover
    double crossover = 0.8;    // evolution.crossover: p_c
    double mutation = 0.2;     // evolution.mutation: r_mut, per offspring
    int tournament_size = 4;   // evolution.tournament_size (the paper: 4)
    Objectives objectives = Objectives::fitness; // evolution.objectives
    // evolution.odd_deme_objectives: what the odd-numbered demes (1, 3, …) rank by, so
    // that islands search under different rankings (none: evolution.objectives in all).
    std::optional<Objectives> odd_deme_objectives;
    NoveltyConfig novelty;            // novelty.*
    RobustConfig robust;              // robust.*: read by the evaluator
    std::int64_t tournaments = 25000; // run.tournaments: selection steps of the run
    ReplacementScheme replacement = ReplacementScheme::steady_state; // evolution.replacement_scheme
    // evolution.elitism: E, the best individuals a generation copies unchanged into the
    // next (generational only; the paper does not say whether it kept any).
    int elitism = 1;
    // evolution.elite_niches: whether the E kept are the fittest or each niche's fittest.
    EliteNiches elite_niches = EliteNiches::none;
    std::int64_t generations = 400;     // run.generations: generations of a generational run
    bool cache = true;                  // evolution.cache: reuse results of equal effective code
    std::size_t cache_capacity = 65536; // evolution.cache_capacity: entries kept
    // evolution.prefix_reuse: a child whose motor signals on a parent's recorded inputs
    // equal the parent's at every update gets the parent's result unsimulated (ODE mode).
    bool prefix_reuse = false;
    // shaping.anneal_tournaments, shaping.anneal_stages: the torso support lowered in
    // stages over the run (none by default).
    SupportSchedule support_schedule;

    // The real chromosome (EvoDyn mode, §3.2.3): one range per gene, so its length is
    // real_genes.size(); empty (ODE mode) means no real chromosome and no draws for it.
    // Set by the mode, not by a key: the ranges belong to the robot's joints.
    std::vector<RealGene> real_genes;
    double real_mutation = 0.012;     // evolution.real_mutation: per-gene rate (≈ 1/84)
    double real_mutation_sigma = 0.1; // evolution.real_mutation_sigma: σ, share of a range
};

// What deme `deme` ranks by: evolution.odd_deme_objectives for an odd one when set,
// else evolution.objectives.
inline Objectives objectives_of_deme(const EvolutionConfig& config, int deme) {
    return deme % 2 == 1 && config.odd_deme_objectives ? *config.odd_deme_objectives
                                                       : config.objectives;
}

// A generation's tournaments of 4: ⌈(P − E)/2⌉, two children each (§3.2.4).
inline std::int64_t tournaments_per_generation(const EvolutionConfig& config) {
    const std::int64_t places = config.population_size - config.elitism;
    return (places + 1) / 2;
}

// A deme's budget in tournaments: run.tournaments (steady state, §3.1.4), or
// run.generations generations (generational).
inline std::int64_t budget_tournaments(const EvolutionConfig& config) {
    if (config.replacement == ReplacementScheme::steady_state) {
        return config.tournaments;
    }
    return config.generations * tournaments_per_generation(config);
}

} // namespace strider::deme
