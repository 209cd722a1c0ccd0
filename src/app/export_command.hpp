// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider export RUN.h5`: a run's champion as a program file, C source or JSON.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_export_command(CLI::App& app);

} // namespace strider::app
