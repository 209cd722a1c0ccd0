// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A robot built in a World: its bodies, joints and degrees of freedom (DOFs), with
// what sensors, motors, energy, termination and fitness need to read and set.
// Models (humanoid26.hpp, biped14.hpp) build one; nothing here knows of LGP.

#include "sim/vec3.hpp"

#include <ode/ode.h>

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace strider::sim {

class World;

enum class JointType {
    hinge,      // 1 DOF: dHingeJoint
    universal,  // 2 DOFs: dUniversalJoint, axis 1 then axis 2
    ball_euler, // 3 DOFs: dBallJoint with a dAMotorJoint in Euler mode, axes 0, 1, 2
};

// Which body of the robot plays which part, for sensors, termination and fitness.
enum class Role {
    pelvis,
    torso,
    head,
    left_foot, // the body whose position is the foot's x_L of Eq. 5
    right_foot,
    other,
};

struct Body {
    std::string name;
    dBodyID id = nullptr;
    double mass = 0.0; // kg
    Role role = Role::other;
    bool touches_ground_allowed = false; // feet and toes; any other body touching is a fall
    std::vector<dGeomID> geoms;
};

// Sign convention of every joint type: each DOF has an axis (a unit vector fixed in
// the parent, the child, or for the middle Euler axis the line between them), and a
// positive angle, velocity or motor torque turns the child right-handedly about that
// axis relative to the parent. ODE measures body1 relative to body2, so the axes
// given to ODE are the negated DOF axes (parent = ODE body1, child = ODE body2).
struct Joint {
    std::string name;
    JointType type = JointType::hinge;
    dJointID id = nullptr;    // the hinge, universal or ball joint
    dJointID motor = nullptr; // the AMotor of a ball_euler joint, else == id
    std::size_t body1 = 0;    // parent (index into Robot::bodies)
    std::size_t body2 = 0;    // child
    // ball_euler only: the Euler axes u0 (fixed in the parent), u1 = u0 × u2 (middle)
    // and u2 (fixed in the child) of the start pose, in the parent's and the child's
    // body frames. angle() computes the Euler angles from them: ODE's own AMotor
    // angles are those of the state before the last step, one step late.
    std::array<Vec3, 3> euler_in_parent{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    std::array<Vec3, 3> euler_in_child{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

// One degree of freedom: register r<index + 1> in the paper's ODE layout.
struct Dof {
    std::string name;      // e.g. "left_hip_pitch"
    std::size_t joint = 0; // index into Robot::joints
    int axis = 0;          // 0 for hinges; 0/1 for universal; 0/1/2 for ball_euler
    double lower = 0.0;    // rad, joint limit
    double upper = 0.0;    // rad
};

// What set_motor() asked of a DOF, and where an exact velocity motor would hold it.
struct MotorCommand {
    double velocity = 0.0;   // rad/s
    double max_torque = 0.0; // N·m; 0 leaves the DOF free
    double reference = 0.0;  // rad: the angle integrated from the commanded velocity
};

class Robot {
public:
    Robot() = default;
    Robot(const Robot&) = delete;
    Robot& operator=(const Robot&) = delete;
    Robot(Robot&&) = default;
    Robot& operator=(Robot&&) = default;

    std::string model;
    std::vector<Body> bodies;
    std::vector<Joint> joints;
    std::vector<Dof> dofs;
    std::vector<MotorCommand> motors; // one per DOF, in the same order
    std::vector<double> torques;      // one per DOF: the held torque of set_torque(), N·m

    std::size_t dof_count() const { return dofs.size(); }

    // Joint angle of a DOF in radians from the start pose (0 there), of the current
    // state; positive as in the sign convention above, per DOF in docs/models.md.
    // ball_euler: intrinsic Euler angles, child = Rot(u0, a0) Rot(u1, a1) Rot(u2, a2)
    // relative to the parent; singular at a1 = ±90°, which the joint limits exclude.
    double angle(std::size_t dof) const;
    // Every DOF's angle, in DOF order. Computed once per state and kept until the
    // next step(): sensors, energy and the motors' correction all read the same
    // numbers without paying for them again.
    std::span<const double> angles() const;
    // Call after setting body states directly (dBodySet*), so that angles() reads
    // the new state; step() does this by itself.
    void state_changed() const { angles_valid_ = false; }
    // Velocity motor of a DOF: drive toward `velocity` (rad/s) with at most `max_torque`
    // (N·m); a positive velocity increases angle(). Holds until the next call.
    void set_motor(std::size_t dof, double velocity, double max_torque);
    // A torque applied directly to a DOF (EvoDyn mode): `torque` clamped to
    // [−max_torque, max_torque] N·m, added about the DOF's axis by every step() until the
    // next call. Positive turns the child right-handedly about the axis relative to the
    // parent, i.e. pushes angle() up; the parent gets the opposite torque. The axes are
    // those of the current pose (for ball_euler: u0, u1 = the line of nodes, u2, as ODE's
    // dJointAddAMotorTorques takes them). Independent of the velocity motor, which a
    // torque-driven model leaves off (max_torque 0: no motor rows, the DOF is free).
    // A NaN torque is held as NaN: the episode loop ends the episode as a blow-up before
    // the next step, since ODE aborts on the NaN it would spread.
    void set_torque(std::size_t dof, double torque, double max_torque);

    // Torque (N·m) that the joint applied to the child about the DOF's axis in the
    // last step, from joint feedback (positive pushes angle() up); 0 before the first
    // step. It includes joint-stop torques: ODE reports motor and stop rows together.
    // Hinge and universal: the torque about the joint anchor (the moment of the joint's
    // constraint force about the child's centre of mass removed) projected on the axis.
    // ball_euler: the AMotor's torque projected on u0, u1, u2 — the generalised torque
    // conjugate to each Euler angle (their sum times the angle rates is exactly the
    // motor's power); when a1 ≠ 0 the axes u0 and u2 are not orthogonal and this differs
    // from the individual AMotor row forces (capped at max_torque) by O(sin a1) times
    // the other rows, so it may exceed max_torque slightly.
    double motor_torque(std::size_t dof) const;

    // One time step of `world` (which this robot is in) with the motors driven as
    // commanded: use this, not World::step, while a robot is in the world.
    //
    // Why: an exact velocity motor below its max torque keeps angle = ∫ velocity dt.
    // QuickStep's 20 iterations leave a residual joint velocity every step that nothing
    // corrects, so at velocity 0 the joints creep and a standing robot, an inverted
    // pendulum on creeping ankles, falls within seconds (dWorldStep does not creep).
    // As ODE does with ERP for its other joint constraints, each motor's target becomes
    // velocity + motor_erp · (reference − angle) / dt, where the reference integrates the
    // commanded velocity. The reference stays within world.motor_slack of the angle, so
    // a motor overpowered by its load (at max torque, where an exact motor slips too)
    // remembers at most that much of the lost ground.
    // Then every non-zero held torque (set_torque) is added, and the world steps.
    void step(World& world);

    // The index of the body owning a geom, or bodies.size() when it is not the robot's.
    std::size_t body_of(dGeomID geom) const;
    // The first body with this role (pelvis, head, feet, ...); throws std::out_of_range.
    const Body& body(Role role) const;

    double total_mass() const;
    // Moves every body by `dx` along x, keeping the pose: the joints hold their anchors
    // and axes in the bodies' frames, so they follow. For placing a model just built.
    void move_along_x(double dx);
    // Centre of mass of all bodies, world frame.
    Vec3 centre_of_mass() const;
    // Its velocity: the bodies' linear velocities weighted by their masses, m/s.
    Vec3 centre_of_mass_velocity() const;
    // Where joint `joint` (index into joints) is, world frame: its anchor as ODE keeps it
    // on the parent (dJointGetHingeAnchor, …Universal…, …Ball…); the child's copy differs
    // by the joint's constraint error. Throws std::out_of_range.
    Vec3 anchor(std::size_t joint) const;

    // Feedback structs live here, at fixed addresses, one per joint and one per AMotor
    // (found again with dJointGetFeedback). The robot's ODE objects belong to its
    // World: a Robot must not be used after its World is destroyed, and the World must
    // not step after the Robot is destroyed.
    std::vector<std::unique_ptr<dJointFeedback>> feedback;

private:
    mutable std::vector<double> angles_;
    mutable bool angles_valid_ = false;
};

} // namespace strider::sim
