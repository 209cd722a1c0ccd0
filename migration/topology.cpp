// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The ring and fully connected topologies, and the factory that names them.

#include "migration/topology.hpp"

#include "migration/unknown_name.hpp"

#include <stdexcept>

namespace strider::migration {

Topology::Topology(int demes) : demes_(demes) {
    if (demes < 1) {
        throw std::invalid_argument("a migration topology needs at least 1 deme, got " +
                                    std::to_string(demes));
    }
}

std::vector<int> Topology::destinations(int deme) const {
    check(deme);
    return destinations_of(deme);
}

std::vector<int> Topology::sources(int deme) const {
    check(deme);
    return sources_of(deme);
}

void Topology::check(int deme) const {
    if (deme < 0 || deme >= demes_) {
        throw std::out_of_range("deme " + std::to_string(deme) + " is not in the " + name() +
                                " topology of demes 0 … " + std::to_string(demes_ - 1));
    }
}

std::vector<int> RingTopology::destinations_of(int deme) const {
    // A deme does not migrate to itself, so a ring of one has no edge.
    if (demes() == 1) {
        return {};
    }
    return {(deme + 1) % demes()};
}

std::vector<int> RingTopology::sources_of(int deme) const {
    if (demes() == 1) {
        return {};
    }
    return {(deme + demes() - 1) % demes()};
}

std::vector<int> FullyConnectedTopology::destinations_of(int deme) const {
    std::vector<int> others;
    others.reserve(static_cast<std::size_t>(demes() - 1));
    for (int d = 0; d < demes(); ++d) {
        if (d != deme) {
            others.push_back(d);
        }
    }
    return others;
}

std::unique_ptr<Topology> make_topology(std::string_view name, int demes) {
    if (name == "ring") {
        return std::make_unique<RingTopology>(demes);
    }
    if (name == "full") {
        return std::make_unique<FullyConnectedTopology>(demes);
    }
    throw detail::unknown_name("topology", name, topology_names);
}

} // namespace strider::migration
