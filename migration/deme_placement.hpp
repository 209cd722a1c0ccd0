// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which rank evolves which deme: D demes dealt to the R ranks like cards, deme d to
// rank d mod R, so rank r holds r, r + R, r + 2R, … With a dedicated collector
// (first rank 1) rank 0 holds none and the demes are dealt to ranks 1 … R−1: deme d to
// rank 1 + d mod (R − 1). A deme's random stream and records are keyed by its index
// alone, so the same D demes make the same run however they are dealt.

#include <vector>

namespace strider::migration {

class DemePlacement {
public:
    // Deals to ranks first_rank … ranks−1. Throws std::invalid_argument unless
    // 0 ≤ first_rank < ranks and every one of those ranks gets a deme.
    DemePlacement(int demes, int ranks, int first_rank = 0);

    int demes() const { return demes_; }
    int ranks() const { return ranks_; }
    // The ranks that hold demes: ranks − first rank.
    int deme_ranks() const { return ranks_ - first_; }
    // The rank that holds `deme`; throws std::out_of_range outside 0 … D−1.
    int owner(int deme) const;
    // The demes that `rank` holds, ascending (none below the first rank); throws
    // std::out_of_range outside 0 … R−1.
    std::vector<int> demes_of(int rank) const;

private:
    int demes_;
    int ranks_;
    int first_;
};

} // namespace strider::migration
