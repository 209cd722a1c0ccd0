// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The humanoid26 model: Winter's segment lengths and masses, 15 bodies, 26 DOFs.

#include "sim/humanoid26.hpp"

#include "sim/world.hpp"

#include <memory>
#include <numbers>
#include <string>

namespace strider::sim {

namespace {

// Winter, Biomechanics and Motor Control of Human Movement (4th ed.), Fig. 4.1:
// heights and widths as fractions of the standing height H.
constexpr double ankle_height = 0.039;
constexpr double knee_height = 0.285;
constexpr double hip_height = 0.530;
constexpr double shoulder_height = 0.818;
constexpr double upper_arm_length = 0.186;
constexpr double forearm_hand_length = 0.146 + 0.108; // forearm + hand
constexpr double foot_length = 0.152;
constexpr double foot_width = 0.055;
constexpr double hip_width = 0.191;
constexpr double shoulder_width = 0.259;

// Winter, Table 4.1: segment masses as fractions of the body mass M.
constexpr double pelvis_mass = 0.142;
constexpr double thorax_abdomen_mass = 0.355;
constexpr double head_neck_mass = 0.081;
constexpr double thigh_mass = 0.100;
constexpr double shank_mass = 0.0465; // Winter's "leg"
constexpr double whole_foot_mass = 0.0145;
constexpr double upper_arm_mass = 0.028;
constexpr double forearm_hand_mass = 0.022;

// Our choices where Winter gives no figure (all fractions of H unless said otherwise).
constexpr double toe_mass_share = 0.2;    // of Winter's foot: the toe segment
constexpr double toe_length_share = 0.25; // of the foot length: toes ahead of the toe joint
constexpr double waist_height = 0.600;    // L4/L5, the pelvis–torso joint
constexpr double pelvis_bottom = 0.490;
constexpr double pelvis_depth = 0.100;
constexpr double torso_depth = 0.120;
constexpr double head_radius = 0.050;
constexpr double thigh_radius = 0.040;
constexpr double shank_radius = 0.030;
constexpr double upper_arm_radius = 0.025;
constexpr double forearm_radius = 0.020;
constexpr double toe_height_share = 0.5; // of the foot box height

constexpr double degree = std::numbers::pi / 180.0;

// A DOF's name and range in degrees, for the left side; mirror() gives the right's.
struct DofSpec {
    const char* name;
    double lower;
    double upper;
};

// Roll and yaw turn the other way on the right side; pitch does not.
DofSpec mirror(DofSpec d) {
    return {d.name, -d.upper, -d.lower};
}

Axis cross(const Axis& a, const Axis& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

constexpr Axis x_axis = {1.0, 0.0, 0.0};
constexpr Axis y_axis = {0.0, 1.0, 0.0};
constexpr Axis z_axis = {0.0, 0.0, 1.0};

class Builder {
public:
    Builder(World& world, Robot& robot, double foot_inertia_scale)
        : world_(world), robot_(robot), foot_inertia_scale_(foot_inertia_scale) {}

    std::size_t box(const std::string& name, double mass, Axis size, Axis centre,
                    Role role = Role::other, bool touches_ground = false) {
        dMass m;
        dMassSetBoxTotal(&m, mass, size[0], size[1], size[2]);
        if (touches_ground) {
            // Feet and toes: light bodies between the ground and the whole robot, which
            // QuickStep's iterations cannot resolve (Humanoid26Config::foot_inertia_scale).
            for (double& entry : m.I) {
                entry *= foot_inertia_scale_;
            }
        }
        const std::size_t i = add_body(name, m, centre, role, touches_ground);
        attach(i, dCreateBox(world_.space(), size[0], size[1], size[2]));
        return i;
    }

    // A capsule along z spanning `length` from end to end (caps included).
    std::size_t capsule(const std::string& name, double mass, double radius, double length,
                        Axis centre, Role role = Role::other) {
        const double cylinder = length - 2.0 * radius;
        dMass m;
        dMassSetCapsuleTotal(&m, mass, 3, radius, cylinder);
        const std::size_t i = add_body(name, m, centre, role, false);
        attach(i, dCreateCapsule(world_.space(), radius, cylinder));
        return i;
    }

    void hinge(const std::string& name, std::size_t parent, std::size_t child, Axis anchor, Axis u,
               const std::string& prefix, DofSpec dof) {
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

    void universal(const std::string& name, std::size_t parent, std::size_t child, Axis anchor,
                   Axis u1, Axis u2, const std::string& prefix, DofSpec dof1, DofSpec dof2) {
        const dJointID j = dJointCreateUniversal(world_.id(), nullptr);
        connect(j, parent, child);
        dJointSetUniversalAnchor(j, anchor[0], anchor[1], anchor[2]);
        // ODE warns whenever the two axes are parallel, as its default axis 2 may be to the
        // new axis 1: first move axis 2 out of the way, perpendicular to the old and new axis 1.
        dVector3 old1;
        dJointGetUniversalAxis1(j, old1);
        Axis away = cross({old1[0], old1[1], old1[2]}, u1);
        if (away[0] * away[0] + away[1] * away[1] + away[2] * away[2] < 1e-12) {
            away = cross(u1, u2);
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

    // A ball joint with an Euler-mode AMotor: u0 fixed in the parent, u2 in the child,
    // the middle axis u1 = u0 × u2. Bodies start unrotated, so the start-pose world
    // axes are also both bodies' frame axes.
    void ball(const std::string& name, std::size_t parent, std::size_t child, Axis anchor, Axis u0,
              Axis u2, const std::string& prefix, DofSpec dof0, DofSpec dof1, DofSpec dof2) {
        const dJointID j = dJointCreateBall(world_.id(), nullptr);
        connect(j, parent, child);
        dJointSetBallAnchor(j, anchor[0], anchor[1], anchor[2]);
        const dJointID m = dJointCreateAMotor(world_.id(), nullptr);
        connect(m, parent, child);
        dJointSetAMotorMode(m, dAMotorEuler);
        dJointSetAMotorNumAxes(m, 3);
        dJointSetAMotorAxis(m, 0, 1, -u0[0], -u0[1], -u0[2]);
        dJointSetAMotorAxis(m, 2, 2, -u2[0], -u2[1], -u2[2]);
        const DofSpec specs[3] = {dof0, dof1, dof2};
        for (int k = 0; k < 3; ++k) {
            dJointSetAMotorParam(m, dParamLoStop + dParamGroup * k, specs[k].lower * degree);
            dJointSetAMotorParam(m, dParamHiStop + dParamGroup * k, specs[k].upper * degree);
        }
        const std::size_t ji = add_joint(name, JointType::ball_euler, j, m, parent, child);
        const Axis u1 = cross(u0, u2);
        robot_.joints[ji].euler_in_parent = {u0, u1, u2};
        robot_.joints[ji].euler_in_child = {u0, u1, u2};
        for (int k = 0; k < 3; ++k) {
            add_dof(prefix, specs[k], ji, k);
        }
    }

private:
    std::size_t add_body(const std::string& name, const dMass& m, Axis centre, Role role,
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

    void attach(std::size_t body, dGeomID geom) {
        dGeomSetBody(geom, robot_.bodies[body].id);
        robot_.bodies[body].geoms.push_back(geom);
    }

    void connect(dJointID j, std::size_t parent, std::size_t child) {
        dJointAttach(j, robot_.bodies[parent].id, robot_.bodies[child].id);
        auto& fb = robot_.feedback.emplace_back(std::make_unique<dJointFeedback>());
        dJointSetFeedback(j, fb.get());
    }

    std::size_t add_joint(const std::string& name, JointType type, dJointID id, dJointID motor,
                          std::size_t parent, std::size_t child) {
        Joint& j = robot_.joints.emplace_back();
        j.name = name;
        j.type = type;
        j.id = id;
        j.motor = motor;
        j.body1 = parent;
        j.body2 = child;
        return robot_.joints.size() - 1;
    }

    void add_dof(const std::string& prefix, DofSpec spec, std::size_t joint, int axis) {
        Dof& d = robot_.dofs.emplace_back();
        d.name = prefix + spec.name;
        d.joint = joint;
        d.axis = axis;
        d.lower = spec.lower * degree;
        d.upper = spec.upper * degree;
        robot_.motors.emplace_back(); // free, with the reference at the start angle 0
    }

    World& world_;
    Robot& robot_;
    double foot_inertia_scale_;
};

} // namespace

Robot build_humanoid26(World& world, const Humanoid26Config& config) {
    const double h = config.height;
    const double m = config.mass;
    Robot robot;
    robot.model = "humanoid26";
    Builder b(world, robot, config.foot_inertia_scale);

    // Feet: the foot box (heel to the toe joint) carries the ankle above its centre, so
    // that the foot centres (x_L, x_R of Eq. 5) start at x = 0 under the centre of mass.
    const double foot_l = (1.0 - toe_length_share) * foot_length * h;
    const double toe_l = toe_length_share * foot_length * h;
    const double foot_h = ankle_height * h;
    const double toe_h = toe_height_share * foot_h;
    const double foot_w = foot_width * h;
    const double hip_y = 0.5 * hip_width * h - thigh_radius * h;
    const double torso_w = shoulder_width * h - 4.0 * upper_arm_radius * h;
    const double shoulder_y = 0.5 * torso_w + upper_arm_radius * h;
    const double elbow_z = (shoulder_height - upper_arm_length) * h;

    const std::size_t pelvis =
        b.box("pelvis", pelvis_mass * m,
              {pelvis_depth * h, hip_width * h, (waist_height - pelvis_bottom) * h},
              {0.0, 0.0, 0.5 * (pelvis_bottom + waist_height) * h}, Role::pelvis);
    const std::size_t torso =
        b.box("torso", thorax_abdomen_mass * m,
              {torso_depth * h, torso_w, (shoulder_height - waist_height) * h},
              {0.0, 0.0, 0.5 * (waist_height + shoulder_height) * h}, Role::torso);
    const std::size_t head =
        b.capsule("head", head_neck_mass * m, head_radius * h, (1.0 - shoulder_height) * h,
                  {0.0, 0.0, 0.5 * (1.0 + shoulder_height) * h}, Role::head);

    struct Leg {
        std::size_t thigh, shank, foot, toe;
    };
    auto build_leg = [&](const std::string& side, double y, Role foot_role) {
        Leg leg;
        leg.thigh = b.capsule(side + "_thigh", thigh_mass * m, thigh_radius * h,
                              (hip_height - knee_height) * h,
                              {0.0, y, 0.5 * (hip_height + knee_height) * h});
        leg.shank = b.capsule(side + "_shank", shank_mass * m, shank_radius * h,
                              (knee_height - ankle_height) * h,
                              {0.0, y, 0.5 * (knee_height + ankle_height) * h});
        leg.foot = b.box(side + "_foot", (1.0 - toe_mass_share) * whole_foot_mass * m,
                         {foot_l, foot_w, foot_h}, {0.0, y, 0.5 * foot_h}, foot_role, true);
        leg.toe = b.box(side + "_toe", toe_mass_share * whole_foot_mass * m, {toe_l, foot_w, toe_h},
                        {0.5 * (foot_l + toe_l), y, 0.5 * toe_h}, Role::other, true);
        return leg;
    };
    struct Arm {
        std::size_t upper, fore;
    };
    auto build_arm = [&](const std::string& side, double y) {
        Arm arm;
        arm.upper = b.capsule(side + "_upper_arm", upper_arm_mass * m, upper_arm_radius * h,
                              upper_arm_length * h,
                              {0.0, y, shoulder_height * h - 0.5 * upper_arm_length * h});
        arm.fore =
            b.capsule(side + "_forearm", forearm_hand_mass * m, forearm_radius * h,
                      forearm_hand_length * h, {0.0, y, elbow_z - 0.5 * forearm_hand_length * h});
        return arm;
    };

    const Leg right_leg = build_leg("right", -hip_y, Role::right_foot);
    const Leg left_leg = build_leg("left", hip_y, Role::left_foot);
    const Arm right_arm = build_arm("right", -shoulder_y);
    const Arm left_arm = build_arm("left", shoulder_y);

    // Joints in register order: right leg, left leg, waist, neck, right arm, left arm.
    // Limits are written for the left side (roll and yaw mirrored on the right) and
    // follow human ranges, except where the Euler singularity (middle angle ±90°) needs
    // a margin: docs/models.md lists them all.
    auto leg_joints = [&](const std::string& side, const Leg& leg, double y, bool right) {
        auto side_spec = [right](DofSpec d) { return right ? mirror(d) : d; };
        const std::string p = side + "_";
        b.ball(p + "hip", pelvis, leg.thigh, {0.0, y, hip_height * h}, y_axis, z_axis, p,
               {"hip_pitch", -120.0, 30.0}, side_spec({"hip_roll", -30.0, 45.0}),
               side_spec({"hip_yaw", -40.0, 45.0}));
        b.hinge(p + "knee", leg.thigh, leg.shank, {0.0, y, knee_height * h}, y_axis, p,
                {"knee_pitch", -5.0, 130.0});
        b.universal(p + "ankle", leg.shank, leg.foot, {0.0, y, ankle_height * h}, y_axis, x_axis, p,
                    {"ankle_pitch", -20.0, 50.0}, side_spec({"ankle_roll", -35.0, 20.0}));
        b.hinge(p + "toe", leg.foot, leg.toe, {0.5 * foot_l, y, 0.5 * toe_h}, y_axis, p,
                {"toe_pitch", -60.0, 40.0});
    };
    auto arm_joints = [&](const std::string& side, const Arm& arm, double y, bool right) {
        auto side_spec = [right](DofSpec d) { return right ? mirror(d) : d; };
        const std::string p = side + "_";
        b.ball(p + "shoulder", torso, arm.upper, {0.0, y, shoulder_height * h}, y_axis, z_axis, p,
               {"shoulder_pitch", -160.0, 60.0}, side_spec({"shoulder_roll", -10.0, 70.0}),
               side_spec({"shoulder_yaw", -70.0, 80.0}));
        b.hinge(p + "elbow", arm.upper, arm.fore, {0.0, y, elbow_z}, y_axis, p,
                {"elbow_pitch", -145.0, 5.0});
    };

    leg_joints("right", right_leg, -hip_y, true);
    leg_joints("left", left_leg, hip_y, false);
    b.universal("waist", pelvis, torso, {0.0, 0.0, waist_height * h}, y_axis, x_axis, "",
                {"waist_pitch", -30.0, 60.0}, {"waist_roll", -30.0, 30.0});
    b.universal("neck", torso, head, {0.0, 0.0, shoulder_height * h}, y_axis, z_axis, "",
                {"neck_pitch", -50.0, 60.0}, {"neck_yaw", -70.0, 70.0});
    arm_joints("right", right_arm, -shoulder_y, true);
    arm_joints("left", left_arm, shoulder_y, false);
    return robot;
}

} // namespace strider::sim
