// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One writer per run: an exclusive lock on RUN.lock beside the run file, held by the
// process that writes the run file (rank 0) for as long as it runs. A second `strider
// evolve` on the same file — a resume started while a killed job's ranks still run, two
// sweep tasks given one output — is refused instead of interleaving two writers.
// The kernel drops the lock when its process dies, kill -9 included, so a stale lock
// file never blocks a resume.

#include <filesystem>
#include <string>

namespace strider::io {

class RunLock {
public:
    // Locks `run_file` + ".lock" (created if need be) and writes the holder's pid,
    // host and start time into it. Throws IoError "RUN is in use by another strider
    // process (pid P on HOST, since T): wait for it to end or stop it, then try again"
    // when another process holds it. Where locks cannot be had at all (a file system
    // without flock, a folder that cannot be written), it holds nothing: the run
    // file's own checks then say what is wrong.
    static RunLock acquire(const std::filesystem::path& run_file);

    RunLock(RunLock&& other) noexcept;
    RunLock& operator=(RunLock&& other) noexcept;
    RunLock(const RunLock&) = delete;
    RunLock& operator=(const RunLock&) = delete;
    ~RunLock();

    bool held() const { return fd_ >= 0; }
    static std::filesystem::path path_for(const std::filesystem::path& run_file);

private:
    explicit RunLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

} // namespace strider::io
