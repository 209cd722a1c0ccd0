// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider survey`: many episodes under one configuration, and the distribution of how
// they end, for comparing readings of the paper before any evolution is run.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_survey_command(CLI::App& app);

} // namespace strider::app
