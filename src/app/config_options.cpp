// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// --config and --set, declared once.

#include "app/config_options.hpp"

#include <filesystem>
#include <optional>

namespace strider::app {

io::Config ConfigOptions::load() const {
    return io::load_config(file.empty() ? std::nullopt : std::optional<std::filesystem::path>(file),
                           sets);
}

void add_config_options(CLI::App& command, ConfigOptions& options) {
    command
        .add_option("--config", options.file,
                    "TOML configuration (configs/paper-ode.toml, configs/quick.toml); default: "
                    "the paper's values (strider config show lists every key)")
        ->type_name("C.toml");
    command
        .add_option("--set", options.sets,
                    "override one configuration key, e.g. --set population.size=32 or --set "
                    "termination.duration_s=60; repeat for more")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false); // so that "--set k=v FILE" leaves FILE alone
}

} // namespace strider::app
