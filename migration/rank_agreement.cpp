// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT

#include "migration/rank_agreement.hpp"

#include "migration/mpi_check.hpp"

#include <mpi.h>

namespace strider::migration {

int first_failed_rank(bool failed) {
    const int mine = failed ? world_rank() : world_size();
    int first = mine;
    check_mpi(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    return first < world_size() ? first : -1;
}

bool any_rank(bool wanted, MPI_Comm ranks) {
    const int mine = wanted ? 1 : 0;
    int any = 0;
    check_mpi(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, ranks), "MPI_Allreduce");
    return any != 0;
}

} // namespace strider::migration
