// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// `strider bench prefix-reuse`: how many of an offspring's world steps are its parent's.

#include <CLI/CLI.hpp>

namespace strider::app {

void add_prefix_reuse_bench(CLI::App& bench);

} // namespace strider::app
