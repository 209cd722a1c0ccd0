// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Choosing the champion of a run file that replay and export work on.

#include "app/run_champion.hpp"

#include "app/usage_error.hpp"
#include "io/checkpoint.hpp"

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

Population last_population(const io::RunContents& run, int deme, const std::string& file,
                           const lgp::RegisterLayout& layout) {
    if (deme < 0 || static_cast<std::size_t>(deme) >= run.checkpoints.size()) {
        throw UsageError("--deme " + std::to_string(deme) + ": " + file + " has demes 0…" +
                         std::to_string(static_cast<int>(run.checkpoints.size()) - 1));
    }
    const std::int64_t tournament = run.checkpoints[static_cast<std::size_t>(deme)];
    if (tournament < 0) {
        throw UsageError(file + ": deme " + std::to_string(deme) +
                         " has no committed checkpoint yet, so no population (its champions "
                         "are in the run file)");
    }
    io::Checkpoint checkpoint =
        io::read_checkpoint(io::checkpoint_path(file, deme, tournament), layout);
    return {tournament, std::move(checkpoint.state.population)};
}

} // namespace strider::app
