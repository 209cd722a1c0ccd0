// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Which individual of a run file a command means: the run's champion, a deme's last, or
// a member of a deme's last population (its committed checkpoint).

#include "deme/individual.hpp"
#include "io/run_file.hpp"
#include "lgp/register_layout.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

// The overall champion of `run` (read from `file`), or with `deme` that deme's last
// champion (its best). Throws UsageError naming `file`: "--deme K: FILE has champions
// for demes 0…N" for a deme out of range or with no champion yet, "FILE holds no
// champion yet" when the run has none.
const io::ChampionRecord& chosen_champion(const io::RunContents& run, std::optional<int> deme,
                                          const std::string& file);

// Deme `deme`'s last population, from its committed checkpoint (read for `layout`), and
// that checkpoint's tournament. Throws UsageError naming `file` for a deme out of range or
// one without a committed checkpoint yet, io::CheckpointError for a checkpoint that
// cannot be read.
struct Population {
    std::int64_t tournament = 0;
    std::vector<deme::Individual> individuals;
};
Population last_population(const io::RunContents& run, int deme, const std::string& file,
                           const lgp::RegisterLayout& layout);

} // namespace strider::app
