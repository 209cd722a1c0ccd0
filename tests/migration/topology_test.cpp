// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Migration topologies: the ring's and the full graph's neighbours, and the factory.

#include "migration/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::migration {
namespace {

using Demes = std::vector<int>;

TEST(Topology, RingOfOneDemeHasNoNeighbours) {
    const RingTopology ring(1);
    EXPECT_EQ(ring.demes(), 1);
    EXPECT_EQ(ring.destinations(0), Demes{});
    EXPECT_EQ(ring.sources(0), Demes{});
}

TEST(Topology, RingOfTwoDemesSendToEachOther) {
    const RingTopology ring(2);
    EXPECT_EQ(ring.destinations(0), Demes{1});
    EXPECT_EQ(ring.destinations(1), Demes{0});
    EXPECT_EQ(ring.sources(0), Demes{1});
    EXPECT_EQ(ring.sources(1), Demes{0});
}

TEST(Topology, RingOfFiveSendsToTheNextAndHearsFromThePrevious) {
    const RingTopology ring(5);
    const std::vector<Demes> next{{1}, {2}, {3}, {4}, {0}};
    const std::vector<Demes> previous{{4}, {0}, {1}, {2}, {3}};
    for (int r = 0; r < 5; ++r) {
        EXPECT_EQ(ring.destinations(r), next[static_cast<std::size_t>(r)]) << "deme " << r;
        EXPECT_EQ(ring.sources(r), previous[static_cast<std::size_t>(r)]) << "deme " << r;
    }
}

TEST(Topology, FullyConnectedSendsToEveryOtherDemeAscending) {
    const FullyConnectedTopology full(4);
    EXPECT_EQ(full.destinations(0), (Demes{1, 2, 3}));
    EXPECT_EQ(full.destinations(2), (Demes{0, 1, 3}));
    EXPECT_EQ(full.sources(3), (Demes{0, 1, 2}));
    EXPECT_EQ(FullyConnectedTopology(1).destinations(0), Demes{});
}

// Whatever the graph, "s sends to d" and "d hears from s" must be the same edge set.
TEST(Topology, SourcesAreExactlyTheDemesThatSendThere) {
    for (const std::string_view name : topology_names) {
        for (int n = 1; n <= 6; ++n) {
            const auto topology = make_topology(name, n);
            for (int s = 0; s < n; ++s) {
                for (int d = 0; d < n; ++d) {
                    const Demes to = topology->destinations(s);
                    const Demes from = topology->sources(d);
                    const bool sends = std::find(to.begin(), to.end(), d) != to.end();
                    const bool hears = std::find(from.begin(), from.end(), s) != from.end();
                    EXPECT_EQ(sends, hears) << name << " of " << n << ": " << s << " → " << d;
                    EXPECT_FALSE(s == d && sends) << name << ": deme " << s << " sends to itself";
                }
            }
        }
    }
}

TEST(Topology, FactoryBuildsTheNamedTopology) {
    const auto ring = make_topology("ring", 3);
    EXPECT_EQ(ring->name(), "ring");
    EXPECT_EQ(ring->demes(), 3);
    EXPECT_EQ(ring->destinations(2), Demes{0});
    const auto full = make_topology("full", 3);
    EXPECT_EQ(full->name(), "full");
    EXPECT_EQ(full->destinations(2), (Demes{0, 1}));
}

TEST(Topology, FactoryRefusesAnUnknownNameListingTheAllowedOnes) {
    try {
        make_topology("star", 4);
        FAIL() << "no exception for an unknown topology";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("\"star\""), std::string::npos) << message;
        EXPECT_NE(message.find("ring, full"), std::string::npos) << message;
    }
}

TEST(Topology, RefusesFewerThanOneDeme) {
    EXPECT_THROW(RingTopology(0), std::invalid_argument);
    EXPECT_THROW(make_topology("full", -1), std::invalid_argument);
}

TEST(Topology, RefusesADemeOutsideItsRange) {
    const RingTopology ring(3);
    EXPECT_THROW(ring.destinations(3), std::out_of_range);
    EXPECT_THROW(ring.sources(-1), std::out_of_range);
}

} // namespace
} // namespace strider::migration
