// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The changes `strider replay` can make to a gait's world to test how robust it is:
// the robot's mass and the ground's friction scaled, and pushes on the torso. (The
// step length and the stepper are --dt and --stepper.)

#include "control/episode_config.hpp"

#include <string>

namespace strider::app {

using control::Push; // a force on the torso for control::push_seconds

// "T:FX,FY" (e.g. "5:200,0": 200 N forward at t = 5 s); throws UsageError naming
// --push, the text and the form, or a value out of range (T in [0, 86400] s, each
// force within ±100,000 N).
Push parse_push(const std::string& text);

// model.mass times `scale` (in [0.1, 10]), every segment with it; throws UsageError.
void scale_mass(control::EpisodeConfig& config, double scale);
// world.contact.friction (Coulomb μ) times `scale` (in [0, 100]); throws UsageError.
void scale_friction(control::EpisodeConfig& config, double scale);

} // namespace strider::app
