// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Counts out in one MPI_Alltoall, then receives exactly what is owed: sends of any
// size complete, since each is matched by a posted receive.

#include "migration/drain.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <mpi.h>

namespace strider::migration {
namespace {

void check(int code, const char* what) {
    if (code != MPI_SUCCESS) {
        throw std::runtime_error(std::string(what) + " failed (MPI error " + std::to_string(code) +
                                 ")");
    }
}

int world_size() {
    int size = 1;
    check(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
    return size;
}

int world_rank() {
    int rank = 0;
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
    return rank;
}

} // namespace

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
    check(MPI_Alltoall(sent.data(), static_cast<int>(n), MPI_UINT64_T, owed.data(),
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

int first_failed_rank(bool failed) {
    const int mine = failed ? world_rank() : world_size();
    int first = mine;
    check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    return first < world_size() ? first : -1;
}

bool any_rank(bool wanted) {
    const int mine = wanted ? 1 : 0;
    int any = 0;
    check(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
    return any != 0;
}

} // namespace strider::migration
