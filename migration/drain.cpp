// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Counts out in one MPI_Alltoall, then receives exactly what is owed: sends of any
// size complete, since each is matched by a posted receive.

#include "migration/drain.hpp"

#include "migration/mpi_check.hpp"

#include <cstdint>
#include <vector>

#include <mpi.h>

namespace strider::migration {

void drain(std::span<ByteChannel* const> channels, const DrainHandler& handle) {
    const auto ranks = static_cast<std::size_t>(world_size());
    const std::size_t n = channels.size();
    // sent[r * n + c]: messages this rank sent to rank r on channel c.
    std::vector<std::uint64_t> sent(ranks * n);
    for (std::size_t r = 0; r < ranks; ++r) {
        for (std::size_t c = 0; c < n; ++c) {
            sent[r * n + c] = channels[c]->sent_to(static_cast<int>(r));
        }
    }
    std::vector<std::uint64_t> owed(ranks * n);
    check_mpi(MPI_Alltoall(sent.data(), static_cast<int>(n), MPI_UINT64_T, owed.data(),
                           static_cast<int>(n), MPI_UINT64_T, MPI_COMM_WORLD),
              "MPI_Alltoall");
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t r = 0; r < ranks; ++r) {
            const int source = static_cast<int>(r);
            while (channels[c]->received_from(source) < owed[r * n + c]) {
                handle(c, channels[c]->receive(source));
            }
        }
    }
    for (ByteChannel* channel : channels) {
        channel->finish_sends();
    }
}

} // namespace strider::migration
