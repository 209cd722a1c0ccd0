// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Building a Robot in a World: bodies with their geoms and masses, joints with their
// DOFs in the sign convention of robot.hpp. The models (humanoid26, biped14) use it.

#include "sim/robot.hpp"

#include <span>
#include <string>

namespace strider::sim {

class World;

// A DOF's name and range in degrees, for the left side; mirror() gives the right's.
struct DofSpec {
    const char* name;
    double lower;
    double upper;
};

// Roll and yaw turn the other way on the right side; pitch does not.
DofSpec mirror(DofSpec d);

inline const Vec3 x_axis = Vec3::UnitX();
inline const Vec3 y_axis = Vec3::UnitY();
inline const Vec3 z_axis = Vec3::UnitZ();

// One shape of a body made of several (ModelBuilder::compound).
struct BodyPart {
    enum class Shape { box, capsule };
    Shape shape = Shape::box;
    double mass = 0.0; // kg
    // box: x, y, z extents; capsule along z: radius, end-to-end length, unused
    Vec3 size = Vec3::Zero();
    Vec3 centre = Vec3::Zero(); // world frame, start pose
};

class ModelBuilder {
public:
    // Bodies that may touch the ground (feet, toes) get `foot_inertia_scale` times the
    // rotational inertia of their shapes (HumanBodyConfig::foot_inertia_scale); every
    // DOF's range is its DofSpec's times `joint_range_scale` (HumanBodyConfig).
    ModelBuilder(World& world, Robot& robot, double foot_inertia_scale, double joint_range_scale);

    // A box body centred at `centre`; returns its index in Robot::bodies.
    std::size_t box(const std::string& name, double mass, Vec3 size, Vec3 centre,
                    Role role = Role::other, bool touches_ground = false);
    // A capsule along z spanning `length` from end to end (caps included).
    std::size_t capsule(const std::string& name, double mass, double radius, double length,
                        Vec3 centre, Role role = Role::other);
    // One rigid body of several shapes: its mass and inertia are the parts' together,
    // its origin their common centre of mass (ODE keeps a body's centre of mass at its
    // origin), each geom offset to its part's centre.
    std::size_t compound(const std::string& name, std::span<const BodyPart> parts,
                         Role role = Role::other);

    void hinge(const std::string& name, std::size_t parent, std::size_t child, Vec3 anchor, Vec3 u,
               const std::string& prefix, DofSpec dof);
    // The axis u1 fixed in the parent, u2 in the child.
    void universal(const std::string& name, std::size_t parent, std::size_t child, Vec3 anchor,
                   Vec3 u1, Vec3 u2, const std::string& prefix, DofSpec dof1, DofSpec dof2);
    // A ball joint with an Euler-mode AMotor: u0 fixed in the parent, u2 in the child,
    // the middle axis u1 = u0 × u2. Bodies start unrotated, so the start-pose world
    // axes are also both bodies' frame axes.
    void ball(const std::string& name, std::size_t parent, std::size_t child, Vec3 anchor, Vec3 u0,
              Vec3 u2, const std::string& prefix, DofSpec dof0, DofSpec dof1, DofSpec dof2);

private:
    std::size_t add_body(const std::string& name, const dMass& m, Vec3 centre, Role role,
                         bool touches_ground);
    void attach(std::size_t body, dGeomID geom);
    void connect(dJointID j, std::size_t parent, std::size_t child);
    std::size_t add_joint(const std::string& name, JointType type, dJointID id, dJointID motor,
                          std::size_t parent, std::size_t child);
    void add_dof(const std::string& prefix, DofSpec spec, std::size_t joint, int axis);
    DofSpec scaled(DofSpec spec) const;

    World& world_;
    Robot& robot_;
    double foot_inertia_scale_;
    double joint_range_scale_;
};

} // namespace strider::sim
