// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The MPI test harness itself (tests/support/mpi_gtest_main.cpp): a failure on one rank
// fails the whole mpirun.

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <string>

// Fails on the rank named by STRIDER_TEST_FAIL_RANK, and only there: CTest runs it
// once (expecting failure) to show that a failure on one rank fails the whole run.
TEST(MpiHarness, FailsOnlyOnTheRankTheEnvironmentNames) {
    const char* named = std::getenv("STRIDER_TEST_FAIL_RANK");
    if (named == nullptr) {
        GTEST_SKIP() << "STRIDER_TEST_FAIL_RANK is not set";
    }
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    EXPECT_NE(rank, std::atoi(named)) << "failing on purpose on rank " << rank;
}
