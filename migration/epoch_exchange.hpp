// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Sync-mode migration: at each epoch boundary every deme sends exactly one message
// along each of its routes (empty when it has no migrants) and takes exactly one along
// each route into it. Arrivals are handed over in the order of destination, then
// source, so they depend only on the tournament count: never on timing, and never on
// how the demes are dealt to ranks (one seed and D demes give one run on any R ≤ D).
// A route between two demes of the same rank never touches MPI.

#include "migration/addressed_bytes.hpp"
#include "migration/byte_channel.hpp"
#include "migration/deme_placement.hpp"
#include "migration/topology.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace strider::migration {

// (source deme, destination deme)
using Route = std::pair<int, int>;

class EpochExchange {
public:
    // `tag` must be used by nothing else; one EpochExchange per rank. Keeps references
    // to `topology` and `placement`, which must have the same number of demes.
    EpochExchange(const Topology& topology, const DemePlacement& placement, int rank, int tag);

    // Sends outgoing[route] (or an empty message) along every route out of this rank's
    // demes, receives one message along every route into them, and waits for its sends.
    // Every rank must call it at the same epoch. Throws std::invalid_argument for an
    // outgoing route that is not one of this rank's, std::runtime_error for a message
    // from another rank that breaks the exchange (a route it does not hold, or twice).
    // Empty messages are left out of the result, which is ordered by destination, then
    // source.
    std::vector<AddressedBytes> exchange(const std::map<Route, std::string>& outgoing);

    std::int64_t epochs() const { return epochs_; }

private:
    const Topology& topology_;
    const DemePlacement& placement_;
    int rank_;
    std::vector<Route> routes_out_;        // from this rank's demes, ascending
    std::map<int, std::int64_t> expected_; // per other rank: its routes into this rank's demes
    ByteChannel channel_;
    std::int64_t epochs_ = 0;
};

} // namespace strider::migration
