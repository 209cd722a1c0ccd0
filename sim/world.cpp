// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The ODE world of one episode: construction, robot–ground contacts and stepping.

#include "sim/world.hpp"

#include <mutex>

namespace strider::sim {

void ensure_ode_initialised() {
    // dInitODE2 once per process; collision needs per-thread data in every thread
    // that collides, hence the thread_local flag beside the once_flag.
    static std::once_flag initialised;
    std::call_once(initialised, [] { dInitODE2(0); });
    thread_local bool thread_data = false;
    if (!thread_data) {
        dAllocateODEDataForThread(dAllocateMaskAll);
        thread_data = true;
    }
}

World::World(const WorldConfig& config) : config_(config) {
    validate(config_);
    ensure_ode_initialised();
    contact_ = contact_erp_cfm(config_);

    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0.0, 0.0, config_.gravity);
    dWorldSetERP(world_, config_.erp);
    dWorldSetCFM(world_, config_.cfm);
    dWorldSetQuickStepNumIterations(world_, config_.quick_iterations);
    dWorldSetContactSurfaceLayer(world_, config_.contact.surface_layer);

    // A simple space: with ~15 geoms tested against one plane, anything cleverer costs more.
    space_ = dSimpleSpaceCreate(nullptr);
    ground_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
    contact_group_ = dJointGroupCreate(0);

    scratch_.resize(static_cast<std::size_t>(config_.contact.max_points));
    contacts_.reserve(64);

    // QuickStep shuffles its constraint rows with ODE's process-wide generator.
    dRandSetSeed(config_.random_seed);
}

World::~World() {
    // Contacts first (they reference bodies), then geoms (the space destroys the robot's),
    // then the world with its bodies and joints.
    dJointGroupDestroy(contact_group_);
    dGeomDestroy(ground_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
}

void World::near_callback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<World*>(data);
    if (a != self->ground_ && b != self->ground_) {
        return; // robot against robot: no self-collision
    }
    const dGeomID robot_geom = a == self->ground_ ? b : a;
    const dBodyID body = dGeomGetBody(robot_geom);
    if (body == nullptr) {
        return; // a static geom has nothing to push
    }
    const int n = dCollide(robot_geom, self->ground_, static_cast<int>(self->scratch_.size()),
                           &self->scratch_[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
        dContact& contact = self->scratch_[static_cast<std::size_t>(i)];
        contact.surface = {};
        contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        contact.surface.mu = self->config_.contact.friction;
        contact.surface.soft_erp = self->contact_.erp;
        contact.surface.soft_cfm = self->contact_.cfm;
        const dJointID joint = dJointCreateContact(self->world_, self->contact_group_, &contact);
        dJointAttach(joint, body, nullptr);

        GroundContact& record = self->contacts_.emplace_back();
        record.geom = robot_geom;
        record.position[0] = contact.geom.pos[0];
        record.position[1] = contact.geom.pos[1];
        record.position[2] = contact.geom.pos[2];
        record.position[3] = 0.0;
    }
}

void World::step() {
    contacts_.clear();
    // Every robot geom against the ground plane only.
    dSpaceCollide2(reinterpret_cast<dGeomID>(space_), ground_, this, &World::near_callback);
    if (config_.stepper == Stepper::quick) {
        dWorldQuickStep(world_, config_.dt);
    } else {
        dWorldStep(world_, config_.dt);
    }
    dJointGroupEmpty(contact_group_);
    ++steps_;
}

} // namespace strider::sim
