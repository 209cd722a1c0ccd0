// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// model.start_knee_deg: the bent-knee start pose of both models, its angles as the
// joints read them, the feet where they were built, and the ranges it must keep to.

#include "sim/biped14.hpp"
#include "sim/errors.hpp"
#include "sim/humanoid26.hpp"

#include "robot_helpers.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace strider::sim {
namespace {

using namespace test; // robot_helpers.hpp

constexpr double deg = std::numbers::pi / 180.0;

using Build = std::function<Robot(World&, const HumanBodyConfig&)>;

struct Model {
    const char* name;
    Build build;
};

class StartPose : public ::testing::TestWithParam<Model> {};

std::size_t joint_index(const Robot& robot, const std::string& name) {
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        if (robot.joints[j].name == name) {
            return j;
        }
    }
    ADD_FAILURE() << "no joint " << name;
    return 0;
}

Vec3 position_of(const Robot& robot, const std::string& body) {
    const dReal* p = dBodyGetPosition(body_named(robot, body).id);
    return {p[0], p[1], p[2]};
}

TEST_P(StartPose, BentKneesReadAsTheirAnglesWithTheFeetWhereTheyWereBuilt) {
    World world(WorldConfig{});
    const Robot upright = GetParam().build(world, {});
    HumanBodyConfig bent_config;
    bent_config.start_knee_deg = 20.0;
    const Robot bent = GetParam().build(world, bent_config);

    const auto angle = [&](const Robot& r, const std::string& dof) {
        return r.angles()[dof_index(r, dof)];
    };
    for (const std::string side : {"right_", "left_"}) {
        EXPECT_NEAR(angle(bent, side + "knee_pitch"), 20.0 * deg, 1e-9) << side;
        EXPECT_NEAR(angle(bent, side + "hip_pitch"), -10.0 * deg, 1e-9) << side;   // flexion
        EXPECT_NEAR(angle(bent, side + "ankle_pitch"), -10.0 * deg, 1e-9) << side; // toes up
        EXPECT_NEAR(angle(bent, side + "hip_roll"), 0.0, 1e-9) << side;
        EXPECT_NEAR(angle(bent, side + "ankle_roll"), 0.0, 1e-9) << side;
        // The feet exactly where the upright robot's are, and flat.
        const Vec3 foot = position_of(bent, side + "foot");
        EXPECT_NEAR((foot - position_of(upright, side + "foot")).norm(), 0.0, 1e-12) << side;
        const dReal* r = dBodyGetRotation(body_named(bent, side + "foot").id);
        EXPECT_NEAR(r[10], 1.0, 1e-12) << side; // the foot's z axis still vertical
        // The knee forward of the hip and the ankle, which stay one above the other.
        const Vec3 hip = bent.anchor(joint_index(bent, side + "hip"));
        const Vec3 knee = bent.anchor(joint_index(bent, side + "knee"));
        const Vec3 ankle = bent.anchor(joint_index(bent, side + "ankle"));
        EXPECT_GT(knee[0], hip[0] + 0.05) << side;
        EXPECT_NEAR(ankle[0], hip[0], 0.005) << side;
    }
    EXPECT_NEAR(lowest_geom_point(bent), lowest_geom_point(upright), 1e-12); // soles at z = 0
    // The pelvis and the upper body upright, lower by the legs' bend.
    const Vec3 pelvis_up = position_of(upright, "pelvis");
    const Vec3 pelvis_bent = position_of(bent, "pelvis");
    const dReal* pr = dBodyGetRotation(bent.body(Role::pelvis).id);
    EXPECT_NEAR(pr[10], 1.0, 1e-12);
    EXPECT_LT(pelvis_bent[2], pelvis_up[2] - 0.01);
    EXPECT_NEAR(pelvis_bent[0], pelvis_up[0], 0.005); // the hips stay over the ankles
    EXPECT_LT(bent.centre_of_mass()[2], upright.centre_of_mass()[2]);
}

// The bodies were moved together with their joints' anchors: every joint's anchor as
// its parent sees it is where its child sees it, so the pose has no constraint error
// for the first step to snap away.
TEST_P(StartPose, TheBentPoseSatisfiesEveryJoint) {
    World world(WorldConfig{});
    HumanBodyConfig config;
    config.start_knee_deg = 30.0;
    const Robot robot = GetParam().build(world, config);
    for (const Joint& j : robot.joints) {
        dVector3 a1;
        dVector3 a2;
        switch (j.type) {
        case JointType::hinge:
            dJointGetHingeAnchor(j.id, a1);
            dJointGetHingeAnchor2(j.id, a2);
            break;
        case JointType::universal:
            dJointGetUniversalAnchor(j.id, a1);
            dJointGetUniversalAnchor2(j.id, a2);
            break;
        case JointType::ball_euler:
            dJointGetBallAnchor(j.id, a1);
            dJointGetBallAnchor2(j.id, a2);
            break;
        }
        EXPECT_NEAR((Vec3(a1[0], a1[1], a1[2]) - Vec3(a2[0], a2[1], a2[2])).norm(), 0.0, 1e-12)
            << j.name;
    }
}

// The narrow ranges of model.joint_range_scale 0.25: the ankle dorsiflexes at most 5°,
// so a bend of 10° fits and one of 12° is refused with the DOF and its range named.
TEST_P(StartPose, ABendPastARangeIsRefused) {
    World world(WorldConfig{});
    HumanBodyConfig config;
    config.joint_range_scale = 0.25;
    config.start_knee_deg = 10.0;
    EXPECT_NO_THROW(GetParam().build(world, config));
    config.start_knee_deg = 12.0;
    try {
        GetParam().build(world, config);
        ADD_FAILURE() << "no SettingError";
    } catch (const SettingError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("model.start_knee_deg"), std::string::npos) << what;
        EXPECT_NE(what.find("right_ankle_pitch"), std::string::npos) << what;
    }
}

INSTANTIATE_TEST_SUITE_P(BothModels, StartPose,
                         ::testing::Values(Model{"biped14",
                                                 [](World& w, const HumanBodyConfig& c) {
                                                     return build_biped14(w, c);
                                                 }},
                                           Model{"humanoid26",
                                                 [](World& w, const HumanBodyConfig& c) {
                                                     return build_humanoid26(w, c);
                                                 }}),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace strider::sim
