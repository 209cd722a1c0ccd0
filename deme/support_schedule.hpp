// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Shaping annealed over a run: the torso support (shaping.torso_stiffness, torso_damping,
// weight_share) lowered to zero in equal stages, so that a population that learned to
// step while held learns to stay up by itself. Stages rather than a continuous ramp:
// fitness measured under one support does not compare with fitness under another, so
// at each stage the whole population is evaluated again (DemeCore). Not in the paper.

#include <algorithm>
#include <cstdint>

namespace strider::deme {

struct SupportSchedule {
    // shaping.anneal_tournaments: the tournaments over which the support goes from as
    // configured to zero; 0 keeps it as configured for the whole run.
    std::int64_t anneal_tournaments = 0;
    int stages = 10; // shaping.anneal_stages: K, equal drops of 1/K of the support

    bool active() const { return anneal_tournaments > 0 && stages > 0; }

    // The stage after `tournaments_done` tournaments: ⌊t · K / N⌋, at most K (0 when
    // inactive). Stage s holds 1 − s/K of the configured support.
    int stage(std::int64_t tournaments_done) const {
        if (!active() || tournaments_done <= 0) {
            return 0;
        }
        const std::int64_t s = tournaments_done * stages / anneal_tournaments;
        return static_cast<int>(std::min<std::int64_t>(s, stages));
    }
    double scale_at_stage(int s) const {
        return active() ? 1.0 - static_cast<double>(s) / static_cast<double>(stages) : 1.0;
    }
    double scale(std::int64_t tournaments_done) const {
        return scale_at_stage(stage(tournaments_done));
    }
};

} // namespace strider::deme
