// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which champion of a run file a command means: the run's, or a deme's last.

#include "io/run_file.hpp"

#include <optional>
#include <string>

namespace strider::app {

// The overall champion of `run` (read from `file`), or with `deme` that deme's last
// champion (its best). Throws UsageError naming `file`: "--deme K: FILE has champions
// for demes 0…N" for a deme out of range or with no champion yet, "FILE holds no
// champion yet" when the run has none.
const io::ChampionRecord& chosen_champion(const io::RunContents& run, std::optional<int> deme,
                                          const std::string& file);

} // namespace strider::app
