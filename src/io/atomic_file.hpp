// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Replacing a file atomically and durably: write a temporary file beside it, fsync,
// rename over the target, fsync the folder. The target is the old file or the new
// one, never part of one, whatever moment the process is killed at.

#include "io/io_error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace strider::io {

namespace atomic_file_detail {

[[noreturn]] inline void cannot_write(const std::filesystem::path& path,
                                      const std::string& reason) {
    throw IoError("cannot write " + path.string() + ": " + reason);
}

// The prefix of every temporary name beside `path`: ".NAME.tmp-".
inline std::string temporary_prefix(const std::filesystem::path& path) {
    // Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string.
    std::string name = path.filename().string();
    name.insert(0, 1, '.');
    name += ".tmp-";
    return name;
}

// fsync of a file or folder; `shown` names the target in messages.
inline void sync(const std::filesystem::path& path, bool folder,
                 const std::filesystem::path& shown) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
    if (fd < 0) {
        cannot_write(shown, "open " + path.string() + " for fsync: " + std::strerror(errno));
    }
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // Some file systems cannot fsync a folder (EINVAL); the rename is then as durable as
    // they make it.
    if (result != 0 && !(folder && (error == EINVAL || error == ENOTSUP))) {
        cannot_write(shown, "fsync " + path.string() + ": " + std::strerror(error));
    }
}

inline std::filesystem::path folder_of(const std::filesystem::path& path) {
    return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

} // namespace atomic_file_detail

// Checks that `path` can be created (its folder exists and is writable, and `path` is
// not a folder), so that a bad output name fails before any work. Throws IoError
// "cannot write FILE: reason".
inline void check_writable(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    using atomic_file_detail::cannot_write;
    if (path.empty() || !path.has_filename()) {
        cannot_write(path, "not a file name");
    }
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        cannot_write(path, "is a folder");
    }
    const fs::path folder = atomic_file_detail::folder_of(path);
    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status)) {
        cannot_write(path, "folder " + folder.string() + " does not exist");
    }
    if (!fs::is_directory(status)) {
        cannot_write(path, folder.string() + " is not a folder");
    }
    // Creating (and renaming into) the folder needs write and search permission on it.
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        cannot_write(path, "folder " + folder.string() + " is not writable (" +
                               std::strerror(errno) + ")");
    }
}

// Writes `bytes` to `path` (created or truncated); `shown` names the target in
// messages: "cannot write SHOWN: write: No space left on device".
inline void write_bytes(const std::filesystem::path& path, std::string_view bytes,
                        const std::filesystem::path& shown) {
    using atomic_file_detail::cannot_write;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        cannot_write(shown, std::string("create: ") + std::strerror(errno));
    }
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            const int error = n < 0 ? errno : ENOSPC;
            ::close(fd);
            cannot_write(shown, std::string("write: ") + std::strerror(error));
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    if (::close(fd) != 0) {
        cannot_write(shown, std::string("close: ") + std::strerror(errno));
    }
}

// A name beside `path` that no other writer (process or call) uses at the same time:
// ".NAME.tmp-PID-K".
inline std::filesystem::path temporary_beside(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    return path.parent_path() / (atomic_file_detail::temporary_prefix(path) +
                                 std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

// Removes the temporary files beside `path` of writers that no longer run (a writer
// killed mid-write leaves one). Those of live processes are left alone: they may be
// writing. PIDs are of this host; on a shared folder a temporary of a writer on
// another host whose PID is free here is removed too (such a writer would be a second
// run on the same file). Errors are ignored: a leftover does no harm.
inline void remove_stale_temporaries(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    const std::string prefix = atomic_file_detail::temporary_prefix(path);
    std::error_code ec;
    for (fs::directory_iterator it(atomic_file_detail::folder_of(path), ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.starts_with(prefix)) {
            continue;
        }
        const std::string rest = name.substr(prefix.size());
        const auto dash = rest.find('-');
        if (dash == std::string::npos || dash == 0 || dash > 9 ||
            rest.find_first_not_of("0123456789") != dash) {
            continue;
        }
        const long pid = std::stol(rest.substr(0, dash));
        if (pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
            std::error_code ignored;
            fs::remove(it->path(), ignored);
        }
    }
}

// Writes `path` by calling `write(temporary)`, which creates and completes the
// temporary file; then fsyncs it, renames it over `path` and fsyncs the folder. On any
// error the temporary file is removed and the error passed on (filesystem errors as
// IoError "cannot write PATH: reason").
template <class Write>
void replace_file(const std::filesystem::path& path, Write&& write) {
    namespace fs = std::filesystem;
    const fs::path temporary = temporary_beside(path);
    try {
        write(temporary);
        atomic_file_detail::sync(temporary, false, path);
        fs::rename(temporary, path);
    } catch (...) {
        std::error_code ec;
        fs::remove(temporary, ec);
        try {
            throw;
        } catch (const fs::filesystem_error& e) {
            atomic_file_detail::cannot_write(path, e.code().message());
        }
    }
    // After the rename: the new name is durable once the folder is.
    atomic_file_detail::sync(atomic_file_detail::folder_of(path), true, path);
}

} // namespace strider::io
