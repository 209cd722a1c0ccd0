// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Decisions every rank takes together: each is one MPI_Allreduce, collective over
// MPI_COMM_WORLD (or the communicator given), so every rank of it must call it at the
// same point.

#include <mpi.h>

namespace strider::migration {

// The lowest rank for which `failed` is true, or −1 when none: lets every rank
// leave together when one of them cannot go on.
int first_failed_rank(bool failed);

// Whether `wanted` is true on any rank of `ranks`.
bool any_rank(bool wanted, MPI_Comm ranks = MPI_COMM_WORLD);

} // namespace strider::migration
