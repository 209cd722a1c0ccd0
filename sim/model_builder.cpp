// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// ODE bodies, geoms, joints and DOFs of a robot model, with the DOF sign convention.

#include "sim/model_builder.hpp"

#include "sim/world.hpp"

#include <memory>
#include <numbers>

namespace strider::sim {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

// A part's mass about its own centre; capsules along z.
dMass part_mass(const BodyPart& part) {
    dMass m;
    if (part.shape == BodyPart::Shape::box) {
        dMassSetBoxTotal(&m, part.mass, part.size[0], part.size[1], part.size[2]);
    } else {
        dMassSetCapsuleTotal(&m, part.mass, 3, part.size[0], part.size[1] - 2.0 * part.size[0]);
    }
    return m;
}

dGeomID part_geom(dSpaceID space, const BodyPart& part) {
    if (part.shape == BodyPart::Shape::box) {
        return dCreateBox(space, part.size[0], part.size[1], part.size[2]);
    }
    return dCreateCapsule(space, part.size[0], part.size[1] - 2.0 * part.size[0]);
}

} // namespace

DofSpec mirror(DofSpec d) {
    return {d.name, -d.upper, -d.lower};
}

ModelBuilder::ModelBuilder(World& world, Robot& robot, double foot_inertia_scale,
                           double joint_range_scale)
    : world_(world), robot_(robot), foot_inertia_scale_(foot_inertia_scale),
      joint_range_scale_(joint_range_scale) {}

DofSpec ModelBuilder::scaled(DofSpec spec) const {
    spec.lower *= joint_range_scale_; // (× 1 is exact: the default leaves every stop's bits)
    spec.upper *= joint_range_scale_;
    return spec;
}

std::size_t ModelBuilder::box(const std::string& name, double mass, Vec3 size, Vec3 centre,
                              Role role, bool touches_ground) {
    dMass m;
    dMassSetBoxTotal(&m, mass, size[0], size[1], size[2]);
    if (touches_ground) {
        // Feet and toes: light bodies between the ground and the whole robot, which
        // QuickStep's iterations cannot resolve (HumanBodyConfig::foot_inertia_scale).
        for (double& entry : m.I) {
            entry *= foot_inertia_scale_;
        }
    }
    const std::size_t i = add_body(name, m, centre, role, touches_ground);
    attach(i, dCreateBox(world_.space(), size[0], size[1], size[2]));
    return i;
}

std::size_t ModelBuilder::capsule(const std::string& name, double mass, double radius,
                                  double length, Vec3 centre, Role role) {
    const double cylinder = length - 2.0 * radius;
    dMass m;
    dMassSetCapsuleTotal(&m, mass, 3, radius, cylinder);
    const std::size_t i = add_body(name, m, centre, role, false);
    attach(i, dCreateCapsule(world_.space(), radius, cylinder));
    return i;
}

std::size_t ModelBuilder::compound(const std::string& name, std::span<const BodyPart> parts,
                                   Role role) {
    // The common centre of mass first, so that every part's inertia is moved to it.
    double total = 0.0;
    Vec3 centre = Vec3::Zero();
    for (const BodyPart& part : parts) {
        total += part.mass;
        centre += part.mass * part.centre;
    }
    centre /= total;
    dMass sum;
    dMassSetZero(&sum);
    for (const BodyPart& part : parts) {
        dMass m = part_mass(part);
        dMassTranslate(&m, part.centre[0] - centre[0], part.centre[1] - centre[1],
                       part.centre[2] - centre[2]);
        dMassAdd(&sum, &m);
    }
    // What rounding leaves of the sum's centre: ODE wants it exactly at the origin.
    dMassTranslate(&sum, -sum.c[0], -sum.c[1], -sum.c[2]);
    const std::size_t i = add_body(name, sum, centre, role, false);
    for (const BodyPart& part : parts) {
        const dGeomID geom = part_geom(world_.space(), part);
        attach(i, geom);
        dGeomSetOffsetPosition(geom, part.centre[0] - centre[0], part.centre[1] - centre[1],
                               part.centre[2] - centre[2]);
    }
    return i;
}

void ModelBuilder::hinge(const std::string& name, std::size_t parent, std::size_t child,
                         Vec3 anchor, Vec3 u, const std::string& prefix, DofSpec dof) {
    dof = scaled(dof);
    const dJointID j = dJointCreateHinge(world_.id(), nullptr);
    connect(j, parent, child);
    dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
    // ODE measures body1 relative to body2: the negated axis makes the child's turn positive.
    dJointSetHingeAxis(j, -u[0], -u[1], -u[2]);
    dJointSetHingeParam(j, dParamLoStop, dof.lower * degree);
    dJointSetHingeParam(j, dParamHiStop, dof.upper * degree);
    const std::size_t ji = add_joint(name, JointType::hinge, j, j, parent, child);
    add_dof(prefix, dof, ji, 0);
}

void ModelBuilder::universal(const std::string& name, std::size_t parent, std::size_t child,
                             Vec3 anchor, Vec3 u1, Vec3 u2, const std::string& prefix, DofSpec dof1,
                             DofSpec dof2) {
    dof1 = scaled(dof1);
    dof2 = scaled(dof2);
    const dJointID j = dJointCreateUniversal(world_.id(), nullptr);
    connect(j, parent, child);
    dJointSetUniversalAnchor(j, anchor[0], anchor[1], anchor[2]);
    // ODE warns whenever the two axes are parallel, as its default axis 2 may be to the
    // new axis 1: first move axis 2 out of the way, perpendicular to the old and new axis 1.
    dVector3 old1;
    dJointGetUniversalAxis1(j, old1);
    Vec3 away = Vec3(old1[0], old1[1], old1[2]).cross(u1);
    if (away.squaredNorm() < 1e-12) {
        away = u1.cross(u2);
    }
    dJointSetUniversalAxis2(j, away[0], away[1], away[2]);
    dJointSetUniversalAxis1(j, -u1[0], -u1[1], -u1[2]);
    dJointSetUniversalAxis2(j, -u2[0], -u2[1], -u2[2]);
    dJointSetUniversalParam(j, dParamLoStop, dof1.lower * degree);
    dJointSetUniversalParam(j, dParamHiStop, dof1.upper * degree);
    dJointSetUniversalParam(j, dParamLoStop2, dof2.lower * degree);
    dJointSetUniversalParam(j, dParamHiStop2, dof2.upper * degree);
    const std::size_t ji = add_joint(name, JointType::universal, j, j, parent, child);
    add_dof(prefix, dof1, ji, 0);
    add_dof(prefix, dof2, ji, 1);
}

void ModelBuilder::ball(const std::string& name, std::size_t parent, std::size_t child, Vec3 anchor,
                        Vec3 u0, Vec3 u2, const std::string& prefix, DofSpec dof0, DofSpec dof1,
                        DofSpec dof2) {
    const dJointID j = dJointCreateBall(world_.id(), nullptr);
    connect(j, parent, child);
    dJointSetBallAnchor(j, anchor[0], anchor[1], anchor[2]);
    const dJointID m = dJointCreateAMotor(world_.id(), nullptr);
    connect(m, parent, child);
    dJointSetAMotorMode(m, dAMotorEuler);
    dJointSetAMotorNumAxes(m, 3);
    dJointSetAMotorAxis(m, 0, 1, -u0[0], -u0[1], -u0[2]);
    dJointSetAMotorAxis(m, 2, 2, -u2[0], -u2[1], -u2[2]);
    const DofSpec specs[3] = {scaled(dof0), scaled(dof1), scaled(dof2)};
    for (int k = 0; k < 3; ++k) {
        dJointSetAMotorParam(m, dParamLoStop + dParamGroup * k, specs[k].lower * degree);
        dJointSetAMotorParam(m, dParamHiStop + dParamGroup * k, specs[k].upper * degree);
    }
    const std::size_t ji = add_joint(name, JointType::ball_euler, j, m, parent, child);
    const Vec3 u1 = u0.cross(u2);
    robot_.joints[ji].euler_in_parent = {u0, u1, u2};
    robot_.joints[ji].euler_in_child = {u0, u1, u2};
    for (int k = 0; k < 3; ++k) {
        add_dof(prefix, specs[k], ji, k);
    }
}

std::size_t ModelBuilder::add_body(const std::string& name, const dMass& m, Vec3 centre, Role role,
                                   bool touches_ground) {
    const dBodyID id = dBodyCreate(world_.id());
    dBodySetMass(id, &m);
    dBodySetPosition(id, centre[0], centre[1], centre[2]);
    Body& b = robot_.bodies.emplace_back();
    b.name = name;
    b.id = id;
    b.mass = m.mass;
    b.role = role;
    b.touches_ground_allowed = touches_ground;
    return robot_.bodies.size() - 1;
}

void ModelBuilder::attach(std::size_t body, dGeomID geom) {
    dGeomSetBody(geom, robot_.bodies[body].id);
    robot_.bodies[body].geoms.push_back(geom);
}

void ModelBuilder::connect(dJointID j, std::size_t parent, std::size_t child) {
    dJointAttach(j, robot_.bodies[parent].id, robot_.bodies[child].id);
    auto& fb = robot_.feedback.emplace_back(std::make_unique<dJointFeedback>());
    dJointSetFeedback(j, fb.get());
}

std::size_t ModelBuilder::add_joint(const std::string& name, JointType type, dJointID id,
                                    dJointID motor, std::size_t parent, std::size_t child) {
    Joint& j = robot_.joints.emplace_back();
    j.name = name;
    j.type = type;
    j.id = id;
    j.motor = motor;
    j.body1 = parent;
    j.body2 = child;
    return robot_.joints.size() - 1;
}

void ModelBuilder::add_dof(const std::string& prefix, DofSpec spec, std::size_t joint, int axis) {
    Dof& d = robot_.dofs.emplace_back();
    d.name = prefix + spec.name;
    d.joint = joint;
    d.axis = axis;
    d.lower = spec.lower * degree;
    d.upper = spec.upper * degree;
    robot_.motors.emplace_back(); // free, with the reference at the start angle 0
    robot_.torques.push_back(0.0);
}

} // namespace strider::sim
