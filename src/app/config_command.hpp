// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider config show`: the fully resolved configuration.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_config_command(CLI::App& app);

} // namespace strider::app
