// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Choosing the champion of a run file that replay and export work on.

#include "app/run_champion.hpp"

#include "app/usage_error.hpp"

namespace strider::app {

const io::ChampionRecord& chosen_champion(const io::RunContents& run, std::optional<int> deme,
                                          const std::string& file) {
    if (deme) {
        const int k = *deme;
        if (k < 0 || static_cast<std::size_t>(k) >= run.champions.size() ||
            run.champions[static_cast<std::size_t>(k)].empty()) {
            std::string message = "--deme ";
            message += std::to_string(k);
            message += ": ";
            message += file;
            message += " has champions for demes 0…";
            message += std::to_string(static_cast<int>(run.champions.size()) - 1);
            throw UsageError(message);
        }
        // A deme's champions are its successive bests: the last is the best.
        return run.champions[static_cast<std::size_t>(k)].back();
    }
    if (!run.has_champion) {
        throw UsageError(file + " holds no champion yet");
    }
    return run.champion;
}

} // namespace strider::app
