// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Build and host facts for run metadata.

#include "io/build_info.hpp"

#include <hdf5.h>

#include <ctime>
#include <unistd.h>

#ifndef STRIDER_VERSION
#error "STRIDER_VERSION must be defined by the build (src/io/CMakeLists.txt)"
#endif
#ifndef STRIDER_GIT_HASH
#define STRIDER_GIT_HASH "unknown"
#endif
#ifndef STRIDER_ODE_VERSION
#define STRIDER_ODE_VERSION "unknown"
#endif

namespace strider::io {

std::string strider_version() {
    return STRIDER_VERSION;
}
std::string git_hash() {
    return STRIDER_GIT_HASH;
}
std::string ode_version() {
    return STRIDER_ODE_VERSION;
}

std::string hdf5_version() {
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

std::string host_name() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) {
        return "unknown";
    }
    return name;
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

} // namespace strider::io
