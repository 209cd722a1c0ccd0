// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// MPI's return codes as exceptions, and this process's place in MPI_COMM_WORLD.

namespace strider::migration {

// Throws std::runtime_error "WHAT failed: MPI's text for the code" unless `code` is
// MPI_SUCCESS.
void check_mpi(int code, const char* what);

int world_rank();
int world_size();

} // namespace strider::migration
