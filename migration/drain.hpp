// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The end of a run's point-to-point traffic, with no message lost and none left for
// MPI_Finalize: every rank tells every other how many messages it sent it on each
// channel (one MPI_Alltoall), takes the ones it has not received yet, then waits for
// its own sends. Collective: every rank of MPI_COMM_WORLD calls it once, with its
// channels in the same order.

#include "migration/byte_channel.hpp"

#include <cstddef>
#include <functional>
#include <span>

namespace strider::migration {

// Called for each message that drain() receives: the channel's index in the list
// given to drain(), and the message.
using DrainHandler = std::function<void(std::size_t channel, ReceivedBytes message)>;

// Receives every message still owed to this rank on `channels` (in order of channel,
// then source rank, then arrival), hands each to `handle`, then finishes the sends.
// Throws std::runtime_error on an MPI error.
void drain(std::span<ByteChannel* const> channels, const DrainHandler& handle);

} // namespace strider::migration
