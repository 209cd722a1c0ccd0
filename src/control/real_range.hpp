// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The range of one real gene: where its random initial value is drawn from and where
// mutation keeps it. One type for the mode that defines the genes (evodyn_genome.hpp)
// and the EA that varies them (deme::RealGene).

namespace strider::control {

struct RealRange {
    double lower = 0.0;
    double upper = 0.0;
    friend bool operator==(const RealRange&, const RealRange&) = default;
};

} // namespace strider::control
