// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The bent-knee start pose: rotations of the legs' chains about their joints' anchors.

#include "sim/start_pose.hpp"

#include "sim/errors.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace strider::sim {

namespace {

std::size_t joint_named(const Robot& robot, const std::string& name) {
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        if (robot.joints[j].name == name) {
            return j;
        }
    }
    throw SettingError("model.start_knee_deg: the robot (" + robot.model + ") has no joint " +
                       name);
}

// `body` and every body below it (the children of its joints, and theirs).
std::vector<std::size_t> chain_below(const Robot& robot, std::size_t body) {
    std::vector<std::size_t> chain = {body};
    for (std::size_t i = 0; i < chain.size(); ++i) {
        for (const Joint& j : robot.joints) {
            if (j.body1 == chain[i]) {
                chain.push_back(j.body2);
            }
        }
    }
    return chain;
}

// Turns `bodies` rigidly by `angle` about the world's +y axis through `pivot`.
void pitch_about(Robot& robot, const std::vector<std::size_t>& bodies, const Vec3& pivot,
                 double angle) {
    dMatrix3 turn;
    dRFromAxisAndAngle(turn, 0.0, 1.0, 0.0, angle);
    for (const std::size_t i : bodies) {
        const dBodyID id = robot.bodies[i].id;
        const dReal* p = dBodyGetPosition(id);
        const dVector3 from_pivot = {p[0] - pivot[0], p[1] - pivot[1], p[2] - pivot[2], 0.0};
        dVector3 turned;
        dMultiply0_331(turned, turn, from_pivot);
        dBodySetPosition(id, pivot[0] + turned[0], pivot[1] + turned[1], pivot[2] + turned[2]);
        dMatrix3 rotation;
        dMultiply0_333(rotation, turn, dBodyGetRotation(id));
        dBodySetRotation(id, rotation);
    }
    robot.state_changed();
}

std::string degrees(double rad) {
    std::ostringstream out;
    out << std::setprecision(4) << rad * 180.0 / std::numbers::pi;
    return out.str();
}

void check_in_range(const Robot& robot, const std::string& dof, double angle, double knee_rad) {
    for (const Dof& d : robot.dofs) {
        if (d.name == dof) {
            if (angle < d.lower || angle > d.upper) {
                throw SettingError("model.start_knee_deg = " + degrees(knee_rad) + " puts " + dof +
                                   " at " + degrees(angle) + "°, outside its range " +
                                   degrees(d.lower) + " … " + degrees(d.upper) +
                                   "° (model.joint_range_scale scales the ranges)");
            }
            return;
        }
    }
    throw SettingError("model.start_knee_deg: the robot (" + robot.model + ") has no DOF " + dof);
}

} // namespace

void bend_knees(Robot& robot, double knee_rad) {
    for (const std::string side : {"right", "left"}) {
        check_in_range(robot, side + "_knee_pitch", knee_rad, knee_rad);
        check_in_range(robot, side + "_hip_pitch", -0.5 * knee_rad, knee_rad);
        check_in_range(robot, side + "_ankle_pitch", -0.5 * knee_rad, knee_rad);
    }
    for (const std::string side : {"right", "left"}) {
        const std::size_t hip = joint_named(robot, side + "_hip");
        const std::size_t knee = joint_named(robot, side + "_knee");
        const std::size_t ankle = joint_named(robot, side + "_ankle");
        const std::size_t foot = robot.joints[ankle].body2;
        const dReal* built = dBodyGetPosition(robot.bodies[foot].id);
        const Vec3 foot_built(built[0], built[1], built[2]);
        // The DOFs' signs (a positive angle turns the child right-handedly about +y):
        // −θ/2 swings the thigh forward (hip flexion), +θ the shank back (knee flexion),
        // −θ/2 the foot's toes up, which leaves the sole flat again.
        pitch_about(robot, chain_below(robot, robot.joints[hip].body2), robot.anchor(hip),
                    -0.5 * knee_rad);
        pitch_about(robot, chain_below(robot, robot.joints[knee].body2), robot.anchor(knee),
                    knee_rad);
        pitch_about(robot, chain_below(robot, foot), robot.anchor(ankle), -0.5 * knee_rad);
        // Each leg is bent alike, so the second leg's foot moves as the first's did.
        if (side == "left") {
            const dReal* now = dBodyGetPosition(robot.bodies[foot].id);
            const double dx = foot_built[0] - now[0];
            const double dz = foot_built[2] - now[2];
            for (const Body& b : robot.bodies) {
                const dReal* p = dBodyGetPosition(b.id);
                dBodySetPosition(b.id, p[0] + dx, p[1], p[2] + dz);
            }
            robot.state_changed();
        }
    }
}

} // namespace strider::sim
