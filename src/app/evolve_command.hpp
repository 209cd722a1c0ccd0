// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider evolve`: a run of the steady-state EA, into an HDF5 run file, with checkpoints.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_evolve_command(CLI::App& app, const std::string& command_line);

} // namespace strider::app
