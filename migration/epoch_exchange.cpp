// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// One addressed message per route and epoch; MPI keeps each rank pair's messages in
// order, and the address says which deme each is for.

#include "migration/epoch_exchange.hpp"

#include "migration/codec.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace strider::migration {

EpochExchange::EpochExchange(const Topology& topology, const DemePlacement& placement, int rank,
                             int tag)
    : topology_(topology), placement_(placement), rank_(rank), channel_(tag) {
    if (topology.demes() != placement.demes()) {
        throw std::invalid_argument("the topology has " + std::to_string(topology.demes()) +
                                    " demes, the placement " + std::to_string(placement.demes()));
    }
    for (const int source : placement_.demes_of(rank_)) {
        for (const int destination : topology_.destinations(source)) {
            routes_out_.emplace_back(source, destination);
        }
    }
    for (int source = 0; source < topology_.demes(); ++source) {
        const int from = placement_.owner(source);
        if (from == rank_) {
            continue;
        }
        for (const int destination : topology_.destinations(source)) {
            if (placement_.owner(destination) == rank_) {
                ++expected_[from];
            }
        }
    }
}

std::vector<AddressedBytes> EpochExchange::exchange(const std::map<Route, std::string>& outgoing) {
    for (const auto& [route, bytes] : outgoing) {
        if (!std::binary_search(routes_out_.begin(), routes_out_.end(), route)) {
            throw std::invalid_argument("rank " + std::to_string(rank_) +
                                        " has no route from deme " + std::to_string(route.first) +
                                        " to deme " + std::to_string(route.second) + " in the " +
                                        topology_.name() + " topology");
        }
    }
    std::vector<AddressedBytes> arrivals;
    for (const Route& route : routes_out_) {
        const auto it = outgoing.find(route);
        const std::string none;
        const std::string& bytes = it == outgoing.end() ? none : it->second;
        const int to = placement_.owner(route.second);
        if (to == rank_) {
            if (!bytes.empty()) {
                arrivals.push_back({route.first, route.second, bytes});
            }
        } else {
            channel_.send(to, address(route.first, route.second, bytes));
        }
    }
    std::set<Route> heard;
    for (const auto& [from, count] : expected_) {
        for (std::int64_t k = 0; k < count; ++k) {
            const ReceivedBytes got = channel_.receive(from);
            AddressedBytes message;
            try {
                message = read_address(got.bytes, topology_.demes());
            } catch (const CodecError& e) {
                throw std::runtime_error("rank " + std::to_string(from) +
                                         " broke the epoch exchange: " + e.what());
            }
            const Route route{message.source, message.destination};
            const std::vector<int> routes = topology_.destinations(message.source);
            if (placement_.owner(message.source) != from ||
                placement_.owner(message.destination) != rank_ ||
                std::find(routes.begin(), routes.end(), message.destination) == routes.end() ||
                !heard.insert(route).second) {
                throw std::runtime_error("rank " + std::to_string(from) +
                                         " broke the epoch exchange: a message from deme " +
                                         std::to_string(message.source) + " to deme " +
                                         std::to_string(message.destination) +
                                         " is not one of its routes into rank " +
                                         std::to_string(rank_) + " this epoch");
            }
            if (!message.payload.empty()) {
                arrivals.push_back(std::move(message));
            }
        }
    }
    channel_.finish_sends();
    ++epochs_;
    std::sort(arrivals.begin(), arrivals.end(),
              [](const AddressedBytes& a, const AddressedBytes& b) {
                  return std::pair(a.destination, a.source) < std::pair(b.destination, b.source);
              });
    return arrivals;
}

} // namespace strider::migration
