// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Non-blocking byte messages over MPI_COMM_WORLD.

#include "migration/byte_channel.hpp"

#include "migration/mpi_check.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace strider::migration {

ByteChannel::~ByteChannel() {
    for (Pending& p : pending_) {
        MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    }
}

void ByteChannel::send(int destination, std::string bytes) {
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::runtime_error("a message of " + std::to_string(bytes.size()) +
                                 " bytes is too long for one MPI send");
    }
    progress();
    Pending& p = pending_.emplace_back();
    p.bytes = std::move(bytes);
    check_mpi(MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, destination,
                        tag_, MPI_COMM_WORLD, &p.request),
              "MPI_Isend");
    ++sent_;
    ++sent_to_[destination];
}

ReceivedBytes ByteChannel::take(const MPI_Status& probed) {
    int count = 0;
    check_mpi(MPI_Get_count(&probed, MPI_BYTE, &count), "MPI_Get_count");
    ReceivedBytes r;
    r.source = probed.MPI_SOURCE;
    r.bytes.resize(static_cast<std::size_t>(count));
    check_mpi(MPI_Recv(r.bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, tag_, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
              "MPI_Recv");
    ++received_;
    ++received_from_[r.source];
    return r;
}

std::optional<ReceivedBytes> ByteChannel::poll() {
    int flag = 0;
    MPI_Status status;
    check_mpi(MPI_Iprobe(MPI_ANY_SOURCE, tag_, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag == 0) {
        return std::nullopt;
    }
    return take(status);
}

ReceivedBytes ByteChannel::receive(int source) {
    MPI_Status status;
    check_mpi(MPI_Probe(source, tag_, MPI_COMM_WORLD, &status), "MPI_Probe");
    return take(status);
}

std::size_t ByteChannel::progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
        int done = 0;
        check_mpi(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
        it = done != 0 ? pending_.erase(it) : std::next(it);
    }
    return pending_.size();
}

std::uint64_t ByteChannel::sent_to(int destination) const {
    const auto it = sent_to_.find(destination);
    return it == sent_to_.end() ? 0 : it->second;
}

std::uint64_t ByteChannel::received_from(int source) const {
    const auto it = received_from_.find(source);
    return it == received_from_.end() ? 0 : it->second;
}

void ByteChannel::finish_sends() {
    for (Pending& p : pending_) {
        check_mpi(MPI_Wait(&p.request, MPI_STATUS_IGNORE), "MPI_Wait");
    }
    pending_.clear();
}

} // namespace strider::migration
