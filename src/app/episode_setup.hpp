// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the episode commands (replay, bench physics) share: loading a mode's program and
// EvoDyn mode's reals, and changing the step length while keeping contact physics and
// control rate.

#include "control/episode_config.hpp"
#include "io/config.hpp"
#include "lgp/program.hpp"
#include "lgp/register_layout.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace strider::app {

// A program for the layout named `layout` (io::mode_layout(config).name): the file's header
// must name it, or be absent.
lgp::Program load_mode_program(const std::string& file, const std::string& layout);

// EvoDyn mode's 84 reals (A_i, k_i, δ_i, then their rate constants c; the order of
// src/control/evodyn_genome.hpp) from a text file: one number per line, anything after
// '#' a comment, blank lines skipped. Throws UsageError naming the file (and the line):
// unreadable, not a number, not finite, not 84 of them.
std::vector<double> load_reals_file(const std::string& file);
// One real of such a file, `text` without surrounding blanks: a decimal number, a leading
// '+' allowed, finite (%.17g output reads back exactly). Throws UsageError
// "WHERE'TEXT' is not a number" or "WHERETEXT: must be finite", `where` being e.g.
// "r.txt:3: ".
double parse_real(std::string_view text, const std::string& where);

// control::change_step_length, after refusing a `dt` that is not > 0 (UsageError).
void change_step_length(control::EpisodeConfig& config, double dt);

} // namespace strider::app
