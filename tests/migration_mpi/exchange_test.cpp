// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Migrants between real MPI ranks: the codec over the byte channel, around a ring.

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "migration/byte_channel.hpp"
#include "migration/codec.hpp"
#include "migration/deme_placement.hpp"
#include "migration/epoch_exchange.hpp"
#include "migration/topology.hpp"

#include "world.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <bit>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::migration {
namespace {

constexpr int migrant_tag = 11;

using test::rank;
using test::size;

// The migrants deme `deme` sends in this test: random programs with made-up metrics.
// Any rank can make any deme's, so a receiver knows what it should get.
std::vector<deme::Individual> migrants_of(int deme, int count) {
    lgp::Rng rng(2007, static_cast<std::uint64_t>(deme));
    std::vector<deme::Individual> out;
    for (int k = 0; k < count; ++k) {
        deme::Individual in;
        in.id = (static_cast<std::uint64_t>(deme) << 48) | static_cast<std::uint64_t>(k + 1);
        in.origin_deme = deme;
        in.birth_tournament = 10 * k;
        in.program = lgp::random_program(lgp::ode_layout(), 32, rng);
        in.result.fitness = 100.0 * rng.uniform01() - 50.0;
        in.result.steps = 4000;
        in.result.duration_s = 36.0;
        in.result.energy_j = rng.uniform01();
        out.push_back(std::move(in));
    }
    return out;
}

void expect_same(const deme::Individual& a, const deme::Individual& b) {
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.origin_deme, b.origin_deme);
    EXPECT_EQ(a.birth_tournament, b.birth_tournament);
    EXPECT_EQ(a.program, b.program);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.result.fitness),
              std::bit_cast<std::uint64_t>(b.result.fitness));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.result.energy_j),
              std::bit_cast<std::uint64_t>(b.result.energy_j));
}

TEST(MpiExchange, RunsOnAtLeastTwoRanks) {
    ASSERT_GE(size(), 2);
}

TEST(MpiExchange, MigrantsGoAroundTheRingIntactBetweenRealRanks) {
    const RingTopology ring(size());
    ByteChannel channel(migrant_tag);
    for (const int destination : ring.destinations(rank())) {
        channel.send(destination, encode(migrants_of(rank(), 3), rank(), 42));
    }
    for (const int source : ring.sources(rank())) {
        const ReceivedBytes got = channel.receive(source);
        EXPECT_EQ(got.source, source);
        const Message message = decode(got.bytes, lgp::ode_layout(), 8);
        EXPECT_EQ(message.source_deme, source);
        EXPECT_EQ(message.source_tournament, 42);
        const std::vector<deme::Individual> expected = migrants_of(source, 3);
        ASSERT_EQ(message.migrants.size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k) {
            expect_same(message.migrants[k], expected[k]);
        }
    }
    channel.finish_sends();
    EXPECT_EQ(channel.sent(), ring.destinations(rank()).size());
    EXPECT_EQ(channel.received(), ring.sources(rank()).size());
    MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiExchange, PollReturnsAtOnceWhenNothingHasArrived) {
    ByteChannel channel(migrant_tag + 1);
    EXPECT_FALSE(channel.poll().has_value());
    MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiExchange, AMalformedMessageIsReceivedAndRefusedNotExecuted) {
    ByteChannel channel(migrant_tag + 2);
    const int next = (rank() + 1) % size();
    // Every rank sends garbage, then a real message, to the next rank.
    channel.send(next, std::string("STRIDERM garbage that is no migrant message"));
    channel.send(next, encode(migrants_of(rank(), 1), rank(), 7));
    const int previous = (rank() + size() - 1) % size();
    const ReceivedBytes garbage = channel.receive(previous);
    EXPECT_THROW(decode(garbage.bytes, lgp::ode_layout(), 8), CodecError);
    const ReceivedBytes real = channel.receive(previous); // in order: MPI does not overtake
    const Message message = decode(real.bytes, lgp::ode_layout(), 8);
    expect_same(message.migrants.at(0), migrants_of(previous, 1).at(0));
    channel.finish_sends();
    MPI_Barrier(MPI_COMM_WORLD);
}

TEST(MpiExchange, PolledArrivalsAllComeInWithoutWaiting) {
    ByteChannel channel(migrant_tag + 3);
    const int next = (rank() + 1) % size();
    constexpr int messages = 50;
    for (int k = 0; k < messages; ++k) {
        channel.send(next, encode(migrants_of(rank(), 1), rank(), k));
    }
    int arrived = 0;
    std::int64_t last = -1;
    while (arrived < messages) {
        channel.progress();
        if (const auto got = channel.poll()) {
            const Message m = decode(got->bytes, lgp::ode_layout(), 8);
            EXPECT_GT(m.source_tournament, last); // one sender's messages keep their order
            last = m.source_tournament;
            ++arrived;
        }
    }
    channel.finish_sends();
    EXPECT_EQ(channel.received(), static_cast<std::uint64_t>(messages));
    MPI_Barrier(MPI_COMM_WORLD);
}

// Sends along every route of this rank's demes for 20 epochs and checks what arrives:
// deme s sends on even epochs only when s is even, to test empty epochs too.
void exchange_for_20_epochs(const Topology& topology, const DemePlacement& placement, int tag) {
    EpochExchange exchange(topology, placement, rank(), tag);
    const std::vector<int> mine = placement.demes_of(rank());
    const auto sends = [](int source, int epoch) { return epoch % 2 == 0 || source % 2 == 1; };
    for (int epoch = 0; epoch < 20; ++epoch) {
        std::map<Route, std::string> outgoing;
        for (const int source : mine) {
            if (sends(source, epoch)) {
                for (const int destination : topology.destinations(source)) {
                    outgoing[{source, destination}] =
                        encode(migrants_of(source, 1 + epoch % 3), source, epoch);
                }
            }
        }
        const std::vector<AddressedBytes> arrivals = exchange.exchange(outgoing);
        // Expected: every route into this rank's demes whose source sent, ordered by
        // destination, then source.
        std::vector<Route> expected;
        for (const int destination : mine) {
            for (const int source : topology.sources(destination)) {
                if (sends(source, epoch)) {
                    expected.emplace_back(destination, source);
                }
            }
        }
        ASSERT_EQ(arrivals.size(), expected.size()) << "epoch " << epoch;
        for (std::size_t k = 0; k < arrivals.size(); ++k) {
            EXPECT_EQ(arrivals[k].destination, expected[k].first) << "epoch " << epoch;
            EXPECT_EQ(arrivals[k].source, expected[k].second) << "epoch " << epoch;
            const Message m = decode(arrivals[k].payload, lgp::ode_layout(), 8);
            EXPECT_EQ(m.source_deme, arrivals[k].source);
            EXPECT_EQ(m.source_tournament, epoch); // this epoch's, never a neighbour's
            EXPECT_EQ(m.migrants.size(), static_cast<std::size_t>(1 + epoch % 3));
        }
    }
    EXPECT_EQ(exchange.epochs(), 20);
}

TEST(EpochExchange, EveryDemeGetsExactlyItsSourcesMessagesEachEpoch) {
    const RingTopology ring(size());
    exchange_for_20_epochs(ring, DemePlacement(size(), size()), migrant_tag + 4);
}

// Four demes on two ranks: 0 and 2 here, 1 and 3 there. The ring's routes all cross
// ranks; the full graph's 0 → 2 and 1 → 3 stay on one rank and never touch MPI.
TEST(EpochExchange, SeveralDemesPerRankEachGetTheirOwnMessagesInOrder) {
    const DemePlacement four(4, size());
    exchange_for_20_epochs(RingTopology(4), four, migrant_tag + 6);
    exchange_for_20_epochs(FullyConnectedTopology(4), four, migrant_tag + 7);
}

TEST(EpochExchange, RefusesARouteTheTopologyDoesNotHave) {
    const RingTopology ring(size());
    const DemePlacement placement(size(), size());
    EpochExchange exchange(ring, placement, rank(), migrant_tag + 5);
    std::map<Route, std::string> to_myself{{{rank(), rank()}, "to myself"}};
    EXPECT_THROW(exchange.exchange(to_myself), std::invalid_argument);
    // Nor from a deme of another rank.
    const int other = (rank() + 1) % size();
    std::map<Route, std::string> not_mine{{{other, ring.destinations(other).at(0)}, "x"}};
    EXPECT_THROW(exchange.exchange(not_mine), std::invalid_argument);
}

} // namespace
} // namespace strider::migration
