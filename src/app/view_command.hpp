// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider view`: a run's champion or a recorded trajectory as a 3-D gait viewer in one HTML file.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_view_command(CLI::App& app);

} // namespace strider::app
