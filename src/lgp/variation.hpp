// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Variation: random programs, two-point crossover (Fig. 2) and mutation (§2.2).

#include "lgp/program.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"

#include <cstddef>
#include <utility>

namespace strider::lgp {

// A random instruction: op uniform over the 7 codes of Table 1; src1 and src2
// uniform over all registers r1…r<count>; dst uniform over the calculation registers.
Instruction random_instruction(const RegisterLayout& layout, Rng& rng);

// A random program whose length is uniform on 1 … 2⟨L_i⟩ − 1, so its expected
// length is ⟨L_i⟩ (`mean_length`, ≥ 1).
Program random_program(const RegisterLayout& layout, int mean_length, Rng& rng);

// Two-point crossover (Fig. 2): a segment of each parent, each at least one
// instruction long, is chosen at random and the two are swapped. Draws that would
// make an offspring longer than `max_length` are redrawn (up to 16 times); after
// that, segments of equal length are swapped, so lengths never exceed the bound
// unless a parent already did.
std::pair<Program, Program> two_point_crossover(const Program& mother, const Program& father,
                                                std::size_t max_length, Rng& rng);

// With probability r_mut per offspring, one instruction chosen uniformly is replaced
// by random_instruction(). Returns whether an instruction was replaced. (The paper
// calls r_mut the mutation rate; Strider reads it as the chance that an offspring is
// mutated, since per-instruction rates of 0.8 would randomise whole programs.)
bool mutate(Program& program, const RegisterLayout& layout, double r_mut, Rng& rng);

} // namespace strider::lgp
