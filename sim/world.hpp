// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// One ODE world: the world, its collision space, the ground plane and the contact
// group, owned together; stepping with robot–ground contacts.
//
// Decision: every episode builds a fresh World and a fresh robot in it. That is how
// "reset to the same start pose" and "the same ODE state" are guaranteed: nothing of
// an earlier episode (warm-started solver state, contact joints, body velocities,
// ODE's random seed) survives into the next. Building World + humanoid26 takes a few
// tens of microseconds, next to ~0.1 s for a 4000-step episode (docs/models.md).
//
// Single-threaded: no ODE threading implementation is attached (ODE's own thread pool
// makes one small world slower), and a process steps one World at a time, because
// QuickStep reads ODE's process-wide random seed (set by the constructor).

#include "sim/world_config.hpp"

#include <ode/ode.h>

#include <cstdint>
#include <vector>

namespace strider::sim {

// Makes sure dInitODE2 has run in this process (once) and that the calling thread
// has ODE's per-thread collision data; every World constructor calls it.
void ensure_ode_initialised();

class World {
public:
    // Builds an empty world with a ground plane z = 0 and calls dRandSetSeed with
    // config.random_seed, so that every episode starts from the same ODE state.
    // Throws SettingError when validate(config) does.
    explicit World(const WorldConfig& config);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    dWorldID id() const { return world_; }
    // The robot's geoms go here. The ground is not in it (see ground()), so that
    // step() tests each robot geom against the ground and never robot against robot.
    dSpaceID space() const { return space_; }
    dGeomID ground() const { return ground_; }
    const WorldConfig& config() const { return config_; }

    // One time step: collide the robot's geoms with the ground (no self-collision),
    // make contact joints, step with the configured stepper, empty the contacts.
    void step();

    // The contact points of the last step, one entry per point: the robot geom that
    // touched the ground and where (world frame). A geom appears once per point.
    struct GroundContact {
        dGeomID geom;
        dVector3 position;
    };
    const std::vector<GroundContact>& ground_contacts() const { return contacts_; }

    std::int64_t steps() const { return steps_; }
    double time() const { return static_cast<double>(steps_) * config_.dt; }

private:
    static void near_callback(void* data, dGeomID a, dGeomID b);

    WorldConfig config_;
    ErpCfm contact_;
    dWorldID world_ = nullptr;
    dSpaceID space_ = nullptr;
    dGeomID ground_ = nullptr;
    dJointGroupID contact_group_ = nullptr;
    std::vector<GroundContact> contacts_;
    std::vector<dContact> scratch_; // max_points contacts, reused by every pair
    std::int64_t steps_ = 0;
};

} // namespace strider::sim
