// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider replay`: one episode of a program, with its metrics and optionally its trajectory.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_replay_command(CLI::App& app);

} // namespace strider::app
