// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider bench physics`: episode throughput against bare ODE stepping of the same motion.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_bench_command(CLI::App& app);

} // namespace strider::app
