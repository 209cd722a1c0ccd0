// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Loading ODE-mode programs; changing dt without changing the physics it stands for.

#include "app/episode_setup.hpp"

#include "app/usage_error.hpp"
#include "control/episode.hpp"
#include "lgp/errors.hpp"
#include "lgp/text_format.hpp"

#include <cmath>

namespace strider::app {

lgp::Program load_ode_program(const std::string& file) {
    const lgp::LoadedProgram loaded = lgp::load_program_file(file, {}, "ode");
    if (loaded.layout->name != "ode") {
        throw lgp::ProgramError(file + ": a program for layout " + loaded.layout->name +
                                "; ODE-mode episodes run programs for layout ode");
    }
    return loaded.program;
}

void change_step_length(control::EpisodeConfig& config, double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw UsageError("--dt " + std::to_string(dt) + ": must be a step length > 0 s");
    }
    sim::WorldConfig& world = config.world;
    if (!config.control.interval_s) {
        config.control.interval_s = control::control_interval_steps(config) * world.dt;
    }
    sim::ContactConfig& contact = world.contact;
    if (!contact.spring_kp || !contact.damper_kd) {
        // Invert ERP = h·kp/(h·kp + kd), CFM = 1/(h·kp + kd) at the old step h.
        contact.spring_kp = contact.erp / (contact.cfm * world.dt);
        contact.damper_kd = (1.0 - contact.erp) / contact.cfm;
    }
    world.dt = dt;
}

} // namespace strider::app
