// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider program …`: look at, run, export and make single LGP programs.

#include <CLI/CLI.hpp>

namespace strider::app {

// Adds the `program` subcommand and its subcommands show, eval, export-c and
// random to `app`. Each runs as the callback of its subcommand, writes its whole
// output to stdout only when it has succeeded, and throws lgp::ProgramError,
// lgp::LayoutError or UsageError on bad input.
void add_program_command(CLI::App& app);

} // namespace strider::app
