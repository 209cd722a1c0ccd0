// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The ODE world: spring-to-ERP/CFM conversion, setting checks, lifetime, determinism, contacts.

#include "sim/world.hpp"

#include "sim/errors.hpp"
#include "sim/humanoid26.hpp"
#include "sim/state_hash.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

namespace strider::sim {
namespace {

TEST(ErpCfmFromSpring, MatchesHandComputedValues) {
    // dt·kp = 0.1·100 = 10, dt·kp + kd = 20.
    const ErpCfm a = erp_cfm_from_spring(100.0, 10.0, 0.1);
    EXPECT_DOUBLE_EQ(a.erp, 0.5);
    EXPECT_DOUBLE_EQ(a.cfm, 0.05);
    // The defaults at Table 2's dt: 0.009·5e5 = 4500, + 5e3 = 9500.
    const ErpCfm b = erp_cfm_from_spring(5.0e5, 5.0e3, 0.009);
    EXPECT_DOUBLE_EQ(b.erp, 4500.0 / 9500.0);
    EXPECT_DOUBLE_EQ(b.cfm, 1.0 / 9500.0);
    // No damper: a stiff spring fully corrected each step.
    EXPECT_DOUBLE_EQ(erp_cfm_from_spring(1000.0, 0.0, 0.01).erp, 1.0);
}

TEST(ContactErpCfm, UsesTheSpringWhenGivenAndErpCfmOtherwise) {
    WorldConfig config;
    config.dt = 0.0045;
    const ErpCfm spring = contact_erp_cfm(config);
    EXPECT_DOUBLE_EQ(spring.erp, erp_cfm_from_spring(5.0e5, 5.0e3, 0.0045).erp);
    config.contact.spring_kp.reset();
    config.contact.damper_kd.reset();
    config.contact.erp = 0.3;
    config.contact.cfm = 2e-4;
    const ErpCfm plain = contact_erp_cfm(config);
    EXPECT_EQ(plain.erp, 0.3);
    EXPECT_EQ(plain.cfm, 2e-4);
}

// The message validate() throws for `config`, or "" when it accepts it.
std::string validation_message(const WorldConfig& config) {
    try {
        validate(config);
    } catch (const SettingError& e) {
        return e.what();
    }
    return "";
}

std::string message_after(const std::function<void(WorldConfig&)>& change) {
    WorldConfig config;
    change(config);
    return validation_message(config);
}

TEST(ValidateWorldConfig, AcceptsTheDefaults) {
    EXPECT_EQ(validation_message(WorldConfig{}), "");
}

TEST(ValidateWorldConfig, NamesTheKeyTheValueAndTheRange) {
    EXPECT_EQ(message_after([](WorldConfig& c) { c.dt = -0.01; }),
              "world.dt = -0.01: must be in [1e-06, 0.1] s");
    EXPECT_EQ(message_after([](WorldConfig& c) { c.quick_iterations = 0; }),
              "world.quick_iterations = 0: must be in 1…1000");
    EXPECT_EQ(message_after([](WorldConfig& c) { c.contact.friction = -1.0; }),
              "world.contact.friction = -1: must be finite and ≥ 0");
    EXPECT_EQ(message_after([](WorldConfig& c) { c.contact.max_points = 65; }),
              "world.contact.max_points = 65: must be in 1…64");
}

TEST(ValidateWorldConfig, RejectsEachSettingOutsideItsRange) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::pair<const char*, std::function<void(WorldConfig&)>> cases[] = {
        {"world.dt", [](WorldConfig& c) { c.dt = 0.2; }},
        {"world.dt", [nan](WorldConfig& c) { c.dt = nan; }},
        {"world.quick_iterations", [](WorldConfig& c) { c.quick_iterations = 1001; }},
        {"world.gravity", [nan](WorldConfig& c) { c.gravity = nan; }},
        {"world.erp", [](WorldConfig& c) { c.erp = 1.5; }},
        {"world.cfm", [](WorldConfig& c) { c.cfm = -1e-9; }},
        {"world.motor_erp", [](WorldConfig& c) { c.motor_erp = -0.1; }},
        {"world.motor_slack", [](WorldConfig& c) { c.motor_slack = -0.1; }},
        {"world.contact.spring_kp", [](WorldConfig& c) { c.contact.spring_kp = 0.0; }},
        {"world.contact.damper_kd", [](WorldConfig& c) { c.contact.damper_kd = -1.0; }},
        {"world.contact.erp", [](WorldConfig& c) { c.contact.erp = 2.0; }},
        {"world.contact.cfm", [](WorldConfig& c) { c.contact.cfm = -1.0; }},
        {"world.contact.max_points", [](WorldConfig& c) { c.contact.max_points = 0; }},
        {"world.contact.surface_layer", [](WorldConfig& c) { c.contact.surface_layer = -1e-3; }},
    };
    for (const auto& [key, change] : cases) {
        const std::string message = message_after(change);
        EXPECT_EQ(message.rfind(std::string(key) + " = ", 0), 0u) << key << ": " << message;
    }
}

TEST(ValidateWorldConfig, RejectsASpringWithoutItsDamper) {
    const std::string message = message_after([](WorldConfig& c) { c.contact.damper_kd.reset(); });
    EXPECT_NE(message.find("world.contact.spring_kp"), std::string::npos) << message;
    EXPECT_NE(message.find("world.contact.damper_kd"), std::string::npos) << message;
}

TEST(ValidateWorldConfig, RejectsASpringWhoseContactIsNotFinite) {
    // dt·kp underflows to 0 and there is no damper: ERP = 0/0, CFM = 1/0.
    const std::string message = message_after([](WorldConfig& c) {
        c.dt = 2e-5;
        c.contact.spring_kp = 5e-324;
        c.contact.damper_kd = 0.0;
    });
    EXPECT_NE(message.find("world.contact.spring_kp = "), std::string::npos) << message;
    EXPECT_NE(message.find("are not finite"), std::string::npos) << message;
    // A soft spring with a damper is a valid (if odd) contact.
    EXPECT_EQ(message_after([](WorldConfig& c) {
                  c.contact.spring_kp = 5e-324;
                  c.contact.damper_kd = 1.0;
              }),
              "");
}

TEST(World, RefusesAnInvalidConfig) {
    WorldConfig config;
    config.dt = 0.0;
    EXPECT_THROW(World{config}, SettingError);
}

TEST(World, CountsStepsAndTime) {
    World world(WorldConfig{});
    EXPECT_EQ(world.steps(), 0);
    world.step();
    world.step();
    EXPECT_EQ(world.steps(), 2);
    EXPECT_DOUBLE_EQ(world.time(), 2 * 0.009);
}

TEST(World, BuildsAndDestroysWithARobotAThousandTimes) {
    for (int i = 0; i < 1000; ++i) {
        World world(WorldConfig{});
        Robot robot = build_humanoid26(world);
        robot.step(world);
        ASSERT_EQ(robot.bodies.size(), 15u);
    }
}

std::uint64_t hash_after_standing(const WorldConfig& config, int steps) {
    World world(config);
    Robot robot = build_humanoid26(world);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        robot.set_motor(d, 0.0, 10.0);
    }
    for (int i = 0; i < steps; ++i) {
        robot.step(world);
    }
    return state_hash(robot);
}

TEST(World, TwoWorldsWithTheSameConfigEndBitIdentical) {
    const WorldConfig config;
    const std::uint64_t first = hash_after_standing(config, 500);
    const std::uint64_t second = hash_after_standing(config, 500);
    EXPECT_EQ(first, second);
    // The hash does see the state: one step more changes it.
    EXPECT_NE(first, hash_after_standing(config, 501));
}

TEST(World, TwoWorldsWithDWorldStepEndBitIdentical) {
    WorldConfig config;
    config.stepper = Stepper::world;
    EXPECT_EQ(hash_after_standing(config, 200), hash_after_standing(config, 200));
}

TEST(World, ReportsOnlyFootAndToeGeomsInContactWhileStanding) {
    World world(WorldConfig{});
    Robot robot = build_humanoid26(world);
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        robot.set_motor(d, 0.0, 10.0);
    }
    std::size_t most = 0;
    for (int i = 0; i < 200; ++i) {
        robot.step(world);
        for (const World::GroundContact& c : world.ground_contacts()) {
            const std::size_t b = robot.body_of(c.geom);
            ASSERT_LT(b, robot.bodies.size());
            EXPECT_TRUE(robot.bodies[b].touches_ground_allowed) << robot.bodies[b].name;
            EXPECT_NEAR(c.position[2], 0.0, 0.005);
        }
        most = std::max(most, world.ground_contacts().size());
    }
    // Both feet and both toes, up to max_points each.
    EXPECT_GE(most, 8u);
    EXPECT_LE(most, 16u);
}

TEST(World, GroundIsNotARobotGeom) {
    World world(WorldConfig{});
    const Robot robot = build_humanoid26(world);
    EXPECT_EQ(robot.body_of(world.ground()), robot.bodies.size());
}

} // namespace
} // namespace strider::sim
