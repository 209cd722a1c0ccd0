// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The parts of the episode loop that do not depend on the mode.

#include "control/episode_loop.hpp"

#include "sim/balance.hpp"
#include "sim/build_model.hpp"
#include "sim/errors.hpp"
#include "sim/state_hash.hpp"

#include <algorithm>
#include <cmath>

namespace strider::control::detail {

namespace {

// 0 when body `b` is the left foot or hangs from it (a toe), 1 for the right, else −1.
// By the body, not by where the contact is: a swinging foot passing over the standing
// one must not take the standing foot's contacts.
int foot_side(const sim::Robot& robot, std::size_t b, dBodyID left, dBodyID right) {
    for (std::size_t depth = 0; depth <= robot.joints.size(); ++depth) {
        if (robot.bodies[b].id == left) {
            return 0;
        }
        if (robot.bodies[b].id == right) {
            return 1;
        }
        const auto parent = std::find_if(robot.joints.begin(), robot.joints.end(),
                                         [&](const sim::Joint& j) { return j.body2 == b; });
        if (parent == robot.joints.end()) {
            return -1;
        }
        b = parent->body1;
    }
    return -1;
}

// `visit(side, contact)` for each of this step's ground contacts of a foot or a toe of
// it (side 0: left, 1: right).
template <class Visit>
void for_each_foot_contact(const LoopState& s, Visit&& visit) {
    for (const sim::World::GroundContact& contact : s.world.ground_contacts()) {
        const std::size_t b = s.robot.body_of(contact.geom);
        if (b < s.robot.bodies.size() && s.robot.bodies[b].touches_ground_allowed) {
            const int side = foot_side(s.robot, b, s.left, s.right);
            if (side >= 0) {
                visit(static_cast<std::size_t>(side), contact);
            }
        }
    }
}

// Whether the left and the right foot (or a toe of it) touch the ground in this step.
std::array<bool, 2> feet_on_ground(const LoopState& s) {
    std::array<bool, 2> down{};
    for_each_foot_contact(
        s, [&down](std::size_t side, const sim::World::GroundContact&) { down[side] = true; });
    return down;
}

sim::TrajectorySample sample(const LoopState& s) {
    const sim::Robot& robot = s.robot;
    sim::TrajectorySample out;
    out.step = s.world.steps();
    out.time = s.world.time();
    out.centre_of_mass = robot.centre_of_mass();
    out.pelvis = position(s.pelvis);
    out.left_foot = position(s.left);
    out.right_foot = position(s.right);
    out.joint_angles.resize(robot.dof_count());
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        out.joint_angles[d] = robot.angle(d);
    }
    out.body_positions.reserve(robot.bodies.size());
    for (const sim::Body& body : robot.bodies) {
        out.body_positions.push_back(position(body.id));
    }
    out.joint_anchors.reserve(robot.joints.size());
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        out.joint_anchors.push_back(robot.anchor(j));
    }
    out.body_orientations.reserve(robot.bodies.size());
    for (const sim::Body& body : robot.bodies) {
        const dReal* q = dBodyGetQuaternion(body.id);
        out.body_orientations.push_back({q[0], q[1], q[2], q[3]});
    }
    const std::array<bool, 2> down = feet_on_ground(s);
    for (std::size_t side = 0; side < down.size(); ++side) {
        out.foot_contact[side] = down[side] ? 1 : 0;
    }
    return out;
}

// Body `b`'s collision shapes as a viewer draws them: ODE's boxes and capsules (the
// models' only kinds, never rotated on their bodies) with their offsets.
void add_shapes(std::vector<sim::BodyShape>& shapes, const sim::Body& body, std::int64_t b) {
    for (const dGeomID geom : body.geoms) {
        sim::BodyShape shape;
        shape.body = b;
        if (dGeomGetClass(geom) == dBoxClass) {
            dVector3 lengths;
            dGeomBoxGetLengths(geom, lengths);
            shape.size = {lengths[0], lengths[1], lengths[2]};
        } else if (dGeomGetClass(geom) == dCapsuleClass) {
            dReal radius = 0.0;
            dReal cylinder = 0.0;
            dGeomCapsuleGetParams(geom, &radius, &cylinder);
            shape.kind = sim::BodyShape::Kind::capsule;
            shape.size = {radius, cylinder + 2.0 * radius, 0.0};
        } else {
            continue;
        }
        const dReal* offset = dGeomGetOffsetPosition(geom);
        shape.offset = {offset[0], offset[1], offset[2]};
        shapes.push_back(shape);
    }
}

// LoopSettings::behaviour_every: behaviour_sample_s in steps (at least 1), or 0 when unset.
std::int64_t behaviour_interval(const EpisodeConfig& config) {
    return config.behaviour_sample_s ? steps_for(*config.behaviour_sample_s, config) : 0;
}

} // namespace

sim::Vec3 position(dBodyID body) {
    const dReal* p = dBodyGetPosition(body);
    return {p[0], p[1], p[2]};
}

sim::Robot build_robot(sim::World& world, const EpisodeConfig& config, const std::string& mode,
                       sim::Model model) {
    if (config.model != model) {
        throw sim::SettingError("model.name = \"" + std::string(sim::model_name(config.model)) +
                                "\": " + mode + " has the model " +
                                std::string(sim::model_name(model)));
    }
    return sim::build_model(world, model, config.humanoid);
}

LoopState::LoopState(sim::World& world_, sim::Robot& robot_, const LoopSettings& settings)
    : world(world_), robot(robot_), pelvis(robot_.body(sim::Role::pelvis).id),
      left(robot_.body(sim::Role::left_foot).id), right(robot_.body(sim::Role::right_foot).id),
      sensors(robot_, settings.sensors, world_.config().dt),
      energy(robot_, settings.energy_of_holding_motors, settings.torques, settings.signed_energy),
      fitness(settings.fitness, settings.gate, robot_, world_.config().dt),
      feet(position(left)[2], position(right)[2]), com_start(robot_.centre_of_mass()),
      behaviour_every(settings.behaviour_every),
      behaviour_samples(behaviour_every > 0 ? settings.max_steps / behaviour_every : 0),
      behaviour_kind(settings.behaviour), left_start(position(left)), right_start(position(right)) {
    behaviour.reserve(static_cast<std::size_t>(behaviour_samples) *
                      behaviour_width(behaviour_kind));
}

void set_common(LoopSettings& settings, const EpisodeConfig& config,
                std::optional<double> seconds) {
    settings.fitness = config.fitness;
    settings.gate = config.gated_speed;
    settings.support = config.torso_support;
    settings.interval = control_interval_steps(config);
    settings.max_steps = steps_for(seconds.value_or(config.termination.duration_s), config);
    settings.speed_cap = config.termination.speed_cap;
    settings.behaviour_every = behaviour_interval(config);
    settings.behaviour = config.behaviour;
    settings.pushes = config.pushes;
    settings.dt = config.world.dt;
    settings.watch_steps = config.gated_speed.fall_watch_s > 0.0
                               ? steps_for(config.gated_speed.fall_watch_s, config)
                               : 0;
}

void push(sim::Robot& robot, const LoopSettings& settings, std::int64_t step) {
    if (settings.pushes.empty()) {
        return;
    }
    const double middle = (static_cast<double>(step) + 0.5) * settings.dt;
    double fx = 0.0, fy = 0.0;
    for (const Push& p : settings.pushes) {
        if (middle >= p.at_s && middle < p.at_s + push_seconds) {
            fx += p.fx;
            fy += p.fy;
        }
    }
    if (fx != 0.0 || fy != 0.0) {
        dBodyAddForce(robot.body(sim::Role::torso).id, fx, fy, 0.0);
    }
}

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

bool torques_finite(const sim::Robot& robot) {
    return std::all_of(robot.torques.begin(), robot.torques.end(),
                       [](double torque) { return std::isfinite(torque); });
}

void start_recording(const EpisodeOptions& options, const LoopState& s) {
    if (options.record == nullptr) {
        return;
    }
    options.record->model = s.robot.model;
    options.record->dt = s.world.config().dt;
    options.record->every = options.record_every;
    options.record->dof_names.clear();
    for (const sim::Dof& dof : s.robot.dofs) {
        options.record->dof_names.push_back(dof.name);
    }
    // The skeleton: bodies and the joints between them, for stick figures.
    options.record->body_names.clear();
    options.record->shapes.clear();
    for (const sim::Body& body : s.robot.bodies) {
        add_shapes(options.record->shapes, body,
                   static_cast<std::int64_t>(options.record->body_names.size()));
        options.record->body_names.push_back(body.name);
    }
    options.record->joint_names.clear();
    options.record->joint_bodies.clear();
    for (const sim::Joint& joint : s.robot.joints) {
        options.record->joint_names.push_back(joint.name);
        options.record->joint_bodies.push_back(
            {static_cast<std::int64_t>(joint.body1), static_cast<std::int64_t>(joint.body2)});
    }
}

void measure(LoopState& s, const EpisodeOptions& options, std::int64_t step) {
    s.sensors.step(s.robot, s.world);
    s.energy.step(s.robot);
    s.fitness.step(s.robot, s.fitness.needs_contacts() ? feet_on_ground(s) : std::array<bool, 2>{});
    s.feet.step(position(s.left), position(s.right), [&s] { return s.robot.centre_of_mass()[1]; });
    if (options.fitness_trace != nullptr) {
        options.fitness_trace->push_back(s.fitness.value());
    }
    if (s.behaviour_every > 0 && step % s.behaviour_every == 0) {
        const auto add = [&](const sim::Vec3& now, const sim::Vec3& start) {
            s.behaviour.push_back(now[0] - start[0]);
            s.behaviour.push_back(now[1] - start[1]);
        };
        if (s.behaviour_kind == Behaviour::feet) {
            add(position(s.left), s.left_start);
            add(position(s.right), s.right_start);
        } else {
            add(s.robot.centre_of_mass(), s.com_start);
        }
    }
    if (options.record != nullptr && step % options.record_every == 0) {
        options.record->samples.push_back(sample(s));
    }
}

double xcom_margin(const LoopState& s) {
    std::vector<sim::PlanePoint> support;
    for_each_foot_contact(s, [&support](std::size_t, const sim::World::GroundContact& contact) {
        support.emplace_back(contact.position[0], contact.position[1]);
    });
    const sim::PlanePoint xcom = sim::extrapolated_com(
        s.robot.centre_of_mass(), s.robot.centre_of_mass_velocity(), s.world.config().gravity);
    return sim::support_margin(std::move(support), xcom);
}

std::uint64_t final_hash(const sim::Robot& robot) {
    return sim::state_hash(robot);
}

EpisodeResult finish(const LoopState& s, EpisodeResult result, std::int64_t steps) {
    result.steps = steps;
    result.duration_s = static_cast<double>(steps) * s.world.config().dt;
    result.state_hash = sim::state_hash(s.robot);
    result.energy_j = s.energy.total();
    if (const std::int64_t at = s.feet.summary().first_ahead_step; at > 0) {
        result.first_step_ahead_s = static_cast<double>(at) * s.world.config().dt;
    }
    result.weight_over_foot_s = s.feet.summary().weight_over_foot_steps * s.world.config().dt;
    // An episode that ended early stays where it ended for the rest of T (a robot that
    // never got to its first sample, where it started).
    result.behaviour = s.behaviour;
    const std::size_t width = behaviour_width(s.behaviour_kind);
    const std::size_t values = static_cast<std::size_t>(s.behaviour_samples) * width;
    while (result.behaviour.size() < values) {
        const std::size_t n = result.behaviour.size();
        result.behaviour.push_back(n >= width ? result.behaviour[n - width] : 0.0);
    }
    if (result.blew_up) {
        result.fitness = blow_up_fitness;
        return result;
    }
    result.fitness = s.fitness.final_value(s.fitness.forfeits(result.termination));
    result.distance_m = s.robot.centre_of_mass()[0] - s.com_start[0];
    result.mean_speed_mps = result.duration_s > 0 ? result.distance_m / result.duration_s : 0.0;
    return result;
}

} // namespace strider::control::detail
