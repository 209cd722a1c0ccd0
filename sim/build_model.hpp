// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The model a configuration names (model.name), built in a world.

#include "sim/human_body.hpp"
#include "sim/model.hpp"
#include "sim/robot.hpp"

namespace strider::sim {

class World;

// build_humanoid26 or build_biped14 with `config`, in its start pose.
Robot build_model(World& world, Model model, const HumanBodyConfig& config);

} // namespace strider::sim
