// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the episode commands (replay, bench physics) share: loading an ODE-mode
// program and changing the step length while keeping contact physics and control rate.

#include "control/episode_config.hpp"
#include "lgp/program.hpp"

#include <string>

namespace strider::app {

// A program for the ode layout: the file's header must say ode, or be absent (then ode).
lgp::Program load_ode_program(const std::string& file);

// Sets world.dt to `dt` and keeps what it should: the control interval in seconds
// (K·dt), and the contact as the same spring and damper (kp, kd; derived from the
// old ERP/CFM when the contact was given that way).
void change_step_length(control::EpisodeConfig& config, double dt);

} // namespace strider::app
