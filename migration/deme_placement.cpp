// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Demes dealt round the ranks.

#include "migration/deme_placement.hpp"

#include <stdexcept>
#include <string>

namespace strider::migration {

DemePlacement::DemePlacement(int demes, int ranks) : demes_(demes), ranks_(ranks) {
    if (ranks < 1 || demes < ranks) {
        throw std::invalid_argument("cannot deal " + std::to_string(demes) + " demes to " +
                                    std::to_string(ranks) +
                                    " ranks: every rank needs a deme (run.demes ≥ ranks ≥ 1)");
    }
}

int DemePlacement::owner(int deme) const {
    if (deme < 0 || deme >= demes_) {
        throw std::out_of_range("deme " + std::to_string(deme) + " is not one of demes 0 … " +
                                std::to_string(demes_ - 1));
    }
    return deme % ranks_;
}

std::vector<int> DemePlacement::demes_of(int rank) const {
    if (rank < 0 || rank >= ranks_) {
        throw std::out_of_range("rank " + std::to_string(rank) + " is not one of ranks 0 … " +
                                std::to_string(ranks_ - 1));
    }
    std::vector<int> held;
    for (int d = rank; d < demes_; d += ranks_) {
        held.push_back(d);
    }
    return held;
}

} // namespace strider::migration
