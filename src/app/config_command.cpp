// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Printing a configuration with every default, file value and override applied.

#include "app/config_command.hpp"

#include "io/config.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

void add_config_command(CLI::App& app) {
    CLI::App* config = app.add_subcommand("config", "Look at configurations.");
    config->require_subcommand(1);
    struct Options {
        std::string file;
        std::vector<std::string> sets;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* show = config->add_subcommand(
        "show", "Print the fully resolved configuration as TOML: the paper's defaults, then the "
                "file, then each --set, every key with a comment saying what it is and allows. "
                "The output is itself a valid configuration file.");
    show->add_option("FILE", opt->file, "TOML configuration; without it, the defaults")
        ->type_name("C.toml");
    show->add_option("--set", opt->sets, "override one key, e.g. --set population.size=32")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    show->callback([opt] {
        const io::Config resolved = io::load_config(
            opt->file.empty() ? std::nullopt : std::optional<std::filesystem::path>(opt->file),
            opt->sets);
        std::cout << io::format_config(resolved);
    });
}

} // namespace strider::app
