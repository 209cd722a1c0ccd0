// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// How a tournament ranks its contestants: by fitness (the paper, §3.1.4), by novelty,
// or by two or three objectives at once: fitness and the time the episode lasted,
// fitness and novelty, all three, fitness and the time the episode lasted after its
// first step forward, or fitness and the time with the weight over a foot, alone or
// added to the time upright (evolution.objectives).

#include "deme/evolution_config.hpp"
#include "deme/individual.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace strider::deme {

// The time an episode lasted before it ended, the second objective: its duration, or 0
// for a blow-up (whose duration says nothing about standing).
double time_upright(const Individual& individual);
// The time an episode lasted after the first step forward touched down
// (EpisodeResult::first_step_ahead_s), the second objective of
// fitness_and_time_after_step: 0 without one or after a blow-up. A statue and a step
// made just before T score 0 or little; a step made early and held, much.
double time_upright_after_step(const Individual& individual);
// fitness_and_step_weighted_time's second objective is the sum of the two: the time
// after the first step forward counts twice. A step made early and held ranks above a
// statue, and a statue above a lunge and above a step that falls soon after it (a step
// at s and a fall at u score u + (u − s), less than a statue's T when u < (T + s) / 2).
// The seconds spent with the weight over a foot while both feet were down
// (EpisodeResult::weight_over_foot_s), 0 after a blow-up. fitness_and_weight_shifted_time's
// second objective is the time upright plus these: a robot that stands 20 s leaning
// over one foot scores up to 40, a statue that keeps its weight between its feet 20, and
// one that leans to the side and falls at u little more than u. It breeds the weight
// shift that a held lift needs (docs/results.md, "What the steps lack").
// fitness_and_weight_over_foot's second objective is these seconds alone: a statue
// scores 0, and only a robot that leans and stays up scores much.
double time_with_weight_over_foot(const Individual& individual);

// What a contestant is ranked on: its fitness, the second objective's value (time
// upright, a weighting of it, or novelty; 0 under fitness alone) and the third's
// (novelty beside time upright; otherwise 0).
struct Standing {
    double fitness = 0.0;
    double second = 0.0;
    double third = 0.0;
};

// An individual's standing under `objectives`. Novelty needs the deme's population and
// archive (deme/novelty.hpp): the caller's, given as `novelty`.
Standing standing(Objectives objectives, const Individual& individual, double novelty = 0.0);

// Orders `contestants` (indices into a population) best first; standings[k] is
// contestants[k]'s. With Objectives::fitness by fitness; with novelty by novelty, then
// fitness; with the Pareto rankings (fitness_and_time, fitness_and_novelty,
// fitness_time_and_novelty, fitness_and_time_after_step, fitness_and_step_weighted_time,
// fitness_and_weight_shifted_time, fitness_and_weight_over_foot)
// by the number of other contestants that dominate each one on (F, second[, third]) — at
// least as good on all, better on one — fewest first, then, within a front, by crowding
// distance (NSGA-II's, over the contestants: a front's extremes on any objective first,
// the first drawn of equal extremes only), then by fitness. All are stable: equal
// contestants keep their order.
void order_contestants(Objectives objectives, std::span<const Standing> standings,
                       std::span<std::size_t> contestants);
// The same, the standings taken from `population`: for objectives without novelty.
void order_contestants(Objectives objectives, std::span<const Individual> population,
                       std::span<std::size_t> contestants);

// Whether `a` ranks before `b` when they are the only two (a tournament's children).
bool ranks_before(Objectives objectives, const Standing& a, const Standing& b);
// The same for objectives without novelty.
bool ranks_before(Objectives objectives, const Individual& a, const Individual& b);

} // namespace strider::deme
