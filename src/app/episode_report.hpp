// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// An episode's result as one JSON object and as lines for people.

#include "app/json.hpp"
#include "control/episode.hpp"

#include <string>

namespace strider::app {

// {"fitness", "steps", "duration_s", "distance_m", "mean_speed_mps", "energy_j",
//  "termination", "fell", "blew_up", "state_hash"} — the hash as 16 hex digits.
std::string episode_json(const control::EpisodeResult& result);
// The same object, open for more keys.
JsonObject episode_json_object(const control::EpisodeResult& result);
std::string episode_text(const control::EpisodeResult& result);
std::string hash_text(std::uint64_t hash);

} // namespace strider::app
