// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The --config and --set options that every command running episodes takes.

#include "io/config.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace strider::app {

struct ConfigOptions {
    std::string file;
    std::vector<std::string> sets;

    // The defaults, then the file (when given), then each --set.
    io::Config load() const;
};

// Adds --config C.toml and --set KEY=VALUE (one per --set, repeatable) to `command`.
void add_config_options(CLI::App& command, ConfigOptions& options);

} // namespace strider::app
