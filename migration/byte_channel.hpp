// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Byte messages between ranks on one MPI tag, without waiting: MPI_Isend of
// MPI_BYTE out; MPI_Iprobe, MPI_Get_count and MPI_Recv in. (Raw MPI with byte
// buffers rather than Boost.MPI's serialized sends.)

#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <optional>
#include <string>

#include <mpi.h>

namespace strider::migration {

struct ReceivedBytes {
    int source = 0;
    std::string bytes;
};

class ByteChannel {
public:
    explicit ByteChannel(int tag) : tag_(tag) {}
    ByteChannel(const ByteChannel&) = delete;
    ByteChannel& operator=(const ByteChannel&) = delete;
    ~ByteChannel(); // waits for sends still in flight: their buffers live here

    // Starts sending `bytes` to `destination` and returns at once; the buffer is kept
    // until MPI says the send is complete. Throws std::runtime_error on an MPI error.
    void send(int destination, std::string bytes);

    // A message that has arrived on this tag, from any rank, or nothing: never waits.
    std::optional<ReceivedBytes> poll();
    // The next message on this tag from `source` (MPI_ANY_SOURCE: any), waiting for it.
    ReceivedBytes receive(int source = MPI_ANY_SOURCE);

    // Frees the buffers of completed sends; returns how many are still in flight.
    std::size_t progress();
    // Waits until every send has completed.
    void finish_sends();

    std::uint64_t sent() const { return sent_; }
    std::uint64_t received() const { return received_; }
    // Messages sent to `destination` and received from `source` so far (for drain()).
    std::uint64_t sent_to(int destination) const;
    std::uint64_t received_from(int source) const;

private:
    ReceivedBytes take(const MPI_Status& probed);

    struct Pending {
        std::string bytes;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    int tag_;
    std::list<Pending> pending_; // a list: buffers and requests keep their addresses
    std::uint64_t sent_ = 0;
    std::uint64_t received_ = 0;
    std::map<int, std::uint64_t> sent_to_;
    std::map<int, std::uint64_t> received_from_;
};

} // namespace strider::migration
