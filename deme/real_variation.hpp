// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Variation of the real chromosome (§3.2.3): random genes, one-point crossover, Gaussian mutation.

#include "deme/evolution_config.hpp"
#include "lgp/random.hpp"

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace strider::deme {

// A random real chromosome: gene i is lower_i + (upper_i − lower_i) · uniform01(), kept
// within [lower_i, upper_i], drawn in gene order (one word each). No genes, no draw.
// Every gene must have finite bounds with lower ≤ upper (EvolutionConfig is checked
// by the deme).
std::vector<double> random_reals(std::span<const RealGene> genes, lgp::Rng& rng);

// One-point crossover (§3.2.4): for n ≥ 2 genes a cut c = 1 + below(n − 1) in 1 … n − 1;
// child 0 is mother[0, c) then father[c, n), child 1 father[0, c) then mother[c, n), so
// each child holds a non-empty part of each parent and the length n. With n < 2 there
// is nowhere to cut: the children are copies and nothing is drawn. Throws
// std::invalid_argument when the parents' lengths differ.
std::pair<std::vector<double>, std::vector<double>>
one_point_crossover(const std::vector<double>& mother, const std::vector<double>& father,
                    lgp::Rng& rng);

// Gaussian mutation: for each gene i in order, bernoulli(p) is always drawn; when it
// hits, x_i += σ · (upper_i − lower_i) · normal(), then x_i is clamped to
// [lower_i, upper_i]. p is the per-gene rate (evolution.real_mutation), σ the step
// as a share of the gene's range (evolution.real_mutation_sigma). Returns how many
// genes were hit (a hit may leave a gene unchanged when it is clamped back to the
// bound it stood on). Throws std::invalid_argument when `reals` and `genes` differ
// in length.
std::size_t mutate_reals(std::vector<double>& reals, std::span<const RealGene> genes, double p,
                         double sigma, lgp::Rng& rng);

} // namespace strider::deme
