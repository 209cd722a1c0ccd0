// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT

#include "migration/mpi_check.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

#include <mpi.h>

namespace strider::migration {

void check_mpi(int code, const char* what) {
    if (code != MPI_SUCCESS) {
        char text[MPI_MAX_ERROR_STRING];
        int length = 0;
        MPI_Error_string(code, text, &length);
        throw std::runtime_error(std::string(what) +
                                 " failed: " + std::string(text, static_cast<std::size_t>(length)));
    }
}

int world_rank() {
    int rank = 0;
    check_mpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
    return rank;
}

int world_size() {
    int size = 1;
    check_mpi(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
    return size;
}

} // namespace strider::migration
