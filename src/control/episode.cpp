// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The episode loop: control every K steps, a world step, then sensors, energy,
// fitness and the termination checks after every step.

#include "control/episode.hpp"

#include "control/ode_controller.hpp"
#include "lgp/effective.hpp"
#include "lgp/validate.hpp"
#include "sim/energy.hpp"
#include "sim/errors.hpp"
#include "sim/fitness.hpp"
#include "sim/humanoid26.hpp"
#include "sim/sensors.hpp"
#include "sim/state_hash.hpp"
#include "sim/world.hpp"

#include <cmath>
#include <string>

namespace strider::control {

namespace {

sim::Vec3 position(dBodyID body) {
    const dReal* p = dBodyGetPosition(body);
    return {p[0], p[1], p[2]};
}

sim::Robot build_robot(sim::World& world, const EpisodeConfig& config) {
    if (config.model != "humanoid26") {
        throw sim::SettingError("model.name = \"" + config.model +
                                "\": ODE mode has the model humanoid26");
    }
    return sim::build_humanoid26(world, config.humanoid);
}

// A numerical blow-up: a body whose position is not finite or that moves faster
// than the cap (m/s, rad/s). Comparisons are written so that NaN counts as too fast.
bool blown_up(const sim::Robot& robot, double speed_cap) {
    const double cap2 = speed_cap * speed_cap;
    for (const sim::Body& body : robot.bodies) {
        const dReal* p = dBodyGetPosition(body.id);
        const dReal* v = dBodyGetLinearVel(body.id);
        const dReal* w = dBodyGetAngularVel(body.id);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
            !(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] <= cap2) ||
            !(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] <= cap2)) {
            return true;
        }
    }
    return false;
}

bool fallen(const sim::Robot& robot, const sim::World& world, const TerminationConfig& t,
            dBodyID pelvis, dBodyID head) {
    if (dBodyGetPosition(pelvis)[2] < t.fall_pelvis_height ||
        dBodyGetPosition(head)[2] < t.fall_head_height) {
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

void check(const EpisodeConfig& config) {
    if (config.sensors.touch || config.sensors.tilt) {
        throw sim::SettingError(
            std::string(config.sensors.touch ? "sensors.touch" : "sensors.tilt") +
            " = true: the ode layout has no registers for it (r56–r67 hold the 12 "
            "accelerations of §3.1.3)");
    }
}

sim::TrajectorySample sample(const sim::Robot& robot, const sim::World& world, dBodyID pelvis,
                             dBodyID left, dBodyID right) {
    sim::TrajectorySample s;
    s.step = world.steps();
    s.time = world.time();
    s.centre_of_mass = robot.centre_of_mass();
    s.pelvis = position(pelvis);
    s.left_foot = position(left);
    s.right_foot = position(right);
    s.joint_angles.resize(robot.dof_count());
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        s.joint_angles[d] = robot.angle(d);
    }
    for (const sim::World::GroundContact& contact : world.ground_contacts()) {
        const std::size_t b = robot.body_of(contact.geom);
        if (b < robot.bodies.size() && robot.bodies[b].touches_ground_allowed) {
            // Toes count with their foot: the nearer foot body in y.
            const double y = contact.position[1];
            const bool is_left = std::fabs(y - dBodyGetPosition(left)[1]) <=
                                 std::fabs(y - dBodyGetPosition(right)[1]);
            s.foot_contact[is_left ? 0 : 1] = 1;
        }
    }
    return s;
}

} // namespace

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
    const lgp::RegisterLayout& layout = lgp::ode_layout();
    lgp::validate(program, layout); // the whole program: an invalid intron is still invalid
    return evaluate(lgp::DecodedProgram(lgp::effective_program(program, layout), layout), config,
                    options);
}

EpisodeResult evaluate(const lgp::DecodedProgram& program, const EpisodeConfig& config,
                       const EpisodeOptions& options) {
    check(config);
    sim::validate(config.world);
    sim::World world(config.world);
    sim::Robot robot = build_robot(world, config);
    OdeController controller(program, config.control, robot.dof_count());

    const TerminationConfig& limits = config.termination;
    const dBodyID pelvis = robot.body(sim::Role::pelvis).id;
    const dBodyID head = robot.body(sim::Role::head).id;
    const dBodyID left = robot.body(sim::Role::left_foot).id;
    const dBodyID right = robot.body(sim::Role::right_foot).id;

    const sim::SensorSettings sensor_settings{config.sensors.moving_average, false, false};
    sim::Sensors sensors(robot, sensor_settings, config.world.dt);
    sim::EnergyMeter energy(robot, limits.energy_of_holding_motors);
    sim::FitnessMeter fitness(config.fitness, position(left), position(right));
    const sim::Vec3 com_start = robot.centre_of_mass();

    const int interval = control_interval_steps(config);
    const std::int64_t max_steps = steps_for(options.seconds.value_or(limits.duration_s), config);
    const bool energy_limit = limits.energy_limit && !options.no_budget;
    const bool early_stop = limits.early_stop && !options.no_budget;
    // Eq. 2: stop when (F(i) + i_c) / i < (F_c + i_c) / i_c, from step i_c on.
    const double early_rate = (limits.early_stop_fc + limits.early_stop_ic) / limits.early_stop_ic;
    if (options.record != nullptr) {
        options.record->model = robot.model;
        options.record->dt = config.world.dt;
        options.record->every = options.record_every;
        options.record->dof_names.clear();
        for (const sim::Dof& dof : robot.dofs) {
            options.record->dof_names.push_back(dof.name);
        }
    }

    EpisodeResult result;
    std::int64_t step = 0;
    while (step < max_steps) {
        if (step % interval == 0) {
            controller.update(robot, sensors.filtered());
            if (options.signals != nullptr) {
                options.signals->insert(options.signals->end(), controller.signals().begin(),
                                        controller.signals().end());
            }
        }
        if (options.before_step) {
            options.before_step(step, robot);
        }
        robot.step(world);
        ++step;
        if (blown_up(robot, limits.speed_cap)) {
            result.termination = sim::Termination::blow_up;
            result.blew_up = true;
            break;
        }
        sensors.step(robot, world);
        energy.step(robot);
        fitness.step(position(left), position(right));
        if (options.record != nullptr && step % options.record_every == 0) {
            options.record->samples.push_back(sample(robot, world, pelvis, left, right));
        }
        if (fallen(robot, world, limits, pelvis, head)) {
            result.termination = sim::Termination::fall;
            result.fell = true;
            break;
        }
        if (energy_limit && energy.total() >= limits.energy_budget) {
            result.termination = sim::Termination::energy;
            break;
        }
        if (early_stop && step >= limits.early_stop_ic &&
            (fitness.value() + limits.early_stop_ic) / static_cast<double>(step) < early_rate) {
            result.termination = sim::Termination::early_stop;
            break;
        }
    }

    result.steps = step;
    result.duration_s = static_cast<double>(step) * config.world.dt;
    result.state_hash = sim::state_hash(robot);
    result.energy_j = energy.total();
    if (result.blew_up) {
        result.fitness = blow_up_fitness;
        return result;
    }
    result.fitness = fitness.value();
    result.distance_m = robot.centre_of_mass()[0] - com_start[0];
    result.mean_speed_mps = result.duration_s > 0 ? result.distance_m / result.duration_s : 0.0;
    return result;
}

std::uint64_t drive_open_loop(const std::vector<std::int8_t>& signals, std::int64_t steps,
                              const EpisodeConfig& config) {
    sim::World world(config.world);
    sim::Robot robot = build_robot(world, config);
    const std::size_t dofs = robot.dof_count();
    const int interval = control_interval_steps(config);
    std::size_t update = 0;
    for (std::int64_t step = 0; step < steps; ++step) {
        if (step % interval == 0 && (update + 1) * dofs <= signals.size()) {
            drive_motors(robot, std::span<const std::int8_t>(signals.data() + update * dofs, dofs),
                         config.control);
            ++update;
        }
        robot.step(world);
    }
    return sim::state_hash(robot);
}

} // namespace strider::control
