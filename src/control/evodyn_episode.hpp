// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One EvoDyn-mode episode (§3.2): a program and its 84 reals drive biped14 with the
// sinusoidal torques of Eq. 6 from the start pose until a termination criterion of
// §3.2.3 ends it; the result is its fitness (Eq. 8) and metrics.

#include "control/episode.hpp"
#include "control/episode_config.hpp"
#include "lgp/program.hpp"
#include "lgp/vrm.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace strider::control {

// Runs the effective code of `program` (a program for the evodyn layout) with `reals`
// (evodyn_genome.hpp). Throws lgp::ProgramError for an invalid program,
// std::invalid_argument for reals that are not 84 finite numbers, and
// sim::SettingError for a bad config (a model other than biped14, sensors.tilt on).
EpisodeResult evaluate_evodyn(const lgp::Program& program, std::span<const double> reals,
                              const EpisodeConfig& config, const EpisodeOptions& options = {});
// The same with a program already decoded for the evodyn layout (the deme's fast path).
EpisodeResult evaluate_evodyn(const lgp::DecodedProgram& program, std::span<const double> reals,
                              const EpisodeConfig& config, const EpisodeOptions& options = {});

// Open loop: the same world and biped driven by recorded torques (14 per update, as
// EpisodeOptions::torques collects them) with nothing else: no VRM, sensors, fitness or
// termination checks. Steps `steps` times and returns the final state hash; the physics
// benchmark compares it with evaluate_evodyn() on the same torques.
std::uint64_t drive_open_loop_torques(const std::vector<double>& torques, std::int64_t steps,
                                      const EpisodeConfig& config);

} // namespace strider::control
