// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The ODE-mode episode: humanoid26, Fig. 4's controller and §3.1.3's termination
// checks in the loop both modes share (episode_loop.hpp).

#include "control/episode.hpp"

#include "control/episode_loop.hpp"
#include "control/ode_controller.hpp"
#include "lgp/effective.hpp"
#include "lgp/validate.hpp"
#include "sim/errors.hpp"
#include "sim/humanoid26.hpp"
#include "sim/state_hash.hpp"
#include "sim/world.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace strider::control {

namespace {

// The heights below which pelvis and head have fallen: metres, or shares of the start pose's.
struct FallHeights {
    double pelvis;
    double head;
};

FallHeights fall_heights(const TerminationConfig& t, dBodyID pelvis, dBodyID head) {
    return {t.fall_pelvis_share ? *t.fall_pelvis_share * dBodyGetPosition(pelvis)[2]
                                : t.fall_pelvis_height,
            t.fall_head_share ? *t.fall_head_share * dBodyGetPosition(head)[2]
                              : t.fall_head_height};
}

bool fallen(const sim::Robot& robot, const sim::World& world, const TerminationConfig& t,
            const FallHeights& heights, dBodyID pelvis, dBodyID head) {
    if (dBodyGetPosition(pelvis)[2] < heights.pelvis || dBodyGetPosition(head)[2] < heights.head) {
        return true;
    }
    if (t.fall_on_body_contact) {
        for (const sim::World::GroundContact& contact : world.ground_contacts()) {
            const std::size_t b = robot.body_of(contact.geom);
            if (b < robot.bodies.size() && !robot.bodies[b].touches_ground_allowed) {
                return true;
            }
        }
    }
    return false;
}

} // namespace

void change_step_length(EpisodeConfig& config, double dt) {
    sim::WorldConfig& world = config.world;
    if (!config.control.interval_s) {
        config.control.interval_s = control_interval_steps(config) * world.dt;
    }
    sim::ContactConfig& contact = world.contact;
    if (!contact.spring_kp || !contact.damper_kd) {
        // Invert ERP = h·kp/(h·kp + kd), CFM = 1/(h·kp + kd) at the old step h.
        contact.spring_kp = contact.erp / (contact.cfm * world.dt);
        contact.damper_kd = (1.0 - contact.erp) / contact.cfm;
    }
    world.dt = dt;
}

int control_interval_steps(const EpisodeConfig& config) {
    if (config.control.interval_s) {
        return std::max(
            1, static_cast<int>(std::lround(*config.control.interval_s / config.world.dt)));
    }
    return config.control.interval_steps;
}

std::int64_t steps_for(double seconds, const EpisodeConfig& config) {
    return std::max<std::int64_t>(1, std::llround(seconds / config.world.dt));
}

EpisodeResult evaluate(const lgp::Program& program, const EpisodeConfig& config,
                       const EpisodeOptions& options) {
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    lgp::validate(program, layout); // the whole program: an invalid intron is still invalid
    return evaluate(lgp::DecodedProgram(lgp::effective_program(program, layout), layout), config,
                    options);
}

EpisodeResult evaluate(const lgp::DecodedProgram& program, const EpisodeConfig& config,
                       const EpisodeOptions& options) {
    sim::validate(config.world);
    sim::World world(config.world);
    sim::Robot robot = detail::build_robot(world, config, "ODE mode", sim::Model::humanoid26);
    OdeController controller(program, ode_layout_for(config), config, robot.dof_count());

    const TerminationConfig& limits = config.termination;
    detail::LoopSettings settings;
    settings.sensors = {config.sensors.moving_average, config.sensors.touch, config.sensors.tilt,
                        true, config.sensors.clock_period_s.value_or(0.0)};
    settings.energy_of_holding_motors = limits.energy_of_holding_motors;
    settings.signed_energy = limits.energy_measure == EnergyMeasure::net;
    detail::set_common(settings, config, options.seconds);
    detail::LoopState state(world, robot, settings);
    const dBodyID head = robot.body(sim::Role::head).id;
    const FallHeights heights = fall_heights(limits, state.pelvis, head);

    const bool energy_limit = limits.energy_limit && !options.no_budget;
    const bool early_stop = limits.early_stop && !options.no_budget;
    // Eq. 2: stop when (F(i) + i_c) / i < (F_c + i_c) / i_c, from step i_c on.
    const double early_rate = (limits.early_stop_fc + limits.early_stop_ic) / limits.early_stop_ic;
    return detail::run_loop(
        state, settings, options,
        [&](detail::LoopState& s) {
            const std::span<const double> sensors = s.sensors.filtered();
            controller.update(s.robot, sensors);
            if (options.signals != nullptr) {
                options.signals->insert(options.signals->end(), controller.signals().begin(),
                                        controller.signals().end());
            }
            if (EpisodeRecording* r = options.recording; r != nullptr) {
                r->angles = controller.angles().size();
                r->sensors = sensors.size();
                r->inputs.insert(r->inputs.end(), controller.angles().begin(),
                                 controller.angles().end());
                r->inputs.insert(r->inputs.end(), sensors.begin(), sensors.end());
                r->signals.insert(r->signals.end(), controller.signals().begin(),
                                  controller.signals().end());
            }
        },
        [&](const detail::LoopState& s, std::int64_t step) -> std::optional<sim::Termination> {
            if (fallen(s.robot, s.world, limits, heights, s.pelvis, head)) {
                return sim::Termination::fall;
            }
            if (energy_limit && s.energy.total() >= limits.energy_budget) {
                return sim::Termination::energy;
            }
            if (early_stop && step >= limits.early_stop_ic &&
                (s.fitness.value() + limits.early_stop_ic) / static_cast<double>(step) <
                    early_rate) {
                return sim::Termination::early_stop;
            }
            return std::nullopt;
        });
}

std::uint64_t drive_open_loop(const std::vector<std::int8_t>& signals, std::int64_t steps,
                              const EpisodeConfig& config) {
    const std::size_t dofs = sim::humanoid26_dofs;
    return detail::drive_recorded(
        config, "ODE mode", sim::Model::humanoid26, signals.size() / dofs, steps,
        [&](sim::Robot& robot, std::size_t update) {
            drive_motors(robot, std::span<const std::int8_t>(signals.data() + update * dofs, dofs),
                         config.control);
        });
}

} // namespace strider::control
