// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// MPI_Init and MPI_Finalize, with errors returned rather than aborting.

#include "migration/mpi_session.hpp"

#include <mpi.h>

#include <stdexcept>

namespace strider::migration {

MpiSession::MpiSession(int& argc, char**& argv) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised == 0) {
        if (MPI_Init(&argc, &argv) != MPI_SUCCESS) {
            throw std::runtime_error("MPI_Init failed");
        }
        owner_ = true;
    }
    // Errors come back as codes, to be turned into messages, not as an abort.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    if (owner_) {
        MPI_Finalize();
    }
}

} // namespace strider::migration
