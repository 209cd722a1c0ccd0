// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// flock(2) on RUN.lock: advisory, per open file, released by the kernel with the process.

#include "io/run_lock.hpp"

#include "io/io_error.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>
#include <utility>

namespace strider::io {

namespace {

std::string holder_text() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char when[32] = {};
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
    std::string text = "pid ";
    text += std::to_string(getpid());
    text += " on ";
    text += host;
    text += ", since ";
    text += when;
    return text;
}

// What the holder wrote, for the message: "pid 123 on node7, since 2026-…Z".
std::string read_holder(int fd) {
    char buffer[512] = {};
    const ssize_t n = pread(fd, buffer, sizeof buffer - 1, 0);
    std::string text = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) {
        text.pop_back();
    }
    return text.empty() ? "pid unknown" : text;
}

} // namespace

std::filesystem::path RunLock::path_for(const std::filesystem::path& run_file) {
    std::filesystem::path lock = run_file;
    lock += ".lock";
    return lock;
}

RunLock RunLock::acquire(const std::filesystem::path& run_file) {
    const std::filesystem::path path = path_for(run_file);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        return RunLock(-1); // the run file's own checks report an unwritable folder
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        if (error == EWOULDBLOCK) {
            std::string message = run_file.string();
            message += " is in use by another strider process (";
            message += read_holder(fd);
            message += "): wait for it to end or stop it, then try again";
            ::close(fd);
            throw IoError(message);
        }
        ::close(fd); // ENOLCK, EOPNOTSUPP…: a file system without locks
        return RunLock(-1);
    }
    // Who holds it, for another process's message; without the note the lock still holds.
    const std::string text = holder_text() + "\n";
    [[maybe_unused]] const bool noted =
        ::ftruncate(fd, 0) == 0 && ::pwrite(fd, text.data(), text.size(), 0) >= 0;
    return RunLock(fd);
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) {
            ::close(fd_);
        }
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

RunLock::~RunLock() {
    if (fd_ >= 0) {
        ::close(fd_); // closing the last descriptor releases the lock
    }
}

} // namespace strider::io
