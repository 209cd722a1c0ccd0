// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the model tests share: finding DOFs and bodies by name, hanging a robot from
// its pelvis, the lowest point of its geoms.

#include "sim/robot.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

namespace strider::sim::test {

inline std::size_t dof_index(const Robot& robot, const std::string& name) {
    for (std::size_t d = 0; d < robot.dofs.size(); ++d) {
        if (robot.dofs[d].name == name) {
            return d;
        }
    }
    ADD_FAILURE() << "no DOF " << name;
    return 0;
}

inline const Body& body_named(const Robot& robot, const std::string& name) {
    for (const Body& b : robot.bodies) {
        if (b.name == name) {
            return b;
        }
    }
    ADD_FAILURE() << "no body " << name;
    return robot.bodies.front();
}

// Lifts the robot 0.2 m and welds its pelvis to the world, so that its limbs move freely.
inline void hang(World& world, Robot& robot) {
    for (const Body& b : robot.bodies) {
        const dReal* p = dBodyGetPosition(b.id);
        dBodySetPosition(b.id, p[0], p[1], p[2] + 0.2);
    }
    const dJointID weld = dJointCreateFixed(world.id(), nullptr);
    dJointAttach(weld, robot.body(Role::pelvis).id, nullptr);
    dJointSetFixed(weld);
    robot.state_changed();
}

inline double lowest_geom_point(const Robot& robot) {
    double lowest = 1e9;
    for (const Body& b : robot.bodies) {
        for (dGeomID g : b.geoms) {
            dReal aabb[6];
            dGeomGetAABB(g, aabb);
            lowest = std::min(lowest, static_cast<double>(aabb[4]));
        }
    }
    return lowest;
}

// Every body's mass is its `fraction` of `total` (in ODE too), and the fractions sum to 1.
inline void expect_masses(const Robot& robot, const std::map<std::string, double>& fraction,
                          double total) {
    double sum = 0.0;
    for (const Body& b : robot.bodies) {
        ASSERT_TRUE(fraction.contains(b.name)) << b.name;
        EXPECT_NEAR(b.mass, fraction.at(b.name) * total, 1e-12) << b.name;
        dMass m;
        dBodyGetMass(b.id, &m);
        EXPECT_DOUBLE_EQ(m.mass, b.mass) << b.name;
        sum += fraction.at(b.name);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_NEAR(robot.total_mass(), total, total * 1e-9);
}

} // namespace strider::sim::test
