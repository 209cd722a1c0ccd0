// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The robot models a configuration names (model.name), and the names they go by.

#include <string_view>

namespace strider::sim {

enum class Model {
    humanoid26, // 26 DOFs, velocity motors: ODE mode's robot (§3.1.1)
    biped14,    // 14 DOFs, torques applied directly: EvoDyn mode's robot (§3.2.1)
};

// The name of `model` in configs, run files and messages ("humanoid26", "biped14").
constexpr std::string_view model_name(Model model) {
    switch (model) {
    case Model::humanoid26:
        return "humanoid26";
    case Model::biped14:
        return "biped14";
    }
    return "(unknown model)";
}

} // namespace strider::sim
