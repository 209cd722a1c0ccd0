// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The EvoDyn-mode episode: biped14, §3.2.2's controller and §3.2.3's termination
// criteria in the loop both modes share (episode_loop.hpp).

#include "control/evodyn_episode.hpp"

#include "control/episode_loop.hpp"
#include "control/evodyn_controller.hpp"
#include "control/evodyn_genome.hpp"
#include "lgp/effective.hpp"
#include "lgp/validate.hpp"
#include "sim/biped14.hpp"
#include "sim/errors.hpp"
#include "sim/evodyn_termination.hpp"
#include "sim/state_hash.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace strider::control {

namespace {

// evodyn.joint_friction: every DOF held by a velocity motor whose torque is capped at the
// friction, so that a torque below it turns nothing. The motor is held at 0, or with
// evodyn.joint_return_s it drives the DOF back toward its start angle, `start` being the
// angles of the start pose (set again at every update then: friction_every_update).
// evodyn.roll_friction, when set, holds the roll DOFs instead.
void apply_joint_friction(sim::Robot& robot, const EvoDynConfig& evodyn,
                          std::span<const double> start) {
    const double roll_friction = evodyn.roll_friction.value_or(evodyn.joint_friction);
    if (!(evodyn.joint_friction > 0.0) && !(roll_friction > 0.0)) {
        return;
    }
    const std::span<const double> angles = robot.angles();
    for (std::size_t d = 0; d < robot.dofs.size(); ++d) {
        const double velocity =
            evodyn.joint_return_s ? (start[d] - angles[d]) / *evodyn.joint_return_s : 0.0;
        const bool roll = std::string_view(robot.dofs[d].name).ends_with("_roll");
        robot.set_motor(d, velocity, roll ? roll_friction : evodyn.joint_friction);
    }
}

// The motors held at 0 are set once; motors that return are set again at every update.
bool friction_every_update(const EvoDynConfig& evodyn) {
    return evodyn.joint_friction > 0.0 && evodyn.joint_return_s.has_value();
}

} // namespace

EpisodeResult evaluate_evodyn(const lgp::Program& program, std::span<const double> reals,
                              const EpisodeConfig& config, const EpisodeOptions& options) {
    const lgp::RegisterLayout& layout = evodyn_layout_for(config);
    lgp::validate(program, layout); // the whole program: an invalid intron is still invalid
    return evaluate_evodyn(lgp::DecodedProgram(lgp::effective_program(program, layout), layout),
                           reals, config, options);
}

EpisodeResult evaluate_evodyn(const lgp::DecodedProgram& program, std::span<const double> reals,
                              const EpisodeConfig& config, const EpisodeOptions& options) {
    check_evodyn_reals(reals);
    sim::validate(config.world);
    sim::World world(config.world);
    sim::Robot robot = detail::build_robot(world, config, "EvoDyn mode", sim::Model::biped14);
    const std::vector<double> start(robot.angles().begin(), robot.angles().end());
    apply_joint_friction(robot, config.evodyn, start);
    const int interval = control_interval_steps(config);
    EvoDynController controller(program, evodyn_layout_for(config), reals,
                                interval * config.world.dt, config.evodyn.max_torque,
                                config.control.symmetry);

    detail::LoopSettings settings;
    // The 8 touch sensors (r63–r70), always on in this mode; tilt and the clock after
    // them when asked for (evodyn_layout_for). No accelerations.
    settings.sensors = {config.sensors.moving_average, true, config.sensors.tilt, false,
                        config.sensors.clock_period_s.value_or(0.0)};
    settings.torques = sim::TorqueSource::applied;
    settings.signed_energy = config.termination.energy_measure == EnergyMeasure::net;
    detail::set_common(settings, config, options.seconds);
    detail::LoopState state(world, robot, settings);
    sim::EvoDynTermination termination(robot, config.evodyn.limits);

    return detail::run_loop(
        state, settings, options,
        [&](detail::LoopState& s) {
            if (friction_every_update(config.evodyn)) {
                apply_joint_friction(s.robot, config.evodyn, start);
            }
            controller.update(s.robot, s.sensors.filtered(), s.world.time());
            if (options.torques != nullptr) {
                options.torques->insert(options.torques->end(), s.robot.torques.begin(),
                                        s.robot.torques.end());
            }
        },
        [&](detail::LoopState& s, std::int64_t) {
            return termination.check(s.robot, termination.needs_touch()
                                                  ? s.sensors.filtered()
                                                  : std::span<const double>{});
        });
}

std::uint64_t drive_open_loop_torques(const std::vector<double>& torques, std::int64_t steps,
                                      const EpisodeConfig& config) {
    constexpr std::size_t dofs = sim::biped14_dofs;
    std::vector<double> start;
    return detail::drive_recorded(
        config, "EvoDyn mode", sim::Model::biped14, torques.size() / dofs, steps,
        [&](sim::Robot& robot, std::size_t update) {
            if (update == 0) {
                start.assign(robot.angles().begin(), robot.angles().end());
            }
            if (update == 0 || friction_every_update(config.evodyn)) {
                apply_joint_friction(robot, config.evodyn, start);
            }
            for (std::size_t d = 0; d < dofs; ++d) {
                robot.set_torque(d, torques[update * dofs + d], config.evodyn.max_torque);
            }
        });
}

} // namespace strider::control
