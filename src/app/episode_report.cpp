// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Formatting an episode's result.

#include "app/episode_report.hpp"

#include "app/json.hpp"

#include <cstdio>

namespace strider::app {

std::string hash_text(std::uint64_t hash) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

std::string episode_json(const control::EpisodeResult& r) {
    return episode_json_object(r).str();
}

JsonObject episode_json_object(const control::EpisodeResult& r) {
    return JsonObject()
        .add("fitness", r.fitness)
        .add("steps", r.steps)
        .add("duration_s", r.duration_s)
        .add("distance_m", r.distance_m)
        .add("mean_speed_mps", r.mean_speed_mps)
        .add("energy_j", r.energy_j)
        .add("termination", sim::termination_name(r.termination))
        .add("fell", r.fell)
        .add("blew_up", r.blew_up)
        .add("state_hash", hash_text(r.state_hash))
        .add_raw("first_step_ahead_s", json_number_or_null(r.first_step_ahead_s))
        .add("weight_over_foot_s", r.weight_over_foot_s);
}

std::string episode_text(const control::EpisodeResult& r) {
    char text[512];
    std::snprintf(
        text, sizeof text,
        "fitness      %.6g\n"
        "steps        %lld (%.3f s)\n"
        "distance     %.4f m (mean speed %.4f m/s)\n"
        "energy       %.4f J\n"
        "termination  %s%s\n"
        "state hash   %s\n",
        r.fitness, static_cast<long long>(r.steps), r.duration_s, r.distance_m, r.mean_speed_mps,
        r.energy_j, std::string(sim::termination_name(r.termination)).c_str(),
        r.blew_up ? " (numerical blow-up: worst fitness)" : "", hash_text(r.state_hash).c_str());
    return text;
}

} // namespace strider::app
