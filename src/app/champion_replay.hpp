// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A program to replay with its configuration, a run's champion among them, and the episode
// that replays it: what `strider replay` and `strider view` share.

#include "control/episode.hpp"
#include "io/config.hpp"
#include "lgp/program.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

// The program and configuration to replay.
struct ReplaySubject {
    io::Config config;
    lgp::Program program;
    std::vector<double> reals; // EvoDyn mode's 84; empty in ODE mode
    std::optional<double> recorded_fitness;
};

// The champion of run file `file` (or with `deme` that deme's last) with the configuration
// stored in the file, `sets` (KEY=VALUE) applied, and the torso support at the share its
// stage had when the support is annealed (shaping.anneal_tournaments). Throws what
// reading the run, choosing the champion (chosen_champion) and loading the configuration
// throw.
ReplaySubject champion_subject(const std::string& file, std::optional<int> deme,
                               const std::vector<std::string>& sets);

// One episode of `subject` under `subject.config.episode`, in its mode (ODE or EvoDyn).
control::EpisodeResult replay_episode(const ReplaySubject& subject,
                                      const control::EpisodeOptions& options);

// The root attributes of the episode's trajectory file: program, config, result, and in
// EvoDyn mode reals (docs/trajectory-format.md).
std::map<std::string, std::string> trajectory_attributes(const ReplaySubject& subject,
                                                         const control::EpisodeResult& result);

} // namespace strider::app
