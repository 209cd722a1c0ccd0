// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// EvoDyn mode (§3.2): the 84 reals, Eqs. 6 and 7 by hand, the controller's registers,
// and real episodes of biped14: collapse, termination, clamping, determinism.

#include "control/evodyn_controller.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "evodyn_test_config.hpp"

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/biped14.hpp"
#include "sim/errors.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

namespace strider::control {
namespace {

using namespace evodyn_reals;
constexpr double pi = std::numbers::pi;

using test::evodyn_config;

// Every parameter and rate 0: no torque at all.
std::vector<double> zero_reals() {
    return std::vector<double>(count, 0.0);
}

using test::random_program;
using test::random_reals;

TEST(EvoDynReals, AreAThenKThenDeltaThenTheirRatesInJointOrder) {
    EXPECT_EQ(amplitude, 0u);
    EXPECT_EQ(frequency, 14u);
    EXPECT_EQ(phase, 28u);
    EXPECT_EQ(amplitude_rate, 42u);
    EXPECT_EQ(frequency_rate, 56u);
    EXPECT_EQ(phase_rate, 70u);
    EXPECT_EQ(count, 84u);
    EXPECT_EQ(evodyn_real_name(0), "A_1");
    EXPECT_EQ(evodyn_real_name(13), "A_14");
    EXPECT_EQ(evodyn_real_name(14), "k_1");
    EXPECT_EQ(evodyn_real_name(30), "δ_3");
    EXPECT_EQ(evodyn_real_name(42), "c(A_1)");
    EXPECT_EQ(evodyn_real_name(56), "c(k_1)");
    EXPECT_EQ(evodyn_real_name(83), "c(δ_14)");
    EXPECT_THROW(evodyn_real_name(84), std::out_of_range);
}

TEST(EvoDynReals, RangesFollowTheTorqueLimit) {
    const auto ranges = evodyn_real_ranges(70.0, 0.5, 4.0);
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        EXPECT_EQ(ranges[amplitude + i], (RealRange{-35.0, 35.0})) << i;
        EXPECT_EQ(ranges[frequency + i], (RealRange{0.0, 4.0 * pi})) << i; // 0–2 Hz
        EXPECT_EQ(ranges[phase + i], (RealRange{-pi, pi})) << i;
        // At its fastest a parameter crosses its whole range in 4 s.
        EXPECT_EQ(ranges[amplitude_rate + i], (RealRange{0.0, 70.0 / 4.0})) << i;
        EXPECT_EQ(ranges[frequency_rate + i], (RealRange{0.0, pi})) << i;
        EXPECT_EQ(ranges[phase_rate + i], (RealRange{0.0, pi / 2.0})) << i;
    }
    EXPECT_EQ(evodyn_real_ranges(10.0, 0.5, 4.0)[0], (RealRange{-5.0, 5.0}));
}

TEST(EvoDynReals, AmplitudesAndTheirRatesFollowTheirShareOfTheTorqueLimit) {
    // evodyn.amplitude_share = 1: A_i within ±τ_max, so that A alone can pass a friction
    // of τ_max/2; its rate still crosses the (now doubled) range in 4 s.
    const auto wide = evodyn_real_ranges(70.0, 1.0, 4.0);
    const auto usual = evodyn_real_ranges(70.0, 0.5, 4.0);
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        EXPECT_EQ(wide[amplitude + i], (RealRange{-70.0, 70.0})) << i;
        EXPECT_EQ(wide[amplitude_rate + i], (RealRange{0.0, 140.0 / 4.0})) << i;
        EXPECT_EQ(wide[frequency + i], usual[frequency + i]) << i;
        EXPECT_EQ(wide[phase + i], usual[phase + i]) << i;
        EXPECT_EQ(wide[frequency_rate + i], usual[frequency_rate + i]) << i;
        EXPECT_EQ(wide[phase_rate + i], usual[phase_rate + i]) << i;
    }
}

TEST(EvoDynReals, RatesFollowTheCrossingTimeAndTheParametersDoNot) {
    // evodyn.rate_crossing_s = 40: at its fastest a parameter crosses its range in 40 s.
    const auto slow = evodyn_real_ranges(70.0, 0.5, 40.0);
    const auto usual = evodyn_real_ranges(70.0, 0.5, 4.0);
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        EXPECT_EQ(slow[amplitude + i], usual[amplitude + i]) << i;
        EXPECT_EQ(slow[frequency + i], usual[frequency + i]) << i;
        EXPECT_EQ(slow[phase + i], usual[phase + i]) << i;
        EXPECT_EQ(slow[amplitude_rate + i], (RealRange{0.0, 70.0 / 40.0})) << i;
        EXPECT_EQ(slow[frequency_rate + i], (RealRange{0.0, 4.0 * pi / 40.0})) << i;
        EXPECT_EQ(slow[phase_rate + i], (RealRange{0.0, 2.0 * pi / 40.0})) << i;
    }
}

TEST(EvoDynReals, RandomOnesLieInTheirRangesAndFollowTheSeed) {
    lgp::Rng rng(9);
    const std::vector<double> reals = random_evodyn_reals(rng, 70.0, 0.5, 4.0);
    ASSERT_EQ(reals.size(), count);
    const auto ranges = evodyn_real_ranges(70.0, 0.5, 4.0);
    for (std::size_t j = 0; j < count; ++j) {
        EXPECT_GE(reals[j], ranges[j].lower) << evodyn_real_name(j);
        EXPECT_LT(reals[j], ranges[j].upper) << evodyn_real_name(j);
    }
    lgp::Rng same(9);
    EXPECT_EQ(random_evodyn_reals(same, 70.0, 0.5, 4.0), reals);
    EXPECT_EQ(rng, same); // one draw per real
    lgp::Rng counted(9);
    for (std::size_t j = 0; j < count; ++j) {
        counted.uniform01();
    }
    EXPECT_EQ(counted, rng);
}

std::string invalid_argument_of(const std::vector<double>& reals) {
    try {
        check_evodyn_reals(reals);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(EvoDynReals, MustBe84FiniteNumbers) {
    EXPECT_EQ(invalid_argument_of(zero_reals()), "");
    EXPECT_EQ(invalid_argument_of(std::vector<double>(42, 0.0)),
              "EvoDyn mode needs 84 reals (A_i, k_i, δ_i and their rate constants c, "
              "i = 1 … 14), got 42");
    std::vector<double> reals = zero_reals();
    reals[3] = std::nan("");
    EXPECT_EQ(invalid_argument_of(reals), "real 3 (A_4) is nan: must be finite");
    reals[3] = 0.0;
    reals[71] = -HUGE_VAL;
    EXPECT_EQ(invalid_argument_of(reals), "real 71 (c(δ_2)) is -inf: must be finite");
}

TEST(EvoDynEquations, Equation6IsTheSinusoidalTorque) {
    EXPECT_DOUBLE_EQ(sinusoid_torque(10.0, 2.0, 0.5, 0.3), 10.0 * std::sin(2.0 * 0.3 + 0.5));
    EXPECT_EQ(sinusoid_torque(5.0, 0.0, pi / 2, 123.0), 5.0); // k = 0: a constant A sin δ
    EXPECT_EQ(sinusoid_torque(0.0, 3.0, 1.0, 7.0), 0.0);
}

TEST(EvoDynEquations, Equation7IsOneEulerStepOfCTanhR) {
    // dz/dt = c tanh r over K·dt = 25 × 0.002 s = 0.05 s.
    EXPECT_DOUBLE_EQ(parameter_step(1.0, 2.0, 0.5, 0.05), 1.0 + 0.05 * 2.0 * std::tanh(0.5));
    // tanh bounds the rate to [−c, c] however large the register.
    EXPECT_DOUBLE_EQ(parameter_step(1.0, 2.0, 1e8, 0.05), 1.0 + 0.05 * 2.0);
    EXPECT_DOUBLE_EQ(parameter_step(1.0, 2.0, -HUGE_VAL, 0.05), 1.0 - 0.05 * 2.0);
    EXPECT_EQ(parameter_step(1.0, 2.0, 0.0, 0.05), 1.0);
    EXPECT_EQ(parameter_step(1.0, 2.0, std::nan(""), 0.05), 1.0); // NaN: no change
}

// Known outputs: r15 = 0.1 + 0.01 (A_1's rate), r16 = r1 + 0.1 (A_2's: the right hip
// pitch's angle), r29 = 0.001 − 0.1 (k_1's), r43 = 0.1 · 0.1 (δ_1's), r44 = r63 + 0.1
// (δ_2's: the left heel-outer touch reading).
const lgp::Program known_outputs = {
    {60, 61, 1, 15}, {1, 60, 1, 16}, {62, 60, 2, 29}, {60, 60, 3, 43}, {63, 60, 1, 44}};

TEST(EvoDynController, UpdateMatchesEquations6And7ByHand) {
    sim::WorldConfig wc;
    wc.dt = 0.002;
    sim::World world(wc);
    sim::Robot robot = sim::build_biped14(world);
    for (int i = 0; i < 30; ++i) { // the knees start to buckle: some angles are not 0
        robot.step(world);
    }
    ASSERT_NE(robot.angle(0), 0.0);

    std::vector<double> reals(count);
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        reals[amplitude + i] = 1.0 + static_cast<double>(i);
        reals[frequency + i] = 2.0 + 0.1 * static_cast<double>(i);
        reals[phase + i] = 0.3;
        reals[amplitude_rate + i] = 2.0;
        reals[frequency_rate + i] = 0.5;
        reals[phase_rate + i] = 0.25;
    }
    const lgp::DecodedProgram program(known_outputs, lgp::evodyn_layout());
    const double h = 25 * 0.002;
    EvoDynController controller(program, lgp::evodyn_layout(), reals, h, 70.0);
    const std::vector<double> touch = {0.4, 0.0, 1.0, 1.0, 0.04, 0.0, 0.0, 1.0};
    const double t = 0.5;
    controller.update(robot, touch, t);

    // Registers: angles in r1–r14, touch in r63–r70, the constants in r60–r62.
    const std::span<const double> r = controller.registers();
    for (std::size_t d = 0; d < evodyn_joints; ++d) {
        EXPECT_EQ(r[d], robot.angle(d)) << "r" << d + 1;
    }
    for (std::size_t k = 0; k < touch.size(); ++k) {
        EXPECT_EQ(r[62 + k], touch[k]) << "r" << 63 + k;
    }
    EXPECT_EQ(r[59], 0.1);
    EXPECT_EQ(r[60], 0.01);
    EXPECT_EQ(r[61], 0.001);
    EXPECT_EQ(r[15], robot.angle(0) + 0.1);

    // Eq. 6 with the initial values at t, held.
    for (std::size_t i = 0; i < evodyn_joints; ++i) {
        EXPECT_EQ(robot.torques[i],
                  reals[amplitude + i] * std::sin(reals[frequency + i] * t + reals[phase + i]))
            << "r" << i + 1;
    }
    // Eq. 7 over K·dt with the rates of r15, r16, r29, r43, r44; every other register 0.
    std::vector<double> expected(reals.begin(), reals.begin() + parameters);
    expected[amplitude + 0] += h * (2.0 * std::tanh(0.1 + 0.01));
    expected[amplitude + 1] += h * (2.0 * std::tanh(robot.angle(0) + 0.1));
    expected[frequency + 0] += h * (0.5 * std::tanh(0.001 - 0.1));
    expected[phase + 0] += h * (0.25 * std::tanh(0.1 * 0.1));
    expected[phase + 1] += h * (0.25 * std::tanh(0.4 + 0.1));
    ASSERT_EQ(controller.parameters().size(), parameters);
    for (std::size_t p = 0; p < parameters; ++p) {
        EXPECT_EQ(controller.parameters()[p], expected[p]) << evodyn_real_name(p);
    }

    // The next update's torques come from the moved parameters, at its own time.
    controller.update(robot, touch, t + h);
    EXPECT_EQ(robot.torques[0],
              expected[amplitude] * std::sin(expected[frequency] * (t + h) + expected[phase]));
    EXPECT_EQ(robot.torques[1],
              expected[amplitude + 1] *
                  std::sin(expected[frequency + 1] * (t + h) + expected[phase + 1]));
}

TEST(EvoDynController, TorquesAreClampedToTheLimit) {
    sim::World world(sim::WorldConfig{});
    sim::Robot robot = sim::build_biped14(world);
    std::vector<double> reals = zero_reals();
    reals[amplitude + 0] = 500.0; // sin(π/2) = 1: 500 N·m asked
    reals[phase + 0] = pi / 2;
    reals[amplitude + 1] = -500.0;
    reals[phase + 1] = pi / 2;
    reals[amplitude + 2] = 30.0;
    reals[phase + 2] = pi / 2;
    const lgp::DecodedProgram program({}, lgp::evodyn_layout());
    EvoDynController controller(program, lgp::evodyn_layout(), reals, 0.05, 70.0);
    controller.update(robot, std::vector<double>(8, 0.0), 0.0);
    EXPECT_EQ(robot.torques[0], 70.0);
    EXPECT_EQ(robot.torques[1], -70.0);
    EXPECT_EQ(robot.torques[2], 30.0);
    EXPECT_EQ(robot.torques[3], 0.0);
}

TEST(EvoDynEpisode, WithoutTorquesTheBipedCollapsesAndTheFallIsDetected) {
    const EpisodeResult r = evaluate_evodyn(lgp::Program{}, zero_reals(), evodyn_config());
    EXPECT_EQ(r.termination, sim::Termination::fall);
    EXPECT_TRUE(r.fell);
    EXPECT_FALSE(r.blew_up);
    // docs/models.md: the knees buckle; the centre of mass is below 0.5 m after 0.91 s.
    EXPECT_EQ(r.steps, 455);
    EXPECT_DOUBLE_EQ(r.duration_s, 0.91);
    EXPECT_EQ(r.energy_j, 0.0); // no torque, no work
    EXPECT_TRUE(std::isfinite(r.fitness));
    EXPECT_LT(std::fabs(r.distance_m), 0.1);
}

TEST(EvoDynEpisode, TheTimeLimitEndsAnEpisodeThatDoesNotFall) {
    EpisodeConfig config = evodyn_config();
    config.termination.duration_s = 0.2;
    const EpisodeResult r = evaluate_evodyn(lgp::Program{}, zero_reals(), config);
    EXPECT_EQ(r.termination, sim::Termination::time_limit);
    EXPECT_EQ(r.steps, 100);
    EpisodeOptions longer;
    longer.seconds = 0.3; // a replay's --seconds
    EXPECT_EQ(evaluate_evodyn(lgp::Program{}, zero_reals(), config, longer).steps, 150);
}

// An episode of zero torques with `push` called before every step.
EpisodeResult pushed(const EpisodeConfig& config,
                     std::function<void(std::int64_t, sim::Robot&)> push) {
    EpisodeOptions options;
    options.before_step = std::move(push);
    return evaluate_evodyn(lgp::Program{}, zero_reals(), config, options);
}

const sim::Body& body_named(const sim::Robot& robot, const std::string& name) {
    for (const sim::Body& b : robot.bodies) {
        if (b.name == name) {
            return b;
        }
    }
    throw std::out_of_range(name);
}

TEST(EvoDynEpisode, EveryTerminationRuleEndsItsEpisodeWithItsCode) {
    EpisodeConfig config = evodyn_config();
    // Upper body below the waist: at step 20 the whole robot is turned upside down about
    // its centre of mass (a rigid turn: the joints stay as they were, the centre of mass
    // stays at its height).
    const EpisodeResult below = pushed(config, [](std::int64_t step, sim::Robot& robot) {
        if (step != 20) {
            return;
        }
        const auto c = robot.centre_of_mass();
        dMatrix3 turn;
        dRFromAxisAndAngle(turn, 1.0, 0.0, 0.0, pi);
        for (const sim::Body& b : robot.bodies) {
            const dReal* p = dBodyGetPosition(b.id);
            const dVector3 from_centre = {p[0] - c[0], p[1] - c[1], p[2] - c[2], 0.0};
            dVector3 turned;
            dMultiply0_331(turned, turn, from_centre);
            dBodySetPosition(b.id, c[0] + turned[0], c[1] + turned[1], c[2] + turned[2]);
            dMatrix3 rotation;
            dMultiply0_333(rotation, turn, dBodyGetRotation(b.id));
            dBodySetRotation(b.id, rotation);
        }
        robot.state_changed();
    });
    EXPECT_EQ(below.termination, sim::Termination::upper_body_below_waist);
    EXPECT_EQ(below.steps, 21);
    EXPECT_FALSE(below.fell);

    // Sideways: a push along +y on the pelvis.
    config.evodyn.limits.max_lateral_deviation = 0.01;
    const EpisodeResult sideways = pushed(config, [](std::int64_t, sim::Robot& robot) {
        dBodyAddForce(robot.body(sim::Role::pelvis).id, 0.0, 300.0, 0.0);
    });
    EXPECT_EQ(sideways.termination, sim::Termination::lateral_deviation);
    EXPECT_LT(sideways.steps, 455);

    // A long first step: the left foot dragged forward while both feet stay down.
    config.evodyn.limits.max_lateral_deviation.reset();
    config.evodyn.limits.max_first_step = 0.02;
    const EpisodeResult lunge = pushed(config, [](std::int64_t, sim::Robot& robot) {
        dBodyAddForce(body_named(robot, "left_foot").id, 200.0, 0.0, 0.0);
    });
    EXPECT_EQ(lunge.termination, sim::Termination::long_first_step);
    EXPECT_LT(lunge.steps, 455);
}

// fitness.fall_forfeit: a fall keeps only (1 − s) of a positive F; the episode itself,
// a negative F and an episode that reaches its end are as without it.
TEST(EvoDynEpisode, AFallForfeitsItsShareOfAPositiveFitness) {
    EpisodeConfig config = evodyn_config();
    // The left foot dragged forward (or back) for the first 0.2 s of a torque-free
    // collapse: the feet's x, and so F, end up ahead (or behind), and the robot falls.
    const auto drag = [](double fx) {
        return [fx](std::int64_t step, sim::Robot& robot) {
            if (step < 100) {
                dBodyAddForce(body_named(robot, "left_foot").id, fx, 0.0, 0.0);
            }
        };
    };
    const EpisodeResult ahead = pushed(config, drag(200.0));
    const EpisodeResult behind = pushed(config, drag(-200.0));
    ASSERT_EQ(ahead.termination, sim::Termination::fall);
    ASSERT_EQ(behind.termination, sim::Termination::fall);
    ASSERT_GT(ahead.fitness, 0.0);
    ASSERT_LT(behind.fitness, 0.0);

    config.gated_speed.fall_forfeit = 0.25;
    const EpisodeResult quarter = pushed(config, drag(200.0));
    EXPECT_EQ(quarter.state_hash, ahead.state_hash);
    EXPECT_EQ(quarter.steps, ahead.steps);
    EXPECT_DOUBLE_EQ(quarter.fitness, 0.75 * ahead.fitness);

    config.gated_speed.fall_forfeit = 1.0;
    EXPECT_EQ(pushed(config, drag(200.0)).fitness, 0.0);
    EXPECT_EQ(pushed(config, drag(-200.0)).fitness, behind.fitness);

    // Stopped by T before the fall: nothing is forfeited.
    config.termination.duration_s = 0.3;
    const EpisodeResult in_time = pushed(config, drag(200.0));
    config.gated_speed.fall_forfeit = 0.0;
    const EpisodeResult in_time_kept = pushed(config, drag(200.0));
    ASSERT_EQ(in_time.termination, sim::Termination::time_limit);
    ASSERT_GT(in_time_kept.fitness, 0.0);
    EXPECT_EQ(in_time.fitness, in_time_kept.fitness);

    // What counts as a fall: §3.2.3's criteria 2 and 3 (and ODE mode's fall), nothing else.
    for (int code = 0; code < sim::termination_count; ++code) {
        const auto t = static_cast<sim::Termination>(code);
        EXPECT_EQ(sim::is_fall(t),
                  t == sim::Termination::fall || t == sim::Termination::upper_body_below_waist)
            << sim::termination_name(t);
    }
}

// fitness.fall_watch_s: an episode that reaches T runs g seconds more, unscored; a fall
// in them forfeits as one before T does, and the result is otherwise the episode's at T.
TEST(EvoDynEpisode, AFallJustAfterTForfeitsAsAFallBeforeIt) {
    EpisodeConfig config = evodyn_config();
    // AFallForfeitsItsShareOfAPositiveFitness's dragged collapse, stopped by T at 0.3 s.
    const auto drag = [](std::int64_t step, sim::Robot& robot) {
        if (step < 100) {
            dBodyAddForce(body_named(robot, "left_foot").id, 200.0, 0.0, 0.0);
        }
    };
    const auto run = [&](const EpisodeConfig& c, std::optional<double>* fell_after_t) {
        EpisodeOptions options;
        options.before_step = drag;
        options.fell_after_t_s = fell_after_t;
        return evaluate_evodyn(lgp::Program{}, zero_reals(), c, options);
    };
    const EpisodeResult whole = run(config, nullptr); // the fall, T = 20 s
    ASSERT_EQ(whole.termination, sim::Termination::fall);
    config.termination.duration_s = 0.3;
    const EpisodeResult at_t = run(config, nullptr);
    ASSERT_EQ(at_t.termination, sim::Termination::time_limit);
    ASSERT_GT(at_t.fitness, 0.0);
    ASSERT_GT(whole.duration_s, 0.5); // the fall comes within 0.3 s + g, not before T

    config.gated_speed.fall_forfeit = 0.25;
    config.gated_speed.fall_watch_s = 2.0;
    std::optional<double> fell_after_t = -1.0; // the episode must reset it
    const EpisodeResult watched = run(config, &fell_after_t);
    EXPECT_EQ(watched.termination, sim::Termination::time_limit);
    EXPECT_EQ(watched.steps, at_t.steps);
    EXPECT_EQ(watched.state_hash, at_t.state_hash); // the state at T, not after the watch
    EXPECT_EQ(watched.distance_m, at_t.distance_m);
    EXPECT_DOUBLE_EQ(watched.fitness, 0.75 * at_t.fitness);
    // The watch goes on with the same physics: the fall is the uninterrupted episode's.
    ASSERT_TRUE(fell_after_t.has_value());
    EXPECT_NEAR(*fell_after_t, whole.duration_s, 1e-9);

    // A watch that ends before the fall: nothing seen, nothing forfeited.
    config.gated_speed.fall_watch_s = whole.duration_s - 0.3 - 0.01;
    const EpisodeResult short_watch = run(config, &fell_after_t);
    EXPECT_FALSE(fell_after_t.has_value());
    EXPECT_EQ(short_watch.fitness, at_t.fitness);

    // An episode that falls before T is not watched: its fall forfeits as before.
    config.termination.duration_s = 20.0;
    config.gated_speed.fall_watch_s = 2.0;
    const EpisodeResult fell_first = run(config, &fell_after_t);
    EXPECT_FALSE(fell_after_t.has_value());
    EXPECT_EQ(fell_first.steps, whole.steps);
    EXPECT_DOUBLE_EQ(fell_first.fitness, 0.75 * whole.fitness);
}

// fitness.balanced_end: an episode that reaches its end forfeits as a fall unless its
// extrapolated centre of mass lies inside its feet's support then (after the watch, when
// there is one); the reading is EpisodeOptions::xcom_margin_at_end_m.
TEST(EvoDynEpisode, AnEndThatCouldNotStopForfeitsWhenAsked) {
    EpisodeConfig config = evodyn_config();
    // AFallForfeitsItsShareOfAPositiveFitness's dragged collapse (F > 0 from the first
    // step, a fall after 0.5 s), stopped by T.
    const auto drag = [](std::int64_t step, sim::Robot& robot) {
        if (step < 100) {
            dBodyAddForce(body_named(robot, "left_foot").id, 200.0, 0.0, 0.0);
        }
    };
    const auto run = [&](const EpisodeConfig& c, std::optional<double>* margin,
                         std::optional<double>* fell_after_t = nullptr) {
        EpisodeOptions options;
        options.before_step = drag;
        options.xcom_margin_at_end_m = margin;
        options.fell_after_t_s = fell_after_t;
        return evaluate_evodyn(lgp::Program{}, zero_reals(), c, options);
    };
    config.gated_speed.fall_forfeit = 0.25;

    // At 0.3 s it stands square on both soles, barely moving: the XCoM is the centre of
    // mass over the soles' middle, half a sole's length from the toes and heels.
    config.termination.duration_s = 0.3;
    std::optional<double> margin = -1.0; // the episode must set it
    const EpisodeResult standing = run(config, &margin);
    ASSERT_EQ(standing.termination, sim::Termination::time_limit);
    ASSERT_GT(standing.fitness, 0.0);
    ASSERT_TRUE(margin.has_value());
    sim::World world(config.world);
    const sim::Robot robot = sim::build_biped14(world, {});
    dVector3 sole;
    dGeomBoxGetLengths(body_named(robot, "left_foot").geoms.front(), sole);
    EXPECT_NEAR(*margin, sole[0] / 2.0, 0.003);
    config.gated_speed.balanced_end = true;
    const EpisodeResult kept = run(config, nullptr);
    EXPECT_EQ(kept.fitness, standing.fitness);
    EXPECT_EQ(kept.state_hash, standing.state_hash);

    // At 0.5 s it is tipping over the dragged foot, still up: the XCoM is past the
    // support and the end forfeits as a fall would, the episode otherwise the same.
    config.termination.duration_s = 0.5;
    config.gated_speed.balanced_end = false;
    const EpisodeResult tipping = run(config, &margin);
    ASSERT_EQ(tipping.termination, sim::Termination::time_limit);
    ASSERT_GT(tipping.fitness, 0.0);
    ASSERT_TRUE(margin.has_value());
    EXPECT_LT(*margin, -0.02);
    const double margin_at_half_second = *margin;
    config.gated_speed.balanced_end = true;
    const EpisodeResult forfeited = run(config, &margin);
    EXPECT_EQ(forfeited.termination, sim::Termination::time_limit);
    EXPECT_EQ(forfeited.steps, tipping.steps);
    EXPECT_EQ(forfeited.state_hash, tipping.state_hash);
    EXPECT_DOUBLE_EQ(forfeited.fitness, 0.75 * tipping.fitness);
    EXPECT_EQ(*margin, margin_at_half_second); // the reading does not depend on the key

    // With a watch, the end is the watch's: T at 0.3 s and 0.2 s watched see no fall,
    // but the robot tipping at 0.5 s, so the balanced 0.3 s forfeits.
    config.termination.duration_s = 0.3;
    config.gated_speed.fall_watch_s = 0.2;
    std::optional<double> fell_after_t;
    const EpisodeResult watched = run(config, &margin, &fell_after_t);
    EXPECT_FALSE(fell_after_t.has_value());
    EXPECT_EQ(watched.state_hash, standing.state_hash); // the result is the one at T
    EXPECT_DOUBLE_EQ(watched.fitness, 0.75 * standing.fitness);
    ASSERT_TRUE(margin.has_value());
    EXPECT_EQ(*margin, margin_at_half_second);
    config.gated_speed.balanced_end = false;
    EXPECT_EQ(run(config, &margin).fitness, standing.fitness);

    // An episode that falls (before T, or in the watch) has no end to read: it forfeits
    // as the fall it is, once.
    config.gated_speed.balanced_end = true;
    config.gated_speed.fall_watch_s = 0.0;
    config.termination.duration_s = 20.0;
    const EpisodeResult fell = run(config, &margin);
    ASSERT_EQ(fell.termination, sim::Termination::fall);
    EXPECT_FALSE(margin.has_value());
    config.gated_speed.balanced_end = false;
    EXPECT_EQ(run(config, nullptr).fitness, fell.fitness);
    config.gated_speed.balanced_end = true;
    config.termination.duration_s = 0.3;
    config.gated_speed.fall_watch_s = 5.0;
    const EpisodeResult fell_in_watch = run(config, &margin, &fell_after_t);
    ASSERT_TRUE(fell_after_t.has_value());
    EXPECT_FALSE(margin.has_value());
    EXPECT_DOUBLE_EQ(fell_in_watch.fitness, 0.75 * standing.fitness);
}

// In the watch only a fall counts: a limit that would have ended the episode (here the
// lateral deviation, checked after the fall rules) neither ends the watch nor hides the
// fall that follows.
TEST(EvoDynEpisode, TheWatchAfterTLooksOnlyForAFall) {
    EpisodeConfig config = evodyn_config();
    config.pushes = {{0.5, 0.0, 300.0}}; // sideways at T = 0.5 s, then the collapse
    const EpisodeResult unlimited = evaluate_evodyn(lgp::Program{}, zero_reals(), config);
    ASSERT_EQ(unlimited.termination, sim::Termination::fall);
    config.evodyn.limits.max_lateral_deviation = 0.05;
    const EpisodeResult limited = evaluate_evodyn(lgp::Program{}, zero_reals(), config);
    ASSERT_EQ(limited.termination, sim::Termination::lateral_deviation);
    ASSERT_LT(limited.steps, unlimited.steps);
    ASSERT_GT(limited.duration_s, 0.5);

    config.termination.duration_s = 0.5;
    config.gated_speed.fall_watch_s = 1.0;
    std::optional<double> fell_after_t;
    EpisodeOptions options;
    options.fell_after_t_s = &fell_after_t;
    const EpisodeResult watched = evaluate_evodyn(lgp::Program{}, zero_reals(), config, options);
    EXPECT_EQ(watched.termination, sim::Termination::time_limit);
    ASSERT_TRUE(fell_after_t.has_value());
    EXPECT_NEAR(*fell_after_t, unlimited.duration_s, 1e-9);
}

// fitness.cutoffs_forfeit: an episode cut off by the lateral deviation or a long first
// step forfeits as a fall does, before T and in the watch; without it, it keeps its F.
TEST(EvoDynEpisode, ACutOffForfeitsOnlyWhenAsked) {
    EpisodeConfig config = evodyn_config();
    // AFallForfeitsItsShareOfAPositiveFitness's forward drag, with the whole robot pushed
    // sideways as well, so that the lateral limit stops it while F > 0.
    const auto drag = [](std::int64_t step, sim::Robot& robot) {
        if (step < 100) {
            dBodyAddForce(body_named(robot, "left_foot").id, 200.0, 0.0, 0.0);
            dBodyAddForce(robot.body(sim::Role::pelvis).id, 0.0, 40.0, 0.0);
        }
    };
    config.evodyn.limits.max_lateral_deviation = 0.02;
    config.gated_speed.fall_forfeit = 0.25;
    const EpisodeResult kept = pushed(config, drag);
    ASSERT_EQ(kept.termination, sim::Termination::lateral_deviation);
    ASSERT_GT(kept.fitness, 0.0);
    config.gated_speed.cutoffs_forfeit = true;
    const EpisodeResult cut = pushed(config, drag);
    EXPECT_EQ(cut.termination, sim::Termination::lateral_deviation);
    EXPECT_EQ(cut.steps, kept.steps);
    EXPECT_EQ(cut.state_hash, kept.state_hash);
    EXPECT_DOUBLE_EQ(cut.fitness, 0.75 * kept.fitness);

    // The same cut-off in the watch after T (T 0.1 s before it, the watch ending 10 ms
    // after it, before the fall): forfeited only when asked.
    const double cut_at = cut.duration_s;
    config.evodyn.limits.max_lateral_deviation.reset();
    const EpisodeResult fall = pushed(config, drag);
    ASSERT_EQ(fall.termination, sim::Termination::fall);
    ASSERT_GT(fall.duration_s, cut_at + 0.01);
    config.evodyn.limits.max_lateral_deviation = 0.02;
    config.termination.duration_s = cut_at - 0.1;
    const EpisodeResult at_t = pushed(config, drag);
    ASSERT_EQ(at_t.termination, sim::Termination::time_limit);
    ASSERT_GT(at_t.fitness, 0.0);
    config.gated_speed.fall_watch_s = 0.11;
    std::optional<double> fell_after_t;
    EpisodeOptions options;
    options.before_step = drag;
    options.fell_after_t_s = &fell_after_t;
    const EpisodeResult watched = evaluate_evodyn(lgp::Program{}, zero_reals(), config, options);
    EXPECT_EQ(watched.termination, sim::Termination::time_limit);
    EXPECT_EQ(watched.state_hash, at_t.state_hash);
    EXPECT_DOUBLE_EQ(watched.fitness, 0.75 * at_t.fitness);
    ASSERT_TRUE(fell_after_t.has_value());
    EXPECT_NEAR(*fell_after_t, cut_at, 1e-9); // the uninterrupted episode's cut-off
    config.gated_speed.cutoffs_forfeit = false;
    const EpisodeResult ignored = evaluate_evodyn(lgp::Program{}, zero_reals(), config, options);
    EXPECT_FALSE(fell_after_t.has_value());
    EXPECT_EQ(ignored.fitness, at_t.fitness);

    // What counts as a cut-off: §3.2.3's additional criteria, nothing else.
    for (int code = 0; code < sim::termination_count; ++code) {
        const auto t = static_cast<sim::Termination>(code);
        EXPECT_EQ(sim::is_cutoff(t), t == sim::Termination::lateral_deviation ||
                                         t == sim::Termination::long_first_step)
            << sim::termination_name(t);
    }
}

TEST(EvoDynEpisode, ABlowUpGetsTheWorstFitnessAndItsFlag) {
    EpisodeConfig config = evodyn_config();
    config.evodyn.max_torque = 1e7;
    std::vector<double> reals = zero_reals();
    reals[amplitude + 4] = 1e7; // the right ankle's pitch, on a 0.65 kg foot
    reals[phase + 4] = pi / 2;
    const EpisodeResult r = evaluate_evodyn(lgp::Program{}, reals, config);
    EXPECT_EQ(r.termination, sim::Termination::blow_up);
    EXPECT_TRUE(r.blew_up);
    EXPECT_EQ(r.fitness, blow_up_fitness);
    EXPECT_EQ(r.distance_m, 0.0);
}

// Finite reals whose Eq. 6 overflows: k_1 t + δ_1 = ∞ at the second update, and
// sin ∞ = NaN. ODE aborted on that torque; now it ends the episode as a blow-up.
TEST(EvoDynEpisode, ATorqueThatIsNotFiniteIsABlowUpBeforeItReachesTheWorld) {
    std::vector<double> reals = zero_reals();
    reals[amplitude] = 10.0;
    reals[frequency] = std::numeric_limits<double>::max();
    reals[phase] = std::numeric_limits<double>::max();
    const EpisodeResult r = evaluate_evodyn(lgp::Program{}, reals, evodyn_config());
    EXPECT_EQ(r.termination, sim::Termination::blow_up);
    EXPECT_TRUE(r.blew_up);
    EXPECT_EQ(r.steps, 25); // the first interval ran; the second update's torque is NaN
    EXPECT_EQ(r.fitness, blow_up_fitness);
    for (const auto& [name, value] : real_metrics(r)) {
        EXPECT_TRUE(std::isfinite(value)) << name;
    }
}

TEST(EvoDynEpisode, SameProgramRealsAndConfigGiveTheSameEpisodeBitForBit) {
    const EpisodeConfig config = evodyn_config();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const lgp::Program program = random_program(seed);
        const std::vector<double> reals = random_reals(seed);
        const EpisodeResult a = evaluate_evodyn(program, reals, config);
        const EpisodeResult b = evaluate_evodyn(program, reals, config);
        EXPECT_EQ(a.state_hash, b.state_hash) << seed;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.fitness), std::bit_cast<std::uint64_t>(b.fitness));
        EXPECT_EQ(a.steps, b.steps);
        std::vector<double> other = reals;
        other[amplitude] += 1e-9;
        EXPECT_NE(evaluate_evodyn(program, other, config).state_hash, a.state_hash) << seed;
    }
}

TEST(EvoDynEpisode, RandomControllersUseEnergyAndTheRecordedTorquesReplayOpenLoop) {
    const EpisodeConfig config = evodyn_config();
    for (std::uint64_t seed : {4u, 5u}) {
        std::vector<double> torques;
        EpisodeOptions options;
        options.torques = &torques;
        const EpisodeResult r =
            evaluate_evodyn(random_program(seed), random_reals(seed), config, options);
        EXPECT_FALSE(r.blew_up) << seed;
        EXPECT_GT(r.energy_j, 0.0) << seed;
        const auto updates = static_cast<std::size_t>((r.steps + 24) / 25);
        ASSERT_EQ(torques.size(), updates * sim::biped14_dofs) << seed;
        for (const double tau : torques) {
            EXPECT_LE(std::fabs(tau), 70.0);
        }
        EXPECT_EQ(drive_open_loop_torques(torques, r.steps, config), r.state_hash) << seed;
    }
}

// The first step forward (EpisodeResult::first_step_ahead_s) is measured in every
// episode, asked for or not, and is the foot meter's: set exactly when a lift came down
// more than 5 cm ahead, at a step's end within the episode. Random controllers at
// screen E18's joints (docs/results.md), where about one in twenty steps forward:
// the first that does ends the loop.
TEST(EvoDynEpisode, TheFirstStepForwardIsTimedInEveryEpisode) {
    EpisodeConfig config = evodyn_config();
    config.evodyn.joint_friction = 35.0;
    config.humanoid.joint_range_scale = 0.25;
    int stepped = 0;
    int not_stepped = 0;
    for (std::uint64_t seed = 1; seed <= 100 && stepped == 0; ++seed) {
        sim::FootLifts feet;
        EpisodeOptions options;
        options.foot_lifts = &feet;
        const EpisodeResult watched =
            evaluate_evodyn(random_program(seed), random_reals(seed), config, options);
        EXPECT_EQ(watched.first_step_ahead_s.has_value(), feet.lifts_ahead > 0) << seed;
        if (!watched.first_step_ahead_s) {
            ++not_stepped;
            continue;
        }
        ++stepped;
        EXPECT_GT(*watched.first_step_ahead_s, 0.0) << seed;
        EXPECT_LE(*watched.first_step_ahead_s, watched.duration_s) << seed;
        const double steps = *watched.first_step_ahead_s / config.world.dt;
        EXPECT_NEAR(steps, std::round(steps), 1e-6) << seed;
        // Without the meter's report asked for, the same.
        const EpisodeResult plain =
            evaluate_evodyn(random_program(seed), random_reals(seed), config);
        EXPECT_EQ(plain.first_step_ahead_s, watched.first_step_ahead_s) << seed;
    }
    // Both kinds, so that neither branch above went untried.
    EXPECT_EQ(stepped, 1);
    EXPECT_GT(not_stepped, 0);
}

// The weight over a foot (EpisodeResult::weight_over_foot_s) is the foot meter's sum
// times dt, measured asked for or not. The statue that joint friction holds keeps its
// weight between its feet (the start pose is symmetric), and some random controller at
// screen E18's joints leans for seconds: the measure tells them apart.
TEST(EvoDynEpisode, TheWeightOverAFootIsMeasuredInEveryEpisode) {
    EpisodeConfig config = evodyn_config();
    config.evodyn.joint_friction = 35.0;
    config.humanoid.joint_range_scale = 0.25;
    const EpisodeResult statue = evaluate_evodyn(lgp::Program{}, zero_reals(), config);
    ASSERT_EQ(statue.termination, sim::Termination::time_limit);
    EXPECT_LT(statue.weight_over_foot_s, 0.01 * statue.duration_s);
    double most = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        sim::FootLifts feet;
        EpisodeOptions options;
        options.foot_lifts = &feet;
        const EpisodeResult watched =
            evaluate_evodyn(random_program(seed), random_reals(seed), config, options);
        EXPECT_DOUBLE_EQ(watched.weight_over_foot_s, feet.weight_over_foot_steps * config.world.dt)
            << seed;
        EXPECT_LE(watched.weight_over_foot_s, watched.duration_s) << seed;
        const EpisodeResult plain =
            evaluate_evodyn(random_program(seed), random_reals(seed), config);
        EXPECT_EQ(plain.weight_over_foot_s, watched.weight_over_foot_s) << seed;
        most = std::max(most, watched.weight_over_foot_s);
    }
    EXPECT_GT(most, 1.0);
}

// evodyn.joint_friction: joints that resist being turned hold the start pose that
// collapses in 0.91 s when they are free (above), and friction does no counted work.
TEST(EvoDynEpisode, JointFrictionHoldsTheStartPoseForTheWholeEpisode) {
    EpisodeConfig config = evodyn_config();
    config.evodyn.joint_friction = 5.0;
    const EpisodeResult r = evaluate_evodyn(lgp::Program{}, zero_reals(), config);
    EXPECT_EQ(r.termination, sim::Termination::time_limit);
    EXPECT_EQ(r.steps, 10000);
    EXPECT_FALSE(r.fell);
    EXPECT_EQ(r.energy_j, 0.0);
    EXPECT_LT(std::fabs(r.distance_m), 0.01);
}

// A torque below the friction turns nothing; one above it does. A constant torque is
// k_i = 0 and δ_i = π/2: r_i = A_i sin(π/2) = A_i (Eq. 6).
TEST(EvoDynEpisode, JointFrictionYieldsOnlyToATorqueAboveIt) {
    EpisodeConfig config = evodyn_config();
    config.termination.duration_s = 0.5;
    config.evodyn.joint_friction = 20.0;
    constexpr std::size_t waist_pitch = 12; // r13; positive leans the upper body forward
    auto waist_angle_after = [&](double torque) {
        std::vector<double> reals = zero_reals();
        reals[amplitude + waist_pitch] = torque;
        reals[phase + waist_pitch] = pi / 2.0;
        double angle = 0.0;
        EpisodeOptions options;
        options.before_step = [&](std::int64_t, sim::Robot& robot) {
            angle = robot.angle(waist_pitch);
        };
        evaluate_evodyn(lgp::Program{}, reals, config, options);
        return angle;
    };
    EXPECT_LT(std::fabs(waist_angle_after(-10.0)), 0.06); // within world.motor_slack
    EXPECT_LT(std::fabs(waist_angle_after(10.0)), 0.06);
    EXPECT_GT(waist_angle_after(40.0), 0.9); // leaning forward against the 60° stop
}

// evodyn.roll_friction: the roll DOFs held by their own friction, the others by
// joint_friction. A torque of 20 N·m turns the waist's roll past 5 N·m of roll
// friction, and neither its pitch (35 N·m) nor, without the key, its roll.
TEST(EvoDynEpisode, RollFrictionHoldsTheRollJointsApart) {
    EpisodeConfig config = evodyn_config();
    config.termination.duration_s = 0.5;
    config.evodyn.joint_friction = 35.0;
    constexpr std::size_t waist_pitch = 12; // r13
    constexpr std::size_t waist_roll = 13;  // r14
    auto angle_after = [&](std::size_t dof) {
        std::vector<double> reals = zero_reals();
        reals[amplitude + dof] = 20.0; // a constant 20 N·m (k = 0, δ = π/2)
        reals[phase + dof] = pi / 2.0;
        double angle = 0.0;
        EpisodeOptions options;
        options.before_step = [&](std::int64_t, sim::Robot& robot) { angle = robot.angle(dof); };
        evaluate_evodyn(lgp::Program{}, reals, config, options);
        return std::fabs(angle);
    };
    EXPECT_LT(angle_after(waist_roll), 0.06); // within world.motor_slack
    config.evodyn.roll_friction = 5.0;
    EXPECT_GT(angle_after(waist_roll), 0.3);
    EXPECT_LT(angle_after(waist_pitch), 0.06);
}

// evodyn.joint_return_s: a push above the friction bends the waist, and once it ends the
// held joint stays bent where the returning one comes back to the start pose.
TEST(EvoDynEpisode, ReturningJointsComeBackToTheStartPoseAfterAPush) {
    EpisodeConfig config = evodyn_config();
    config.termination.duration_s = 2.0;
    config.evodyn.joint_friction = 35.0;
    constexpr std::size_t waist_pitch = 12; // r13; positive leans the upper body forward
    auto waist_angles = [&](std::optional<double> return_s) {
        config.evodyn.joint_return_s = return_s;
        std::vector<double> angles;
        EpisodeOptions options;
        options.before_step = [&](std::int64_t step, sim::Robot& robot) {
            robot.set_torque(waist_pitch, step < 50 ? 60.0 : 0.0, 70.0); // 0.1 s, then none
            angles.push_back(robot.angle(waist_pitch));
        };
        const EpisodeResult r = evaluate_evodyn(lgp::Program{}, zero_reals(), config, options);
        EXPECT_EQ(r.termination, sim::Termination::time_limit);
        return angles;
    };
    const std::vector<double> held = waist_angles(std::nullopt);
    const std::vector<double> returned = waist_angles(0.2);
    ASSERT_EQ(held.size(), 1000u);
    ASSERT_EQ(returned.size(), 1000u);
    EXPECT_GT(held[100], 0.1); // bent forward by the push, either way
    EXPECT_GT(returned[100], 0.1);
    EXPECT_NEAR(held.back(), held[200], 0.01);   // held where the push left it
    EXPECT_LT(std::fabs(returned.back()), 0.06); // back within world.motor_slack
}

TEST(EvoDynEpisode, WithJointFrictionTheRecordedTorquesStillReplayOpenLoop) {
    EpisodeConfig config = evodyn_config();
    config.evodyn.joint_friction = 10.0;
    std::vector<double> torques;
    EpisodeOptions options;
    options.torques = &torques;
    const EpisodeResult r = evaluate_evodyn(random_program(6), random_reals(6), config, options);
    EXPECT_NE(r.state_hash, evaluate_evodyn(random_program(6), random_reals(6), evodyn_config())
                                .state_hash); // the friction changed the episode
    EXPECT_EQ(drive_open_loop_torques(torques, r.steps, config), r.state_hash);
    // Joints that return are set again at every update, in the open-loop drive as well.
    config.evodyn.joint_return_s = 0.5;
    std::vector<double> returning;
    options.torques = &returning;
    const EpisodeResult back = evaluate_evodyn(random_program(6), random_reals(6), config, options);
    EXPECT_NE(back.state_hash, r.state_hash); // the return changed the episode
    EXPECT_EQ(drive_open_loop_torques(returning, back.steps, config), back.state_hash);
}

TEST(EvoDynEpisode, RefusesBadRealsAndAModelOtherThanBiped14) {
    const EpisodeConfig config = evodyn_config();
    EXPECT_THROW(evaluate_evodyn(lgp::Program{}, std::vector<double>(83, 0.0), config),
                 std::invalid_argument);
    std::vector<double> reals = zero_reals();
    reals[50] = std::nan("");
    EXPECT_THROW(evaluate_evodyn(lgp::Program{}, reals, config), std::invalid_argument);
    EpisodeConfig humanoid = config;
    humanoid.model = sim::Model::humanoid26;
    EXPECT_THROW(evaluate_evodyn(lgp::Program{}, zero_reals(), humanoid), sim::SettingError);
    // And ODE mode does not drive biped14.
    EXPECT_THROW(evaluate(lgp::Program{}, config), sim::SettingError);
}

TEST(EvoDynEpisode, RefusesAProgramForAnotherLayout) {
    // r67 of the ode layout is a sensor; here it is a touch sensor that cannot be written.
    const lgp::Program writes_a_sensor = {{60, 60, 1, 67}};
    EXPECT_ANY_THROW(evaluate_evodyn(writes_a_sensor, zero_reals(), evodyn_config()));
}

} // namespace
} // namespace strider::control
