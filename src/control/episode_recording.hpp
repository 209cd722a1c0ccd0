// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// An ODE-mode episode as its controller saw it: at every control update the joint angles
// and filtered sensors that went into the registers, and the motor signals that came out.
// Episodes are deterministic and the physics hears nothing of a program but its
// signals, so another program whose signals on these inputs equal the recorded ones at
// every update has this very episode, bit for bit, and its result (evolution.prefix_reuse).

#include "control/episode_config.hpp"
#include "lgp/vrm.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace strider::control {

struct EpisodeRecording {
    std::size_t angles = 0;           // inputs per update: one angle per DOF …
    std::size_t sensors = 0;          // … then the filtered sensors
    std::vector<double> inputs;       // (angles + sensors) per update, in update order
    std::vector<std::int8_t> signals; // angles per update: the motor directions set

    std::size_t updates() const { return angles == 0 ? 0 : signals.size() / angles; }
};

// Whether `program` (decoded for ode_layout_for(config)) sets exactly the recorded signals
// at every update when its controller is fed the recorded inputs in order: then its
// episode under `config` is the recorded one. Stops at the first difference.
bool replays_alike(const lgp::DecodedProgram& program, const EpisodeConfig& config,
                   const EpisodeRecording& recording);

} // namespace strider::control
