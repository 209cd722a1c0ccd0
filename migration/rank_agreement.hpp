// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Decisions every rank takes together: each is one MPI_Allreduce, collective over
// MPI_COMM_WORLD, so every rank must call it at the same point.

namespace strider::migration {

// The lowest rank for which `failed` is true, or −1 when none: lets every rank
// leave together when one of them cannot go on.
int first_failed_rank(bool failed);

// Whether `wanted` is true on any rank.
bool any_rank(bool wanted);

} // namespace strider::migration
