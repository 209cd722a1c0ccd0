// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The end of a run: drain() takes every message still owed, on several channels,
// including messages far above MPI's eager limit whose sends cannot complete alone.

#include "migration/byte_channel.hpp"
#include "migration/drain.hpp"
#include "migration/rank_agreement.hpp"

#include "world.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace strider::migration {
namespace {

using test::rank;
using test::size;

// What rank `from` sends rank `to` as its k-th message on channel c: sizes from a few
// bytes to 2 MiB, so that some go by rendezvous.
std::string payload(int from, int to, int c, int k) {
    const std::size_t bytes = (k % 3 == 2) ? (std::size_t{2} << 20) : std::size_t(16 + k);
    return std::string(bytes, static_cast<char>('a' + (from * 7 + to * 3 + c + k) % 26));
}

int messages(int from, int to, int c) {
    return (from + 2 * to + c) % 4 + 1;
}

TEST(MpiDrain, EveryOwedMessageIsReceivedOnceWithNothingLeft) {
    ByteChannel first(31);
    ByteChannel second(32);
    std::array<ByteChannel*, 2> channels{&first, &second};
    for (int to = 0; to < size(); ++to) {
        if (to == rank()) {
            continue;
        }
        for (int c = 0; c < 2; ++c) {
            for (int k = 0; k < messages(rank(), to, c); ++k) {
                channels[static_cast<std::size_t>(c)]->send(to, payload(rank(), to, c, k));
            }
        }
    }
    // One message of the first channel is taken before the end, as a run would.
    const int before = (rank() + size() - 1) % size();
    const ReceivedBytes early = first.receive(before);
    EXPECT_EQ(early.bytes, payload(before, rank(), 0, 0));

    std::vector<std::vector<int>> count(2, std::vector<int>(static_cast<std::size_t>(size())));
    bool intact = true;
    drain(channels, [&](std::size_t c, ReceivedBytes m) {
        const int k =
            count[c][static_cast<std::size_t>(m.source)]++ + (c == 0 && m.source == before);
        intact = intact && m.bytes == payload(m.source, rank(), static_cast<int>(c), k);
    });
    EXPECT_TRUE(intact);
    for (int from = 0; from < size(); ++from) {
        for (int c = 0; c < 2; ++c) {
            const int expected =
                from == rank() ? 0 : messages(from, rank(), c) - (c == 0 && from == before);
            EXPECT_EQ(count[static_cast<std::size_t>(c)][static_cast<std::size_t>(from)], expected)
                << "from rank " << from << " on channel " << c;
        }
    }
    // Nothing is left on either tag.
    int flag = 1;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Iprobe(MPI_ANY_SOURCE, 31, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    EXPECT_EQ(flag, 0);
    MPI_Iprobe(MPI_ANY_SOURCE, 32, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    EXPECT_EQ(flag, 0);
    EXPECT_EQ(first.progress(), 0U);
}

TEST(MpiDrain, FirstFailedRankAndAnyRankAgreeEverywhere) {
    EXPECT_EQ(first_failed_rank(false), -1);
    EXPECT_EQ(first_failed_rank(rank() == size() - 1), size() - 1);
    EXPECT_EQ(first_failed_rank(true), 0);
    EXPECT_FALSE(any_rank(false));
    EXPECT_TRUE(any_rank(rank() == 1));
}

} // namespace
} // namespace strider::migration
