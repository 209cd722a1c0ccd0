// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Shaping annealed over a run: the torso support (shaping.torso_stiffness, torso_damping,
// weight_share) lowered to zero in equal stages, so that a population that learned to
// step while held learns to stay up by itself. Stages rather than a continuous ramp:
// fitness measured under one support does not compare with fitness under another, so
// at each stage the whole population is evaluated again (DemeCore). Not in the paper.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace strider::deme {

// How each stage's share falls (shaping.anneal_schedule).
enum class AnnealShape {
    linear,  // stage s holds 1 − s/K: equal drops
    halving, // stage s < K holds 2^−s, stage K none: most stages where little is left
};

struct SupportSchedule {
    // shaping.anneal_tournaments: the tournaments over which the support goes from as
    // configured to zero; 0 keeps it as configured for the whole run.
    std::int64_t anneal_tournaments = 0;
    int stages = 10; // shaping.anneal_stages: K, stages from the whole support to none
    AnnealShape shape = AnnealShape::linear;

    bool active() const { return anneal_tournaments > 0 && stages > 0; }

    // The stage after `tournaments_done` tournaments: ⌊t · K / N⌋, at most K (0 when
    // inactive). Stage s holds 1 − s/K of the configured support (linear) or 2^−s
    // (halving), and stage K none.
    int stage(std::int64_t tournaments_done) const {
        if (!active() || tournaments_done <= 0) {
            return 0;
        }
        const std::int64_t s = tournaments_done * stages / anneal_tournaments;
        return static_cast<int>(std::min<std::int64_t>(s, stages));
    }
    double scale_at_stage(int s) const {
        if (!active()) {
            return 1.0;
        }
        if (shape == AnnealShape::halving) {
            return s >= stages ? 0.0 : std::ldexp(1.0, -s);
        }
        return 1.0 - static_cast<double>(s) / static_cast<double>(stages);
    }
    double scale(std::int64_t tournaments_done) const {
        return scale_at_stage(stage(tournaments_done));
    }
};

} // namespace strider::deme
