// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The model a configuration names, built.

#include "sim/build_model.hpp"

#include "sim/biped14.hpp"
#include "sim/humanoid26.hpp"

namespace strider::sim {

Robot build_model(World& world, Model model, const HumanBodyConfig& config) {
    return model == Model::biped14 ? build_biped14(world, config) : build_humanoid26(world, config);
}

} // namespace strider::sim
