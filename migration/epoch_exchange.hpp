// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Sync-mode migration: at each epoch boundary every deme sends exactly one message
// to each of its destinations (empty when it has no migrants) and takes exactly one
// from each of its sources, in source order. Arrivals then depend only on the
// tournament count, never on timing, so a seed and a number of ranks give one run.

#include "migration/byte_channel.hpp"
#include "migration/topology.hpp"

#include <map>
#include <string>
#include <vector>

namespace strider::migration {

class EpochExchange {
public:
    // `tag` must be used by nothing else; one EpochExchange per rank.
    EpochExchange(const Topology& topology, int rank, int tag);

    // Sends outgoing[d] (or an empty message) to every destination d, receives one
    // message from every source (ascending), and waits for its sends. Every rank of
    // the topology must call it at the same epoch. Empty messages are left out of the
    // result, which lists (source, bytes) in ascending source order.
    std::vector<ReceivedBytes> exchange(const std::map<int, std::string>& outgoing);

    std::int64_t epochs() const { return epochs_; }

private:
    const Topology& topology_;
    int rank_;
    ByteChannel channel_;
    std::int64_t epochs_ = 0;
};

} // namespace strider::migration
