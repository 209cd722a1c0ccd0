// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reading and driving a Robot's DOFs through ODE: angles, velocity motors, torques.

#include "sim/robot.hpp"

#include "sim/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace strider::sim {

namespace {

Vec3 to_vec3(const dReal* v) {
    return {v[0], v[1], v[2]};
}

// A body-frame vector in the world frame.
Vec3 to_world(dBodyID body, const Vec3& local) {
    dVector3 world;
    dBodyVectorToWorld(body, local[0], local[1], local[2], world);
    return to_vec3(world);
}

// The Euler frame of a ball_euler joint in its current pose, world frame.
struct EulerFrame {
    Vec3 u0, u1, u2; // u0 fixed in the parent, u1 the line of nodes, u2 fixed in the child
    double a1;       // the middle angle
};

EulerFrame euler_frame(const Robot& robot, const Joint& joint) {
    const dBodyID parent = robot.bodies[joint.body1].id;
    const dBodyID child = robot.bodies[joint.body2].id;
    EulerFrame f;
    f.u0 = to_world(parent, joint.euler_in_parent[0]);
    f.u2 = to_world(child, joint.euler_in_child[2]);
    // child = Rot(u0, a0) Rot(u1, a1) Rot(u2, a2) puts u2 at u2·cos a1 − u0·sin a1.
    f.a1 = -std::asin(std::clamp(f.u0.dot(f.u2), -1.0, 1.0));
    f.u1 = f.u0.cross(f.u2).normalized();
    return f;
}

// a0 turns the parent's u1 to the line of nodes about u0; a2 turns the line of nodes
// to the child's u1 about u2: u1' = u1·cos a − u_other·sin a in each body's frame.
double euler_angle(const Robot& robot, const Joint& joint, int axis) {
    const EulerFrame f = euler_frame(robot, joint);
    if (axis == 1) {
        return f.a1;
    }
    if (axis == 0) {
        const dBodyID parent = robot.bodies[joint.body1].id;
        const Vec3 p1 = to_world(parent, joint.euler_in_parent[1]);
        const Vec3 p2 = to_world(parent, joint.euler_in_parent[2]);
        return std::atan2(-f.u1.dot(p2), f.u1.dot(p1));
    }
    const dBodyID child = robot.bodies[joint.body2].id;
    const Vec3 c0 = to_world(child, joint.euler_in_child[0]);
    const Vec3 c1 = to_world(child, joint.euler_in_child[1]);
    return std::atan2(-f.u1.dot(c0), f.u1.dot(c1));
}

// Torque the joint applied to the child (ODE body2) about the joint anchor, world frame.
Vec3 torque_on_child_at(const dJointFeedback& fb, dBodyID child, const dVector3 anchor) {
    const Vec3 r = to_vec3(anchor) - to_vec3(dBodyGetPosition(child));
    return to_vec3(fb.t2) - r.cross(to_vec3(fb.f2));
}

} // namespace

double Robot::angle(std::size_t dof) const {
    (void)dofs.at(dof); // out_of_range for a DOF the robot does not have
    return angles()[dof];
}

std::span<const double> Robot::angles() const {
    if (angles_valid_) {
        return angles_;
    }
    angles_.resize(dofs.size());
    for (std::size_t i = 0; i < dofs.size(); ++i) {
        const Dof& d = dofs[i];
        const Joint& j = joints[d.joint];
        switch (j.type) {
        case JointType::hinge:
            angles_[i] = dJointGetHingeAngle(j.id);
            break;
        case JointType::universal:
            angles_[i] =
                d.axis == 0 ? dJointGetUniversalAngle1(j.id) : dJointGetUniversalAngle2(j.id);
            break;
        case JointType::ball_euler:
            angles_[i] = euler_angle(*this, j, d.axis);
            break;
        }
    }
    angles_valid_ = true;
    return angles_;
}

namespace {

// The ODE velocity motor of one DOF.
void drive(const Robot& robot, std::size_t dof, double velocity, double max_torque) {
    const Dof& d = robot.dofs[dof];
    const Joint& j = robot.joints[d.joint];
    switch (j.type) {
    case JointType::hinge:
        dJointSetHingeParam(j.id, dParamVel, velocity);
        dJointSetHingeParam(j.id, dParamFMax, max_torque);
        break;
    case JointType::universal:
        dJointSetUniversalParam(j.id, d.axis == 0 ? dParamVel : dParamVel2, velocity);
        dJointSetUniversalParam(j.id, d.axis == 0 ? dParamFMax : dParamFMax2, max_torque);
        break;
    case JointType::ball_euler:
        // dParamVel2 = dParamVel + dParamGroup, and so on for axis 2.
        dJointSetAMotorParam(j.motor, dParamVel + dParamGroup * d.axis, velocity);
        dJointSetAMotorParam(j.motor, dParamFMax + dParamGroup * d.axis, max_torque);
        break;
    }
}

// Adds a DOF's torque to its joint's bodies for the coming step. ODE's axes are the
// negated DOF axes (robot.hpp) and it adds +torque·axis to body1 (the parent), so the
// child gets +torque about the DOF's axis.
void add_torque(const Robot& robot, std::size_t dof, double torque) {
    const Dof& d = robot.dofs[dof];
    const Joint& j = robot.joints[d.joint];
    switch (j.type) {
    case JointType::hinge:
        dJointAddHingeTorque(j.id, torque);
        break;
    case JointType::universal:
        dJointAddUniversalTorques(j.id, d.axis == 0 ? torque : 0.0, d.axis == 1 ? torque : 0.0);
        break;
    case JointType::ball_euler:
        dJointAddAMotorTorques(j.motor, d.axis == 0 ? torque : 0.0, d.axis == 1 ? torque : 0.0,
                               d.axis == 2 ? torque : 0.0);
        break;
    }
}

} // namespace

void Robot::set_torque(std::size_t dof, double torque, double max_torque) {
    double& held = torques.at(dof);
    // NaN fails both comparisons and stays NaN, as robot.hpp promises.
    held = torque > max_torque ? max_torque : torque < -max_torque ? -max_torque : torque;
}

void Robot::set_motor(std::size_t dof, double velocity, double max_torque) {
    MotorCommand& m = motors.at(dof);
    m.velocity = velocity;
    m.max_torque = max_torque;
    drive(*this, dof, velocity, max_torque);
}

void Robot::step(World& world) {
    const WorldConfig& config = world.config();
    const std::span<const double> now = angles();
    for (std::size_t i = 0; i < dofs.size(); ++i) {
        MotorCommand& m = motors[i];
        const double a = now[i];
        if (m.max_torque <= 0.0) {
            // A free joint owes nothing when its motor comes back. Its ODE motor is already
            // off (set_motor set it so) and would be set again to the same values: a
            // torque-driven model (biped14) pays nothing for motors it does not have.
            m.reference = a + m.velocity * config.dt;
            continue;
        }
        m.reference = std::clamp(m.reference, a - config.motor_slack, a + config.motor_slack);
        drive(*this, i, m.velocity + config.motor_erp * (m.reference - a) / config.dt,
              m.max_torque);
        // Where an exact motor would have the DOF after this step.
        m.reference += m.velocity * config.dt;
    }
    // Held torques; a robot driven by motors alone (ODE mode) adds nothing at all.
    for (std::size_t i = 0; i < torques.size(); ++i) {
        if (torques[i] != 0.0) {
            add_torque(*this, i, torques[i]);
        }
    }
    world.step();
    angles_valid_ = false;
}

double Robot::motor_torque(std::size_t dof) const {
    const Dof& d = dofs.at(dof);
    const Joint& j = joints[d.joint];
    const dJointFeedback* fb = dJointGetFeedback(j.motor);
    assert(fb != nullptr);
    const dBodyID child = bodies[j.body2].id;
    switch (j.type) {
    case JointType::hinge: {
        dVector3 anchor, axis;
        dJointGetHingeAnchor2(j.id, anchor);
        dJointGetHingeAxis(j.id, axis);
        return torque_on_child_at(*fb, child, anchor).dot(-to_vec3(axis));
    }
    case JointType::universal: {
        dVector3 anchor, axis;
        dJointGetUniversalAnchor2(j.id, anchor);
        if (d.axis == 0) {
            dJointGetUniversalAxis1(j.id, axis);
        } else {
            dJointGetUniversalAxis2(j.id, axis);
        }
        return torque_on_child_at(*fb, child, anchor).dot(-to_vec3(axis));
    }
    case JointType::ball_euler: {
        // An AMotor applies torques only, so t2 is already about any point.
        const EulerFrame f = euler_frame(*this, j);
        const Vec3& u = d.axis == 0 ? f.u0 : d.axis == 1 ? f.u1 : f.u2;
        return to_vec3(fb->t2).dot(u);
    }
    }
    return 0.0;
}

std::size_t Robot::body_of(dGeomID geom) const {
    const dBodyID id = dGeomGetBody(geom);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
        if (bodies[i].id == id && id != nullptr) {
            return i;
        }
    }
    return bodies.size();
}

const Body& Robot::body(Role role) const {
    for (const Body& b : bodies) {
        if (b.role == role) {
            return b;
        }
    }
    throw std::out_of_range("robot " + model + " has no body with the requested role");
}

double Robot::total_mass() const {
    double total = 0.0;
    for (const Body& b : bodies) {
        total += b.mass;
    }
    return total;
}

void Robot::move_along_x(double dx) {
    for (const Body& b : bodies) {
        const dReal* p = dBodyGetPosition(b.id);
        dBodySetPosition(b.id, p[0] + dx, p[1], p[2]);
    }
    state_changed();
}

Vec3 Robot::centre_of_mass() const {
    Vec3 sum = Vec3::Zero();
    for (const Body& b : bodies) {
        // ODE keeps each body's centre of mass at its origin.
        sum += b.mass * to_vec3(dBodyGetPosition(b.id));
    }
    return sum / total_mass();
}

Vec3 Robot::centre_of_mass_velocity() const {
    Vec3 sum = Vec3::Zero();
    for (const Body& b : bodies) {
        sum += b.mass * to_vec3(dBodyGetLinearVel(b.id));
    }
    return sum / total_mass();
}

Vec3 Robot::anchor(std::size_t joint) const {
    const Joint& j = joints.at(joint);
    dVector3 a = {0.0, 0.0, 0.0, 0.0};
    switch (j.type) {
    case JointType::hinge:
        dJointGetHingeAnchor(j.id, a);
        break;
    case JointType::universal:
        dJointGetUniversalAnchor(j.id, a);
        break;
    case JointType::ball_euler:
        dJointGetBallAnchor(j.id, a); // the ball joint, not its AMotor
        break;
    }
    return to_vec3(a);
}

} // namespace strider::sim
