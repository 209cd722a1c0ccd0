// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Strider's configuration: defaults (the paper's), a TOML file, then `--set key=value`
// overrides, checked key by key; and the resolved configuration as TOML text.

#include "control/episode_config.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::io {

// Bad configuration: one line naming where (the file, "--set", or "config" for checks
// across keys), the key, the value and what is allowed, e.g.
// "config paper.toml: world.dt = -0.01: must be in (0, 0.1]",
// "config paper.toml:3:7: <TOML syntax error>", "--set: unknown key 'world.dtt'".
class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The whole configuration. Later sections (run, population, migration) join here.
struct Config {
    control::EpisodeConfig episode;
};

// Defaults, then the file (when given), then each override "key=value" in order
// (the value is TOML; a bare word such as `world` is a string). Every key is checked
// for existence, type and range; then control.interval_s (if given) sets K, and
// sim::validate checks the world. Throws ConfigError, also for an unreadable file.
Config load_config(const std::optional<std::filesystem::path>& file,
                   const std::vector<std::string>& overrides = {});

// Every key with its resolved value, as TOML that load_config reads back to the same Config.
std::string format_config(const Config& config);

} // namespace strider::io
