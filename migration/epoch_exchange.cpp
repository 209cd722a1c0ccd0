// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// One message per neighbour pair and epoch; MPI keeps each pair's messages in order.

#include "migration/epoch_exchange.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace strider::migration {

EpochExchange::EpochExchange(const Topology& topology, int rank, int tag)
    : topology_(topology), rank_(rank), channel_(tag) {}

std::vector<ReceivedBytes> EpochExchange::exchange(const std::map<int, std::string>& outgoing) {
    const std::vector<int> destinations = topology_.destinations(rank_);
    for (const auto& [destination, bytes] : outgoing) {
        if (std::find(destinations.begin(), destinations.end(), destination) ==
            destinations.end()) {
            throw std::invalid_argument("deme " + std::to_string(rank_) + " has no route to deme " +
                                        std::to_string(destination) + " in the " +
                                        topology_.name() + " topology");
        }
    }
    for (const int destination : destinations) {
        const auto it = outgoing.find(destination);
        channel_.send(destination, it == outgoing.end() ? std::string() : it->second);
    }
    std::vector<ReceivedBytes> arrivals;
    for (const int source : topology_.sources(rank_)) {
        ReceivedBytes got = channel_.receive(source);
        if (!got.bytes.empty()) {
            arrivals.push_back(std::move(got));
        }
    }
    channel_.finish_sends();
    ++epochs_;
    return arrivals;
}

} // namespace strider::migration
