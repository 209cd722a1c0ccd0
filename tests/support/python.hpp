// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Runs a Python script with the build's python3 (h5py, numpy), as a user's notebook would.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#ifndef STRIDER_PYTHON
#error "STRIDER_PYTHON must be defined by the build (tests/io/CMakeLists.txt)"
#endif

namespace strider::testing {

// Writes `script` to FOLDER/check.py and runs it with `arguments`; returns the exit
// status (-1 when it did not exit) and stdout and stderr together. Arguments are
// single-quoted for the shell, so they must not hold a quote.
inline std::pair<int, std::string> run_python(const std::filesystem::path& folder,
                                              const std::string& script,
                                              const std::vector<std::string>& arguments) {
    const std::filesystem::path file = folder / "check.py";
    std::ofstream(file) << script;
    std::string command = std::string(STRIDER_PYTHON) + " '" + file.string() + "'";
    for (const std::string& argument : arguments) {
        command += " '" + argument + "'";
    }
    command += " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return {-1, "popen failed"};
    }
    std::string output;
    std::array<char, 512> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
        output += buffer.data();
    }
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

} // namespace strider::testing
