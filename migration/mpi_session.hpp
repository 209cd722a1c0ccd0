// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The process's MPI session: MPI_Init on construction, MPI_Finalize on destruction,
// once per process. MPI's global state is wrapped here and nowhere else.

namespace strider::migration {

class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0;
    int size_ = 1;
    bool owner_ = false; // this object initialised MPI, so it finalises it
};

} // namespace strider::migration
