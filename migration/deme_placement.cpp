// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Demes dealt round the ranks.

#include "migration/deme_placement.hpp"

#include <stdexcept>
#include <string>

namespace strider::migration {

DemePlacement::DemePlacement(int demes, int ranks, int first_rank)
    : demes_(demes), ranks_(ranks), first_(first_rank) {
    if (first_rank < 0 || first_rank >= ranks || demes < ranks - first_rank) {
        throw std::invalid_argument("cannot deal " + std::to_string(demes) + " demes to ranks " +
                                    std::to_string(first_rank) + " … " + std::to_string(ranks - 1) +
                                    ": every one of them needs a deme");
    }
}

int DemePlacement::owner(int deme) const {
    if (deme < 0 || deme >= demes_) {
        throw std::out_of_range("deme " + std::to_string(deme) + " is not one of demes 0 … " +
                                std::to_string(demes_ - 1));
    }
    return first_ + deme % deme_ranks();
}

std::vector<int> DemePlacement::demes_of(int rank) const {
    if (rank < 0 || rank >= ranks_) {
        throw std::out_of_range("rank " + std::to_string(rank) + " is not one of ranks 0 … " +
                                std::to_string(ranks_ - 1));
    }
    std::vector<int> held;
    for (int d = rank - first_; rank >= first_ && d < demes_; d += deme_ranks()) {
        held.push_back(d);
    }
    return held;
}

} // namespace strider::migration
