// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which rank evolves which deme: D demes dealt to R ranks like cards, deme d to rank
// d mod R, so rank r holds r, r + R, r + 2R, … A deme's random stream and records are
// keyed by its index alone, so the same D demes make the same run on any R ≤ D.

#include <vector>

namespace strider::migration {

class DemePlacement {
public:
    // Throws std::invalid_argument unless 1 ≤ ranks ≤ demes.
    DemePlacement(int demes, int ranks);

    int demes() const { return demes_; }
    int ranks() const { return ranks_; }
    // The rank that holds `deme`; throws std::out_of_range outside 0 … D−1.
    int owner(int deme) const;
    // The demes that `rank` holds, ascending; throws std::out_of_range outside 0 … R−1.
    std::vector<int> demes_of(int rank) const;

private:
    int demes_;
    int ranks_;
};

} // namespace strider::migration
