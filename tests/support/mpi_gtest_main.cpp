// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// A GoogleTest main for tests run as `mpirun -np N`: every rank runs every test, and
// the exit code is the worst over all ranks, so a failure on rank 1 fails the test.

#include "migration/mpi_session.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

int main(int argc, char** argv) {
    strider::migration::MpiSession session(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const int local = RUN_ALL_TESTS() == 0 ? 0 : 1;
    int any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (session.rank() == 0 && any != 0 && local == 0) {
        std::fprintf(stderr, "a test failed on another rank\n");
    }
    return any;
}
