// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// control.symmetry = "mirrored": the sagittal mirror is humanoid26's own (names, limits,
// and the physics of a mirrored motion), and the mirrored controller answers a mirrored
// state with the mirrored signals.

#include "control/episode.hpp"
#include "control/episode_recording.hpp"
#include "control/ode_controller.hpp"
#include "control/sagittal_mirror.hpp"

#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/variation.hpp"
#include "sim/humanoid26.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace strider::control {
namespace {

SensorConfig all_sensors() {
    SensorConfig sensors;
    sensors.touch = true;
    sensors.tilt = true;
    sensors.clock_period_s = 1.0;
    return sensors;
}

EpisodeConfig mirrored_config() {
    EpisodeConfig config;
    config.sensors = all_sensors();
    config.control.symmetry = Symmetry::mirrored;
    return config;
}

TEST(SagittalMirror, PairsEachDofWithItsNamesakeOnTheOtherSide) {
    sim::World world(sim::WorldConfig{});
    const sim::Robot robot = sim::build_humanoid26(world);
    const SagittalMirror mirror(all_sensors());
    ASSERT_EQ(mirror.dofs(), robot.dof_count());
    int pairs = 0;
    for (std::size_t d = 0; d < robot.dof_count(); ++d) {
        const std::string& name = robot.dofs[d].name;
        const sim::Dof& partner = robot.dofs[mirror.dof(d).source];
        std::string expected = name;
        if (name.starts_with("right_")) {
            expected = "left_" + name.substr(6);
            EXPECT_EQ(mirror.side(d), BodySide::right) << name;
            ++pairs;
        } else if (name.starts_with("left_")) {
            expected = "right_" + name.substr(5);
            EXPECT_EQ(mirror.side(d), BodySide::left) << name;
        } else {
            EXPECT_EQ(mirror.side(d), BodySide::centre) << name;
        }
        EXPECT_EQ(partner.name, expected);
        // The model's limits are mirror images: a pitch's range is its partner's, a roll's
        // or a yaw's is its partner's negated (right hip roll −45…30, left −30…45).
        const double sign = mirror.dof(d).sign;
        EXPECT_DOUBLE_EQ(sign > 0 ? partner.lower : -partner.upper, robot.dofs[d].lower) << name;
        EXPECT_DOUBLE_EQ(sign > 0 ? partner.upper : -partner.lower, robot.dofs[d].upper) << name;
    }
    EXPECT_EQ(pairs, 11); // 7 per leg, 4 per arm
}

TEST(SagittalMirror, ReflectingTwiceGivesBackTheState) {
    const SagittalMirror mirror(all_sensors());
    EXPECT_EQ(mirror.sensor_channels(), sim::acceleration_channels + sim::touch_channels +
                                            sim::tilt_channels + sim::clock_channels);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> angles(26), sensors(mirror.sensor_channels());
    std::ranges::generate(angles, [&] { return u(rng); });
    std::ranges::generate(sensors, [&] { return u(rng); });
    std::vector<double> once(angles.size()), twice(angles.size());
    mirror.angles(angles, once);
    mirror.angles(once, twice);
    EXPECT_EQ(twice, angles);
    EXPECT_NE(once, angles);
    std::vector<double> s_once(sensors.size()), s_twice(sensors.size());
    mirror.sensors(sensors, s_once);
    mirror.sensors(s_once, s_twice);
    EXPECT_EQ(s_twice, sensors);
    // The clock turns by half a period: sin φ and cos φ change sign.
    const std::size_t clock = sensors.size() - 2;
    EXPECT_EQ(s_once[clock], -sensors[clock]);
    EXPECT_EQ(s_once[clock + 1], -sensors[clock + 1]);
}

// The same motion on the other side: one episode drives a few DOFs of the right side,
// the waist's roll and the neck's yaw, the other their mirror images. Every sensor of
// the second is the first's mirror image, as far as the solver is even-handed
// (dWorldStep; QuickStep's sweep over the constraints in order favours one side).
TEST(SagittalMirror, AMirroredMotionGivesTheMirroredSensorsAndAngles) {
    const SagittalMirror mirror(all_sensors());
    std::vector<std::int8_t> push(26, 0);
    push[1] = 1;   // right hip roll
    push[3] = 1;   // right knee
    push[15] = 1;  // waist roll
    push[17] = -1; // neck yaw
    push[19] = 1;  // right shoulder roll
    std::vector<std::int8_t> pushed_back(26);
    mirror.signals(push, pushed_back);

    const auto run = [&](const std::vector<std::int8_t>& signals, std::vector<double>& sensors,
                         std::vector<double>& angles) {
        sim::WorldConfig exact;
        exact.stepper = sim::Stepper::world;
        sim::World world(exact);
        sim::Robot robot = sim::build_humanoid26(world);
        const sim::SensorSettings settings{10, true, true, true, 1.0};
        sim::Sensors senses(robot, settings, world.config().dt);
        drive_motors(robot, signals, ControlConfig{});
        for (int step = 0; step < 10; ++step) { // 0.09 s: before the contacts part
            robot.step(world);
            senses.step(robot, world);
        }
        const std::span<const double> s = senses.filtered();
        sensors.assign(s.begin(), s.end());
        const std::span<const double> a = robot.angles();
        angles.assign(a.begin(), a.end());
    };
    std::vector<double> sensors, angles, sensors_m, angles_m;
    run(push, sensors, angles);
    run(pushed_back, sensors_m, angles_m);
    std::vector<double> reflected(sensors.size()), reflected_angles(angles.size());
    mirror.sensors(sensors, reflected);
    mirror.angles(angles, reflected_angles);
    // Every acceleration and tilt (the touch sensors are left out: a box's corner
    // contacts are found in an order of their own, and the clock is not moved by the
    // motion). A wrong sign would miss by twice the value: the head turns at 7 and
    // 11 rad/s² about x and z, the torso tilts 0.01 rad sideways.
    std::vector<std::size_t> channels(sim::acceleration_channels);
    std::iota(channels.begin(), channels.end(), 0);
    for (std::size_t c = 0; c < sim::tilt_channels; ++c) {
        channels.push_back(sim::acceleration_channels + sim::touch_channels + c);
    }
    double largest = 0.0;
    for (const std::size_t c : channels) {
        largest = std::max(largest, std::abs(sensors[c]));
        EXPECT_NEAR(sensors_m[c], reflected[c], 0.02 * std::abs(reflected[c]) + 0.008)
            << "channel " << c;
    }
    EXPECT_GT(largest, 5.0); // the motion is felt
    for (std::size_t d = 0; d < angles.size(); ++d) {
        EXPECT_NEAR(angles_m[d], reflected_angles[d], 1e-3) << "DOF " << d;
    }
}

TEST(MirroredController, AnswersTheMirroredStateWithTheMirroredSignals) {
    const EpisodeConfig config = mirrored_config();
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    const SagittalMirror mirror(config.sensors);
    std::mt19937_64 draw(11);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    int trunk_moves = 0, side_moves = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        lgp::Rng rng(seed);
        const lgp::DecodedProgram program(
            lgp::effective_program(lgp::random_program(layout, 128, rng), layout), layout);
        OdeController controller(program, layout, config, 26);
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<double> angles(26), sensors(mirror.sensor_channels());
            std::ranges::generate(angles, [&] { return u(draw); });
            std::ranges::generate(sensors, [&] { return u(draw); });
            const std::vector<std::int8_t> signals(controller.compute(angles, sensors).begin(),
                                                   controller.compute(angles, sensors).end());
            std::vector<double> angles_m(26), sensors_m(sensors.size());
            mirror.angles(angles, angles_m);
            mirror.sensors(sensors, sensors_m);
            const std::span<const std::int8_t> answer = controller.compute(angles_m, sensors_m);
            std::vector<std::int8_t> expected(26);
            mirror.signals(signals, expected);
            EXPECT_TRUE(std::ranges::equal(answer, expected)) << "seed " << seed;
            for (std::size_t d = 0; d < 26; ++d) {
                (mirror.side(d) == BodySide::centre ? trunk_moves : side_moves) += signals[d] != 0;
            }
        }
    }
    EXPECT_GT(trunk_moves, 0); // the property is not met by signals that are all 0
    EXPECT_GT(side_moves, 0);
}

TEST(MirroredController, TheLeftSideIsTheProgramsOwnAndTheRightItsMirrorImage) {
    // r34 and r35 (the left hip's pitch and roll outputs, DOFs 7 and 8) := r55 + r55 =
    // 0.2 > κ: the left hip drives +1 on the program's own run; on the mirrored run the
    // same program drives its "left" (the right hip) +1, mirrored: a pitch keeps its sign,
    // a roll changes it.
    EpisodeConfig config = mirrored_config();
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    const lgp::Program program = {{55, 55, 1, 34}, {55, 55, 1, 35}};
    const lgp::DecodedProgram decoded(lgp::effective_program(program, layout), layout);
    OdeController controller(decoded, layout, config, 26);
    const std::vector<double> angles(26, 0.0),
        sensors(SagittalMirror(config.sensors).sensor_channels(), 0.0);
    const std::span<const std::int8_t> signals = controller.compute(angles, sensors);
    EXPECT_EQ(signals[7], 1);  // left hip pitch: the program's own output
    EXPECT_EQ(signals[0], 1);  // right hip pitch: the mirrored run's left hip pitch
    EXPECT_EQ(signals[8], 1);  // left hip roll
    EXPECT_EQ(signals[1], -1); // right hip roll: a roll changes sign
    // The program's own right-side outputs (r27–r33) are not used: all 0 here anyway.
    config.control.symmetry = Symmetry::none;
    OdeController plain(decoded, layout, config, 26);
    const std::span<const std::int8_t> paper = plain.compute(angles, sensors);
    EXPECT_EQ(paper[0], 0);
    EXPECT_EQ(paper[1], 0);
    EXPECT_EQ(paper[7], 1);
}

TEST(MirroredController, AnEpisodeReplaysAlikeUnderItsOwnSymmetryOnly) {
    // Recorded episodes under the mirrored controller: replaying the program on the
    // recorded inputs gives the recorded signals (so prefix reuse holds), and the
    // controller of the paper would have set other ones for most programs.
    EpisodeConfig config = mirrored_config();
    config.termination.duration_s = 3.0;
    EpisodeConfig plain = config;
    plain.control.symmetry = Symmetry::none;
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    int differ = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        lgp::Rng rng(seed);
        const lgp::DecodedProgram program(
            lgp::effective_program(lgp::random_program(layout, 128, rng), layout), layout);
        EpisodeRecording recording;
        EpisodeOptions options;
        options.recording = &recording;
        const EpisodeResult result = evaluate(program, config, options);
        ASSERT_GT(recording.updates(), 0u);
        EXPECT_TRUE(replays_alike(program, config, recording)) << seed;
        differ += !replays_alike(program, plain, recording);
        EXPECT_EQ(evaluate(program, config).state_hash, result.state_hash) << seed;
    }
    EXPECT_GE(differ, 5);
}

} // namespace
} // namespace strider::control
