// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider report`: a run's summary, or a sweep's Table 5.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_report_command(CLI::App& app);

} // namespace strider::app
